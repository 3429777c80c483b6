#!/bin/sh
# Whole-process timings of `probebake sh`, median of RUNS runs, for the README.
#   tests/bench/sh_process.sh [BUILD_DIR] [RUNS]
# One file (the shipped 1024×512 float DWAB EXR) at 9 and 16 coefficients, with the auto window,
# and 100 files in one run (links to the same map, so the page cache serves them all alike).
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
runs=${2:-9}
pb="$build/probebake"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/tests/bench/timing.sh"

map="$here/examples/courtyard.exr"
i=0
while [ $i -lt 100 ]; do ln -s "$map" "$work/map$i.exr"; i=$((i + 1)); done
time_runs "probebake sh courtyard.exr (9 coefficients)" "$pb" sh "$map" -q
time_runs "probebake sh courtyard.exr --coeffs 16" "$pb" sh "$map" --coeffs 16 -q
time_runs "probebake sh courtyard.exr --coeffs 16 --window auto" "$pb" sh "$map" --coeffs 16 --window auto -q
time_runs "probebake sh 100 files --coeffs 16 --json" "$pb" sh "$work"/map*.exr --coeffs 16 --json -q
time_runs "probebake sh 100 files --coeffs 16 --json -j1" "$pb" sh "$work"/map*.exr --coeffs 16 --json -q -j1
