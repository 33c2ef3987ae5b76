uavbench_add_bench(mujoco_step_bench
  SOURCES mujoco_step_bench.cpp
  LIBS uavbench_mujoco)
# rl::train on each task against the UAV scene's loop: training steps per second.
uavbench_add_bench(mujoco_training_bench
  SOURCES mujoco_training_bench.cpp
  LIBS uavbench_rl nlohmann_json::nlohmann_json)
