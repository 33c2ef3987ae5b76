#include "uavbench/rl/training/policy_rollout.hpp"

namespace uavbench::rl {

PolicyRollout rollout_policy(Agent& agent, const ObservationNormalizer& normalizer, const ActionScaling& scaling,
                             UavEnvironment& environment, const UavState& start, const Goal& goal) {
  PolicyRollout rollout;
  environment.reset_to(start, goal);
  const double dt = environment.scene().kinematics.dt;
  rollout.total_return = environment.start_reward();
  rollout.collided = environment.collision_world().collides(start);
  UavState state = start;
  float observation[ObservationNormalizer::kMaxSize];
  float action = 0.0f;
  for (;;) {
    normalizer.apply(make_observation(state, goal), observation);
    agent.act(observation, /*deterministic=*/true, &action);
    const double tau = scaling.torque(action);
    rollout.path.samples.push_back({rollout.steps * dt, state, tau});
    const StepResult step = environment.step(tau);
    rollout.total_return += step.reward;
    rollout.collided = rollout.collided || step.collision;
    ++rollout.steps;
    state = step.state;
    if (step.done) {
      rollout.success = step.success;
      break;
    }
  }
  rollout.path.samples.push_back({rollout.steps * dt, state, 0.0});
  return rollout;
}

PolicyRollout rollout_policy(Agent& agent, const ObservationNormalizer& normalizer, const ActionScaling& scaling,
                             UavEnvironment& environment) {
  const Scene& scene = environment.scene();
  return rollout_policy(agent, normalizer, scaling, environment, scene.start.nominal(), scene.goal.nominal());
}

}  // namespace uavbench::rl
