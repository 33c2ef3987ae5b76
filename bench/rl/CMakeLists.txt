uavbench_add_bench(rl_update_bench
  SOURCES update_bench.cpp
  LIBS uavbench_rl uavbench_mujoco)
