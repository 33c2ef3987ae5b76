# Recipe 10 of results/obstacles (ours, not the paper's method): SACHER
# taught by a planner's path, with jittered starts on the demonstration,
# layer-normalised critics, HER's future goals and goal features. It met
# every bar of the obstacles issue on all three seeds of env2 and env2b.
# Use it with one flag:
#   uavbench train --agent sacher --scene env2 --episodes 2000 --seed 1 \
#       --demonstrations planner:nlopt-slsqp --config configs/recipe-10.yaml --out DIR
# (suites/obstacles.yaml spells the same settings out for its cells).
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
obstacle_margin: 0.05
demo_start_exit_rate: 0.5
