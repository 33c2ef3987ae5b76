uavbench_add_bench(mujoco_step_bench
  SOURCES mujoco_step_bench.cpp
  LIBS uavbench_mujoco)
