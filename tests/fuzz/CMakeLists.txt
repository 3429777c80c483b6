# The readers' libFuzzer targets, built in the sanitized tree (cmake/sanitize.cmake: clang, ASan,
# UBSan) from the project's own libraries, so that one clang build serves both the sanitized suite
# and the fuzzers. Each target links one reader (read_file_fuzzer.cpp, and runtime_fuzzer.cpp for
# the runtime library's own readers). tests/CMakeLists.txt adds this folder where clang's libFuzzer
# runtime is installed.

# libFuzzer's coverage (-fsanitize=fuzzer-no-link: edge counters and comparison hooks) in the
# libraries that parse files: formats/ and runtime/. lib/ stays without it: the readers reach
# only a little of it, and its arithmetic is what the sanitized suite spends its time in.
set(PROBEBAKE_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
foreach(library probebake_formats probebake_baker_formats probebake_runtime)
  target_compile_options(${library} PRIVATE ${PROBEBAKE_FUZZ_COVERAGE})
endforeach()

set(PROBEBAKE_FUZZ_TARGETS ktx2 dds exr hdr png gltf glb bake_description part)
foreach(t ${PROBEBAKE_FUZZ_TARGETS})
  set(sources read_file_fuzzer.cpp)
  if(t STREQUAL "hdr" OR t STREQUAL "png")
    list(APPEND sources ${PROJECT_SOURCE_DIR}/formats/oiio_plugin.cpp)  # the OpenImageIO plugin, linked in
  endif()
  add_executable(fuzz_${t} ${sources})
  string(TOUPPER ${t} T)
  target_compile_definitions(fuzz_${t} PRIVATE PROBEBAKE_FUZZ_${T})
  target_link_libraries(fuzz_${t} PRIVATE probebake_baker_formats probebake_formats)
  if(t STREQUAL "hdr" OR t STREQUAL "png")
    target_link_libraries(fuzz_${t} PRIVATE PkgConfig::OIIO PkgConfig::OCIO)
  endif()
endforeach()

# The runtime library (runtime/): standard library only, so its targets link nothing of the above.
foreach(t runtime_probes runtime_ktx2)
  add_executable(fuzz_${t} runtime_fuzzer.cpp)
  string(TOUPPER ${t} T)
  target_compile_definitions(fuzz_${t} PRIVATE PROBEBAKE_FUZZ_${T})
  target_link_libraries(fuzz_${t} PRIVATE probebake_runtime)
  list(APPEND PROBEBAKE_FUZZ_TARGETS ${t})
endforeach()
foreach(t ${PROBEBAKE_FUZZ_TARGETS})
  target_compile_options(fuzz_${t} PRIVATE ${PROBEBAKE_FUZZ_COVERAGE})
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${t} PROPERTIES UNITY_BUILD OFF)  # the plugin's source must not join the fuzzer's
endforeach()

# Each target for PROBEBAKE_FUZZ_SECONDS from its seeds, its regression files and the hostile files
# of its reader. In CI this step replays those files under the sanitizers and fuzzes briefly, to
# catch regressions; the long searches are `tests/fuzz/run.sh TARGET SECONDS` (README "Fuzzing").
# One core for 11 × 4 s: the highest COST, so that ctest starts it first and the other tests share
# the second core with it.
set(PROBEBAKE_FUZZ_SECONDS 4 CACHE STRING "Seconds each libFuzzer target runs in ctest's fuzz_readers")
add_test(NAME fuzz_readers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DFUZZ_DIR=${CMAKE_CURRENT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work -DSECONDS=${PROBEBAKE_FUZZ_SECONDS} "-DTARGETS=${PROBEBAKE_FUZZ_TARGETS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.cmake)
set_tests_properties(fuzz_readers PROPERTIES TIMEOUT 900 COST 10000)
