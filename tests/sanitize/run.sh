#!/bin/sh
# The sanitized suite: one clang build (tests/fuzz/CMakeLists.txt: the whole project under
# AddressSanitizer and UndefinedBehaviorSanitizer with libFuzzer's coverage, -O1, no debug info) in
# a folder of its own, then
#   1. every test of that build's ctest under ASan + UBSan: the unit tests of probebake_tests, and
#      its CLI tests, which run the sanitized binaries;
#   2. the readers' libFuzzer targets, FUZZ_SECONDS each (default 12) on their seeds, with the
#      regression files and the hostile files of tests/hostile replayed first (run_fuzzers.cmake).
# With --fuzz-only, only the fuzz targets are built and run: ctest's `fuzz_readers`, the part of it
# that fits in CI's budget (README "Limits and hostile input" has the figures).
# Usage: tests/sanitize/run.sh [--fuzz-only] [BUILD_DIR [DATA_DIR]]
#   BUILD_DIR  the sanitized build (default build/sanitized)
#   DATA_DIR   where `sh .ci/deps` put the corpus and the npm readers the tests use (default build)
# Left out of step 1: install_and_consume, which builds a consumer with plain CMake that cannot
# link the sanitized libraries, and the browser tests, which test the shaders and the viewer in
# Chromium, not our C++ (the g++ run has them all).
set -eu
cd "$(dirname "$0")/../.."
fuzzOnly=0
if [ "${1:-}" = "--fuzz-only" ]; then fuzzOnly=1; shift; fi
build=${1:-build/sanitized}
data=$(realpath -m "${2:-build}")
clangxx=$(command -v clang++ || command -v clang++-14 || true)
if [ -z "$clangxx" ]; then
  echo "tests/sanitize/run.sh: clang++ is not installed (sh .ci/deps installs it)" >&2
  exit 1
fi
mkdir -p "$build"
# The corpus and the npm readers the tests use are where .ci/deps put them (before configuring:
# the configuration looks for them).
for shared in corpus texcheck; do
  if [ -d "$data/$shared" ] && [ ! -e "$build/$shared" ]; then ln -s "$data/$shared" "$build/$shared"; fi
done
launcher=""
command -v ccache >/dev/null 2>&1 && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
# shellcheck disable=SC2086
cmake -S tests/fuzz -B "$build" -DCMAKE_CXX_COMPILER="$clangxx" $launcher >/dev/null
if [ "$fuzzOnly" = 1 ]; then
  cmake --build "$build" -j2 --target fuzz_targets
else
  cmake --build "$build" -j2 --target probebake_tests fuzz_targets
  # allocator_may_return_null lets the size-bomb tests see std::bad_alloc as the g++ build does
  # instead of ASan aborting on a huge request. Leak checking is off: in a fresh clone
  # LeakSanitizer's own tracer crashed (signal 11 in its exit-time check) in a `convert -o x.png`
  # started by a test, not in our code; set ASAN_OPTIONS yourself (detect_leaks=1) to check leaks.
  ASAN_OPTIONS="${ASAN_OPTIONS:-allocator_may_return_null=1:detect_leaks=0:abort_on_error=0}" \
  UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
    ctest --test-dir "$build" --output-on-failure -j2 -E '^(install_and_consume|browser_shaders|browser_viewer)$'
fi
cmake -DSOURCE_DIR="$PWD" -DBUILD_DIR="$(realpath "$build")" -DWORK_DIR="$(realpath "$build")/fuzz_work" \
  -DSECONDS="${FUZZ_SECONDS:-12}" -P tests/fuzz/run_fuzzers.cmake
