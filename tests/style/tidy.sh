#!/bin/sh
# Runs clang-tidy 14 (the .clang-tidy nearest each file: the root's) over every translation
# unit of a build's compile_commands.json, and exits 1 if it reports anything: the tree is clean
# when this prints "clang-tidy: N translation units, no findings".
#   sh tests/style/tidy.sh BUILD_DIR [REGEX]      e.g. sh tests/style/tidy.sh build 'lib/sh/'
# BUILD_DIR is a configured build (the root CMakeLists exports compile_commands.json); REGEX limits
# the run to the files whose path matches it (Python regex). Each TU is parsed and analysed whole
# (CLI11, gtest, Embree and tinygltf headers included): 51 TUs took ~70 minutes on two cores shared
# at a load of ~15 (December 2026): too slow for ctest or CI; run it by hand on what you changed. The fuzz targets and tests/consumer (built outside this compile
# database) are not covered.
# Needs clang-tidy-14 (Debian: clang-tidy-14, which provides run-clang-tidy-14). JOBS (default 2)
# sets the parallelism; it runs under nice -n 10. TIDY_LOG=FILE keeps the whole output.
set -eu
[ $# -ge 1 ] && [ $# -le 2 ] || { echo "usage: $0 BUILD_DIR [REGEX]" >&2; exit 2; }
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
[ -f "$build/compile_commands.json" ] || { echo "$0: no $build/compile_commands.json (configure with CMake first)" >&2; exit 1; }
# A unity build's database holds its batches (unity_N_cxx.cxx), not each source's own command.
if grep -q 'unity_[0-9]*_cxx\.cxx' "$build/compile_commands.json"; then
  echo "$0: $build is a unity build (CMAKE_UNITY_BUILD=ON, as README command 2 configures it): configure a build without it for clang-tidy" >&2
  exit 1
fi
filter=${2:-"$src/(lib|formats|bake|runtime|python|tests)/"}
# TIDY_LOG=FILE keeps clang-tidy's whole output.
if [ -n "${TIDY_LOG:-}" ]; then
  log=$TIDY_LOG
else
  log=$(mktemp)
  trap 'rm -f "$log"' EXIT
fi
count=$(python3 -c 'import json, re, sys
print(len({e["file"] for e in json.load(open(sys.argv[1])) if re.search(sys.argv[2], e["file"])}))' "$build/compile_commands.json" "$filter")
[ "$count" -gt 0 ] || { echo "$0: no translation unit matches '$filter'" >&2; exit 1; }
# The compile commands are g++'s: clang does not know some of its warning flags.
status=0
nice -n 10 run-clang-tidy-14 -quiet -j "${JOBS:-2}" -p "$build" -extra-arg=-Wno-unknown-warning-option "$filter" >"$log" 2>&1 ||
  status=$?
# A header's finding is reported once per TU that includes it: print each finding once.
# run-clang-tidy-14 asks for colour: strip it before reading the lines.
findings=$(sed 's/\x1b\[[0-9;]*m//g' "$log" | grep -E '^/[^ ]+:[0-9]+:[0-9]+: (warning|error):' | sort -u || true)
if [ -n "$findings" ]; then
  printf '%s\n' "$findings"
  echo "clang-tidy: $count translation units, $(printf '%s\n' "$findings" | wc -l) findings" >&2
  exit 1
fi
if [ "$status" -ne 0 ]; then
  cat "$log" >&2
  echo "clang-tidy: failed (exit $status)" >&2
  exit 1
fi
echo "clang-tidy: $count translation units, no findings"
