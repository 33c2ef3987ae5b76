# Training: the one room of rl that knows an environment. The environment
# interface (environment.hpp) with the UAV scene (uav_task) and, when the
# build has them, the MuJoCo tasks (mujoco_task) behind it and their
# registry; the off-policy loop and the one run over it, its settings, state, logs, checkpoints and
# resume check; the evaluation and rollout of a policy; hindsight
# relabelling, demonstrations, exploring starts and the reverse curriculum.
# Depends on the agents (and through them replay and nn), uavbench_env,
# and uavbench_mujoco only where UAVBENCH_MUJOCO is on.
uavbench_rl_room(training
  SOURCES
    observation_normalizer.cpp
    hindsight_relabeller.cpp
    environment_registry.cpp
    uav_task.cpp
    checkpoint.cpp
    policy_rollout.cpp
    policy_evaluation.cpp
    exploring_start.cpp
    demonstration.cpp
    reverse_curriculum.cpp
    trainer_config.cpp
    training_log.cpp
    training_state.cpp
    resume_check.cpp
    off_policy_loop.cpp
    trainer.cpp
    training_run_episodes.cpp
    training_run_flights.cpp
    training_run_demonstrations.cpp
    training_run_records.cpp
  LINKS uavbench_rl_agents uavbench_env)
# What needs MuJoCo, or in a build without it what refuses its scenes.
if(UAVBENCH_MUJOCO)
  target_sources(uavbench_rl_training PRIVATE
    mujoco_task.cpp
    mujoco_scene.cpp)
  target_link_libraries(uavbench_rl_training PUBLIC uavbench_mujoco)
else()
  target_sources(uavbench_rl_training PRIVATE without_mujoco.cpp)
endif()
target_link_libraries(uavbench_rl_training PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
