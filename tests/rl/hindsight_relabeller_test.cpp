#include "uavbench/rl/training/hindsight_relabeller.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "uavbench/env/scene_file.hpp"
#include "uavbench/rl/training/uav_task.hpp"

namespace uavbench::rl {
namespace {

constexpr double kObservationTolerance = 1e-5;  // float storage of normalised values

// The first `steps` states of the zero-torque straight flight from env1's start.
EpisodeRecord straight_episode(UavEnvironment& env, int steps) {
  EpisodeRecord record;
  record.goal = env.scene().goal.nominal();
  record.states.push_back(env.reset_to(env.scene().start.nominal(), record.goal));
  for (int t = 0; t < steps; ++t) {
    record.actions.push_back(0.0f);
    record.states.push_back(env.step(0.0).state);
  }
  return record;
}

// Recovers the (x, y) goal stored in a normalised observation.
Goal stored_goal(const ObservationNormalizer& n, const Eigen::Ref<const Vector>& observation) {
  return {observation[5] * n.scale[5] + n.offset[5], observation[6] * n.scale[6] + n.offset[6]};
}

class HindsightRelabellerTest : public ::testing::Test {
 protected:
  Scene scene = load_scene("env1");
  ObservationNormalizer normalizer = ObservationNormalizer::for_scene(scene);
  UavTask task{scene, normalizer, ActionScaling::for_scene(scene)};
  UavEnvironment& env = task.uav();
};

TEST_F(HindsightRelabellerTest, EpisodeStrategyStoresOnePlusMCopiesWithVisitedGoals) {
  const EpisodeRecord episode = straight_episode(env, 20);
  ReplayBuffer buffer(1000, 7, 1);
  HindsightRelabeller her(HerStrategy::kEpisode, 4, task);
  std::mt19937_64 rng(1);
  EXPECT_EQ(her.store(task.goal_episode(episode), rng, &buffer), 20 * 5);
  ASSERT_EQ(buffer.size(), 100);
  for (int i = 0; i < buffer.size(); ++i) {
    const int t = i / 5;
    const Goal g = stored_goal(normalizer, buffer.observation(i));
    if (i % 5 == 0) {
      // The original transition first, with the episode's goal.
      EXPECT_NEAR(g.x, episode.goal.x, kObservationTolerance);
      EXPECT_NEAR(g.y, episode.goal.y, kObservationTolerance);
    } else {
      // A relabelled goal is the (x, y) of some visited state s_0..s_T.
      bool visited = false;
      for (const UavState& s : episode.states) {
        visited = visited || (std::abs(s.x - g.x) < 1e-4 && std::abs(s.y - g.y) < 1e-4);
      }
      EXPECT_TRUE(visited) << "transition " << i;
    }
    // Reward and done recomputed for that goal from s_{t+1}.
    const UavState& next = episode.states[t + 1];
    EXPECT_NEAR(buffer.reward(i), env.reward(next, g), 1e-4) << "transition " << i;
    EXPECT_EQ(buffer.done(i), env.done(next, g)) << "transition " << i;
    EXPECT_EQ(buffer.observation(i)[5], buffer.next_observation(i)[5]);  // same goal on both sides
  }
}

TEST_F(HindsightRelabellerTest, FinalStrategyMakesTheLastTransitionASuccess) {
  // g' = (x, y) of s_T: s_T lies in its own landing square, so the last
  // transition gets the landing bonus c1 and ends the episode.
  const EpisodeRecord episode = straight_episode(env, 10);
  ReplayBuffer buffer(100, 7, 1);
  HindsightRelabeller her(HerStrategy::kFinal, 1, task);
  std::mt19937_64 rng(2);
  her.store(task.goal_episode(episode), rng, &buffer);
  ASSERT_EQ(buffer.size(), 20);
  const int last_relabelled = 19;
  EXPECT_TRUE(buffer.done(last_relabelled));
  const Goal g{episode.states.back().x, episode.states.back().y};
  EXPECT_NEAR(buffer.reward(last_relabelled), env.reward(episode.states.back(), g), 1e-4);
  EXPECT_GT(buffer.reward(last_relabelled), scene.reward.c1 - 1.0);
  EXPECT_FALSE(buffer.done(last_relabelled - 1));  // the original goal is far away
}

TEST_F(HindsightRelabellerTest, FutureStrategyDrawsGoalsAfterTheTransition) {
  const EpisodeRecord episode = straight_episode(env, 30);
  ReplayBuffer buffer(1000, 7, 1);
  HindsightRelabeller her(HerStrategy::kFuture, 3, task);
  std::mt19937_64 rng(3);
  her.store(task.goal_episode(episode), rng, &buffer);
  for (int i = 0; i < buffer.size(); ++i) {
    if (i % 4 == 0) continue;
    const int t = i / 4;
    // Flying straight towards -x: a later state has a smaller x.
    const Goal g = stored_goal(normalizer, buffer.observation(i));
    EXPECT_LT(g.x, episode.states[t].x - 1e-3) << "transition " << i;
  }
}

TEST_F(HindsightRelabellerTest, GoalJitterMovesEachRelabelledGoalWithinItsBoxAndScoresItThere) {
  const EpisodeRecord episode = straight_episode(env, 30);
  ReplayBuffer buffer(1000, 7, 1);
  const double jitter = 0.5;
  HindsightRelabeller her(HerStrategy::kFuture, 3, task, jitter);
  std::mt19937_64 rng(3);
  her.store(task.goal_episode(episode), rng, &buffer);
  int off_path = 0, relabelled = 0, landed = 0;
  for (int i = 0; i < buffer.size(); ++i) {
    const int t = i / 4;
    const Goal g = stored_goal(normalizer, buffer.observation(i));
    if (i % 4 == 0) {  // the episode's own goal is never moved
      EXPECT_NEAR(g.x, episode.goal.x, kObservationTolerance);
      EXPECT_NEAR(g.y, episode.goal.y, kObservationTolerance);
      continue;
    }
    ++relabelled;
    // Within the box around some state after the transition.
    bool in_a_box = false;
    for (int k = t + 1; k <= episode.transitions(); ++k) {
      const UavState& s = episode.states[k];
      in_a_box = in_a_box || (std::abs(s.x - g.x) <= jitter + 1e-4 && std::abs(s.y - g.y) <= jitter + 1e-4);
    }
    EXPECT_TRUE(in_a_box) << "transition " << i;
    // The straight flight keeps y at the start's: any y offset is the jitter's.
    off_path += std::abs(g.y - episode.states[0].y) > 1e-3;
    const UavState& next = episode.states[t + 1];
    EXPECT_NEAR(buffer.reward(i), env.reward(next, g), 1e-4) << "transition " << i;
    EXPECT_EQ(buffer.done(i), env.done(next, g)) << "transition " << i;
    landed += buffer.done(i);
  }
  EXPECT_GT(off_path, relabelled * 9 / 10);
  EXPECT_GT(landed, 0) << "no moved goal was landed on: the scoring is not checked where it matters";
}

TEST_F(HindsightRelabellerTest, WithoutJitterTheGoalsAreTheVisitedStatesOfTheSameDraws) {
  // A run without the setting stays bit for bit what it was: each goal is
  // the state of the future strategy's one draw, and nothing else is drawn.
  const EpisodeRecord episode = straight_episode(env, 30);
  ReplayBuffer buffer(1000, 7, 1);
  std::mt19937_64 rng(5), expected_rng(5);
  HindsightRelabeller(HerStrategy::kFuture, 3, task, 0.0).store(task.goal_episode(episode), rng, &buffer);
  const int T = episode.transitions();
  for (int t = 0; t < T; ++t) {
    for (int k = 1; k <= 3; ++k) {
      const UavState& drawn = episode.states[std::uniform_int_distribution<int>(t + 1, T)(expected_rng)];
      const Goal g = stored_goal(normalizer, buffer.observation(4 * t + k));
      EXPECT_NEAR(g.x, drawn.x, kObservationTolerance) << "transition " << t << ", goal " << k;
      EXPECT_NEAR(g.y, drawn.y, kObservationTolerance) << "transition " << t << ", goal " << k;
    }
  }
  EXPECT_EQ(rng(), expected_rng());
}

TEST_F(HindsightRelabellerTest, NoneStoresTheEpisodeOnly) {
  const EpisodeRecord episode = straight_episode(env, 12);
  ReplayBuffer buffer(100, 7, 1);
  HindsightRelabeller her(HerStrategy::kNone, 4, task);
  std::mt19937_64 rng(4);
  EXPECT_EQ(her.store(task.goal_episode(episode), rng, &buffer), 12);
}

}  // namespace
}  // namespace uavbench::rl

