# The sanitized tree's settings, an initial cache (cmake -C cmake/sanitize.cmake -S . -B build-sanitize):
# clang, ASan + UBSan (PROBEBAKE_SANITIZE), -O1 without debug info and with assertions on, unity
# batches, and nothing the suite does not run (benchmarks, the Python module). Read by
# tests/sanitize/run.sh (the suite and the fuzzers, part of .ci/run) and tests/fuzz/run.sh.
set(CMAKE_CXX_COMPILER clang++ CACHE STRING "")
# A build type of its own: -O1 keeps ASan's reports readable at about half the build time of -O2,
# and no -DNDEBUG, so the asserts run too. No debug info: reports name functions, not lines.
set(CMAKE_BUILD_TYPE Sanitize CACHE STRING "")
set(CMAKE_CXX_FLAGS_SANITIZE "-O1" CACHE STRING "")
set(PROBEBAKE_SANITIZE ON CACHE BOOL "")
set(PROBEBAKE_BUILD_BENCHMARKS OFF CACHE BOOL "")
set(PROBEBAKE_BUILD_PYTHON OFF CACHE BOOL "")
# Unity batches: the heavy headers (gtest, CLI11, nlohmann-json, tinygltf) are compiled and
# instrumented once per batch instead of once per source file.
set(CMAKE_UNITY_BUILD ON CACHE BOOL "")
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8 CACHE STRING "")
