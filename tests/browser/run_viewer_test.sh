#!/bin/sh
# ctest browser_viewer: bakes the example room (examples/room_bake.json, 256 rays, with --ktx2; and
# placed adaptively, 64 rays) and prefilters the example sky, then runs viewer_test.mjs in headless Chromium. With a sixth
# argument, the same test at 640×400 on the example's own bake (1024 rays) and a 256² chain, with
# the screenshots written there: the README's, made with
#   sh tests/browser/run_viewer_test.sh build/probebake build/tests/browser/browser_reference \
#     build/texcheck/node_modules "$PWD" build/viewer_shots examples/viewer/screenshots
#   sh run_viewer_test.sh PROBEBAKE BROWSER_REFERENCE NODE_MODULES SOURCE_DIR WORK_DIR [SCREENSHOT_DIR]
set -eu
probebake=$1 reference=$2 modules=$3 source=$4 work=$5 shots=${6:-}
rm -rf "$work" && mkdir -p "$work"
rays="--rays 256"
[ -z "$shots" ] || rays=""  # the screenshots: the example's own 1024 rays
# shellcheck disable=SC2086
"$probebake" probes "$source/examples/room.gltf" --bake "$source/examples/room_bake.json" $rays --ktx2 -q -o "$work/room.json"
# The same room placed adaptively (bricks down to level 2), which the viewer samples from NAME.bin.
"$probebake" probes "$source/examples/room.gltf" --bake "$source/examples/room_bake.json" --adaptive --error 0.1 --min-spacing 0.08 \
  --rays 64 -q -o "$work/room_adaptive.json"
if [ -n "$shots" ]; then
  "$probebake" prefilter "$source/examples/courtyard.exr" -o "$work/courtyard_ggx.ktx2" --size 256 --levels 6 -q
  exec node "$source/tests/browser/viewer_test.mjs" --modules "$modules" --source "$source" --data "$work" --reference "$reference" \
    --width 640 --height 400 --screenshots "$shots"
fi
"$probebake" prefilter "$source/examples/courtyard.exr" -o "$work/courtyard_ggx.ktx2" --size 64 -q
exec node "$source/tests/browser/viewer_test.mjs" --modules "$modules" --source "$source" --data "$work" --reference "$reference"
