#!/bin/sh
# Converts the example lat-long into what an engine loads: a 256² cube KTX2 with its full mip
# chain (each level filtered by solid angle), and a mirror ball PNG a person can look at.
#   sh examples/convert_example.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
mkdir -p "$here/out"
"$build/probebake" info "$here/courtyard.exr"
"$build/probebake" convert "$here/courtyard.exr" -o "$here/out/courtyard.ktx2" --size 256 --mips 0 -v
"$build/probebake" convert "$here/courtyard.exr" --to mirrorball --size 512 -o "$here/out/courtyard_ball.png" -v
"$build/probebake" info "$here/out/courtyard.ktx2"
