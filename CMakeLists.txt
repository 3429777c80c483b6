cmake_minimum_required(VERSION 3.22)
project(probebake VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # build/compile_commands.json, for tests/style/tidy.sh (clang-tidy)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the OpenImageIO plugin is a module that links the library
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# No -ffast-math, ever: HDR input holds NaN and Inf and the code must see them. No -march=native.
add_compile_options(-Wall -Wextra)
# Stricter warnings on every target the project compiles (lib/, formats/, bake/, runtime/, python/,
# tests/) through one interface target, on by default; PROBEBAKE_WERROR makes them errors (off by
# default, so that a newer compiler's new warning does not break a user's build).
option(PROBEBAKE_STRICT_WARNINGS "Add -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual -Wmissing-declarations" ON)
option(PROBEBAKE_WERROR "Turn the project's warnings into errors" OFF)
add_library(probebake_warnings INTERFACE)
if(PROBEBAKE_STRICT_WARNINGS)
  target_compile_options(probebake_warnings INTERFACE -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual -Wmissing-declarations)
endif()
if(PROBEBAKE_WERROR)
  target_compile_options(probebake_warnings INTERFACE -Werror)
endif()
add_compile_definitions(PROBEBAKE_VERSION="${PROJECT_VERSION}")

option(PROBEBAKE_BUILD_TESTS "Build the tests" ON)
option(PROBEBAKE_BUILD_BENCHMARKS "Build the benchmarks in tests/bench" ON)
# ASan + UBSan over everything the project compiles (the sanitized tree: cmake/sanitize.cmake,
# tests/sanitize/run.sh). UBSan stops at the first report, so a test cannot pass over undefined
# behaviour. With clang this tree also builds the readers' libFuzzer targets (tests/fuzz).
option(PROBEBAKE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PROBEBAKE_SANITIZE)
  set(PROBEBAKE_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${PROBEBAKE_SANITIZE_FLAGS})
  add_link_options(${PROBEBAKE_SANITIZE_FLAGS})
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED COMPONENTS tbb)
find_package(OpenEXR 3.1 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(embree 3.13 CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
# Compressed glTF meshes. Debian's CMake configs for both work (draco::draco, meshoptimizer::meshoptimizer),
# but Debian's libdraco.so exports a copy of tinygltf and stb_image of its own (for its glTF
# transcoder), whose symbols would stand in for libtinygltf's and free a Model of another layout.
# The dynamic linker binds each symbol to the first library that defines it, in link-line order,
# so TinyGLTF and libstb always come before Draco (its static archive does not help: ld takes its
# copy of tinygltf out of it to supply stbi_* to libtinygltf.so even when libstb is named first).
find_package(draco 1.5 CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
# stb_image decodes the glTF textures a bake reads (formats/gltf_scene.cpp). Named by its full path
# (STB_LINK_LIBRARIES), which keeps its place in the link line: before libdraco.so, so that
# libtinygltf's stbi_* calls too reach Debian's libstb, not Draco's copy.
pkg_check_modules(STB REQUIRED stb)
# OpenImageIO through pkg-config: its CMake config needs openimageio-tools and names a missing
# /usr/include/opencv4 (../shared/NOTES.md). OpenColorIO likewise: Debian's CMake config is broken.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
# libdeflate inflates the ZIP chunks of EXR files (formats/exr_file.cpp): about 3x zlib's speed.
pkg_check_modules(DEFLATE REQUIRED libdeflate)

# ---- lib/ and formats/: two libraries, each with the readers and writers of its own files ------
# probebake::maths   lib/{core,image,sphere,resample,sh,prefilter}: layouts, resampling, SH,
#                    roughness chains, images. glm in its headers; TBB inside. No Embree.
# probebake::formats formats/ for images, textures and env maps (EXR, KTX2, DDS, the OpenImageIO
#                    bridge, glTF IBL). On the maths; OpenEXR inside. No Embree, no tinygltf.
# probebake::baker   lib/{scene,trace,transport}: the scene, Embree tracing, the light transport.
# probebake::baker_formats formats/ for scenes and bakes (glTF scenes, bake descriptions, probe
#                    and part files). On the baker and formats; tinygltf, Draco, meshoptimizer inside.
# probebake::probebake all four, for a consumer that wants everything.
# A header named *_detail.h is private to the library (platform intrinsics, Embree's packet layout,
# benchmark hooks) and is not installed.
include(cmake/probebake_include_tree.cmake)  # the folder lists and build/include/probebake/
probebake_include_tree(${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/include)
# formats/ files that read or write scenes and bakes; every other formats/*.cpp is in formats.
set(PROBEBAKE_BAKER_FORMATS bake_description bake_limits gltf_compression gltf_files gltf_scene inside_geometry
    part_file probe_file probe_preview probe_textures)
function(probebake_sources out root)
  set(sources)
  foreach(folder ${ARGN})
    file(GLOB folder_sources CONFIGURE_DEPENDS ${root}/${folder}/*.cpp)
    list(APPEND sources ${folder_sources})
  endforeach()
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

probebake_sources(PROBEBAKE_MATHS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/lib ${PROBEBAKE_MATHS_FOLDERS})
add_library(probebake_maths STATIC ${PROBEBAKE_MATHS_SOURCES})
target_include_directories(probebake_maths PUBLIC
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(probebake_maths PUBLIC glm::glm PRIVATE TBB::tbb $<BUILD_INTERFACE:probebake_warnings>)

probebake_sources(PROBEBAKE_BAKER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/lib ${PROBEBAKE_BAKER_FOLDERS})
add_library(probebake_baker STATIC ${PROBEBAKE_BAKER_SOURCES})
target_link_libraries(probebake_baker PUBLIC probebake_maths PRIVATE TBB::tbb embree $<BUILD_INTERFACE:probebake_warnings>)

set(PROBEBAKE_OIIO_PLUGIN_NAME probebake_oiio)
file(GLOB PROBEBAKE_FORMATS_SOURCES CONFIGURE_DEPENDS formats/*.cpp)
list(FILTER PROBEBAKE_FORMATS_SOURCES EXCLUDE REGEX "oiio_plugin\\.cpp$")
set(PROBEBAKE_BAKER_FORMATS_SOURCES ${PROBEBAKE_BAKER_FORMATS})
list(TRANSFORM PROBEBAKE_BAKER_FORMATS_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/formats/)
list(TRANSFORM PROBEBAKE_BAKER_FORMATS_SOURCES APPEND .cpp)
list(REMOVE_ITEM PROBEBAKE_FORMATS_SOURCES ${PROBEBAKE_BAKER_FORMATS_SOURCES})
add_library(probebake_formats STATIC ${PROBEBAKE_FORMATS_SOURCES})
target_link_libraries(probebake_formats PUBLIC probebake_maths PRIVATE OpenEXR::OpenEXR OpenEXR::OpenEXRCore ${DEFLATE_LINK_LIBRARIES}
                      nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:probebake_warnings>)
target_compile_definitions(probebake_formats PRIVATE
  PROBEBAKE_OIIO_PLUGIN_FILE="lib${PROBEBAKE_OIIO_PLUGIN_NAME}.so"
  PROBEBAKE_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_LIBDIR}/probebake")

add_library(probebake_baker_formats STATIC ${PROBEBAKE_BAKER_FORMATS_SOURCES})
target_link_libraries(probebake_baker_formats PUBLIC probebake_formats probebake_baker
                      PRIVATE TinyGLTF::TinyGLTF ${STB_LINK_LIBRARIES} draco::draco meshoptimizer::meshoptimizer
                      nlohmann_json::nlohmann_json $<BUILD_INTERFACE:probebake_warnings>)
target_include_directories(probebake_baker_formats PRIVATE ${STB_INCLUDE_DIRS})

add_library(probebake INTERFACE)
target_link_libraries(probebake INTERFACE probebake_baker_formats probebake_formats probebake_baker probebake_maths)
foreach(name maths formats baker baker_formats probebake)
  set(target probebake_${name})
  if(name STREQUAL "probebake")
    set(target probebake)
  endif()
  add_library(probebake::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
endforeach()

# OpenImageIO and OpenColorIO live in a module loaded on first use: linking them costs ~0.3 s and
# 130 MB at every start (../shared/NOTES.md), which the EXR / KTX2 / DDS path must not pay.
add_library(${PROBEBAKE_OIIO_PLUGIN_NAME} MODULE formats/oiio_plugin.cpp)
target_link_libraries(${PROBEBAKE_OIIO_PLUGIN_NAME} PRIVATE probebake_formats PkgConfig::OIIO PkgConfig::OCIO)
set_target_properties(${PROBEBAKE_OIIO_PLUGIN_NAME} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# ---- bake/jobs/: one job per command (a spec in, files out), called by the command line and tests -
file(GLOB PROBEBAKE_JOBS_SOURCES CONFIGURE_DEPENDS bake/jobs/*.cpp)
add_library(probebake_jobs STATIC ${PROBEBAKE_JOBS_SOURCES})
target_include_directories(probebake_jobs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(probebake_jobs PUBLIC probebake PRIVATE nlohmann_json::nlohmann_json TBB::tbb probebake_warnings)

# ---- bake/: the command line -------------------------------------------------------------------
file(GLOB PROBEBAKE_CLI_SOURCES CONFIGURE_DEPENDS bake/*.cpp)
# Two executables from the same sources (bake/forward.h): `probebake`, which runs every command
# but hands `probes` and `capture` to `probebake-bake`, the only one that loads Embree and tinygltf.
# Only the commands that read PROBEBAKE_FORWARD_BAKE are compiled for each; the rest are compiled
# once, into an object library both link (CLI11 and nlohmann-json make each of them slow to build).
set(PROBEBAKE_CLI_FORWARDING_SOURCES cmd_capture cmd_info cmd_merge cmd_probes)
list(TRANSFORM PROBEBAKE_CLI_FORWARDING_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/bake/)
list(TRANSFORM PROBEBAKE_CLI_FORWARDING_SOURCES APPEND .cpp)
list(REMOVE_ITEM PROBEBAKE_CLI_SOURCES ${PROBEBAKE_CLI_FORWARDING_SOURCES})
add_library(probebake_cli_common OBJECT ${PROBEBAKE_CLI_SOURCES})
add_executable(probebake_cli ${PROBEBAKE_CLI_FORWARDING_SOURCES})
add_executable(probebake_bake_cli ${PROBEBAKE_CLI_FORWARDING_SOURCES})
foreach(target probebake_cli_common probebake_cli probebake_bake_cli)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE probebake_jobs probebake CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb probebake_warnings)
  target_compile_definitions(${target} PRIVATE PROBEBAKE_LIBEXEC_INSTALL_DIR="${CMAKE_INSTALL_LIBEXECDIR}/probebake")
endforeach()
foreach(cli probebake_cli probebake_bake_cli)
  target_link_libraries(${cli} PRIVATE probebake_cli_common)
  set_target_properties(${cli} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_dependencies(${cli} ${PROBEBAKE_OIIO_PLUGIN_NAME})
endforeach()
set_target_properties(probebake_cli PROPERTIES OUTPUT_NAME probebake)
set_target_properties(probebake_bake_cli PROPERTIES OUTPUT_NAME probebake-bake)
target_compile_definitions(probebake_cli PRIVATE PROBEBAKE_FORWARD_BAKE)
# Without --as-needed the light one would still name libembree3 and libtinygltf (the static
# libraries carry them) and pay for loading them.
target_link_options(probebake_cli PRIVATE -Wl,--as-needed)
add_dependencies(probebake_cli probebake_bake_cli)

# ---- runtime/: the reader engines link (standard library only) -----------------------------------
add_subdirectory(runtime)

# ---- python/: `import probebake` (pybind11), built only where pybind11 is installed --------------
option(PROBEBAKE_BUILD_PYTHON "Build the Python module when pybind11 is found" ON)
if(PROBEBAKE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# ---- man pages (scdoc) ---------------------------------------------------------------------------
find_program(SCDOC scdoc)
file(GLOB PROBEBAKE_MAN_SOURCES CONFIGURE_DEPENDS man/*.scd)
set(PROBEBAKE_MAN_PAGES)
if(SCDOC)
  foreach(src ${PROBEBAKE_MAN_SOURCES})
    get_filename_component(page ${src} NAME_WLE)
    add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/man/${page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
      COMMAND sh -c "${SCDOC} < '${src}' > '${CMAKE_BINARY_DIR}/man/${page}'"
      DEPENDS ${src} VERBATIM)
    list(APPEND PROBEBAKE_MAN_PAGES ${CMAKE_BINARY_DIR}/man/${page})
  endforeach()
  add_custom_target(man ALL DEPENDS ${PROBEBAKE_MAN_PAGES})
endif()

# ---- install and package config ------------------------------------------------------------------
# Two export sets, so that find_package(probebake COMPONENTS maths) loads the maths and formats
# without looking up Embree or tinygltf (cmake/probebakeConfig.cmake.in).
install(TARGETS probebake_maths probebake_formats EXPORT probebakeMathsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS probebake_baker probebake_baker_formats probebake EXPORT probebakeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS probebake_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS probebake_bake_cli RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/probebake)
install(TARGETS ${PROBEBAKE_OIIO_PLUGIN_NAME} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/probebake)
install(DIRECTORY lib/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/probebake FILES_MATCHING PATTERN "*.h" PATTERN "*_detail.h" EXCLUDE)
install(DIRECTORY formats/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/probebake/formats FILES_MATCHING PATTERN "*.h" PATTERN "*_detail.h" EXCLUDE)
if(PROBEBAKE_MAN_PAGES)
  foreach(page ${PROBEBAKE_MAN_PAGES})
    get_filename_component(name ${page} NAME)
    string(REGEX REPLACE ".*\\.([0-9])$" "\\1" section ${name})
    install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man${section})
  endforeach()
endif()
install(EXPORT probebakeMathsTargets NAMESPACE probebake:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/probebake)
install(EXPORT probebakeTargets NAMESPACE probebake:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/probebake)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/probebakeConfig.cmake.in ${CMAKE_BINARY_DIR}/probebakeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/probebake)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/probebakeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/probebakeConfig.cmake ${CMAKE_BINARY_DIR}/probebakeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/probebake)

if(PROBEBAKE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
