// HER on velocity goals (rl/training/hindsight_relabeller.hpp through rl/training/mujoco_task.hpp):
// which goals, which rewards.
#include "uavbench/rl/training/hindsight_relabeller.hpp"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "uavbench/rl/training/mujoco_task.hpp"

namespace uavbench::rl {
namespace {

// The velocity-goal Hopper: 11 task observations, the target appended, 3 actions.
constexpr int kState = 11, kObservation = 12, kAction = 3;
const MujocoTask& hopper() {
  static const MujocoTask task(mujoco::find_locomotion_task("hopper"), 1000, /*velocity_goal=*/true);
  return task;
}

// Three steps whose task observations are 10, 11, 12, 13 in their first
// entry (0 elsewhere) and whose actions are 0.1, 0.2, 0.3 in every entry; the
// task ended the episode at the last step.
struct ThreeSteps {
  std::vector<float> observations = {10.0f, 11.0f, 12.0f, 13.0f};
  std::vector<float> actions = {0.1f, 0.2f, 0.3f};
  std::vector<double> velocities = {1.0, 2.0, 3.0};
  std::vector<double> goal_free_rewards = {0.5, 0.25, -1.0};
  std::vector<char> terminals = {0, 0, 1};
};
GoalEpisode three_steps() {
  const ThreeSteps e;
  GoalEpisode episode;
  episode.state_size = kState;
  episode.goal_size = 1;
  episode.action_size = kAction;
  episode.info_size = 3;
  episode.desired_goal = {5.0};
  for (float o : e.observations) {
    episode.states.push_back(o);
    episode.states.insert(episode.states.end(), kState - 1, 0.0);
  }
  for (int t = 0; t < 3; ++t) {
    episode.actions.insert(episode.actions.end(), kAction, e.actions[t]);
    episode.achieved_goals.push_back(e.velocities[t]);
    episode.infos.insert(episode.infos.end(), {e.velocities[t], e.goal_free_rewards[t], e.terminals[t] ? 1.0 : 0.0});
  }
  return episode;
}

TEST(VelocityGoalRelabellingTest, StoresEachStepWithItsGoalThenMCopiesWhoseRewardSwapsOnlyTheTrackingTerm) {
  HindsightRelabeller relabeller(HerStrategy::kEpisode, 4, hopper());
  ReplayBuffer buffer(100, kObservation, kAction);
  std::mt19937_64 rng(1);
  EXPECT_EQ(relabeller.store(three_steps(), rng, &buffer), 15);
  ASSERT_EQ(buffer.size(), 15);
  const ThreeSteps e;
  std::set<float> relabelled_goals;
  for (int i = 0; i < buffer.size(); ++i) {
    const int t = i / 5;
    const float goal = buffer.observation(i)[kState];
    EXPECT_EQ(buffer.observation(i)[0], e.observations[t]);
    EXPECT_EQ(buffer.next_observation(i)[0], e.observations[t + 1]);
    EXPECT_EQ(buffer.next_observation(i)[kState], goal);  // s' keeps the goal of s
    for (int a = 0; a < kAction; ++a) EXPECT_EQ(buffer.action(i, a), e.actions[t]);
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

TEST(VelocityGoalRelabellingTest, FutureAndFinalDrawFromWhereTheyShould) {
  ReplayBuffer future_buffer(100, kObservation, kAction), final_buffer(100, kObservation, kAction);
  std::mt19937_64 rng(2);
  HindsightRelabeller(HerStrategy::kFuture, 8, hopper()).store(three_steps(), rng, &future_buffer);
  HindsightRelabeller(HerStrategy::kFinal, 2, hopper()).store(three_steps(), rng, &final_buffer);
  for (int i = 0; i < future_buffer.size(); ++i) {
    const int t = i / 9;
    if (i % 9 != 0) {
      EXPECT_GE(future_buffer.observation(i)[kState], static_cast<float>(t + 1)) << i;
    }
  }
  for (int i = 0; i < final_buffer.size(); ++i) {
    if (i % 3 != 0) {
      EXPECT_EQ(final_buffer.observation(i)[kState], 3.0f) << i;
    }
  }
}

TEST(VelocityGoalRelabellingTest, NoneStoresTheEpisodeOnce) {
  ReplayBuffer buffer(100, kObservation, kAction);
  std::mt19937_64 rng(3);
  HindsightRelabeller relabeller(HerStrategy::kNone, 4, hopper());
  EXPECT_EQ(relabeller.store(three_steps(), rng, &buffer), 3);
  EXPECT_EQ(relabeller.goals_per_transition(), 0);
}

}  // namespace
}  // namespace uavbench::rl
