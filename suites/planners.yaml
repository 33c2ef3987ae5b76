# Every registered planner on the paper's four scenes, three seeds, with the
# same replay scoring and hexarotor tracking as the learners get:
#
#   uavbench suite suites/planners.yaml --out results/planners --jobs 2
#
# About 4 minutes on two idle cores (results/planners: 132 cells).
name: planners
scenes: [env1, env2, env2a, env2b]
seeds: [1, 2, 3]
planners:
  - {planner: ompl-rrt, time_limit: 5}
  - {planner: ompl-sst, time_limit: 5}
  - {planner: ompl-kpiece1, time_limit: 5}
  - {planner: ompl-est, time_limit: 5}
  - {planner: ompl-pdst, time_limit: 5}
  - {planner: dubins-rrtstar, time_limit: 5}
  - {planner: dubins-bitstar, time_limit: 5}
  - {planner: dubins-abitstar, time_limit: 5}
  - {planner: nlopt-slsqp, time_limit: 10}
  - {planner: nlopt-mma, time_limit: 10}
  - {planner: nlopt-cobyla, time_limit: 10}
