// Easy queries: a curve that needs no planning lands clean. The cases are
// chosen so that each verdict follows from the scene's geometry by hand.
#include <gtest/gtest.h>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/suite/query_difficulty.hpp"

namespace uavbench::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

Query query(double x, double y, double z, double psi, double gx, double gy) {
  Query q;
  q.start = {x, y, z, psi, 0.0};
  q.goal = {gx, gy};
  return q;
}

TEST(QueryDifficulty, HeadingTowardsTheGoalWithoutObstaclesIsEasyBothWays) {
  const Scene scene = load_scene("env1");
  const CollisionWorld world(scene);
  // The paper's start: 28.3 m along its heading, 40 m of reach from z = 10.
  const QueryEase ease = query_ease(scene, world, query(20, 20, 10, 5 * kPi / 4, 0, 0));
  EXPECT_TRUE(ease.straight_clean);
  EXPECT_TRUE(ease.dubins_clean);
  EXPECT_TRUE(ease.easy());
}

TEST(QueryDifficulty, TheDubinsCurveMustTurnRoundAndThenRunsOutOfAltitude) {
  const Scene scene = load_scene("env1");
  const CollisionWorld world(scene);
  // Heading away from the goal: the straight segment (heading ignored) is
  // 28.3 m, within the 40 m of reach; turning round on a 5 m radius adds
  // more than 12 m, so the Dubins curve meets the ground first.
  const QueryEase ease = query_ease(scene, world, query(20, 20, 10, kPi / 4, 0, 0));
  EXPECT_TRUE(ease.straight_clean);
  EXPECT_FALSE(ease.dubins_clean);
  EXPECT_TRUE(ease.easy());
}

TEST(QueryDifficulty, TooLowToReachTheGoalIsHard) {
  const Scene scene = load_scene("env1");
  const CollisionWorld world(scene);
  // From z = 2 the UAV flies 4 m before the ground; the goal is 20 m away.
  const QueryEase ease = query_ease(scene, world, query(20, 0, 2, kPi, 0, 0));
  EXPECT_FALSE(ease.straight_clean);
  EXPECT_FALSE(ease.dubins_clean);
  // From z = 6 it flies 24 m: enough.
  EXPECT_TRUE(query_ease(scene, world, query(20, 0, 6, kPi, 0, 0)).easy());
}

TEST(QueryDifficulty, TheDiagonalThroughTheCylindersIsHardAndAnAisleIsEasy) {
  const Scene scene = load_scene("env2");
  const CollisionWorld world(scene);
  // The paper's query: the diagonal runs through the cylinders at (15, 15),
  // (10, 10) and (5, 5), and so does the Dubins curve, which is that diagonal.
  const QueryEase diagonal = query_ease(scene, world, query(20, 20, 10, 5 * kPi / 4, 0, 0));
  EXPECT_FALSE(diagonal.straight_clean);
  EXPECT_FALSE(diagonal.dubins_clean);
  EXPECT_FALSE(diagonal.easy());
  // y = 7.5 runs between the rows at y = 5 and y = 10, 2.5 m from each.
  const QueryEase aisle = query_ease(scene, world, query(20, 7.5, 10, kPi, 0, 7.5));
  EXPECT_TRUE(aisle.straight_clean);
  EXPECT_TRUE(aisle.dubins_clean);
  // Shifted to y = 5.5 the aisle passes 0.5 m from the centres at y = 5: inside radius 1 plus the body.
  EXPECT_FALSE(query_ease(scene, world, query(20, 5.5, 10, kPi, 0, 5.5)).easy());
}

TEST(QueryDifficulty, EasyQueriesKeepTheOrder) {
  const Scene scene = load_scene("env2");
  const std::vector<Query> queries = {query(20, 20, 10, 5 * kPi / 4, 0, 0), query(20, 7.5, 10, kPi, 0, 7.5)};
  EXPECT_EQ(easy_queries(scene, queries), (std::vector<bool>{false, true}));
}

}  // namespace
}  // namespace uavbench::eval
