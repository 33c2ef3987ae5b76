cmake_minimum_required(VERSION 3.25)
project(uavbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UAVBENCH_NATIVE "Compile for the host CPU (-march=native); Eigen's products need it for speed" ON)
option(UAVBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UAVBENCH_USE_OPENBLAS "Route Eigen's large products through OpenBLAS (EIGEN_USE_BLAS)" OFF)
option(UAVBENCH_OPENMP "Let Eigen's products run on several threads (OpenMP)" ON)
option(UAVBENCH_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(UAVBENCH_FUZZ "Build fuzz/ as libFuzzer programs (clang; scripts/fuzz.sh)" OFF)
# The MuJoCo locomotion tasks (mujoco/, docs/mujoco.md). Without them the
# mujoco:TASK scenes are refused with one line saying how this build was
# made, and the installed package does not need MuJoCo.
option(UAVBENCH_MUJOCO "Build the MuJoCo locomotion tasks (Debian's libmujoco-dev)" ON)
# The Python module `import uavbench` (python/, docs/python.md). ON requires
# Debian's pybind11-dev, python3-dev and python3-numpy
# (scripts/install-deps.sh installs them); OFF builds without them.
option(UAVBENCH_PYTHON "Build the Python module uavbench (Debian's pybind11-dev, python3-numpy)" ON)

add_compile_options(-Wall -Wextra)
# Eigen's packing buffers on the stack instead of fresh mmap memory per
# product: 4x faster products and no allocation in an update
# (docs/learners.md, "Math backend").
# Set for every target so that all translation units agree on Eigen's code.
# An installed uavbench passes it on to its users (cmake/UavbenchInstall.cmake).
set(UAVBENCH_EIGEN_STACK_ALLOCATION_LIMIT 4194304)
add_compile_definitions(EIGEN_STACK_ALLOCATION_LIMIT=${UAVBENCH_EIGEN_STACK_ALLOCATION_LIMIT})
if(UAVBENCH_NATIVE)
  add_compile_options(-march=native)
endif()
if(UAVBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(UAVBENCH_FUZZ)
  # Coverage for libFuzzer and the sanitizers in everything a harness links.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
if(UAVBENCH_MUJOCO)
  find_package(mujoco REQUIRED)
endif()
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

include(cmake/UavbenchHelpers.cmake)

enable_testing()

# Dependencies point one way (docs/layout.md):
#   core <- {env, mujoco}; env <- {rl, planners, eval/tracking}; mujoco <- rl
#   {rl, planners, eval/tracking} <- eval/queries <- eval/suite <- eval/report <- eval/cli
# and inside rl: core <- rl/nn <- rl/replay <- rl/agents <- rl/training,
# the one of them that uses env and mujoco (rl/CMakeLists.txt);
# and a target links only the rooms it may use; tests/layout checks the
# includes against the same rule.
foreach(part core env mujoco rl planners eval)
  if(part STREQUAL "mujoco" AND NOT UAVBENCH_MUJOCO)
    continue()
  endif()
  add_subdirectory(${part})
endforeach()
# Headers and the CMake package for projects outside the tree (examples/).
include(cmake/UavbenchInstall.cmake)
if(UAVBENCH_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(tests)
add_subdirectory(fuzz)
if(UAVBENCH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
