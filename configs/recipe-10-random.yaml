# Recipe 10 (configs/recipe-10.yaml) on a randomised scene: the same
# settings without obstacle_margin, which the generalisation suite leaves
# out too (on env2-random cylinders widened 5 cm would reach into the goal
# region, which the scene's checks refuse). With a library of teacher
# answers it is the first recipe of issue 45 (results/teaching-pilots):
#   uavbench train --agent sacher --scene env2-random --episodes 3000 --seed 1 \
#       --demonstrations library:results/libraries/env2-random-sst-nlopt:1600 \
#       --config configs/recipe-10-random.yaml --out DIR
policy_average_tau: 1e-4
learning_rate_half_life: 2e5
landing_centring: 10
demo_start_step: 20
demo_start_jitter: 0.15
demo_start_heading_jitter: 0.1
demo_starts_after: 0.1
critic_layer_norm: true
bc_weight: 10
target_entropy: -3
her: future
goal_features: 0.5
demo_start_exit_rate: 0.5
