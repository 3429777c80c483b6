# The runtime library: what an engine or tool links to read probebake's outputs (probe files,
# roughness chains) and evaluate them. C++17 and the standard library only.
add_library(probebake_runtime STATIC src/adaptive_set.cpp src/cube_chain.cpp src/grid_taps.cpp src/json.cpp src/ktx2_file.cpp
  src/probe_file.cpp src/probe_textures.cpp src/read_bytes.cpp src/sh.cpp)
add_library(probebake::runtime ALIAS probebake_runtime)
set_target_properties(probebake_runtime PROPERTIES EXPORT_NAME runtime)
target_compile_features(probebake_runtime PUBLIC cxx_std_17)
target_link_libraries(probebake_runtime PRIVATE $<BUILD_INTERFACE:probebake_warnings>)
target_include_directories(probebake_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# An export set of its own, so that find_package(probebake COMPONENTS runtime) loads it without
# looking up any of the baker's dependencies (cmake/probebakeConfig.cmake.in).
install(TARGETS probebake_runtime EXPORT probebakeRuntimeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT probebakeRuntimeTargets NAMESPACE probebake:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/probebake)
install(DIRECTORY include/probebake/runtime DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/probebake)
# The GLSL and WGSL that evaluate the --ktx2 probe textures and sample roughness chains on the GPU.
install(FILES shaders/probebake_probes.glsl shaders/probebake_probes.wgsl DESTINATION ${CMAKE_INSTALL_DATADIR}/probebake/shaders)
