# OMPL PDST on env2 with six times the budget of suites/planning.yaml: does
# a longer limit land the seeds it misses in 10 s? (results/planning/NOTES.md)
#
#   uavbench suite suites/planning-pdst-60s.yaml --out results/planning/pdst-60s --jobs 2
name: planning-pdst-60s
scenes: [env2]
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
planners:
  - {planner: ompl-pdst, time_limit: 60}
