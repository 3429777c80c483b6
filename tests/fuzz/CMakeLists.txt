# The one clang build of the sanitized suite (tests/sanitize/run.sh): the whole project, added
# from the root, compiled with ASan and UBSan (PROBEBAKE_SANITIZE) and libFuzzer's coverage
# (-fsanitize=fuzzer-no-link), and beside it the readers' libFuzzer targets, which link the
# project's own libraries. One compilation serves both the unit tests run under the sanitizers
# and the fuzzers, and the main g++ build stays as it is. Each fuzz target links one reader
# (read_file_fuzzer.cpp, and runtime_fuzzer.cpp for the runtime library's own readers).
#
# What keeps it small (ccache is not in CI): -O1 and no debug info (enough for ASan's reports:
# function names come from the symbols), and only what the sanitized run uses (no benchmarks, no
# Python module). Unity batches (-DCMAKE_UNITY_BUILD=ON) would cut the compile time further but do
# not build yet: files define helpers of the same name in their anonymous namespaces (the first:
# Luminance in lib/transport/coefficient_choice.cpp and adaptive_placement.cpp).
cmake_minimum_required(VERSION 3.22)
project(probebake_sanitized LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the sanitized build needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

set(CMAKE_BUILD_TYPE Sanitized CACHE STRING "Build type" FORCE)
set(CMAKE_CXX_FLAGS_SANITIZED "-O1" CACHE STRING "Flags of the sanitized build (no -DNDEBUG: asserts stay on)")
set(PROBEBAKE_SANITIZE ON)
set(PROBEBAKE_BUILD_BENCHMARKS OFF)
set(PROBEBAKE_BUILD_PYTHON OFF)
add_compile_options(-fsanitize=fuzzer-no-link)
enable_testing()
add_subdirectory(${ROOT} probebake)

# OpenImageIO for the HDR and PNG targets, which link the plugin's source (the root's imported
# target is not visible from here).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZ_OIIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
pkg_check_modules(FUZZ_OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)

# The root's PROBEBAKE_SANITIZE flags reach only the targets below it: the fuzz targets here carry
# the same, and libFuzzer's main.
set(FUZZ_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(PROBEBAKE_FUZZ_TARGETS ktx2 dds exr hdr png gltf glb bake_description part)
foreach(t ${PROBEBAKE_FUZZ_TARGETS})
  set(sources read_file_fuzzer.cpp)
  if(t STREQUAL "hdr" OR t STREQUAL "png")
    list(APPEND sources ${ROOT}/formats/oiio_plugin.cpp)  # the OpenImageIO plugin, linked in
  endif()
  add_executable(fuzz_${t} ${sources})
  string(TOUPPER ${t} T)
  target_compile_definitions(fuzz_${t} PRIVATE PROBEBAKE_FUZZ_${T} PROBEBAKE_VERSION="fuzz")
  target_link_libraries(fuzz_${t} PRIVATE probebake_formats probebake)
  if(t STREQUAL "hdr" OR t STREQUAL "png")
    target_link_libraries(fuzz_${t} PRIVATE PkgConfig::FUZZ_OIIO PkgConfig::FUZZ_OCIO)
  endif()
  target_compile_options(fuzz_${t} PRIVATE ${FUZZ_SANITIZE})
  target_link_options(fuzz_${t} PRIVATE ${FUZZ_SANITIZE} -fsanitize=fuzzer)
endforeach()

# The runtime library (runtime/): standard library only, so its targets link nothing of the above.
foreach(t runtime_probes runtime_ktx2)
  add_executable(fuzz_${t} runtime_fuzzer.cpp)
  string(TOUPPER ${t} T)
  target_compile_definitions(fuzz_${t} PRIVATE PROBEBAKE_FUZZ_${T})
  target_link_libraries(fuzz_${t} PRIVATE probebake_runtime)
  target_compile_options(fuzz_${t} PRIVATE ${FUZZ_SANITIZE})
  target_link_options(fuzz_${t} PRIVATE ${FUZZ_SANITIZE} -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_targets)
foreach(t ${PROBEBAKE_FUZZ_TARGETS} runtime_probes runtime_ktx2)
  add_dependencies(fuzz_targets fuzz_${t})
endforeach()
