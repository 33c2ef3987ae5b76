# The command line, one file per command, built at the build root so that
# tests, suites and scripts find it as build/uavbench.
add_executable(uavbench
  main.cpp
  scene_commands.cpp
  rollout_command.cpp
  eval_command.cpp
  suite_command.cpp
  train_command.cpp
  plan_command.cpp)
target_link_libraries(uavbench PRIVATE
  uavbench_report uavbench_suite uavbench_tracking uavbench_rl uavbench_planners uavbench_env uavbench_core
  CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(uavbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
