# A uavbench program with one environment of its own, built against an
# installed uavbench (README.md). The registration file is the only source:
# uavbench::cli_main brings main() and every command, so `train` trains any
# agent of the registry (SAC, TD3, ...) on the new task.
cmake_minimum_required(VERSION 3.25)
project(uavbench_custom_environment LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(uavbench 0.1 REQUIRED)

add_executable(uavbench-point-mass point_mass_task.cpp)
target_compile_options(uavbench-point-mass PRIVATE -Wall -Wextra)
target_link_libraries(uavbench-point-mass PRIVATE uavbench::cli_main)
