uavbench_add_test(uavbench_report_tests
  SOURCES report_statistics_test.cpp report_view_test.cpp planner_table_test.cpp generalisation_table_test.cpp
    locomotion_table_test.cpp locomotion_figures_test.cpp suite_report_with_test.cpp teacher_table_test.cpp
    tracking_figure_test.cpp time_profile_test.cpp query_files_table_test.cpp
  LIBS uavbench_report nlohmann_json::nlohmann_json)
