# What every room shares and that is not the UAV scene: errors, file I/O,
# declared settings, settings files, CSV tables, the strict YAML reader, the
# records of a suite cell's files, other programs it runs and the version.
configure_file(${PROJECT_SOURCE_DIR}/include/uavbench/core/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/uavbench/core/version.hpp @ONLY)
add_library(uavbench_core
  io.cpp
  settings.cpp
  settings_file.cpp
  yaml_reader.cpp
  csv_table.cpp
  cell_files.cpp
  cell_scores.cpp
  cell_columns.cpp
  file_batch.cpp
  directory_lock.cpp
  subprocess.cpp
  wilson_interval.cpp)
target_include_directories(uavbench_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
target_link_libraries(uavbench_core PUBLIC yaml-cpp nlohmann_json::nlohmann_json)
add_library(uavbench::core ALIAS uavbench_core)
uavbench_install_target(uavbench_core core)
