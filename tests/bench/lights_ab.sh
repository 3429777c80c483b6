#!/bin/sh
# A/B of the light transport's speed on two builds, runs alternating, medians and their ratio
# (B / A): probebake_bench's single-thread probe bakes (the example room: one spot and the
# emissive lamp; the dense room; wall time, as the benchmarks measure it: TBB's worker does the
# work, so the main thread's CPU time says nothing), and `probebake capture` of the example room (a 32² cube of 16
# samples a texel, timed by its CPU seconds at -j1, which a loaded machine disturbs least).
#   tests/bench/lights_ab.sh BUILD_A BUILD_B [ROUNDS]
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
a=$(cd "$1" && pwd)
b=$(cd "$2" && pwd)
rounds=${3:-5}
[ -x /usr/bin/time ] || { echo "$0: needs GNU time (/usr/bin/time)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/tests/bench/timing.sh"

filter='^BM_ProbeBakeExampleRoom/1/real_time$|^BM_ProbeBakeDenseRoom/1/real_time$'
bench() {  # build, tag: appends "name ms" lines (wall time per bake, each over ≥ 2 s) to $work/bench.<tag>
  "$1/tests/bench/probebake_bench" --benchmark_filter="$filter" --benchmark_min_time=2 --benchmark_format=csv 2>/dev/null |
    awk -F, '/^"BM_/ { gsub(/"/, "", $1); print $1, $3 }' >> "$work/bench.$2"
}
capture() {  # build, tag: appends the CPU seconds of one capture to $work/capture.<tag>
  /usr/bin/time -f '%U %S' -o "$work/cpu" "$1/probebake" capture "$here/examples/room.gltf" --bake "$here/examples/room_bake.json" \
    --at 0,1.5,0 --size 32 --samples 16 -j1 -q -o "$work/cube.exr" > /dev/null 2>&1
  awk '{ print $1 + $2 }' "$work/cpu" >> "$work/capture.$2"
}
i=0
while [ $i -lt "$rounds" ]; do
  bench "$a" A; capture "$a" A
  bench "$b" B; capture "$b" B
  i=$((i + 1))
done
for name in $(awk '{ print $1 }' "$work/bench.A" | sort -u); do
  ma=$(awk -v n="$name" '$1 == n { print $2 }' "$work/bench.A" | median)
  mb=$(awk -v n="$name" '$1 == n { print $2 }' "$work/bench.B" | median)
  printf '%-44s A %8.1f ms  B %8.1f ms  B/A %.3f  (wall ms a bake, medians of %d alternating rounds)\n' "$name" "$ma" "$mb" "$(awk "BEGIN { print $mb / $ma }")" "$rounds"
done
ma=$(median < "$work/capture.A"); mb=$(median < "$work/capture.B")
printf '%-44s A %8.2f s   B %8.2f s   B/A %.3f  (CPU s at -j1, medians of %d alternating rounds)\n' "capture room 32² × 16 samples" "$ma" "$mb" \
  "$(awk "BEGIN { print $mb / $ma }")" "$rounds"
