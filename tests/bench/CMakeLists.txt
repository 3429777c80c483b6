# Benchmarks: built with the project, never run by ctest. Run them by hand:
#   build/tests/bench/probebake_bench            (kernels, Google Benchmark)
#   tests/bench/convert_process.sh build/probebake   (whole process, median of runs)
find_package(benchmark CONFIG REQUIRED)
add_executable(probebake_bench resample_bench.cpp sh_bench.cpp probe_bench.cpp prefilter_bench.cpp bench_maps.cpp)
target_link_libraries(probebake_bench PRIVATE probebake_formats probebake benchmark::benchmark_main embree TBB::tbb)
target_compile_definitions(probebake_bench PRIVATE PROBEBAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
