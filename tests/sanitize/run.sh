#!/bin/sh
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer, built with clang in a
# build folder of its own (default build-sanitize): every unit test, every CLI test (they run the
# sanitized binaries), the hostile files of tests/hostile and the fuzzers' regression files, which
# the CLI tests replay. Usage: tests/sanitize/run.sh [BUILD_DIR] [ctest arguments...]
# The libFuzzer step (fuzz_readers) is left out: it is a sanitized build of its own.
set -eu
cd "$(dirname "$0")/../.."
build=${1:-build-sanitize}
[ $# -gt 0 ] && shift
clangxx=$(command -v clang++ || command -v clang++-14 || true)
if [ -z "$clangxx" ]; then
  echo "tests/sanitize/run.sh: clang++ is not installed (sh .ci/deps installs it)" >&2
  exit 1
fi
launcher=""
command -v ccache >/dev/null 2>&1 && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
# -O1: ASan's reports stay readable and the build fits the CI budget; benchmarks are not built.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_CXX_COMPILER="$clangxx" -DPROBEBAKE_SANITIZE=ON -DPROBEBAKE_BUILD_BENCHMARKS=OFF $launcher >/dev/null
cmake --build "$build" -j2
# Leaks are reported too (a leak is a bug); allocator_may_return_null lets the size-bomb tests see
# std::bad_alloc as the g++ build does instead of ASan aborting on a huge request.
ASAN_OPTIONS=${ASAN_OPTIONS:-allocator_may_return_null=1:detect_leaks=1:abort_on_error=0} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
  ctest --test-dir "$build" --output-on-failure -j2 -E '^fuzz_readers$' "$@"
