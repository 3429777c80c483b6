#!/bin/sh
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer, and the readers' fuzzers:
# one clang tree of its own (cmake/sanitize.cmake; default folder build-sanitize) builds both. Every
# unit test, every CLI test (they run the sanitized binaries), the hostile files of tests/hostile and
# the fuzzers' regression files, and fuzz_readers (4 s per reader). Part of .ci/run, after the g++
# build; run `sh .ci/deps` first (the corpus and the npm readers it puts in build/ serve this tree
# too). Usage: tests/sanitize/run.sh [BUILD_DIR] [ctest arguments...]
set -eu
cd "$(dirname "$0")/../.."
build=${1:-build-sanitize}
[ $# -gt 0 ] && shift
if ! command -v clang++ >/dev/null 2>&1; then
  echo "tests/sanitize/run.sh: clang++ is not installed (sh .ci/deps installs it)" >&2
  exit 1
fi
# ccache when it is installed, unless the environment names a launcher (CMake reads
# CMAKE_CXX_COMPILER_LAUNCHER from it, e.g. to time each compile).
launcher=""
if [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ] && command -v ccache >/dev/null 2>&1; then
  launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
fi
# shellcheck disable=SC2086
cmake -C cmake/sanitize.cmake -S . -B "$build" $launcher >/dev/null
cmake --build "$build" -j2
# The corpus and the npm readers the tests use are where .ci/deps put them, beside the main build.
for shared in corpus texcheck; do
  if [ -d "build/$shared" ] && [ "$build" != build ] && [ ! -e "$build/$shared" ]; then ln -s "$PWD/build/$shared" "$build/$shared"; fi
done
# Left out here (the g++ suite runs them):
# - install_and_consume: a consumer built by plain CMake cannot link the sanitized libraries;
# - browser_shaders, browser_viewer: they test the GLSL, the WGSL and the viewer's JavaScript in
#   Chromium; the C++ they compare with (runtime/) is under the sanitizers in its unit tests;
# - the three whole-corpus sweeps that repeat, map after map, arithmetic the other prefilter and
#   resample tests run under the sanitizers on smaller inputs (98 s of test time in an earlier
#   sanitized run):
#   PrefilterCorpus.EveryDefaultLevelWithinOnePercentOfTheExactConvolution,
#   ResampleExactArea.MatchesTheIndependentAreaAverageOnTheWholeCorpus and
#   ResampleAccuracy.CorpusThroughTheDefaultCube.
left_out='^(install_and_consume|browser_shaders|browser_viewer'
left_out="$left_out|PrefilterCorpus\\.EveryDefaultLevelWithinOnePercentOfTheExactConvolution"
left_out="$left_out|ResampleExactArea\\.MatchesTheIndependentAreaAverageOnTheWholeCorpus|ResampleAccuracy\\.CorpusThroughTheDefaultCube)\$"
# allocator_may_return_null lets the size-bomb tests see std::bad_alloc as the g++ build does
# instead of ASan aborting on a huge request. Leak checking is off: in a fresh clone LeakSanitizer's
# own tracer crashed (signal 11 in its exit-time check) in a `convert -o x.png` started by a test,
# not in our code; set ASAN_OPTIONS yourself (detect_leaks=1) to check leaks by hand.
# Every report goes to a file in $build/sanitizer-reports as well as ending its process: a CLI test
# that expects a failing exit could otherwise pass over a report in the binary it runs, so any
# report at all fails this script, whatever the tests said.
reports="$PWD/$build/sanitizer-reports"
rm -rf "$reports" && mkdir -p "$reports"
status=0
ASAN_OPTIONS="${ASAN_OPTIONS:-allocator_may_return_null=1:detect_leaks=0:abort_on_error=0}:log_path=$reports/asan" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}:log_path=$reports/ubsan" \
  ctest --test-dir "$build" --output-on-failure -j2 -E "$left_out" "$@" || status=$?
if [ -n "$(ls -A "$reports")" ]; then
  for report in "$reports"/*; do
    echo "== $report"
    head -n 40 "$report"
  done
  echo "tests/sanitize/run.sh: the sanitizers reported the problems above (files in $reports)" >&2
  exit 1
fi
exit "$status"
