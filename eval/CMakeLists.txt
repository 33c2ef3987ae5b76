add_library(uavbench_eval INTERFACE)
target_link_libraries(uavbench_eval INTERFACE uavbench_env)

# The command line, built at the build root (DESIGN.md).
add_executable(uavbench
  cli/main.cpp
  cli/scene_commands.cpp
  cli/rollout_command.cpp)
target_link_libraries(uavbench PRIVATE uavbench_eval CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(uavbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
