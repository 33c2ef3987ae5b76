# Vehicle tracking: the tilted hexarotor, the backstepping controller, the
# reference built from a path, the tracker (HEXAROTOR.md).
add_library(uavbench_eval
  hexarotor_params.cpp
  rotor_allocation.cpp
  hexarotor_model.cpp
  quintic_spline.cpp
  path_reference.cpp
  backstepping_controller.cpp
  path_tracker.cpp
  tracking_csv.cpp
  vehicle_file.cpp
  suite_file.cpp
  suite_runner.cpp
  suite_progress.cpp
  suite_results.cpp
  suite_report.cpp
  report_figures.cpp)
target_include_directories(uavbench_eval PUBLIC ${PROJECT_SOURCE_DIR}/include)
# Suites record the commit of this source tree in their suite.json.
set_source_files_properties(suite_runner.cpp PROPERTIES COMPILE_DEFINITIONS UAVBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(uavbench_eval PUBLIC uavbench_env Eigen3::Eigen PRIVATE uavbench_rl uavbench_planners yaml-cpp nlohmann_json::nlohmann_json)

# The command line, built at the build root (DESIGN.md).
add_executable(uavbench
  cli/main.cpp
  cli/scene_commands.cpp
  cli/rollout_command.cpp
  cli/eval_command.cpp
  cli/suite_command.cpp
  cli/train_command.cpp
  cli/plan_command.cpp)
target_link_libraries(uavbench PRIVATE uavbench_eval uavbench_planners CLI11::CLI11 nlohmann_json::nlohmann_json)
target_link_libraries(uavbench PRIVATE uavbench_rl)
set_target_properties(uavbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