namespace uavbench::rl {
namespace {

// On a randomised scene HER's goals are visited states, far outside the
// scene's goal region; the policy must still see them through the scaling
// of real goals, inside [-1, 1] wherever the flight stayed in the bounds.
TEST(HindsightRelabellerRandomSceneTest, RelabelledGoalsOfARandomisedSceneStayInTheNormalisedRange) {
  const Scene scene = load_scene("env2-random");
  const ObservationNormalizer normalizer = ObservationNormalizer::for_scene(scene);
  UavTask task(scene, normalizer, ActionScaling::for_scene(scene));
  UavEnvironment& env = task.uav();
  HindsightRelabeller her(HerStrategy::kEpisode, 4, task);
  std::mt19937_64 rng(3);
  int outside_goal_region = 0, stored = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    EpisodeRecord episode;
    episode.states.push_back(env.reset(seed));
    episode.goal = env.goal();
    // Full torque one way: the flight spirals in within a few metres of its
    // start, inside the bounds (a straight one would leave them).
    const float torque = seed % 2 ? 1.0f : -1.0f;
    for (bool done = false; !done;) {
      episode.actions.push_back(torque);
      const StepResult step = env.step(0.5 * torque);
      episode.states.push_back(step.state);
      done = step.done;
    }
    ReplayBuffer buffer(5000, 7, 1);
    stored += her.store(task.goal_episode(episode), rng, &buffer);
    for (int i = 0; i < buffer.size(); ++i) {
      for (int k : {5, 6}) {
        EXPECT_LE(std::abs(buffer.observation(i)[k]), 1.0f) << "episode " << seed << ", transition " << i;
      }
      const Goal g = stored_goal(normalizer, buffer.observation(i));
      outside_goal_region += !(scene.goal.x.contains_to_rounding(g.x) && scene.goal.y.contains_to_rounding(g.y));
    }
  }
  // Most relabelled goals lie outside [-2, 4]^2: HER teaches landing anywhere flown.
  EXPECT_GT(outside_goal_region, stored / 2);
}

}  // namespace
}  // namespace uavbench::rl
