include(GoogleTest)
include(GNUInstallDirs)

# uavbench_add_test(NAME SOURCES src... LIBS lib...)
# One GoogleTest executable whose tests are discovered by ctest.
function(uavbench_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  # Shared test helpers: #include "support/temp_dir.hpp", "support/cli_run.hpp".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    UAVBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UAVBENCH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    PROPERTIES ENVIRONMENT "UAVBENCH_CLI=$<TARGET_FILE:uavbench>")
endfunction()

# uavbench_add_bench(NAME SOURCES src... LIBS lib...)
function(uavbench_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
endfunction()

# Sub-folders of tests/ and bench/ each own their CMakeLists.txt; their
# mujoco/ only in a build with MuJoCo.
function(uavbench_add_existing_subdirectories)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child ${children})
    if(child STREQUAL "mujoco" AND NOT UAVBENCH_MUJOCO)
      continue()
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()

# uavbench_install_target(TARGET NAME)
# Installs a room's library (or the program) into the export set
# uavbenchTargets, where it is uavbench::NAME, the name of its in-tree alias
# (cmake/UavbenchInstall.cmake installs the headers and the package files).
function(uavbench_install_target target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT uavbenchTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
