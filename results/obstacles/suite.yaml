# Learners that fly among obstacles (issue 14): SACHER and SAC taught by a
# demonstration from NLopt SLSQP, and SACHER by one from OMPL RRT (a poor
# teacher: its paths are far from optimal), on env2 and env2b, three seeds,
# 2000 episodes, the paper's settings otherwise. The paper-settings rows
# beside them come from results/paper (not rerun). Ours, not the paper's
# method: the paper's SACHER learns without demonstrations.
#
# Besides the demonstration buffer and the reverse curriculum (defaults),
# the actor clones the demonstration where the critic prefers it
# (bc_weight 10, the Q-filter). Chosen on pilots of sacher + nlopt-slsqp,
# env2, seed 1 (docs/learners.md, "Demonstrations"): without cloning the
# curriculum had reached only state 61 of 142 by episode 850 and 81 runs
# had landed from the scene's start; with bc_weight 10 it was at state 42
# by episode 516 and 40 of the last 50 runs from the start landed.
#
#   uavbench suite suites/obstacles.yaml --out results/obstacles --jobs 2 [--resume]
#
# About 30 minutes per cell on one core.
name: obstacles
scenes: [env2, env2b]
seeds: [1, 2, 3]
learners:
  - {agent: sacher, episodes: 2000, demonstrations: [planner:nlopt-slsqp], set: {policy_average_tau: 1e-4, bc_weight: 10}}
  - {agent: sacher, episodes: 2000, demonstrations: [planner:ompl-rrt], set: {policy_average_tau: 1e-4, bc_weight: 10}}
  - {agent: sac, episodes: 2000, demonstrations: [planner:nlopt-slsqp], set: {policy_average_tau: 1e-4, bc_weight: 10}}
