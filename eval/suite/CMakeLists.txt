# Suites: the suite file, the runner of its cells and its backends (a local
# process pool, a Slurm job array), progress, and the cells' results as the
# report reads them. The first room that sees both learners
# and planners (it checks their settings before any cell runs).
add_library(uavbench_suite
  suite_file.cpp
  suite_learner_teachers.cpp
  method_environment.cpp
  cell_steps.cpp
  demonstration_source.cpp
  demonstration_teacher.cpp
  demonstration_library_build.cpp
  cell_runner.cpp
  suite_runner.cpp
  suite_backend.cpp
  cell_bookkeeping.cpp
  slurm_backend.cpp
  suite_progress.cpp
  suite_results.cpp
  query_difficulty.cpp
  locomotion_result.cpp)
target_include_directories(uavbench_suite PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
# Suites record the commit of this source tree in their suite.json.
set_source_files_properties(suite_runner.cpp PROPERTIES COMPILE_DEFINITIONS UAVBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(uavbench_suite
  PUBLIC uavbench_env
  PRIVATE uavbench_rl uavbench_planners uavbench_queries uavbench_tracking yaml-cpp nlohmann_json::nlohmann_json)
add_library(uavbench::suite ALIAS uavbench_suite)
uavbench_install_target(uavbench_suite suite)
# suite_results.cpp computes numbers the report shows (rates, sums of
# planning times): none of it may depend on the host's FMA (see eval/report).
target_compile_options(uavbench_suite PRIVATE -ffp-contract=off)
