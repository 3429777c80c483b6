# The `code_format` test: every C++ source of the project is as clang-format (the root's
# .clang-format) writes it. Lists the files that are not, with the command that fixes them.
# Usage: cmake -DSOURCE_DIR=... -DCLANG_FORMAT=... -P check_format.cmake
file(GLOB_RECURSE sources LIST_DIRECTORIES false RELATIVE ${SOURCE_DIR}
  ${SOURCE_DIR}/bake/*.cpp ${SOURCE_DIR}/bake/*.h ${SOURCE_DIR}/lib/*.cpp ${SOURCE_DIR}/lib/*.h
  ${SOURCE_DIR}/formats/*.cpp ${SOURCE_DIR}/formats/*.h ${SOURCE_DIR}/runtime/*.cpp ${SOURCE_DIR}/runtime/*.h
  ${SOURCE_DIR}/python/*.cpp ${SOURCE_DIR}/python/*.h ${SOURCE_DIR}/tests/*.cpp ${SOURCE_DIR}/tests/*.h
  ${SOURCE_DIR}/examples/*.cpp ${SOURCE_DIR}/examples/*.h)
list(LENGTH sources count)
if(count LESS 100)
  message(FATAL_ERROR "found only ${count} C++ sources under ${SOURCE_DIR}: wrong SOURCE_DIR?")
endif()
# One clang-format for every file (a process per file costs a minute on a loaded machine); each
# unformatted file is named in its "FILE:LINE:COL: error: code should be clang-formatted" lines.
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${sources} WORKING_DIRECTORY ${SOURCE_DIR}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE report)
if(NOT rc EQUAL 0)
  string(REGEX MATCHALL "[^\n:]+:[0-9]+:[0-9]+: error: code should be clang-formatted" lines "${report}")
  set(unformatted "")
  foreach(line ${lines})
    string(REGEX REPLACE ":[0-9]+:[0-9]+: error: .*" "" f "${line}")
    list(APPEND unformatted ${f})
  endforeach()
  list(REMOVE_DUPLICATES unformatted)
  if(NOT unformatted)
    message(FATAL_ERROR "clang-format failed (exit ${rc}):\n${report}")
  endif()
  list(JOIN unformatted " " files)
  message(FATAL_ERROR "not formatted as .clang-format says; fix with:\n  clang-format-14 -i ${files}")
endif()
message(STATUS "${count} sources formatted")
