#!/bin/sh
# Every example in turn (README command 1): the probe bake of the room, the sky converted to a
# cube and a mirror ball, its spherical harmonics in a batch, and its roughness chain.
#   sh examples/run.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
sh "$here/bake_example.sh" "$build"
sh "$here/convert_example.sh" "$build"
sh "$here/sh_batch.sh" "$build"
sh "$here/prefilter_example.sh" "$build"
