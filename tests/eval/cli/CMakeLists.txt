# The commands, run as a user runs them (the built uavbench executable).
uavbench_add_test(uavbench_cli_tests
  SOURCES cli_test.cpp eval_command_test.cpp hostile_input_test.cpp queries_command_test.cpp refused_command_test.cpp
    report_command_test.cpp eval_fallback_test.cpp
  LIBS uavbench_report uavbench_suite uavbench_tracking uavbench_env nlohmann_json::nlohmann_json)
add_dependencies(uavbench_cli_tests uavbench)
if(UAVBENCH_MUJOCO)
  target_sources(uavbench_cli_tests PRIVATE eval_command_mujoco_test.cpp)
endif()
# The commands run in this process (uavbench::run_cli), so that a test can
# register a method first, as a program outside the tree does.
uavbench_add_test(uavbench_cli_registry_tests
  SOURCES agents_command_test.cpp
  LIBS uavbench_cli)
