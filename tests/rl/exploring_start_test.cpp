#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "uavbench/env/reward.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/rl/exploring_start.hpp"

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

}  // namespace
}  // namespace uavbench::rl
