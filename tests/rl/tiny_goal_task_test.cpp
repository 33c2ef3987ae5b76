// A tiny SAC learns a trivial 1-D goal task: the end-to-end check that the
// losses, their gradients and Adam add up to learning.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/rl/agents/sac.hpp"

namespace uavbench::rl {
namespace {

// x' = x + 0.1 a from x = 0 towards g = 1; reward -|x' - g|, plus 1 and the
// end of the episode within 0.05 of g; at most 40 steps (a time limit, not
// a terminal: those transitions keep done = 0).
struct LineTask {
  static constexpr float kGoal = 1.0f;
  static constexpr float kStep = 0.1f;
  static constexpr float kRadius = 0.05f;
  static constexpr int kHorizon = 40;
};

TEST(TinyGoalTaskTest, SmallSacLearnsToReachTheGoal) {
  Sac sac;
  sac.settings().set("hidden_units", "32");
  sac.settings().set("batch_size", "64");
  sac.settings().set("learning_rate", "1e-3");
  sac.settings().set("gamma", "0.9");
  sac.setup({2, 1, 1});
  ReplayBuffer buffer(20000, 2, 1);
  Batch batch(2, 1, 64);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);

  int steps = 0;
  for (int episode = 0; episode < 150; ++episode) {
    float x = 0.0f;
    for (int t = 0; t < LineTask::kHorizon; ++t) {
      const float observation[2] = {x, LineTask::kGoal};
      float action = 0.0f;
      if (steps < 300) {
        action = uniform(rng);
      } else {
        sac.act(observation, false, &action);
      }
      const float next_x = x + LineTask::kStep * action;
      const bool reached = std::abs(next_x - LineTask::kGoal) < LineTask::kRadius;
      const float reward = -std::abs(next_x - LineTask::kGoal) + (reached ? 1.0f : 0.0f);
      const float next_observation[2] = {next_x, LineTask::kGoal};
      buffer.add(observation, &action, reward, next_observation, reached);
      ++steps;
      if (steps >= 300) {
        buffer.sample(rng, &batch);
        sac.update(batch);
      }
      x = next_x;
      if (reached) break;
    }
  }

  // The deterministic policy reaches the goal, about as fast as full throttle (10 steps).
  float x = 0.0f;
  int t = 0;
  for (; t < LineTask::kHorizon && std::abs(x - LineTask::kGoal) >= LineTask::kRadius; ++t) {
    const float observation[2] = {x, LineTask::kGoal};
    float action = 0.0f;
    sac.act(observation, true, &action);
    x += LineTask::kStep * action;
  }
  EXPECT_LT(std::abs(x - LineTask::kGoal), LineTask::kRadius) << "x = " << x;
  EXPECT_LE(t, 14);
}

}  // namespace
}  // namespace uavbench::rl
