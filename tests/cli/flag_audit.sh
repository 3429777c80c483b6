#!/bin/sh
# Goes through every flag of `probebake probes` and `probebake info`, and every key of the bake
# description (man 5 probebake-bake), with 0, negative, NaN, Inf, huge, fractional and wrong-type
# values, and prints one line per run: the arguments (or the description), the exit code and the
# first line of stderr. Values that are accepted (rc=0) are listed first, so a value that quietly
# falls back to a default stands out. Not run by ctest: the refusals it found are tested in
# CliProbes.FlagsThatFellBackToDefaultsOrRambledAreRefusedInOneLine and CliFaults.*.
#   sh tests/cli/flag_audit.sh BUILD_DIR
set -u
BUILD=${1:?give the build folder}
B=$BUILD/probebake
D=$(mktemp -d)
trap 'rm -rf "$D"' EXIT
cp "$(dirname "$0")/../../examples/room.gltf" "$D/room.gltf"
S=$D/room.gltf
run() { out=$("$B" "$@" 2>&1 >/dev/null); rc=$?; printf 'rc=%s | %s | %s\n' "$rc" "$*" "$(echo "$out" | head -1 | cut -c1-200)"; }
desc() { printf '%s' "$1" > "$D/d.json"; out=$("$B" probes "$S" --bake "$D/d.json" -o "$D/p.json" 2>&1 >/dev/null); rc=$?
         printf 'rc=%s | %s | %s\n' "$rc" "$1" "$(echo "$out" | head -1 | cut -c1-200)"; }
{
for flag in --rays --max-rays --bounces --backface-threshold --noise-target --seed --spacing --store-size --store-samples \
            --sky-intensity --sky-rotation --coeffs --threads --max-triangles --max-pixels; do
  for v in 0 -1 nan inf 1e300 abc 2.5; do
    extra=""
    case $flag in --spacing) extra="--grid 0,0,0:1,1,1";; --store-size|--store-samples) extra="--store cube";; esac
    run probes "$S" --points 0,1,0 --rays 16 -o "$D/p.json" $extra $flag=$v
  done
done
for v in "nan,0,0" "1e300,0,0" "a,b,c" "0,0" ""; do run probes "$S" --points "$v" -o "$D/p.json"; done
for v in 0,0,0:1,1,1:0,1,1 0,0,0:1,1,1:1.5,1,1 nan,0,0:1,1,1:2,2,2 0,0,0:1,1,1:2,2 1,1,1:0,0,0:2,2,2; do run probes "$S" --grid "$v" -o "$D/p.json"; done
for f in --sky-color --ambient; do for v in -1,0,0 nan,1,1 1e300,1,1 1,1 a,b,c; do run probes "$S" --points 0,1,0 -o "$D/p.json" $f "$v"; done; done
for f in --window --convention --store --sky-from --scene --shard --exclude; do
  for v in bogus "" -1 3/2 0/0 ,; do run probes "$S" --points 0,1,0 --rays 16 -o "$D/p.json" "$f=$v"; done
done
for v in nan 0 -1 abc; do run info "$S" --threads $v; run info "$S" --scene=$v; run info "$S" --max-pixels=$v; done
run info "$S" --from mirrorball
run info "$S" --colorspace sRGB
P='"probes": [{"points": [[0, 1, 0]]}], "rays": 16'
for k in rays max_rays bounces coeffs seed backface_threshold noise_target; do
  for v in 0 -1 1e999 1e300 '"8"' 2.5 null true '[1]'; do desc "{$P, \"$k\": $v}" | sed 's/"rays": 16, //'; done
done
for k in window convention scene; do for v in '"bogus"' 5 -1 null '[]' '""'; do desc "{$P, \"$k\": $v}"; done; done
for k in relocate double_sided; do for v in 1 '"yes"' null; do desc "{$P, \"$k\": $v}"; done; done
for v in '"Sky"' '[1]' '[""]' null; do desc "{$P, \"exclude\": $v}"; done
for v in '{"color": [-1, 0, 0]}' '{"color": [1e300, 0, 0]}' '{"color": [1, 1]}' '{"map": 5}' '{"color": [1,1,1], "intensity": -1}' \
         '{"color": [1,1,1], "rotation": 1e300}' '{"color": [1,1,1], "layout": "bogus"}' '{}' '{"color":[1,1,1], "x": 1}'; do
  desc "{$P, \"environment\": $v}"
done
for v in '[-1, 0, 0]' '[1e300, 0, 0]' '"x"' '[1,1]'; do desc "{$P, \"ambient\": $v}"; done
for v in '{"lamp": {"falloff": "bogus"}}' '{"lamp": {"spot_falloff": {"cosine_power": -1}}}' '{"lamp": {"spot_falloff": "x"}}' \
         '{"lamp": {"contribution": "some"}}' '{"lamp": {"cookie": 5}}' '{"lamp": 5}' '[]'; do desc "{$P, \"lights\": $v}"; done
for v in '{}' '[{"points": []}]' '[{"points": [[0,0]]}]' '[{"points": [[1e300,0,0]]}]' \
         '[{"grid": {"min": [0,0,0], "max": [1,1,1], "counts": [0,1,1]}}]' '[{"grid": {"min": [0,0,0], "max": [1,1,1], "counts": [1.5,1,1]}}]' \
         '[{"grid": {"min": [0,0,0], "max": [1,1,1], "spacing": 0}}]' '[{"grid": {"min": [0,0,0], "max": [1,1,1], "spacing": 1e-300}}]' \
         '[{"name": 5, "points": [[0,0,0]]}]' '[{"points": [[0,0,0]], "x": 1}]'; do desc "{\"probes\": $v}"; done
} | sort -s -t'|' -k1,1
