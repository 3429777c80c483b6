#!/bin/sh
# Whole-process timings of `probebake convert`, median of RUNS runs, for the README.
#   tests/bench/convert_process.sh [BUILD_DIR] [RUNS]
# Converts the shipped 1024×512 lat-long (examples/courtyard.exr, float, DWAB) to a 256² cube
# KTX2, and the same map stored as a ZIP float EXR; with Filament's cmgen installed
# (apt-get install libfilament-tools) it times cmgen's conversion of the ZIP copy to 256² faces
# too (cmgen cannot read DWAB).
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
runs=${2:-9}
pb="$build/probebake"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

. "$here/tests/bench/timing.sh"

"$pb" convert "$here/examples/courtyard.exr" -o "$work/zip.exr" --format float -q
time_runs "probebake --version (process start)" "$pb" --version
time_runs "probebake info courtyard.exr" "$pb" info "$here/examples/courtyard.exr"
time_runs "probebake convert courtyard.exr (DWAB) -> 256² cube .ktx2" "$pb" convert "$here/examples/courtyard.exr" -o "$work/a.ktx2" -q
time_runs "probebake convert zip.exr -> 256² cube .ktx2" "$pb" convert "$work/zip.exr" -o "$work/b.ktx2" -q
time_runs "probebake convert zip.exr -> 256² faces .exr" "$pb" convert "$work/zip.exr" --to faces -o "$work/f.exr" -q
time_runs "probebake convert zip.exr -> 256² cube, 1 thread" "$pb" convert "$work/zip.exr" -o "$work/c.ktx2" -q -j1
time_runs "probebake convert courtyard.exr -> mirror ball .png (OIIO)" "$pb" convert "$here/examples/courtyard.exr" --to mirrorball --size 512 -o "$work/ball.png" -q
if command -v cmgen >/dev/null 2>&1; then
  mkdir -p "$work/cmgen"
  time_runs "cmgen --size=256 --extract (zip.exr -> 256² faces .exr)" cmgen -q --size=256 --format=exr --extract="$work/cmgen" "$work/zip.exr"
fi
