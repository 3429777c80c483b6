#!/bin/sh
# The proof that a refactoring changed no output: runs every example (examples/run.sh) and a fixed
# list of further CLI runs covering every command, every layout and every output format, then
# writes one "sha256  relative-path" line per output file, sorted. Run it on two builds and diff:
#   sh tests/bench/output_hashes.sh BUILD_DIR OUT.txt
#   sh tests/bench/output_hashes.sh /work/scratch/base/build base.txt
#   sh tests/bench/output_hashes.sh build mine.txt && diff base.txt mine.txt && echo identical
# The work folder is fixed ($PROBEBAKE_HASH_WORK, default /tmp/probebake-output-hashes, emptied
# first) because some outputs name their inputs by path (the sh batch's JSON lines, the probe
# file's name of its .bin); keep it the same for the two builds you compare. Both builds must be
# of the same project version: the KTX2 KTXwriter, the glTF generator, the probe file's generator
# and OIIO's Software attribute say "probebake VERSION". Nothing written names a time or a commit.
# Excluded: what commands print with -v or --json about timings (seconds, Mrays/s), which goes
# to /dev/null here; every file they write is hashed. Takes about a minute on one core.
set -eu
[ $# -eq 2 ] || { echo "usage: $0 BUILD_DIR OUT.txt" >&2; exit 2; }
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
out=$(realpath -m "$2")
work=${PROBEBAKE_HASH_WORK:-/tmp/probebake-output-hashes}
pb="$build/probebake"
[ -x "$pb" ] || { echo "$0: no $pb" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work"
cp -r "$src/examples" "$work/examples"
rm -rf "$work/examples/out"
cd "$work"
mkdir -p in o
# Every example (they write into examples/out).
sh examples/run.sh "$build" > o/examples_stdout.txt 2> /dev/null

# Inputs: the example sky, and a small one so the many runs below stay quick.
cp examples/courtyard.exr in/sky.exr
"$pb" convert in/sky.exr -o in/small.exr --size 64 -q
run() { "$pb" "$@" -q > /dev/null; }
text() { name=$1; shift; "$pb" "$@" > "o/$name" 2> /dev/null; }

# convert: every layout, every format, every texture pixel format, mips, and back.
for layout in latlong mirrorball angular octahedral hcross vcross hstrip vstrip; do
  run convert in/small.exr --to $layout --size 32 -o "o/c_$layout.exr"
done
run convert in/small.exr --to cube --size 16 -o o/c_cube.ktx2
run convert in/small.exr --to cube --size 16 -o o/c_cube.dds
run convert in/small.exr --to faces --size 16 -o o/c_faces.exr
run convert in/small.exr --to octahedral --size 32 -o o/c_oct.ktx2
run convert in/small.exr --to latlong --size 32 -o o/c_ll.dds
for format in rgba16f rgba32f b10g11r11 e5b9g9r9 rgba8srgb; do
  run convert in/small.exr --size 16 --format $format --mips 0 -o "o/c_$format.ktx2"
  run convert in/small.exr --size 16 --format $format --mips 3 -o "o/c_$format.dds"
done
run convert in/small.exr --format float --size 32 -o o/c_float.exr
run convert in/small.exr --size 32 -o o/c_ll.hdr
run convert in/small.exr --size 32 -o o/c_ll.png
run convert in/small.exr --to mirrorball --size 32 -o o/c_ball.png
run convert in/small.exr --size 32 -o o/c_same.exr
for layout in mirrorball angular octahedral; do
  run convert "o/c_$layout.exr" --from $layout --size 32 -o "o/c_${layout}_back.exr"
done
for layout in hcross vcross hstrip vstrip; do run convert "o/c_$layout.exr" --size 16 -o "o/c_${layout}.ktx2"; done
run convert o/c_cube.ktx2 --size 32 -o o/c_cube_back.exr
run convert o/c_cube.dds --to octahedral --size 32 -o o/c_cube_oct.exr
run convert o/c_faces.exr --size 32 -o o/c_faces_back.exr
run convert o/c_ll.png --size 16 -o o/c_png_cube.ktx2
run convert o/c_ll.hdr --negative zero --nan fail --size 16 -o o/c_hdr_cube.dds
run convert in/sky.exr --size 48 -o o/c_big_cube.ktx2

# sh: every preset, window and coefficient count, irradiance, rotation, reconstructions, shards.
for conv in raw three filament unity godot babylon ext-ibl; do
  text "sh_$conv.txt" sh in/small.exr --convention $conv
  text "sh_${conv}_irr.json" sh in/small.exr --convention $conv --irradiance --json
done
for window in none hann lanczos auto; do
  for coeffs in 4 9 16; do text "sh_${window}_$coeffs.txt" sh in/small.exr --window $window --coeffs $coeffs; done
done
text sh_rot.txt sh in/small.exr --rotate 30,10,5 --coeffs 16
text sh_oct.txt sh o/c_octahedral.exr --from octahedral
text sh_cube.json sh o/c_cube.ktx2 o/c_hcross.exr o/c_faces.exr --json
text sh_rec.txt sh in/small.exr --coeffs 16 --reconstruct o/sh_rec.exr
text sh_rec_cube.txt sh in/small.exr --irradiance --reconstruct o/sh_rec.ktx2 --reconstruct-size 8
text sh_rec_ball.txt sh in/small.exr --reconstruct o/sh_rec_ball.exr --reconstruct-layout mirrorball --reconstruct-size 16
printf '%s\n' in/small.exr o/c_cube.ktx2 o/c_mirrorball_back.exr > o/list.txt
for k in 0 1; do run sh @o/list.txt --json --shard $k/2 -o "o/sh_part$k.txt"; done
text sh_merged.jsonl merge o/sh_part1.txt o/sh_part0.txt

# prefilter: each lobe model, the sampler, brute irradiance, per-level images, formats.
for model in ggx phong blinn; do run prefilter in/small.exr --model $model --size 16 -o "o/p_$model.ktx2"; done
run prefilter in/small.exr --size 16 --samples 16 -o o/p_samples.dds
run prefilter in/small.exr --size 16 --samples 16 --unfiltered -o o/p_unfiltered.ktx2
run prefilter in/small.exr --size 8 --levels 2 -o o/p_levels.exr
run prefilter in/small.exr --size 16 --format rgba32f --irradiance o/p_irr.ktx2 --irradiance-method brute --irradiance-size 8 \
  --brdf-lut o/p_dfg.exr --brdf-lut-size 16 -o o/p_full.ktx2
run prefilter in/small.exr --size 16 --gltf o/p_ibl.gltf -o o/p_ibl.ktx2
run prefilter o/c_octahedral.exr --from octahedral --size 8 --reference -o o/p_ref.ktx2

# probes, capture, merge of probe parts, info.
bake="--bake examples/room_bake.json"
run probes examples/room.gltf $bake --grid 0,0.5,0:3,2.5,3:2,2,2 --rays 64 --coeffs 16 --window hann --convention three \
  --store octahedral --store-size 8 --store-samples 4 --ktx2 -o o/probes_a.json
run probes examples/room.gltf $bake --points "0,1,0;1,1.5,1" --rays 64 --store cube --store-size 4 --store-samples 4 -o o/probes_b.json
for k in 0 1; do run probes examples/room.gltf $bake --grid 0,0.5,0:3,2.5,3:2,2,2 --rays 64 --shard $k/2 -o "o/probes_part$k.txt"; done
"$pb" merge o/probes_part0.txt o/probes_part1.txt -o o/probes_merged.json 2> /dev/null
run capture examples/room.gltf $bake --at 0,1.5,0 --size 8 --samples 4 --to octahedral -o o/capture_oct.exr
run capture examples/room.gltf $bake --at 0,1.5,0 --size 8 --samples 4 --prefilter o/capture_ggx.dds --model phong -o o/capture.ktx2
# Every kind of light and light setting: the room with a point light of each distance falloff
# (linear, range from glTF's range, none through "*") and a sun of indirect contribution added,
# its spot of a cosine-power cone with a cookie.
python3 - examples/room.gltf in/lights.gltf << 'PY'
import json, sys
g = json.load(open(sys.argv[1]))
lights = g["extensions"]["KHR_lights_punctual"]["lights"]
added = [({"name": "lamp", "type": "point", "intensity": 20, "color": [1, 0.9, 0.8]}, [0.6, 2.2, -0.8], None),
         ({"name": "lamp_range", "type": "point", "intensity": 15, "range": 2.5}, [-1.0, 1.8, 1.0], None),
         ({"name": "lamp_plain", "type": "point", "intensity": 0.5}, [0.0, 2.5, 1.5], None),
         ({"name": "sun", "type": "directional", "intensity": 4, "color": [1, 0.95, 0.9]}, [0, 5, 0], [-0.5, 0.1, 0, 0.8602325])]
for light, at, rotation in added:
    node = {"name": light["name"], "translation": at, "extensions": {"KHR_lights_punctual": {"light": len(lights)}}}
    if rotation: node["rotation"] = rotation
    lights.append(light)
    g["nodes"].append(node)
    g["scenes"][0]["nodes"].append(len(g["nodes"]) - 1)
json.dump(g, open(sys.argv[2], "w"))
PY
cat > in/lights_bake.json << 'JSON'
{"environment": {"map": "../examples/courtyard.exr"}, "rays": 64, "bounces": 2, "seed": 3,
 "lights": {"spot": {"spot_falloff": {"cosine_power": 3}, "cookie": "../examples/courtyard.exr"},
            "lamp": {"falloff": "linear"}, "sun": {"contribution": "indirect"}, "*": {"falloff": "none"},
            "lamp_range": {}}}
JSON
lights="--bake in/lights_bake.json"
run probes in/lights.gltf $lights --grid -1.5,0.5,-2:1.5,2.5,2:3,2,3 --rays 64 -o o/probes_lights.json
run probes in/lights.gltf $lights --points "0,1,0;1,1.5,1" --rays 64 --cache-rays 16 -o o/probes_lights_cache.json
run capture in/lights.gltf $lights --at 0,1.5,0 --size 8 --samples 4 -o o/capture_lights.exr
for f in in/sky.exr o/c_cube.ktx2 o/c_ll.png o/c_faces_px.exr o/c_hcross.exr; do
  text "info_$(basename "$f").txt" info "$f"
  text "info_$(basename "$f").json" info "$f" --json
done
text info_square.txt info o/c_mirrorball.exr
text info_ball.json info o/c_mirrorball.exr --from mirrorball --json
text info_room.txt info examples/room.gltf
text info_room.json info examples/room.gltf --json

find . -type f ! -path ./in/sky.exr -print | LC_ALL=C sort | sed 's|^\./||' | xargs sha256sum > "$out"
echo "$(wc -l < "$out") files hashed into $out (outputs in $work)"
