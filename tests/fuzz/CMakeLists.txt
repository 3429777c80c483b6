# The libFuzzer build of the readers: a project of its own, configured with clang by
# run_fuzzers.cmake (from ctest) or run.sh, so the main g++ build is unchanged. Every source is
# built with ASan, UBSan and libFuzzer's coverage; each target links one reader (read_file_fuzzer.cpp,
# and runtime_fuzzer.cpp for the runtime library's own readers).
cmake_minimum_required(VERSION 3.22)
project(probebake_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz build needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(PkgConfig REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED COMPONENTS tbb)
find_package(OpenEXR 3.1 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(embree 3.13 CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(draco 1.5 CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
# stb_image decodes the glTF textures a bake reads (formats/gltf_scene.cpp). Named by its full path
# (STB_LINK_LIBRARIES), which keeps its place in the link line: before libdraco.so, so that
# libtinygltf's stbi_* calls too reach Debian's libstb, not Draco's copy.
pkg_check_modules(STB REQUIRED stb)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)

# -O1 and no debug info: enough for ASan's reports, and the build stays inside ctest's budget.
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(-O1 ${SANITIZE} -fsanitize=fuzzer-no-link)
add_compile_definitions(PROBEBAKE_VERSION="fuzz")
add_link_options(${SANITIZE})

# Only the parts of lib/ the readers reach (the linker takes what is used from the archive).
file(GLOB LIB_SOURCES CONFIGURE_DEPENDS ${ROOT}/lib/core/*.cpp ${ROOT}/lib/image/*.cpp ${ROOT}/lib/sphere/*.cpp
     ${ROOT}/lib/scene/*.cpp ${ROOT}/lib/sh/*.cpp ${ROOT}/lib/resample/*.cpp)
list(APPEND LIB_SOURCES ${ROOT}/lib/transport/probe_set.cpp ${ROOT}/lib/transport/light_falloff.cpp)  # for the bake description
set(FORMATS_SOURCES atomic_file bake_description bake_limits byte_io dds env_map_file exr_file file_bytes gltf_compression gltf_files gltf_scene half_float part_file
    image_file input_limits ktx2 oiio_bridge texture texture_file)
list(TRANSFORM FORMATS_SOURCES PREPEND ${ROOT}/formats/)
list(TRANSFORM FORMATS_SOURCES APPEND .cpp)
add_library(readers STATIC ${LIB_SOURCES} ${FORMATS_SOURCES})
include(${ROOT}/cmake/probebake_include_tree.cmake)
probebake_include_tree(${ROOT} ${CMAKE_BINARY_DIR}/include)
target_include_directories(readers PUBLIC ${CMAKE_BINARY_DIR}/include ${STB_INCLUDE_DIRS})
target_link_libraries(readers PUBLIC glm::glm TBB::tbb OpenEXR::OpenEXR OpenEXR::OpenEXRCore TinyGLTF::TinyGLTF ${STB_LINK_LIBRARIES} draco::draco meshoptimizer::meshoptimizer
                      nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(readers PRIVATE PROBEBAKE_OIIO_PLUGIN_FILE="libprobebake_oiio.so" PROBEBAKE_PLUGIN_INSTALL_DIR="lib/probebake")

set(TARGETS ktx2 dds exr hdr png gltf glb bake_description part)
foreach(t ${TARGETS})
  set(sources read_file_fuzzer.cpp)
  if(t STREQUAL "hdr" OR t STREQUAL "png")
    list(APPEND sources ${ROOT}/formats/oiio_plugin.cpp)  # the OpenImageIO plugin, linked in
  endif()
  add_executable(fuzz_${t} ${sources})
  string(TOUPPER ${t} T)
  target_compile_definitions(fuzz_${t} PRIVATE PROBEBAKE_FUZZ_${T})
  target_link_libraries(fuzz_${t} PRIVATE readers)
  if(t STREQUAL "hdr" OR t STREQUAL "png")
    target_link_libraries(fuzz_${t} PRIVATE PkgConfig::OIIO PkgConfig::OCIO)
  endif()
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()

# The runtime library (runtime/): standard library only, so its targets link nothing of the above.
file(GLOB RUNTIME_SOURCES CONFIGURE_DEPENDS ${ROOT}/runtime/src/*.cpp)
add_library(runtime STATIC ${RUNTIME_SOURCES})
target_include_directories(runtime PUBLIC ${ROOT}/runtime/include)
foreach(t runtime_probes runtime_ktx2)
  add_executable(fuzz_${t} runtime_fuzzer.cpp)
  string(TOUPPER ${t} T)
  target_compile_definitions(fuzz_${t} PRIVATE PROBEBAKE_FUZZ_${T})
  target_link_libraries(fuzz_${t} PRIVATE runtime)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
