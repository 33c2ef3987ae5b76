uavbench_add_bench(uavbench_env_bench
  SOURCES uav_environment_bench.cpp collision_world_bench.cpp
  LIBS uavbench_env)
