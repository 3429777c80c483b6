#!/bin/sh
# What splitting a probe bake costs: a larger grid of the example room (the description's 120
# probes and a 16x8x20 grid, 2680 probes at 256 rays (RAYS=...), 2 bounces, the courtyard sky) baked in one
# process and as N shards run one after another on this machine, each process on one thread
# (-j1) so that CPU time adds up cleanly; then the merge. Prints medians over RUNS of:
#   - one process: wall and CPU seconds, probes per second per core;
#   - N shards: the sum of their CPU and wall seconds, the ratio to one process;
#   - the fixed cost of a shard: (N shards summed - one process) / (N - 1), wall and CPU; and of
#     that, what lies outside the bake (a shard's wall time minus the "seconds" of its --json):
#     start-up, scene load, BVH build, writing the part (the sky's projection and mean maps are
#     made inside the bake, once per process);
#   - merge: wall seconds (reading the parts, filling, writing the probe file);
# and checks that the merged probe file is the one-process file, byte for byte.
#   tests/bench/shard_overhead.sh [BUILD_DIR] [SHARDS] [RUNS]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build} shards=${2:-4} runs=${3:-3} rays=${RAYS:-256}
bin="$build/probebake"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/one" "$work/merged"
. "$here/timing.sh"
scene="$here/../../examples/room.gltf" bake="$here/../../examples/room_bake.json"
set -- probes "$scene" --bake "$bake" --grid -1.9,0.1,-2.4:1.9,2.9,2.4:16,8,20 --rays "$rays" -j1 -q --json
probes=2680

measure() {  # output file for stdout, command...: prints "wall cpu" (seconds) of the command
  out=$1; shift
  python3 -c '
import resource, subprocess, sys, time
start = time.monotonic()
with open(sys.argv[1], "wb") as out:
    code = subprocess.run(sys.argv[2:], stdout=out).returncode
wall = time.monotonic() - start
use = resource.getrusage(resource.RUSAGE_CHILDREN)
if code: sys.exit("failed: " + " ".join(sys.argv[2:]))
print(f"{wall:.4f} {use.ru_utime + use.ru_stime:.4f}")' "$out" "$@"
}
bake_seconds() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["seconds"])' "$1"; }

: > "$work/one_wall"; : > "$work/one_cpu"; : > "$work/sum_wall"; : > "$work/sum_cpu"; : > "$work/fixed"; : > "$work/merge"
i=0
while [ $i -lt "$runs" ]; do
  read -r wall cpu <<EOF
$(measure "$work/one.out" "$bin" "$@" -o "$work/one/bake.json")
EOF
  echo "$wall" >> "$work/one_wall"; echo "$cpu" >> "$work/one_cpu"
  sw=0 sc=0 k=0
  rm -f "$work"/*.part
  while [ $k -lt "$shards" ]; do
    read -r wall cpu <<EOF
$(measure "$work/shard.out" "$bin" "$@" --shard "$k/$shards" -o "$work/$k.part")
EOF
    sw=$(awk "BEGIN { print $sw + $wall }"); sc=$(awk "BEGIN { print $sc + $cpu }")
    awk "BEGIN { print $wall - $(bake_seconds "$work/shard.out") }" >> "$work/fixed"
    k=$((k + 1))
  done
  echo "$sw" >> "$work/sum_wall"; echo "$sc" >> "$work/sum_cpu"
  read -r wall cpu <<EOF
$(measure "$work/merge.out" "$bin" merge "$work"/*.part -o "$work/merged/bake.json" 2>/dev/null)
EOF
  echo "$wall" >> "$work/merge"
  cmp -s "$work/one/bake.json" "$work/merged/bake.json" && cmp -s "$work/one/bake.bin" "$work/merged/bake.bin" ||
    { echo "the merged probe file differs from the one-process file" >&2; exit 1; }
  i=$((i + 1))
done

ow=$(median < "$work/one_wall") oc=$(median < "$work/one_cpu") nw=$(median < "$work/sum_wall") nc=$(median < "$work/sum_cpu")
printf '%d probes at %d rays, %d runs, every process -j1; merged file identical to the one-process file\n' "$probes" "$rays" "$runs"
printf 'one process:        median wall %.2f s, CPU %.2f s: %.0f probes/s/core\n' "$ow" "$oc" "$(awk "BEGIN { print $probes / $oc }")"
printf '%2d shards (summed): median wall %.2f s, CPU %.2f s: %.3fx the one-process CPU\n' "$shards" "$nw" "$nc" "$(awk "BEGIN { print $nc / $oc }")"
printf 'fixed cost a shard: %.3f s wall, %.3f s CPU ((N shards - one process) / (N - 1), of the medians)\n' \
  "$(awk "BEGIN { print ($nw - $ow) / ($shards - 1) }")" "$(awk "BEGIN { print ($nc - $oc) / ($shards - 1) }")"
printf '  of it outside the bake: median %.3f s (min %.3f, max %.3f over %d shards): start, scene load, BVH, part\n' \
  "$(median < "$work/fixed")" "$(sort -g "$work/fixed" | head -1)" "$(sort -g "$work/fixed" | tail -1)" "$(wc -l < "$work/fixed")"
printf 'merge:              median wall %.3f s\n' "$(median < "$work/merge")"
