# Runs each libFuzzer target of tests/fuzz, built in the sanitized tree (tests/fuzz/CMakeLists.txt),
# for SECONDS on a copy of its seed corpus. Any crash, sanitizer report, timeout, memory blow-up or
# broken error message fails the test and names the input left in WORK_DIR/findings: copy it to
# tests/fuzz/regressions/TARGET/ (see tests/fuzz/README.md).
# Arguments: -DSOURCE_DIR= -DFUZZ_DIR= (where fuzz_TARGET is) -DWORK_DIR= -DSECONDS= -DTARGETS="ktx2;dds;..."
file(REMOVE_RECURSE ${WORK_DIR}/findings)
file(MAKE_DIRECTORY ${WORK_DIR}/findings)
set(failed)
foreach(t ${TARGETS})
  # A fresh copy of the seeds each run, so that the committed corpus stays as it is.
  file(REMOVE_RECURSE ${WORK_DIR}/corpus/${t})
  file(MAKE_DIRECTORY ${WORK_DIR}/corpus/${t})
  file(GLOB seeds ${SOURCE_DIR}/tests/fuzz/corpus/${t}/*)
  # The regression files and the hand-built hostile files of this reader go in too: libFuzzer runs
  # every file of the corpus once before mutating, so each is replayed under ASan and UBSan here
  # (the g++ suite replays them through the CLI without sanitizers).
  if(t STREQUAL "bake_description")
    set(pattern "*_bake.json")
  elseif(t STREQUAL "runtime_ktx2")
    set(pattern "*.ktx2")  # the hostile KTX2 files of formats/ktx2.cpp, replayed through the runtime's own parser
  elseif(t STREQUAL "runtime_probes")
    set(pattern "*.runtime_probes")
  else()
    set(pattern "*.${t}")
  endif()
  file(GLOB regressions ${SOURCE_DIR}/tests/fuzz/regressions/${t}/* ${SOURCE_DIR}/tests/hostile/${pattern})
  file(COPY ${seeds} ${regressions} DESTINATION ${WORK_DIR}/corpus/${t})
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 TMPDIR=${WORK_DIR}
            ${FUZZ_DIR}/fuzz_${t} ${WORK_DIR}/corpus/${t} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2560
            -malloc_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${WORK_DIR}/findings/${t}-
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" runs "${err}")
  message(STATUS "fuzz_${t}: ${runs}, exit ${result}")
  if(NOT result EQUAL 0)
    string(LENGTH "${err}" n)
    math(EXPR from "${n} - 4000")
    if(from LESS 0)
      set(from 0)
    endif()
    string(SUBSTRING "${err}" ${from} -1 tail)
    message(STATUS "fuzz_${t} found a problem:\n${tail}")
    list(APPEND failed ${t})
  endif()
endforeach()
if(failed)
  file(GLOB findings ${WORK_DIR}/findings/*)
  message(FATAL_ERROR "fuzz targets failed: ${failed}; inputs: ${findings}")
endif()
