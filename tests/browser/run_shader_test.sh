#!/bin/sh
# ctest browser_shaders: bakes the example room in every preset with --ktx2 (16 coefficients, few
# rays: the values only have to be the same on both sides) and prefilters the example sky to a
# small chain, then runs shader_test.mjs in headless Chromium.
#   sh run_shader_test.sh PROBEBAKE BROWSER_REFERENCE NODE_MODULES SOURCE_DIR WORK_DIR
set -eu
probebake=$1 reference=$2 modules=$3 source=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
for preset in raw three filament unity godot babylon ext-ibl; do
  "$probebake" probes "$source/examples/room.gltf" --grid -1.7,0.3,-2.2:1.7,2.7,2.2:5,4,6 --sky "$source/examples/courtyard.exr" \
    --rays 16 --coeffs 16 --ktx2 -q --convention "$preset" -o "$work/$preset.json"
done
"$probebake" prefilter "$source/examples/courtyard.exr" -o "$work/sky_ggx.ktx2" --size 32 --levels 5 -q
exec node "$source/tests/browser/shader_test.mjs" --modules "$modules" --source "$source" --data "$work" --reference "$reference"
