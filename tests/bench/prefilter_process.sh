#!/bin/sh
# Whole-process timings of the prefilter job, median of RUNS runs, for the README: the shipped
# 1024×512 EXR to a 256² GGX chain (7 levels, the default convolution) plus a 32² irradiance map,
# the same with a looser --tolerance and with the importance sampler (--samples), then its 9 SH
# coefficients, as one build step would run them.
#   tests/bench/prefilter_process.sh [BUILD_DIR] [RUNS]
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
runs=${2:-5}
pb="$build/probebake"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/tests/bench/timing.sh"
map="$here/examples/courtyard.exr"
time_runs "prefilter 256² GGX chain + irradiance" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q
time_runs "prefilter 256² GGX chain + irradiance, -j1" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q -j1
time_runs "prefilter ... --tolerance 0.004" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q --tolerance 0.004
time_runs "prefilter ... --samples 128" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q --samples 128
time_runs "sh (9 coefficients)" "$pb" sh "$map" -q
both() { "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q && "$pb" sh "$map" -q; }
time_runs "prefilter chain + irradiance, then sh" both
