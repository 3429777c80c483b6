#!/bin/sh
# Projects environment maps to spherical harmonics in one batch run, the way a build script does:
# every map given (default: the example) at 9 coefficients for three.js and Unity, and at 16
# with the auto window, one JSON line per map, plus a reconstruction a person can compare with
# the input.
#   sh examples/sh_batch.sh [BUILD_DIR] [MAP...]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
[ $# -gt 0 ] && shift
[ $# -eq 0 ] && set -- "$here/courtyard.exr"
out="$here/out"
mkdir -p "$out"
pb="$build/probebake"
# The list of maps, as a pipeline would produce it; `-` reads it from stdin.
printf '%s\n' "$@" > "$out/maps.txt"
"$pb" sh @"$out/maps.txt" --convention three --json -o "$out/sh_three.jsonl"
"$pb" sh - --convention unity --irradiance --json -o "$out/sh_unity.jsonl" < "$out/maps.txt"
"$pb" sh @"$out/maps.txt" --coeffs 16 --window auto --json -o "$out/sh16_auto.jsonl" \
  --reconstruct "$out/{}_sh16.exr"
"$pb" sh "$1" --coeffs 16 --window auto
echo "wrote $out/sh_three.jsonl, sh_unity.jsonl, sh16_auto.jsonl and the *_sh16.exr reconstructions"
