# Benchmarks: built with the project, never run by ctest (but frontier_tiny below). Run them by hand:
#   build/tests/bench/probebake_bench            (kernels, Google Benchmark)
#   tests/bench/convert_process.sh build/probebake   (whole process, median of runs)
find_package(benchmark CONFIG REQUIRED)
add_executable(probebake_bench resample_bench.cpp sh_bench.cpp probe_bench.cpp prefilter_bench.cpp bench_maps.cpp)
target_link_libraries(probebake_bench PRIVATE probebake_warnings probebake benchmark::benchmark_main embree TBB::tbb)
target_compile_definitions(probebake_bench PRIVATE PROBEBAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Accuracy tools over the real corpus (tests/corpus/README.md), reading it through the tests'
# helpers; their output is what the README's accuracy figures quote.
find_package(GTest CONFIG REQUIRED)
function(probebake_corpus_tool name)
  add_executable(${name} ${ARGN} ${PROJECT_SOURCE_DIR}/tests/test_support.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE probebake_warnings probebake GTest::gtest TBB::tbb)
  target_compile_definitions(${name} PRIVATE
    PROBEBAKE_BINARY="$<TARGET_FILE:probebake_cli>"
    PROBEBAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PROBEBAKE_SHARED_DIR="${PROBEBAKE_SHARED_DIR}"
    PROBEBAKE_TEXCHECK_NODE_MODULES="${CMAKE_BINARY_DIR}/texcheck/node_modules"
    PROBEBAKE_CORPUS_DIR="${CMAKE_BINARY_DIR}/corpus/hdri")
endfunction()
# The chain against the exact convolution (README "Roughness mip chains"):
#   build/tests/bench/prefilter_accuracy --size 128 --stride 2
probebake_corpus_tool(prefilter_accuracy prefilter_accuracy.cpp)
# The probe bake on the two real scenes (README "Probe bake"): build/tests/bench/probe_accuracy
probebake_corpus_tool(probe_accuracy probe_accuracy.cpp ${PROJECT_SOURCE_DIR}/tests/bake/scene_builders.cpp
                      ${PROJECT_SOURCE_DIR}/tests/bake/real_scenes.cpp)

# The runtime library (runtime/): build/tests/bench/runtime_bench
add_executable(runtime_bench runtime_bench.cpp)
target_link_libraries(runtime_bench PRIVATE probebake_warnings probebake_runtime probebake benchmark::benchmark_main)

# The error measures of tests/bench/frontier.sh (README "Speed against accuracy").
add_executable(frontier_measure frontier_measure.cpp)
target_include_directories(frontier_measure PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(frontier_measure PRIVATE probebake_warnings probebake TBB::tbb nlohmann_json::nlohmann_json)
# Its tiny mode as a test, so the script cannot rot (one 64×32 map, no peers: ~12 s of CPU).
add_test(NAME frontier_tiny COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/frontier_check.sh ${CMAKE_BINARY_DIR})

# Interpolation error against probe count, uniform grids against adaptive placement (README
# "Probe bake", "Adaptive placement"): tests/bench/adaptive_frontier.sh build
probebake_corpus_tool(adaptive_frontier adaptive_frontier.cpp ${PROJECT_SOURCE_DIR}/tests/bake/scene_builders.cpp
                      ${PROJECT_SOURCE_DIR}/tests/bake/real_scenes.cpp ${PROJECT_SOURCE_DIR}/tests/bake/example_room.cpp)
