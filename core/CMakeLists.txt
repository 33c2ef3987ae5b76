# What every room shares and that is not the UAV scene: errors, file I/O,
# declared settings, settings files, CSV tables and the strict YAML reader.
add_library(uavbench_core
  io.cpp
  settings.cpp
  settings_file.cpp
  yaml_reader.cpp
  csv_table.cpp)
target_include_directories(uavbench_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(uavbench_core PUBLIC yaml-cpp)
add_library(uavbench::core ALIAS uavbench_core)
uavbench_install_target(uavbench_core core)
