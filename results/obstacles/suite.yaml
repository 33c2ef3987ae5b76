# Learners that fly among obstacles (issue 14): SACHER and SAC taught by a
# demonstration from NLopt SLSQP, and SACHER by one from OMPL RRT (a poor
# teacher: its paths are far from optimal), on env2 and env2b, three seeds,
# 2000 episodes; env2a once, to show that its collision cannot be learned
# away. The paper-settings rows beside them come from results/paper (not
# rerun). Ours, not the paper's method: the paper's SACHER learns without
# demonstrations and with the settings below at their defaults.
#
# Besides the demonstration buffer and the reverse curriculum (defaults):
#   bc_weight 10           the actor clones the demonstration where the critic prefers it (Q-filter)
#   target_entropy -3      instead of -|A| = -1: a sampled policy narrow enough for the 0.4 m square
#   policy_average_tau 1e-4  evaluations fly the Polyak-averaged actor
#   her future             relabelled goals from the states after a transition, not the paper's
#                          "episode" (any state, half of them behind the vehicle)
#   goal_features 0.5      two inputs tanh((x - gx) / 0.5), tanh((y - gy) / 0.5)
#   obstacle_margin 0.05   train among cylinders 5 cm wider, so that the penalty band
#                          covers the vehicle's body (on env2 it ends 5 mm inside contact)
#   demo_start_exit_rate 0.5  the curriculum ends once the episodes from the scene's
#                          start land half the time
# The first five chosen on pilots of sacher + nlopt-slsqp, env2, seed 2, the
# seed the first recipe failed on (docs/learners.md, "Demonstrations"); the
# last two on seeds 1-3 (same place, "Session 13 pilots" and "Session 14
# pilots"). A demonstration keeping 20 cm from the cylinders
# (planner:nlopt-slsqp:10:clearance_margin=0.2) was tried in the suite's
# first cell and dropped (same place).
#
# That is recipe 1. Recipe 2 adds learning_rate_half_life 2e5 (every step
# size halves every 200 000 updates): recipe 1's seed 2 on env2 landed clean
# at the end but missed the square in 5 of its last 10 evaluations, while
# its landings from the start fell to 56 in the hundred episodes 1800-1900.
# Piloted on that seed (suites/obstacles-pilots.yaml, docs/learners.md,
# "Session 16 pilots"); that pilot's cell is this suite's
# sacher+nlopt-slsqp-lr-decay/env2/seed-2, copied from results/obstacles-pilots.
#
# Recipe 2 missed bars on seed 1 of both scenes (results/obstacles/README.md).
# Recipe 3 is recipe 1 with policy_average_tau 3e-5: its training is recipe
# 1's bit for bit (only the evaluated average differs), and on recipe 1's
# missed cell it landed clean in all of the last 10 evaluations (the other
# pilot). Its training being recipe 1's, it landed too late on seed 3 of env2
# for the 1200 landings from the start (results/obstacles/README.md).
#
# Recipe 4 is recipe 2 with landing_bonus 30: the learner is paid 30 instead
# of the scene's 10 for entering the landing square (every score keeps 10).
# In every cell that missed a bar, the episodes from the start that did not
# land were clean misses beside the square, worth only about 11 less than a
# landing (docs/learners.md, "Landing bonus"). Chosen from that reading of
# the finished cells, not tuned on a seed; run first on the two seeds recipe
# 2 missed on: --only 'sacher+nlopt-slsqp-landing-bonus/*/seed-1'. It met every
# bar there on env2 and forgot for 600 episodes on env2b, then missed the 1200
# landings on env2 seed 2 (results/obstacles/README.md).
#
# Recipe 5 is recipe 2 with explore_with_average: exploration flies the
# averaged actor (policy_average_tau 1e-4), which the evaluations fly, instead
# of the current one, whose dips are what every failing cell shows. Chosen
# from that reading, without a pilot. Its seed 1 on env2 could no longer reach
# the 1200 landings from the start, and seed 2 had not landed for 300 episodes
# (results/obstacles/README.md).
#
# Recipe 6 is recipe 2 with landing_centring 10: the learner is paid up to 10
# more for a landing whose line of flight passes through the square's centre,
# in proportion to how near (docs/learners.md, "Landing centring"). Inside the
# square the scene's reward is flat, so nothing tells the critic which side the
# edge is on, and the failing cells of recipes 1-5 miss beside the square. Run first on the
# cells recipes 4 and 5 failed worst: --only
# 'sacher+nlopt-slsqp-landing-centring/env2/seed-2,sacher+nlopt-slsqp-landing-centring/env2b/seed-1'.
# On env2 seed 2 it landed 315 times from the start in 1325 episodes, and its
# evaluations collapsed after 98 landings in the hundred 1100-1200: stopped there.
#
# Recipe 7 is recipe 2 with her_goal_jitter 0.3: each relabelled goal moves by
# up to 0.3 m in x and y from the visited state it was drawn from (docs/learners.md,
# "Goal jitter"). Recipe 6's collapse on env2 seed 2 was not a drift across the
# square: its policy of episode 1300 passed the goal 0.38 m away after flying
# round the cylinders on another line than its best policy's (0.39 m from the
# (15, 15) cylinder instead of 0.10 m). The final approach is learnt on one thin
# line of states, a near-deterministic policy's, and does not steer to the square
# from the states beside it. HER's goals are all on the flown line; moved, they
# show the critic flights that pass a square by up to 0.3 m, and which turns land.
# On env2 seed 2 its critic diverged (mean loss per hundred episodes 2-5, then up to 11992) and its final path
# collides; on env2b seed 1 its loss rose the same way and it was stopped at
# episode 1000. Dropped (docs/learners.md, "Goal jitter").
#
# Recipe 8 is recipe 6 with demo_start_step 20: the curriculum's start moves
# back 20 states at a time instead of 10. On env2 the 1200 landings follow from
# when the curriculum ends (results/obstacles/README.md): by episode 484, 1286 or
# more; at 543 or later, 1136 or fewer. While it runs the episodes from the
# scene's start land 0-16 times per hundred. With steps of 10 the curriculum
# needs 14 moves of at least 20 episodes from its start each, about 560
# episodes at demo_starts 0.5, unless the exit rate ends it; with 20, half.
#
#   uavbench suite suites/obstacles.yaml --out results/obstacles --jobs 2 [--resume]
#
# About 35 minutes per cell with two at a time on two cores: resumable.
name: obstacles
scenes: [env2, env2b, env2a]
seeds: [1, 2, 3]
learners:
  # Recipe 1, superseded: seed 2 on env2 missed the square in 5 of its last 10
  # evaluations. Its cells stay as they were measured; seed 3 was not run.
  - {agent: sacher, episodes: 2000, scenes: [env2, env2b], seeds: [1, 2], demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, bc_weight: 10, target_entropy: -3, her: future, goal_features: 0.5,
          obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
  # Recipe 2: recipe 1 and learning_rate_half_life 2e5 (suites/obstacles-pilots.yaml).
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-lr-decay, scenes: [env2, env2b],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, bc_weight: 10, target_entropy: -3, her: future,
          goal_features: 0.5, obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
  # The poor teacher, with recipe 1.
  - {agent: sacher, episodes: 2000, scenes: [env2, env2b], demonstrations: [planner:ompl-rrt],
     set: {policy_average_tau: 1e-4, bc_weight: 10, target_entropy: -3, her: future, goal_features: 0.5,
          obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
  # env2a once, with recipe 2.
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-env2a, scenes: [env2a], seeds: [1],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, bc_weight: 10, target_entropy: -3, her: future,
          goal_features: 0.5, obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
  # SAC with recipe 2 but the paper's HER-less replay (no her, so no her: future).
  - {agent: sac, episodes: 2000, label: sac+nlopt-slsqp-lr-decay, scenes: [env2, env2b],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, bc_weight: 10, target_entropy: -3,
          goal_features: 0.5, obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
  # Recipe 3: recipe 1 with slower policy averaging. Stopped after seeds 1 and 3
  # of env2: training is recipe 1's, and seed 3 had 1074 landings from the start.
  # Seed 2 flew it as a pilot (results/obstacles-pilots).
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-slow-average, scenes: [env2], seeds: [1, 3],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 3e-5, bc_weight: 10, target_entropy: -3, her: future, goal_features: 0.5,
          obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
  # Recipe 4: recipe 2 and landing_bonus 30.
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-landing-bonus, scenes: [env2, env2b],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, landing_bonus: 30, bc_weight: 10,
          target_entropy: -3, her: future, goal_features: 0.5, obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
  # Recipe 5: recipe 2 and explore_with_average (exploration flies the averaged
  # actor, which the evaluations fly; docs/learners.md, "Exploring with the average").
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-average-explores, scenes: [env2, env2b],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, explore_with_average: true, learning_rate_half_life: 2e5, bc_weight: 10,
          target_entropy: -3, her: future, goal_features: 0.5, obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
  # Recipe 6: recipe 2 and landing_centring 10 (docs/learners.md, "Landing centring").
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-landing-centring, scenes: [env2, env2b],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, landing_centring: 10, bc_weight: 10,
          target_entropy: -3, her: future, goal_features: 0.5, obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
  # Recipe 7: recipe 2 and her_goal_jitter 0.3 (docs/learners.md, "Goal jitter").
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-goal-jitter, scenes: [env2, env2b],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, her_goal_jitter: 0.3, bc_weight: 10,
          target_entropy: -3, her: future, goal_features: 0.5, obstacle_margin: 0.05, demo_start_exit_rate: 0.5}}
  # Recipe 8: recipe 6 and demo_start_step 20 (a curriculum half as long).
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-short-curriculum, scenes: [env2, env2b],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, landing_centring: 10, demo_start_step: 20,
          bc_weight: 10, target_entropy: -3, her: future, goal_features: 0.5, obstacle_margin: 0.05,
          demo_start_exit_rate: 0.5}}
  # Recipe 9: recipe 8 with jittered starts (docs/learners.md, "Jittered starts"):
  # starts on the demonstration moved by up to 0.15 m and 0.1 rad, and a tenth
  # of the episodes still started on it once the curriculum is over.
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-jittered-starts, scenes: [env2, env2b],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, landing_centring: 10, demo_start_step: 20,
          demo_start_jitter: 0.15, demo_start_heading_jitter: 0.1, demo_starts_after: 0.1,
          bc_weight: 10, target_entropy: -3, her: future, goal_features: 0.5, obstacle_margin: 0.05,
          demo_start_exit_rate: 0.5}}
  # Recipe 10: recipe 9 with layer-normalised critics (docs/learners.md,
  # "Layer-normalised critics").
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-normalized-critics, scenes: [env2, env2b],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, landing_centring: 10, demo_start_step: 20,
          demo_start_jitter: 0.15, demo_start_heading_jitter: 0.1, demo_starts_after: 0.1, critic_layer_norm: true,
          bc_weight: 10, target_entropy: -3, her: future, goal_features: 0.5, obstacle_margin: 0.05,
          demo_start_exit_rate: 0.5}}
  # Recipe 11: recipe 9 with the jitter ramped up from the goal over 20 m
  # (docs/learners.md, "Jittered starts"), so that the curriculum's first
  # starts, near the goal, are nearly on the line.
  - {agent: sacher, episodes: 2000, label: sacher+nlopt-slsqp-ramped-jitter, scenes: [env2, env2b],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, landing_centring: 10, demo_start_step: 20,
          demo_start_jitter: 0.15, demo_start_heading_jitter: 0.1, demo_starts_after: 0.1, demo_start_jitter_ramp: 20,
          bc_weight: 10, target_entropy: -3, her: future, goal_features: 0.5, obstacle_margin: 0.05,
          demo_start_exit_rate: 0.5}}
  # SAC with recipe 10, without HER (SAC's replay is the paper's): the same
  # teacher, starts and critics as SACHER's best recipe, so that the two
  # learners differ in HER alone.
  - {agent: sac, episodes: 2000, label: sac+nlopt-slsqp-normalized-critics, scenes: [env2, env2b],
     demonstrations: [planner:nlopt-slsqp],
     set: {policy_average_tau: 1e-4, learning_rate_half_life: 2e5, landing_centring: 10, demo_start_step: 20,
          demo_start_jitter: 0.15, demo_start_heading_jitter: 0.1, demo_starts_after: 0.1, critic_layer_norm: true,
          bc_weight: 10, target_entropy: -3, goal_features: 0.5, obstacle_margin: 0.05,
          demo_start_exit_rate: 0.5}}
