#pragma once

#include "uavbench/env/path.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/rl/agents/agent.hpp"
#include "uavbench/rl/training/observation_normalizer.hpp"

namespace uavbench::rl {

// One deterministic flight of a policy, scored as the environment scores
// it; `path` replays (replay.hpp) to the same states and return.
struct PolicyRollout {
  Path path;
  double total_return = 0.0;  // the paper's R = sum_{t=0..T} r(s_t, g)
  int steps = 0;
  bool success = false;
  bool collided = false;
};

// Flies the agent's deterministic action from `start` towards `goal` until
// the episode ends (it always does: z falls every step).
PolicyRollout rollout_policy(Agent& agent, const ObservationNormalizer& normalizer, const ActionScaling& scaling,
                             UavEnvironment& environment, const UavState& start, const Goal& goal);

// From the scene's nominal start and goal.
PolicyRollout rollout_policy(Agent& agent, const ObservationNormalizer& normalizer, const ActionScaling& scaling,
                             UavEnvironment& environment);

}  // namespace uavbench::rl
