# One policy for every query against a planner per query (issue 17,
# docs/generalisation.md): SACHER and SAC, and SACHER taught by an NLopt
# demonstration (the obstacles work, on env2-random), trained on the
# randomised scenes, three seeds; NLopt SLSQP, SST and BIT* plan each query
# (one seed: a planner's answer barely depends on it, and 200 queries cost
# 200 planning runs). Every method answers the same 200 held-out queries
# per scene, drawn by
#
#   uavbench queries --scene env1-random --count 200 --seed 2026 --out suites/queries/env1-random-200.csv
#   uavbench queries --scene env2-random --count 200 --seed 2026 --out suites/queries/env2-random-200.csv
#
# and the report's generalisation table compares them. Run with
#
#   uavbench suite suites/generalisation.yaml --out results/generalisation --jobs 2 [--resume]
#
# 5000 episodes: a pilot of sacher on env1-random, seed 1, landed 94% of the
# queries clean after 3000 episodes and 98% after 5000. Long (about 85
# minutes per learning cell on one core): resumable.
#
# sacher-future-gf (ours, not the paper's method): SACHER with the settings
# that made the obstacles learner land (docs/learners.md, "Goal features"),
# chosen on a validation file, not the held-out one (docs/generalisation.md,
# "Pilots on a validation file"): 198 of 200 clean there after 3000
# episodes, mean return -19.96 against NLopt's -19.97. About 45 minutes per
# cell.
#
# sacher+nlopt-slsqp-normalized-critics (ours), on env2-random only: the
# obstacles suite's recipe 10, the one that met every bar there on every seed
# (results/obstacles/README.md), taught by NLopt's path for the scene's
# nominal query (the middle of its start box and goal region), without its
# obstacle margin: widened 5 cm the cylinders' penalty bands would reach into
# the goal region, which the scene's validation refuses. Not piloted on this
# scene.
name: generalisation
scenes: [env1-random, env2-random]
seeds: [1, 2, 3]
learners:
  - {agent: sacher, episodes: 5000}
  - {agent: sac, episodes: 5000}
  - {agent: sacher, episodes: 3000, label: sacher-future-gf,
     set: {target_entropy: -3, policy_average_tau: 1e-4, her: future, goal_features: 0.5}}
  - {agent: sacher, episodes: 3000, label: sacher+nlopt-slsqp-normalized-critics, scenes: [env2-random],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, landing_centring: 10, demo_start_step: 20,
           demo_start_jitter: 0.15, demo_start_heading_jitter: 0.1, demo_starts_after: 0.1, critic_layer_norm: true,
           bc_weight: 10, target_entropy: -3, her: future, goal_features: 0.5, demo_start_exit_rate: 0.5}}
planners:
  - {planner: nlopt-slsqp, time_limit: 10, seeds: [1]}
  - {planner: ompl-sst, time_limit: 5, seeds: [1]}
  - {planner: dubins-bitstar, time_limit: 5, seeds: [1]}
  # SST's time profile (issue 45): the same planner at three smaller
  # budgets beside its 5 s, so that the report finds its plateau budget.
  - {planner: ompl-sst, label: ompl-sst-0.05, time_limit: 0.05, seeds: [1]}
  - {planner: ompl-sst, label: ompl-sst-0.2, time_limit: 0.2, seeds: [1]}
  - {planner: ompl-sst, label: ompl-sst-1, time_limit: 1, seeds: [1]}
queries:
  env1-random: queries/env1-random-200.csv
  env2-random: queries/env2-random-200.csv
