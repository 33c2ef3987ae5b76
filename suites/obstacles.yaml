# Learners that fly among obstacles (issue 14): SACHER and SAC taught by a
# demonstration from NLopt SLSQP, and SACHER by one from OMPL RRT (a poor
# teacher: its paths are far from optimal), on env2 and env2b, three seeds,
# 2000 episodes, the paper's settings otherwise. The paper-settings rows
# beside them come from results/paper (not rerun). Ours, not the paper's
# method: the paper's SACHER learns without demonstrations.
#
# Besides the demonstration buffer and the reverse curriculum (defaults),
# the actor clones the demonstration where the critic prefers it
# (bc_weight 10, the Q-filter), and SAC's entropy target is -3 instead of
# -1 (-|A|). Chosen on pilots of sacher + nlopt-slsqp, env2, seed 1
# (docs/learners.md, "Demonstrations"): without cloning the curriculum had
# reached only state 61 of 142 by episode 850 and 81 runs had landed from
# the scene's start; with bc_weight 10 it ended, and the final path landed
# clean (-29.24), but the sampled policy, too wide for the 0.4 m landing
# square, landed only 797 of its episodes from the start. With
# target_entropy -3 as well: 1269 landings, final -29.43, the last 10
# evaluations clean (-6: 71% of the late episodes landed). Taught by RRT,
# the default entropy never landed (final -42.24, the curriculum stuck);
# with -3 the evaluations landed at -31.6 by episode 1200, better than RRT's
# own -32.53.
#
#   uavbench suite suites/obstacles.yaml --out results/obstacles --jobs 2 [--resume]
#
# About 50 minutes per cell with two at a time on two cores: resumable.
name: obstacles
scenes: [env2, env2b]
seeds: [1, 2, 3]
learners:
  - {agent: sacher, episodes: 2000, demonstrations: [planner:nlopt-slsqp], set: {policy_average_tau: 1e-4, bc_weight: 10, target_entropy: -3}}
  - {agent: sacher, episodes: 2000, demonstrations: [planner:ompl-rrt], set: {policy_average_tau: 1e-4, bc_weight: 10, target_entropy: -3}}
  - {agent: sac, episodes: 2000, demonstrations: [planner:nlopt-slsqp], set: {policy_average_tau: 1e-4, bc_weight: 10, target_entropy: -3}}
