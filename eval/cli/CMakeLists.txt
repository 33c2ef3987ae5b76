# The command line, one file per command. The commands and their dispatcher
# are a library, uavbench_cli (uavbench::run_cli), so that a program outside
# the tree is a full uavbench with methods of its own: it links
# uavbench_cli_main (main() calling run_cli, like gtest_main) beside its
# registration file (examples/).
add_library(uavbench_cli
  run_cli.cpp
  scene_commands.cpp
  rollout_command.cpp
  eval_command.cpp
  eval_queries.cpp
  queries_command.cpp
  suite_command.cpp
  train_command.cpp
  agents_command.cpp
  plan_command.cpp
  demos_command.cpp)
if(UAVBENCH_MUJOCO)
  target_sources(uavbench_cli PRIVATE locomotion_eval.cpp)
else()
  target_sources(uavbench_cli PRIVATE without_mujoco.cpp)
endif()
target_include_directories(uavbench_cli PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
# Public: a program's registration file includes the rooms' headers.
target_link_libraries(uavbench_cli
  PUBLIC uavbench_report uavbench_suite uavbench_queries uavbench_tracking uavbench_rl uavbench_planners uavbench_env uavbench_core
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
add_library(uavbench::cli ALIAS uavbench_cli)
uavbench_install_target(uavbench_cli cli)

add_library(uavbench_cli_main main.cpp)
target_link_libraries(uavbench_cli_main PUBLIC uavbench_cli)
add_library(uavbench::cli_main ALIAS uavbench_cli_main)
uavbench_install_target(uavbench_cli_main cli_main)

# The program, built at the build root so that tests, suites and scripts
# find it as build/uavbench.
add_executable(uavbench main.cpp)
target_link_libraries(uavbench PRIVATE uavbench_cli)
set_target_properties(uavbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
uavbench_install_target(uavbench uavbench)
