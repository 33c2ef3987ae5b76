uavbench_add_test(uavbench_mujoco_tests
  SOURCES
    models_test.cpp
    locomotion_tasks_test.cpp
    portable_random_test.cpp
    mujoco_environment_test.cpp
  LIBS uavbench_mujoco uavbench_core)
