#!/bin/sh
# Two `probebake prefilter` runs writing the same chain of EXR faces at once, ROUNDS times: how
# many rounds leave a mix of both runs' files (README "Outputs and faults").
#   sh tests/bench/concurrent_writers.sh BINARY [SIZE] [ROUNDS]
# The two inputs are the example map as float and as half EXR: the same work, different bytes.
# A face equal in both runs' serial outputs says nothing and is skipped.
set -eu
B=$1; S=${2:-32}; N=${3:-20}
here=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT; cd "$dir"
"$B" convert "$here/examples/courtyard.exr" -o one.exr --size 64 --format float -q
"$B" convert "$here/examples/courtyard.exr" -o two.exr --size 64 --format half -q
"$B" prefilter one.exr -o a.exr --size "$S" --samples 1 -q
"$B" prefilter two.exr -o b.exr --size "$S" --samples 1 -q
mixed=0
for i in $(seq 1 "$N"); do
  "$B" prefilter one.exr -o chain.exr --size "$S" --samples 1 -q & "$B" prefilter two.exr -o chain.exr --size "$S" --samples 1 -q & wait
  na=0; nb=0
  for f in chain_*.exr; do
    g=${f#chain}
    cmp -s "a$g" "b$g" && continue
    cmp -s "$f" "a$g" && na=$((na + 1))
    cmp -s "$f" "b$g" && nb=$((nb + 1))
  done
  if [ $na -gt 0 ] && [ $nb -gt 0 ]; then mixed=$((mixed + 1)); fi
done
echo "$B: size $S, $mixed of $N rounds mixed both runs' files"
