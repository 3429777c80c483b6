#!/bin/sh
# Whole-process timings of the prefilter job, median of RUNS runs, for the README: the shipped
# 1024×512 EXR to a 256² GGX chain (7 levels, the default convolution) plus a 32² irradiance map,
# the same with --tolerance 0.02 and with the importance sampler (--samples 128), then its 9 SH
# coefficients, as one build step would run them. With BASE_BUILD (another build of the project,
# e.g. the commit before a change) the default job runs alternately with that build's probebake,
# and with --tolerance 0.02, and the script prints the medians and the medians of the ratios to the base.
# With a fourth argument `cpu`, only that alternation runs, each run timed by its CPU time on one
# thread (user + system, `-j1`, GNU time), which a loaded machine disturbs far less.
#   tests/bench/prefilter_process.sh [BUILD_DIR] [RUNS] [BASE_BUILD] [cpu]
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
runs=${2:-5}
base=${3:-}
cpu=${4:-}
pb="$build/probebake"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/tests/bench/timing.sh"
map="$here/examples/courtyard.exr"
seconds() {  # command...: its wall time, or with cpu its CPU time at -j1
  if [ -n "$cpu" ]; then
    /usr/bin/time -f '%U %S' -o "$work/cpu" "$@" -j1 >/dev/null 2>&1
    awk '{ print $1 + $2 }' "$work/cpu"
  else
    s=$(date +%s.%N); "$@" >/dev/null 2>&1; e=$(date +%s.%N)
    awk "BEGIN { print $e - $s }"
  fi
}
if [ -n "$base" ]; then
  : > "$work/pairs"
  i=0
  while [ $i -lt "$runs" ]; do
    a=$(seconds "$base/probebake" prefilter "$map" -o "$work/a.ktx2" --irradiance "$work/ai.ktx2" -q)
    b=$(seconds "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q)
    c=$(seconds "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q --tolerance 0.02)
    awk "BEGIN { print $a, $b, $b / $a, $c, $c / $a }" >> "$work/pairs"
    i=$((i + 1))
  done
  printf 'alternating with %s, %d runs each%s: base median %.3f s; this build %.3f s (median ratio %.2f), --tolerance 0.02 %.3f s (%.2f)\n' \
    "$base" "$runs" "${cpu:+, CPU seconds at -j1}" "$(cut -d' ' -f1 "$work/pairs" | median)" "$(cut -d' ' -f2 "$work/pairs" | median)" \
    "$(cut -d' ' -f3 "$work/pairs" | median)" "$(cut -d' ' -f4 "$work/pairs" | median)" "$(cut -d' ' -f5 "$work/pairs" | median)"
  [ -n "$cpu" ] && exit 0
fi
time_runs "prefilter 256² GGX chain + irradiance" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q
time_runs "prefilter 256² GGX chain + irradiance, -j1" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q -j1
time_runs "prefilter ... --tolerance 0.02" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q --tolerance 0.02
time_runs "prefilter ... --samples 128" "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q --samples 128
time_runs "sh (9 coefficients)" "$pb" sh "$map" -q
both() { "$pb" prefilter "$map" -o "$work/sky.ktx2" --irradiance "$work/irr.ktx2" -q && "$pb" sh "$map" -q; }
time_runs "prefilter chain + irradiance, then sh" both
