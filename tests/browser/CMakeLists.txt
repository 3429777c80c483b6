# The shader code and the viewer in a real browser: Debian's chromium (WebGL 2 on SwiftShader)
# driven by puppeteer-core from npm, both installed by .ci/deps. Registered where both are found.
add_executable(browser_reference browser_reference.cpp)
target_link_libraries(browser_reference PRIVATE probebake_runtime probebake_warnings)

find_program(PROBEBAKE_CHROMIUM chromium)
find_program(PROBEBAKE_NODE node)
set(PROBEBAKE_NODE_MODULES ${CMAKE_BINARY_DIR}/texcheck/node_modules)
if(PROBEBAKE_CHROMIUM AND PROBEBAKE_NODE AND EXISTS ${PROBEBAKE_NODE_MODULES}/puppeteer-core)
  add_test(NAME browser_shaders
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_shader_test.sh $<TARGET_FILE:probebake_cli> $<TARGET_FILE:browser_reference>
      ${PROBEBAKE_NODE_MODULES} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/shader_work)
  add_test(NAME browser_viewer
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_viewer_test.sh $<TARGET_FILE:probebake_cli> $<TARGET_FILE:browser_reference>
      ${PROBEBAKE_NODE_MODULES} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/viewer_work)
  set_tests_properties(browser_shaders browser_viewer PROPERTIES TIMEOUT 300 ENVIRONMENT CHROMIUM=${PROBEBAKE_CHROMIUM})
else()
  message(STATUS "chromium, node or puppeteer-core (sh .ci/deps) not found: the browser tests are not registered")
endif()
