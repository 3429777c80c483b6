#!/bin/sh
# Whole-process timings of the prefilter job, median of RUNS runs, for the README: the shipped
# 1024×512 EXR to a 256² GGX chain (7 levels, the default convolution) plus a 32² irradiance map,
# the same with --tolerance 0.02 and with the importance sampler (--samples 128), then its 9 SH
# coefficients, as one build step would run them. With BASE_BUILD (another build of the project,
# e.g. the commit before a change) the default job runs alternately with that build's probebake,
# and with --tolerance 0.02, and the script prints the medians and the medians of the ratios to the base.
#   tests/bench/prefilter_process.sh [BUILD_DIR] [RUNS] [BASE_BUILD]
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
runs=${2:-5}
base=${3:-}
pb="$build/probebake"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/tests/bench/timing.sh"
map="$here/examples/courtyard.exr"
if [ -n "$base" ]; then
  : > "$work/pairs"
  i=0
  while [ $i -lt "$runs" ]; do
    s=$(date +%s.%N); "$base/probebake" prefilter "$map" -o "$work/a.ktx2" --irradiance "$work/ai.ktx2" -q; m=$(date +%s.%N)
    "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q; e=$(date +%s.%N)
    "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q --tolerance 0.02; f=$(date +%s.%N)
    awk "BEGIN { print $m - $s, $e - $m, ($e - $m) / ($m - $s), $f - $e, ($f - $e) / ($m - $s) }" >> "$work/pairs"
    i=$((i + 1))
  done
  printf 'alternating with %s, %d runs each: base median %.3f s; this build %.3f s (median ratio %.2f), --tolerance 0.02 %.3f s (%.2f)\n' \
    "$base" "$runs" "$(cut -d' ' -f1 "$work/pairs" | median)" "$(cut -d' ' -f2 "$work/pairs" | median)" "$(cut -d' ' -f3 "$work/pairs" | median)" \
    "$(cut -d' ' -f4 "$work/pairs" | median)" "$(cut -d' ' -f5 "$work/pairs" | median)"
fi
time_runs "prefilter 256² GGX chain + irradiance" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q
time_runs "prefilter 256² GGX chain + irradiance, -j1" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q -j1
time_runs "prefilter ... --tolerance 0.02" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q --tolerance 0.02
time_runs "prefilter ... --samples 128" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q --samples 128
time_runs "sh (9 coefficients)" "$pb" sh "$map" -q
both() { "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q && "$pb" sh "$map" -q; }
time_runs "prefilter chain + irradiance, then sh" both
