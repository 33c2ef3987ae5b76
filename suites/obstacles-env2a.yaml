# env2a (v1 = 8) once with a demonstration (issue 14): its obstacle at
# (15, 15) cannot be avoided at that speed by any planner, so a learner
# taught by one cannot learn the collision away either.
#
#   uavbench suite suites/obstacles-env2a.yaml --out results/obstacles/env2a --jobs 1
name: obstacles-env2a
scenes: [env2a]
seeds: [1]
learners:
  - {agent: sacher, episodes: 2000, demonstrations: [planner:nlopt-slsqp], set: {policy_average_tau: 1e-4, bc_weight: 10, target_entropy: -3}}
