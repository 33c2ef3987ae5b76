# Pilots for the obstacles suite (issue 14), on the cell its first recipe
# missed: sacher + nlopt-slsqp, env2, seed 2, whose final path lands clean but
# 5 of whose last 10 evaluations (episodes 1825-1925) miss the square. Each
# entry is suites/obstacles.yaml's first learner with one setting changed:
#
#   slow-average   policy_average_tau 3e-5 instead of 1e-4. Evaluations fly
#                  the averaged actor; training never reads it, so training
#                  is the first recipe's bit for bit and only the evaluations
#                  (and the final path) can differ.
#   lr-decay       learning_rate_half_life 2e5: every step size halves every
#                  200 000 updates (about 1300 episodes here), so late updates
#                  move the policy less.
#
#   uavbench suite suites/obstacles-pilots.yaml --out results/obstacles-pilots --jobs 2 [--resume]
#
# About 40 minutes per cell, one core each. docs/learners.md, "Session 16 pilots".
name: obstacles-pilots
scenes: [env2]
seeds: [2]
learners:
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-slow-average, demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 3e-5, bc_weight: 10, target_entropy: -3, her: future, goal_features: 0.5,
          obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-lr-decay, demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, bc_weight: 10, target_entropy: -3, her: future,
          goal_features: 0.5, obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
