# Reports: tables, statistics and gnuplot figures made from a suite's cells.
add_library(uavbench_report
  suite_report.cpp
  report_cells.cpp
  report_figures.cpp
  gnuplot.cpp
  tables.cpp
  planner_table.cpp
  teacher_table.cpp
  generalisation_table.cpp
  generalisation_rates.cpp
  generalisation_figures.cpp
  time_profile.cpp
  locomotion_table.cpp
  locomotion_figures.cpp
  path_tracking_figure.cpp
  tracking_table.cpp)
target_include_directories(uavbench_report PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(uavbench_report
  PUBLIC uavbench_suite
  PRIVATE uavbench_queries uavbench_tracking nlohmann_json::nlohmann_json)
add_library(uavbench::report ALIAS uavbench_report)
uavbench_install_target(uavbench_report report)
# Reported numbers must not depend on the host CPU: no multiply-adds fused
# behind the code's back (-march=native would fuse them where the CPU has
# FMA); where a fused one is meant, the code says std::fma.
target_compile_options(uavbench_report PRIVATE -ffp-contract=off)
