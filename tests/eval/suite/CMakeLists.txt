uavbench_add_test(uavbench_suite_tests
  SOURCES suite_file_test.cpp suite_progress_test.cpp suite_results_test.cpp suite_integration_test.cpp
    suite_demonstrations_test.cpp kill_resume_soak_test.cpp slurm_backend_test.cpp suite_queries_test.cpp
    suite_fallback_test.cpp suite_time_profile_test.cpp suite_query_files_test.cpp
    method_environment_test.cpp
  LIBS uavbench_suite uavbench_report uavbench_rl uavbench_planners nlohmann_json::nlohmann_json)
add_dependencies(uavbench_suite_tests uavbench)
# The MuJoCo cells of a suite: they train and read MuJoCo tasks.
if(UAVBENCH_MUJOCO)
  target_sources(uavbench_suite_tests PRIVATE suite_mujoco_test.cpp locomotion_result_test.cpp)
endif()

# The demonstration library: its teacher, `uavbench demos` (kill and resume)
# and `train --demonstrations library:DIR`.
uavbench_add_test(uavbench_demos_tests
  SOURCES demonstration_teacher_test.cpp demonstration_library_build_test.cpp train_from_library_test.cpp
  LIBS uavbench_suite uavbench_queries uavbench_rl nlohmann_json::nlohmann_json)
add_dependencies(uavbench_demos_tests uavbench)

# Easy and hard queries: the straight segment and the shortest Dubins curve.
uavbench_add_test(uavbench_query_difficulty_tests
  SOURCES query_difficulty_test.cpp
  LIBS uavbench_suite uavbench_env)
