# A tool that wants the maths and the env-map files alone: find_package(probebake COMPONENTS maths)
# with Embree, tinygltf, Draco, meshoptimizer, OpenImageIO and OpenColorIO made unfindable, which
# works only if the maths component looks none of them up and its targets link none of them.
# run_consumer.cmake configures it with COMPONENTS=maths (must work) and COMPONENTS=baker (must
# fail: the proof that the packages are really hidden).
cmake_minimum_required(VERSION 3.22)
project(probebake_maths_only LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
foreach(package embree TinyGLTF draco meshoptimizer OpenImageIO OpenColorIO)
  set(CMAKE_DISABLE_FIND_PACKAGE_${package} TRUE)
endforeach()
find_package(probebake CONFIG REQUIRED COMPONENTS ${COMPONENTS})
if(NOT TARGET probebake::maths OR NOT TARGET probebake::formats)
  message(FATAL_ERROR "find_package(probebake COMPONENTS ${COMPONENTS}) gave no probebake::maths / probebake::formats")
endif()
if(TARGET probebake::baker OR TARGET probebake::baker_formats OR TARGET probebake::probebake)
  message(FATAL_ERROR "the maths component loaded the baker's targets too")
endif()
add_executable(maths_consumer ../maths_main.cpp)
target_link_libraries(maths_consumer PRIVATE probebake::formats probebake::maths)
