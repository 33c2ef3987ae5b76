# A uavbench program with one planner of its own, built against an installed
# uavbench (README.md). The registration file is the only source:
# uavbench::cli_main brings main() and every command.
cmake_minimum_required(VERSION 3.25)
project(uavbench_custom_planner LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(uavbench 0.1 REQUIRED)

add_executable(uavbench-bang-bang bang_bang_planner.cpp)
target_compile_options(uavbench-bang-bang PRIVATE -Wall -Wextra)
target_link_libraries(uavbench-bang-bang PRIVATE uavbench::cli_main)
