# bang-bang beside the built-in zero-torque and SST planners, on env1 and on
# env1 with a turned start (this folder), one seed; seconds per cell.
#
#   build/uavbench-bang-bang suite suite.yaml --out out/bang-bang
name: bang-bang
scenes: [env1, env1-turned.yaml]
seeds: [1]
planners:
  - {planner: bang-bang, time_limit: 1}
  - {planner: zero-torque, time_limit: 1}
  - {planner: ompl-sst, time_limit: 1}
