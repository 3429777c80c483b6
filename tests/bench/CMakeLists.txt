# Benchmarks: built with the project, never run by ctest. Run them by hand:
#   build/tests/bench/probebake_bench            (kernels, Google Benchmark)
#   tests/bench/convert_process.sh build/probebake   (whole process, median of runs)
find_package(benchmark CONFIG REQUIRED)
add_executable(probebake_bench resample_bench.cpp sh_bench.cpp probe_bench.cpp prefilter_bench.cpp bench_maps.cpp)
target_link_libraries(probebake_bench PRIVATE probebake_formats probebake benchmark::benchmark_main embree TBB::tbb)
target_compile_definitions(probebake_bench PRIVATE PROBEBAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The probe bake's accuracy over the whole corpus on the two real scenes (README, Probe bake):
#   build/tests/bench/probe_accuracy
find_package(GTest CONFIG REQUIRED)
add_executable(probe_accuracy probe_accuracy.cpp ../test_support.cpp ../bake/scene_builders.cpp ../bake/real_scenes.cpp)
target_include_directories(probe_accuracy PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR})
target_link_libraries(probe_accuracy PRIVATE probebake_formats probebake GTest::gtest TBB::tbb)
target_compile_definitions(probe_accuracy PRIVATE
  PROBEBAKE_BINARY="$<TARGET_FILE:probebake_cli>"
  PROBEBAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PROBEBAKE_SHARED_DIR="${PROBEBAKE_SHARED_DIR}"
  PROBEBAKE_TEXCHECK_NODE_MODULES="${CMAKE_BINARY_DIR}/texcheck/node_modules"
  PROBEBAKE_CORPUS_DIR="${CMAKE_BINARY_DIR}/corpus/hdri")
