#!/bin/sh
# Bakes the example room's light probes: a 5×4×6 grid of 9-coefficient SH probes lit by the
# courtyard sky through the window, the ceiling lamp and the spot light, with two bounces; probes
# inside the tall block are moved out. Writes examples/out/room_probes.json + .bin and a preview.
#   sh examples/bake_example.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
mkdir -p "$here/out"
"$build/probebake" probes "$here/room.gltf" --bake "$here/room_bake.json" -o "$here/out/room_probes.json" \
  --preview "$here/out/room_preview.png" -v
