# An engine that wants the runtime alone: find_package(probebake COMPONENTS runtime) with every
# package the baker depends on made unfindable, which works only if the runtime component looks
# none of them up. run_consumer.cmake configures it with COMPONENTS=runtime (must work) and
# COMPONENTS=baker (must fail: the proof that the packages are really hidden).
cmake_minimum_required(VERSION 3.22)
project(probebake_runtime_only LANGUAGES CXX)
foreach(package glm TBB OpenEXR Imath embree TinyGLTF draco meshoptimizer nlohmann_json OpenImageIO OpenColorIO)
  set(CMAKE_DISABLE_FIND_PACKAGE_${package} TRUE)
endforeach()
find_package(probebake CONFIG REQUIRED COMPONENTS ${COMPONENTS})
if(NOT TARGET probebake::runtime)
  message(FATAL_ERROR "find_package(probebake COMPONENTS ${COMPONENTS}) gave no probebake::runtime")
endif()
if(TARGET probebake::probebake OR TARGET probebake::formats)
  message(FATAL_ERROR "the runtime component loaded the baker's targets too")
endif()
add_executable(runtime_consumer ../runtime_main.cpp)
set_target_properties(runtime_consumer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(runtime_consumer PRIVATE probebake::runtime)
