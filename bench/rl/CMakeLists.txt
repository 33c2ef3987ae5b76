# It measures the update at the MuJoCo tasks' sizes too, read off their models.
if(UAVBENCH_MUJOCO)
  uavbench_add_bench(rl_update_bench
    SOURCES update_bench.cpp
    LIBS uavbench_rl uavbench_mujoco)
endif()
