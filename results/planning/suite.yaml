# The planner comparison of results/planning: every planner on the paper's
# four scenes, ten seeds, 10 s each, each path replayed and flown by the
# hexarotor like every other method's. The report's planner table gives
# success, return (mean, median, best), first-solution time and, for the
# Dubins planners, how far the flown path strays from the geometric one.
#
#   uavbench suite suites/planning.yaml --out results/planning-suite --jobs 2
#
# About an hour on two cores.
name: planning
scenes: [env1, env2, env2a, env2b]
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
planners:
  - {planner: ompl-rrt, time_limit: 10}
  - {planner: ompl-sst, time_limit: 10}
  - {planner: ompl-kpiece1, time_limit: 10}
  - {planner: ompl-est, time_limit: 10}
  - {planner: ompl-pdst, time_limit: 10}
  - {planner: dubins-rrtstar, time_limit: 10}
  - {planner: dubins-bitstar, time_limit: 10}
  - {planner: dubins-abitstar, time_limit: 10}
  - {planner: nlopt-slsqp, time_limit: 10}
  - {planner: nlopt-mma, time_limit: 10}
  - {planner: nlopt-cobyla, time_limit: 10}
