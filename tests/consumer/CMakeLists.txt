# A project outside probebake that uses its installed package, as another engine's tools would.
cmake_minimum_required(VERSION 3.22)
project(probebake_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(probebake CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE probebake::formats probebake::probebake)
