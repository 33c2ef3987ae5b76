#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "uavbench/env/reward.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/rl/training/exploring_start.hpp"

namespace uavbench::rl {
namespace {

constexpr std::uint64_t kStream = 12345;
constexpr int kEpisodes = 400;

TEST(ExploringStartTest, AboutTheFractionOfEpisodesGetsAFreeStart) {
  const Scene scene = load_scene("env2");
  const CollisionWorld world(scene);
  const Goal goal = scene.goal.nominal();
  int drawn = 0;
  std::set<double> xs;
  for (int episode = 0; episode < kEpisodes; ++episode) {
    const std::optional<UavState> start = draw_exploring_start(scene, world, goal, 0.5, kStream, episode);
    if (!start) continue;
    ++drawn;
    xs.insert(start->x);
    EXPECT_GE(start->x, scene.bounds.x.lo);
    EXPECT_LE(start->x, scene.bounds.x.hi);
    EXPECT_GE(start->y, scene.bounds.y.lo);
    EXPECT_LE(start->y, scene.bounds.y.hi);
    EXPECT_LE(std::abs(start->psi), M_PI);
    EXPECT_EQ(start->z, scene.start.nominal().z);
    EXPECT_EQ(start->psi_dot, 0.0);
    EXPECT_FALSE(world.collides(*start));
    EXPECT_EQ(reward_terms::obstacle_penalty(scene.reward, scene.obstacles, *start), 0.0);
    EXPECT_FALSE(in_landing_square(scene.landing, *start, goal));
    // The same episode draws the same start: a resumed run repeats it.
    const std::optional<UavState> again = draw_exploring_start(scene, world, goal, 0.5, kStream, episode);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(again->x, start->x);
    EXPECT_EQ(again->psi, start->psi);
  }
  // Binomial(400, 0.5): 200 ± 10; ±50 is five standard deviations.
  EXPECT_GT(drawn, 150);
  EXPECT_LT(drawn, 250);
  EXPECT_EQ(xs.size(), static_cast<std::size_t>(drawn));  // every draw its own
}

TEST(ExploringStartTest, FractionZeroNeverAndOneAlways) {
  const Scene scene = load_scene("env2");
  const CollisionWorld world(scene);
  for (int episode = 0; episode < 50; ++episode) {
    EXPECT_FALSE(draw_exploring_start(scene, world, scene.goal.nominal(), 0.0, kStream, episode).has_value());
    EXPECT_TRUE(draw_exploring_start(scene, world, scene.goal.nominal(), 1.0, kStream, episode).has_value());
  }
}

TEST(ExploringStartTest, StartsAvoidObstaclesEvenWithoutAPenalty) {
  // c2 = 0: the reward margin says nothing, the collision checker still does.
  Scene scene = load_scene("env2");
  scene.reward.c2 = 0.0;
  scene.obstacles = {{10.0, 10.0, 12.0}};  // covers most of the bounds
  const CollisionWorld world(scene);
  int drawn = 0;
  for (int episode = 0; episode < 100; ++episode) {
    const std::optional<UavState> start = draw_exploring_start(scene, world, scene.goal.nominal(), 1.0, kStream, episode);
    if (!start) continue;
    ++drawn;
    EXPECT_FALSE(world.collides(*start)) << "episode " << episode << " at (" << start->x << ", " << start->y << ")";
  }
  EXPECT_GT(drawn, 90);  // a third of the area is free: 1000 tries always find it
}

TEST(ExploringStartTest, NoFreeRoomKeepsTheScenesStart) {
  Scene scene = load_scene("env2");
  scene.obstacles = {{10.0, 10.0, 30.0}};  // covers the whole bounds
  const CollisionWorld world(scene);
  EXPECT_FALSE(draw_exploring_start(scene, world, scene.goal.nominal(), 1.0, kStream, 0).has_value());
}

TEST(JitterStartTest, MovesTheStartByAtMostTheJitterAndKeepsItFree) {
  const Scene scene = load_scene("env2");
  const CollisionWorld world(scene);
  const Goal goal = scene.goal.nominal();
  // Beside the cylinder at (5, 5) of radius 1: some of the offsets up to
  // 0.5 m would reach it (with the body's 0.1 m).
  UavState start = scene.start.nominal();
  start.x = 5.0 + scene.obstacles.front().radius + 0.3;
  start.y = 5.0;
  start.psi = 3.0;
  ASSERT_EQ(scene.obstacles.front().x, 5.0);
  ASSERT_EQ(scene.obstacles.front().y, 5.0);
  ASSERT_FALSE(world.collides(start));
  std::set<double> xs;
  double widest = 0.0, turned = 0.0;
  for (int episode = 0; episode < kEpisodes; ++episode) {
    const UavState moved = jitter_start(scene, world, goal, start, 0.5, 0.2, kStream, episode);
    xs.insert(moved.x);
    EXPECT_LE(std::abs(moved.x - start.x), 0.5);
    EXPECT_LE(std::abs(moved.y - start.y), 0.5);
    // The heading wraps: 3.0 + 0.2 is -3.083.
    const double turn = std::remainder(moved.psi - start.psi, 2.0 * M_PI);
    EXPECT_LE(std::abs(turn), 0.2 + 1e-12);
    EXPECT_LE(std::abs(moved.psi), M_PI);
    EXPECT_FALSE(world.collides(moved)) << "episode " << episode;
    EXPECT_EQ(moved.z, start.z);
    widest = std::max(widest, std::abs(moved.y - start.y));
    turned = std::max(turned, std::abs(turn));
    const UavState again = jitter_start(scene, world, goal, start, 0.5, 0.2, kStream, episode);
    EXPECT_EQ(again.x, moved.x);
    EXPECT_EQ(again.psi, moved.psi);
  }
  EXPECT_GT(xs.size(), static_cast<std::size_t>(kEpisodes) - 5);  // nearly every one moved, each its own way
  EXPECT_GT(widest, 0.45);
  EXPECT_GT(turned, 0.18);
}

TEST(JitterStartTest, NoJitterIsTheStartItselfAndNoRoomKeepsIt) {
  Scene scene = load_scene("env2");
  const UavState start = scene.start.nominal();
  {
    const CollisionWorld world(scene);
    const UavState same = jitter_start(scene, world, scene.goal.nominal(), start, 0.0, 0.0, kStream, 3);
    EXPECT_EQ(same.x, start.x);
    EXPECT_EQ(same.y, start.y);
    EXPECT_EQ(same.psi, start.psi);
  }
  // A goal under the start: every offset of up to 0.1 m lies in its landing
  // square (half-width 0.2 m), where an episode would begin landed.
  const CollisionWorld world(scene);
  Goal goal = scene.goal.nominal();
  goal.x = start.x;
  goal.y = start.y;
  ASSERT_EQ(scene.landing.lx, 0.2);
  for (int episode = 0; episode < 20; ++episode) {
    const UavState kept = jitter_start(scene, world, goal, start, 0.1, 0.0, kStream, episode);
    EXPECT_EQ(kept.x, start.x);
    EXPECT_EQ(kept.y, start.y);
  }
  // With room beyond the square the same draws find a point outside it.
  const UavState moved = jitter_start(scene, world, goal, start, 1.0, 0.0, kStream, 0);
  EXPECT_FALSE(in_landing_square(scene.landing, moved, goal));
}

TEST(JitterStartTest, WithARampTheShareGrowsWithTheDistanceFromTheGoal) {
  UavState start;
  const Goal goal{1.0, 2.0};
  start.x = 1.0 + 3.0;  // 5 m from the goal
  start.y = 2.0 + 4.0;
  EXPECT_DOUBLE_EQ(jitter_share(start, goal, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(jitter_share(start, goal, 20.0), 0.25);
  EXPECT_DOUBLE_EQ(jitter_share(start, goal, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(jitter_share(start, goal, 4.0), 1.0);  // beyond the ramp: full
  start.x = goal.x;
  start.y = goal.y;
  EXPECT_DOUBLE_EQ(jitter_share(start, goal, 20.0), 0.0);
}

}  // namespace
}  // namespace uavbench::rl
