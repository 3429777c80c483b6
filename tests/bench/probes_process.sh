#!/bin/sh
# The example room's default bake (examples/room_bake.json: 120 probes, 1024 rays, 2 bounces, the
# courtyard sky) as a whole process, A/B against a baseline build, the two runs alternating so
# that this VM's drifting speed hits both alike; prints each side's median and the median of the
# per-pair ratios (new / base).
#   tests/bench/probes_process.sh NEW_BUILD_DIR BASE_BUILD_DIR [PAIRS]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
new=$1 base=$2 pairs=${3:-15}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene="$here/../../examples/room.gltf" bake="$here/../../examples/room_bake.json"
. "$here/timing.sh"
one() {  # build dir, output: seconds of one run
  start=$(date +%s.%N)
  "$1/probebake" probes "$scene" --bake "$bake" -o "$work/$2.json" -q
  end=$(date +%s.%N)
  awk "BEGIN { print $end - $start }"
}
: > "$work/new" ; : > "$work/base" ; : > "$work/ratio"
i=0
while [ $i -lt "$pairs" ]; do
  b=$(one "$base" base); n=$(one "$new" new)
  echo "$b" >> "$work/base"; echo "$n" >> "$work/new"; awk "BEGIN { print $n / $b }" >> "$work/ratio"
  i=$((i + 1))
done
printf 'base %s: median %.3f s\nnew  %s: median %.3f s\nper-pair ratio new/base: median %.3f (min %.3f, max %.3f, %d pairs)\n' \
  "$base" "$(median < "$work/base")" "$new" "$(median < "$work/new")" "$(median < "$work/ratio")" \
  "$(sort -g "$work/ratio" | head -1)" "$(sort -g "$work/ratio" | tail -1)" "$pairs"
