# A project outside probebake that uses its installed package, as another engine's tools would.
cmake_minimum_required(VERSION 3.22)
project(probebake_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(probebake CONFIG REQUIRED)
# The baker: probebake::probebake is every library (maths, formats, baker, baker_formats).
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE probebake::probebake)
# An engine's runtime: C++17 and the runtime library alone.
add_executable(runtime_consumer runtime_main.cpp)
set_target_properties(runtime_consumer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(runtime_consumer PRIVATE probebake::runtime)
