#!/bin/sh
# Whole-process A/B of any commands, for a README figure: ROUNDS rounds; in each, every command in
# turn runs REPS times back to back (timed together, so GNU time's 10 ms CPU resolution is
# divided by REPS); prints each command's per-run median wall and CPU time (user + system).
#   tests/bench/ab_commands.sh ROUNDS REPS "CMD1" "CMD2" ...
# e.g. two builds and a peer on the same input (README "Speed against accuracy").
rounds=$1; reps=$2; shift 2
t=$(mktemp -d)
i=0
while [ $i -lt $rounds ]; do
  k=0
  for c in "$@"; do
    k=$((k+1))
    s=$(date +%s.%N)
    /usr/bin/time -f '%U %S' -o $t/cpu sh -c "k=0; while [ \$k -lt $reps ]; do $c || exit 1; k=\$((k+1)); done" </dev/null >/dev/null 2>$t/err || { echo "failed: $c" >&2; cat $t/err >&2; }
    e=$(date +%s.%N)
    echo "$(awk "BEGIN{print ($e-$s)/$reps}") $(awk -v r=$reps '{print ($1+$2)/r}' $t/cpu)" >> $t/$k
  done
  i=$((i+1))
done
med() { sort -g | awk '{v[NR]=$1} END{print (NR%2)?v[(NR+1)/2]:(v[NR/2]+v[NR/2+1])/2}'; }
k=0
for c in "$@"; do
  k=$((k+1))
  printf '%-3s wall %.4f cpu %.4f  %s\n' "$k" "$(cut -d' ' -f1 $t/$k | med)" "$(cut -d' ' -f2 $t/$k | med)" "$(echo "$c" | cut -c1-110)"
done
rm -rf $t
