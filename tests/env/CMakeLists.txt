uavbench_add_test(uavbench_env_tests
  SOURCES
    kinematics_test.cpp
    reward_test.cpp
    uav_environment_test.cpp
    collision_world_test.cpp
    obstacle_view_test.cpp
    scene_file_test.cpp
    settings_test.cpp
    path_test.cpp
    query_test.cpp
  LIBS uavbench_env uavbench_core)

