find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Unit tests of lib/ and formats/, one binary, each TEST registered on its own.
file(GLOB_RECURSE PROBEBAKE_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sphere/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/image/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/resample/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sh/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bake/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/prefilter/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/formats/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/runtime/*_test.cpp)
add_executable(probebake_tests ${PROBEBAKE_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sh/sh_test_support.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bake/scene_builders.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bake/gltf_writer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bake/example_room.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bake/real_scenes.cpp)
target_include_directories(probebake_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
# OpenEXR's C++ reader: formats/exr_read_test.cpp checks ReadExr against it on every kind of file
target_link_libraries(probebake_tests PRIVATE OpenEXR::OpenEXR)
# In unity batches where CMAKE_UNITY_BUILD is on (.ci/run, cmake/sanitize.cmake): the helpers in the
# test files' anonymous namespaces need names of their own across files, since a batch of 8 files
# is one translation unit.
# draco and meshoptimizer: their encoders build the compressed glTF test assets
# (bake/gltf_compression_test.cpp); TinyGLTF and stb before Draco (see ../CMakeLists.txt).
target_link_libraries(probebake_tests PRIVATE probebake_warnings probebake_jobs probebake probebake_runtime GTest::gtest_main TBB::tbb nlohmann_json::nlohmann_json
                      TinyGLTF::TinyGLTF ${STB_LINK_LIBRARIES} draco::draco meshoptimizer::meshoptimizer)
# Where the tests find the binary, the shipped data, the shared data and the independent readers.
# ../shared beside the checkout; -DPROBEBAKE_SHARED_DIR=... for a checkout elsewhere (a git worktree).
set(PROBEBAKE_SHARED_DIR "" CACHE PATH "The shared data and tools (default: ../shared beside the sources)")
if(NOT PROBEBAKE_SHARED_DIR)
  get_filename_component(PROBEBAKE_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
endif()
target_compile_definitions(probebake_tests PRIVATE
  PROBEBAKE_BINARY="$<TARGET_FILE:probebake_cli>"
  PROBEBAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PROBEBAKE_SHARED_DIR="${PROBEBAKE_SHARED_DIR}"
  PROBEBAKE_TEXCHECK_NODE_MODULES="${CMAKE_BINARY_DIR}/texcheck/node_modules"
  PROBEBAKE_CORPUS_DIR="${CMAKE_BINARY_DIR}/corpus/hdri")
add_dependencies(probebake_tests probebake_cli)
gtest_discover_tests(probebake_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# A tiny consumer of the installed package proves find_package(probebake CONFIG) works.
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work -DPYTHON=${PROBEBAKE_PYTHON_INTERPRETER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 600)

# The Python module (python/), through pytest, where it was built.
if(PROBEBAKE_PYTHON_MODULE_DIR)
  add_test(NAME python_module
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROBEBAKE_PYTHON_MODULE_DIR} PROBEBAKE_BINARY=$<TARGET_FILE:probebake_cli>
      ${PROBEBAKE_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES TIMEOUT 300)
endif()

add_subdirectory(browser)

# The house style (the root's .clang-format): clang-format 14, as .ci/deps installs it; other
# versions format some constructs differently, so only 14 is asked for.
find_program(PROBEBAKE_CLANG_FORMAT NAMES clang-format-14)
if(PROBEBAKE_CLANG_FORMAT)
  add_test(NAME code_format
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${PROBEBAKE_CLANG_FORMAT}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/style/check_format.cmake)
else()
  message(STATUS "clang-format-14 not found (Debian: clang-format-14): the code_format test is not registered")
endif()

# The readers' libFuzzer targets (tests/fuzz) and their ctest step fuzz_readers: in the sanitized
# tree (cmake/sanitize.cmake, clang), where clang's libFuzzer runtime is installed. The g++ tree
# has no fuzz step: tests/sanitize/run.sh (part of .ci/run) runs it.
if(PROBEBAKE_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} --print-runtime-dir OUTPUT_VARIABLE clang_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  file(GLOB libfuzzer "${clang_runtime}/libclang_rt.fuzzer-*.a")
  if(libfuzzer)
    add_subdirectory(fuzz)
  else()
    message(STATUS "clang++ has no libFuzzer runtime (Debian: libclang-rt-14-dev): the fuzz targets are not built")
  endif()
endif()

if(PROBEBAKE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
  # Not in unity batches: these two tools open `using namespace probebake;`, which would make the
  # tests' helpers compiled after them in the same batch see two namespaces named `testing`.
  set_target_properties(adaptive_frontier probe_accuracy PROPERTIES UNITY_BUILD OFF)
endif()
