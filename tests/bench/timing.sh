# Shared by the whole-process benchmark scripts (sourced): median timings of commands.
# Needs $runs and $work set by the caller.

median() {  # the median of the numbers on stdin
  sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

time_runs() {  # label, command...: prints "label: median s (min .. max) over N runs"
  label=$1; shift
  : > "$work/times"
  i=0
  while [ $i -lt "$runs" ]; do
    start=$(date +%s.%N); "$@" >/dev/null 2>&1; end=$(date +%s.%N)
    awk "BEGIN { print $end - $start }" >> "$work/times"
    i=$((i + 1))
  done
  printf '%-58s median %.3f s  (min %.3f, max %.3f, %d runs)\n' "$label" "$(median < "$work/times")" \
    "$(sort -g "$work/times" | head -1)" "$(sort -g "$work/times" | tail -1)" "$runs"
}
