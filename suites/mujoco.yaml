# MuJoCo locomotion (docs/mujoco.md, "In suites and reports"): SAC, TD3 and
# DDPG on the four standard tasks (our Gymnasium -v4 Hopper, Walker2d,
# HalfCheetah and Ant) at the Stable-Baselines3 zoo's budget of 1,000,000
# environment steps, reported beside the zoo's SAC and TD3 and the paper's
# Table III; SAC and SACHER (whose HER relabels the target velocity) on the
# four velocity-goal variants, also at 1,000,000 steps. One seed; every run
# evaluates every 10,000 steps over 10 deterministic episodes, the MuJoCo
# loop's defaults. 20 cells, all learners (the report's "MuJoCo locomotion").
#
#   build/uavbench suite suites/mujoco.yaml --out results/mujoco --jobs 2    # --resume continues it
#
# Cost, measured (results/mujoco/report.md, its learning time table):
# 0.8-1.8 h per cell on one core of this machine with the other core busy
# (one gradient step per environment step is most of it), 26.0
# core-hours for the 20 cells: about 13 h with --jobs 2.
name: mujoco
scenes: [mujoco:hopper, mujoco:walker2d, mujoco:halfcheetah, mujoco:ant,
         mujoco:hopper-velocity, mujoco:walker2d-velocity, mujoco:halfcheetah-velocity, mujoco:ant-velocity]
seeds: [1]
learners:
  - {agent: sac, steps: 1000000}
  - {agent: td3, steps: 1000000, scenes: [mujoco:hopper, mujoco:walker2d, mujoco:halfcheetah, mujoco:ant]}
  - {agent: ddpg, steps: 1000000, scenes: [mujoco:hopper, mujoco:walker2d, mujoco:halfcheetah, mujoco:ant]}
  - {agent: sacher, steps: 1000000,
     scenes: [mujoco:hopper-velocity, mujoco:walker2d-velocity, mujoco:halfcheetah-velocity, mujoco:ant-velocity]}
