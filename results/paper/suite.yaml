# The paper's experiments (Section IV): SAC, DDPG and SACHER on Environments
# I, II, II-A and II-B for 2000 episodes with the hyperparameters of its
# Table II (the agents' defaults), three seeds; and every planner on the same
# scenes and seeds, for the side-by-side comparison the paper does not make.
#
#   uavbench suite suites/paper.yaml --out results/paper --jobs 2 [--resume]
#
# About 20 minutes per learning cell on one core: run it in the background
# and continue it with --resume after an interruption.
name: paper
scenes: [env1, env2, env2a, env2b]
seeds: [1, 2, 3]
# SAC and SACHER evaluate a Polyak average of their actor (policy_average_tau,
# not in the paper; docs/learners.md): their training is bit for bit the
# paper's, but the deterministic path no longer flips between landing and
# missing from one evaluation to the next (suites/policy-average.yaml).
learners:
  - {agent: sac, episodes: 2000, set: {policy_average_tau: 1e-4}}
  - {agent: ddpg, episodes: 2000}
  - {agent: sacher, episodes: 2000, set: {policy_average_tau: 1e-4}}
planners:
  - {planner: ompl-rrt, time_limit: 10}
  - {planner: ompl-sst, time_limit: 10}
  - {planner: ompl-kpiece1, time_limit: 10}
  - {planner: ompl-est, time_limit: 10}
  - {planner: ompl-pdst, time_limit: 10}
  - {planner: dubins-rrtstar, time_limit: 10}
  - {planner: dubins-bitstar, time_limit: 10}
  - {planner: dubins-abitstar, time_limit: 10}
  - {planner: nlopt-slsqp, time_limit: 20}
  - {planner: nlopt-mma, time_limit: 20}
  - {planner: nlopt-cobyla, time_limit: 20}
