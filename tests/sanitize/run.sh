#!/bin/sh
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer, built with clang in a
# build folder of its own (default build-sanitize): every unit test, every CLI test (they run the
# sanitized binaries), the hostile files of tests/hostile and the fuzzers' regression files, which
# the CLI tests replay. Run `sh .ci/deps` first (the corpus and the npm readers it puts in build/
# serve this build too). Usage: tests/sanitize/run.sh [BUILD_DIR] [ctest arguments...]
# Left out: the libFuzzer step (fuzz_readers), a sanitized build of its own; install_and_consume and
# python_module, which load the sanitized libraries into hosts built without the sanitizer runtimes
# (a consumer built by plain CMake, the system python3) and so cannot link or import them.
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
# The corpus and the npm readers the tests use are where .ci/deps put them, beside the main build.
for shared in corpus texcheck; do
  if [ -d "build/$shared" ] && [ "$build" != build ] && [ ! -e "$build/$shared" ]; then ln -s "$PWD/build/$shared" "$build/$shared"; fi
done
# allocator_may_return_null lets the size-bomb tests see std::bad_alloc as the g++ build does
# instead of ASan aborting on a huge request. Leak checking is off: in a fresh clone LeakSanitizer's
# own tracer crashed (signal 11 in its exit-time check) in a `convert -o x.png` started by a test,
# not in our code; set ASAN_OPTIONS yourself (detect_leaks=1) to check leaks by hand.
ASAN_OPTIONS=${ASAN_OPTIONS:-allocator_may_return_null=1:detect_leaks=0:abort_on_error=0} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
  ctest --test-dir "$build" --output-on-failure -j2 -E '^(fuzz_readers|install_and_consume|python_module)$' "$@"
