# Learners that fly among obstacles (issue 14): SACHER and SAC taught by a
# demonstration from NLopt SLSQP, and SACHER by one from OMPL RRT (a poor
# teacher: its paths are far from optimal), on env2 and env2b, three seeds,
# 2000 episodes, the paper's settings otherwise. The paper-settings rows
# beside them come from results/paper (not rerun). Ours, not the paper's
# method: the paper's SACHER learns without demonstrations.
#
#   uavbench suite suites/obstacles.yaml --out results/obstacles --jobs 2 [--resume]
#
# About 30 minutes per cell on one core.
name: obstacles
scenes: [env2, env2b]
seeds: [1, 2, 3]
learners:
  - {agent: sacher, episodes: 2000, demonstrations: [planner:nlopt-slsqp], set: {policy_average_tau: 1e-4}}
  - {agent: sac, episodes: 2000, demonstrations: [planner:nlopt-slsqp], set: {policy_average_tau: 1e-4}}
  - {agent: sacher, episodes: 2000, demonstrations: [planner:ompl-rrt], set: {policy_average_tau: 1e-4}}
