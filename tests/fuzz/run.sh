#!/bin/sh
# Runs one fuzz target for longer than ctest does: tests/fuzz/run.sh TARGET SECONDS
# TARGET is one of ktx2 dds exr hdr png gltf glb bake_description part runtime_probes runtime_ktx2. Builds it in
# the sanitized tree (cmake/sanitize.cmake; build-sanitize, or FUZZ_BUILD_DIR), then fuzzes with the
# committed seeds, keeping what it learns in build/fuzz/corpus/TARGET across runs. A finding is
# written to build/fuzz/findings/; copy it to tests/fuzz/regressions/TARGET/ so that the regression
# test replays it.
set -eu
if [ $# -ne 2 ]; then
  echo "usage: $0 TARGET SECONDS (TARGET: ktx2 dds exr hdr png gltf glb bake_description part runtime_probes runtime_ktx2)" >&2
  exit 2
fi
target=$1 seconds=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build-sanitize}
work=${FUZZ_WORK_DIR:-$root/build/fuzz}
launcher=""
command -v ccache >/dev/null 2>&1 && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
# shellcheck disable=SC2086
cmake -C "$root/cmake/sanitize.cmake" -S "$root" -B "$build" $launcher >/dev/null
cmake --build "$build" -j2 --target "fuzz_$target"
mkdir -p "$work/corpus/$target" "$work/findings"
cp -n "$root/tests/fuzz/corpus/$target"/* "$work/corpus/$target/" 2>/dev/null || true
ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 TMPDIR="$work" \
  exec "$build/tests/fuzz/fuzz_$target" "$work/corpus/$target" -max_total_time="$seconds" -timeout=10 \
  -rss_limit_mb=2560 -malloc_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/findings/$target-"
