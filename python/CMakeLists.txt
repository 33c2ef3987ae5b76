# The Python module `import uavbench` (docs/python.md): pybind11 bindings of
# what the CLI wires together (scenes, the environment, planners, replay,
# tracking, policies), one file per concept in src/, and the Python package
# around them in uavbench/. No logic of its own beyond the Gymnasium API.
#
# A python3 without AddressSanitizer cannot load a module built with it.
if(UAVBENCH_SANITIZE OR UAVBENCH_FUZZ)
  message(STATUS "uavbench Python module: left out of sanitizer and fuzz builds")
  return()
endif()

# Debian's python3 is the one the module is built for and installed into,
# unless Python_EXECUTABLE names another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the uavbench module is built for")
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "UAVBENCH_PYTHON is ON (the default) and needs Debian's pybind11-dev, python3-dev and "
                      "python3-numpy: run scripts/install-deps.sh, or configure with -DUAVBENCH_PYTHON=OFF")
endif()
message(STATUS "uavbench Python module: for ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")

# NO_EXTRAS: no link-time optimisation (the rooms are built without it).
pybind11_add_module(uavbench_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/scene_binding.cpp
  src/environment_batch.cpp
  src/environment_binding.cpp
  src/path_binding.cpp
  src/planner_binding.cpp
  src/tracking_binding.cpp
  src/policy_binding.cpp)
if(UAVBENCH_MUJOCO)
  target_sources(uavbench_python PRIVATE src/mujoco_binding.cpp)
else()
  target_sources(uavbench_python PRIVATE src/without_mujoco.cpp)
endif()
set(module_rooms uavbench_tracking uavbench_rl uavbench_planners uavbench_env uavbench_core)
if(UAVBENCH_MUJOCO)
  list(APPEND module_rooms uavbench_mujoco)
endif()
target_link_libraries(uavbench_python PRIVATE ${module_rooms} nlohmann_json::nlohmann_json)
# The module is a shared object, so the static libraries it links are
# compiled position-independent (the rooms it does not link are not);
# uavbench_rl is an interface target over rl's own rooms, which are the
# libraries (UAVBENCH_RL_ROOM_TARGETS, from rl/CMakeLists.txt).
set(module_libraries ${module_rooms})
list(REMOVE_ITEM module_libraries uavbench_rl)
list(APPEND module_libraries ${UAVBENCH_RL_ROOM_TARGETS})
set_target_properties(${module_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(uavbench_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

# The package in the build tree: build/python/uavbench/ holds the Python
# files and the compiled _core, so PYTHONPATH=build/python imports it.
set(UAVBENCH_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/uavbench)
set_target_properties(uavbench_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${UAVBENCH_PYTHON_PACKAGE_DIR})
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/uavbench/*.py)
foreach(package_file ${package_files})
  get_filename_component(name ${package_file} NAME)
  configure_file(${package_file} ${UAVBENCH_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

# Installed where Debian's python3 finds packages of /usr/local
# (/usr/local/lib/python3.X/dist-packages for the default prefix).
set(UAVBENCH_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the uavbench package, under the install prefix")
install(TARGETS uavbench_python LIBRARY DESTINATION ${UAVBENCH_PYTHON_INSTALL_DIR}/uavbench)
install(FILES ${package_files} DESTINATION ${UAVBENCH_PYTHON_INSTALL_DIR}/uavbench)

# pytest through ctest: the README's test command runs these too.
add_test(NAME python.pytest
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python.pytest PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};UAVBENCH_CLI=$<TARGET_FILE:uavbench>;PYTHONDONTWRITEBYTECODE=1")

# The installed package imports on its own: installed into a staging prefix,
# then imported from there alone.
set(python_stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
add_test(NAME python.InstalledModuleImports
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSTAGE=${python_stage}
          -DPACKAGES=${python_stage}/${UAVBENCH_PYTHON_INSTALL_DIR} -DPYTHON=${Python_EXECUTABLE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_installed_module.cmake)

# examples/python/cross_entropy.py at a small budget: it trains, its policy
# lands on env1, and its flight is replayed and tracked.
add_test(NAME python.ExampleCrossEntropyLands
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/cross_entropy.py --iterations 8 --population 20)
set_tests_properties(python.ExampleCrossEntropyLands PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1"
  PASS_REGULAR_EXPRESSION "landed True, clean True")
