// HER on velocity goals (rl/velocity_relabeller.hpp): which goals, which rewards.
#include "uavbench/rl/velocity_relabeller.hpp"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

namespace uavbench::rl {
namespace {

// Three steps of a one-number task observation and one action; the task
// ended the episode at the last step.
VelocityGoalEpisode three_steps() {
  VelocityGoalEpisode e;
  e.observation_size = 1;
  e.goal = 5.0;
  e.observations = {10.0f, 11.0f, 12.0f, 13.0f};
  e.actions = {0.1f, 0.2f, 0.3f};
  e.velocities = {1.0, 2.0, 3.0};
  e.goal_free_rewards = {0.5, 0.25, -1.0};
  e.terminals = {0, 0, 1};
  return e;
}

TEST(VelocityGoalRelabellerTest, StoresEachStepWithItsGoalThenMCopiesWhoseRewardSwapsOnlyTheTrackingTerm) {
  VelocityGoalRelabeller relabeller(HerStrategy::kEpisode, 4, 1);
  ReplayBuffer buffer(100, 2, 1);
  std::mt19937_64 rng(1);
  EXPECT_EQ(relabeller.store(three_steps(), rng, &buffer), 15);
  ASSERT_EQ(buffer.size(), 15);
  const VelocityGoalEpisode e = three_steps();
  std::set<float> relabelled_goals;
  for (int i = 0; i < buffer.size(); ++i) {
    const int t = i / 5;
    const float goal = buffer.observation(i)[1];
    EXPECT_EQ(buffer.observation(i)[0], e.observations[t]);
    EXPECT_EQ(buffer.next_observation(i)[0], e.observations[t + 1]);
    EXPECT_EQ(buffer.next_observation(i)[1], goal);  // s' keeps the goal of s
    EXPECT_EQ(buffer.action(i), e.actions[t]);
    EXPECT_EQ(buffer.done(i), t == 2);  // termination does not depend on the goal
    EXPECT_FLOAT_EQ(buffer.reward(i), static_cast<float>(e.goal_free_rewards[t] - std::abs(e.velocities[t] - goal)));
    if (i % 5 == 0) {
      EXPECT_EQ(goal, 5.0f);
    } else {
      EXPECT_TRUE(goal == 1.0f || goal == 2.0f || goal == 3.0f) << goal;  // an achieved velocity of the episode
      relabelled_goals.insert(goal);
    }
  }
  EXPECT_EQ(relabelled_goals.size(), 3u);
}

TEST(VelocityGoalRelabellerTest, FutureAndFinalDrawFromWhereTheyShould) {
  ReplayBuffer future_buffer(100, 2, 1), final_buffer(100, 2, 1);
  std::mt19937_64 rng(2);
  VelocityGoalRelabeller(HerStrategy::kFuture, 8, 1).store(three_steps(), rng, &future_buffer);
  VelocityGoalRelabeller(HerStrategy::kFinal, 2, 1).store(three_steps(), rng, &final_buffer);
  for (int i = 0; i < future_buffer.size(); ++i) {
    const int t = i / 9;
    if (i % 9 != 0) {
      EXPECT_GE(future_buffer.observation(i)[1], static_cast<float>(t + 1)) << i;
    }
  }
  for (int i = 0; i < final_buffer.size(); ++i) {
    if (i % 3 != 0) {
      EXPECT_EQ(final_buffer.observation(i)[1], 3.0f) << i;
    }
  }
}

TEST(VelocityGoalRelabellerTest, NoneStoresTheEpisodeOnce) {
  ReplayBuffer buffer(100, 2, 1);
  std::mt19937_64 rng(3);
  VelocityGoalRelabeller relabeller(HerStrategy::kNone, 4, 1);
  EXPECT_EQ(relabeller.store(three_steps(), rng, &buffer), 3);
  EXPECT_EQ(relabeller.goals_per_transition(), 0);
}

}  // namespace
}  // namespace uavbench::rl
