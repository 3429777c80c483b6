#!/bin/sh
# What a PBR engine samples at run time, from the example sky: a 256² GGX roughness chain (7
# levels) as a KTX2 cube, its irradiance map, the split-sum DFG table, and a reflection probe
# captured in the example room with its own chain; and the chain as a glTF EXT_lights_image_based
# light (courtyard_ibl.gltf and its RGBD PNGs) that Babylon.js loads.
#   sh examples/prefilter_example.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
mkdir -p "$here/out"
"$build/probebake" prefilter "$here/courtyard.exr" -o "$here/out/courtyard_ggx.ktx2" \
  --irradiance "$here/out/courtyard_irradiance.ktx2" --brdf-lut "$here/out/dfg.ktx2" --gltf "$here/out/courtyard_ibl.gltf" -v
"$build/probebake" capture "$here/room.gltf" --bake "$here/room_bake.json" --at 0,1.5,0 --size 64 --samples 32 \
  -o "$here/out/room_capture.ktx2" --prefilter "$here/out/room_capture_ggx.ktx2" -v
