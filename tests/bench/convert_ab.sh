#!/bin/sh
# A/B whole-process timings of `probebake convert`: two builds, runs alternating, medians and their
# ratio (B / A), for the README and for reviewing a change to the resampler.
#   tests/bench/convert_ab.sh BUILD_A BUILD_B [RUNS] [cpu]
# With `cpu`, each run is timed by the CPU time it takes on one thread (user + system, `-j1`,
# from GNU time): a loaded machine disturbs that far less than the wall time.
# Jobs: the shipped 1024×512 lat-long (examples/courtyard.exr) to a 256² cube KTX2 (the default
# size), to a 64² cube (a strong reduction, also a prefilter chain's level 0), to a 512×256
# lat-long, a 256² cube back to a 1024×512 lat-long (partly magnified), and a 512² mirror ball PNG.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
a=$1/probebake
b=$2/probebake
runs=${3:-9}
cpu=${4:-}
if [ -n "$cpu" ] && [ ! -x /usr/bin/time ]; then echo "cpu needs GNU time (/usr/bin/time)" >&2; exit 2; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

. "$here/tests/bench/timing.sh"

in="$here/examples/courtyard.exr"
"$a" convert "$in" -o "$work/cube256.ktx2" -q
one() {  # binary, label, args...: appends one run's seconds to $work/<label>.<binary tag>
  bin=$1; tag=$2; shift 2
  if [ -n "$cpu" ]; then
    /usr/bin/time -f '%U %S' -o "$work/cpu" "$bin" "$@" -j1 >/dev/null 2>&1
    awk '{ print $1 + $2 }' "$work/cpu" >> "$work/$tag"
    return
  fi
  start=$(date +%s.%N); "$bin" "$@" >/dev/null 2>&1; end=$(date +%s.%N)
  awk "BEGIN { print $end - $start }" >> "$work/$tag"
}
job() {  # label, args...
  label=$1; shift
  : > "$work/A"; : > "$work/B"
  i=0
  while [ $i -lt "$runs" ]; do
    one "$a" A "$@"; one "$b" B "$@"
    i=$((i + 1))
  done
  ma=$(median < "$work/A"); mb=$(median < "$work/B")
  printf '%-46s A %.3f s  B %.3f s  B/A %.2f  (medians of %d alternating runs%s)\n' "$label" "$ma" "$mb" \
    "$(awk "BEGIN { print $mb / $ma }")" "$runs" "${cpu:+, CPU seconds at -j1}"
}
job "courtyard.exr -> 256² cube .ktx2" convert "$in" -o "$work/o1.ktx2" -q
job "courtyard.exr -> 64² cube .ktx2" convert "$in" -o "$work/o2.ktx2" --size 64 -q
job "courtyard.exr -> 512×256 lat-long .exr" convert "$in" -o "$work/o3.exr" --size 256 -q
job "256² cube .ktx2 -> 1024×512 lat-long .exr" convert "$work/cube256.ktx2" -o "$work/o4.exr" --to latlong --size 512 -q
job "courtyard.exr -> 512² mirror ball .png" convert "$in" -o "$work/o5.png" --to mirrorball --size 512 -q
