uavbench_add_test(uavbench_suite_tests
  SOURCES suite_file_test.cpp report_statistics_test.cpp report_view_test.cpp suite_progress_test.cpp suite_results_test.cpp suite_integration_test.cpp
  LIBS uavbench_eval nlohmann_json::nlohmann_json)
target_include_directories(uavbench_suite_tests PRIVATE ${PROJECT_SOURCE_DIR}/eval)
add_dependencies(uavbench_suite_tests uavbench)
