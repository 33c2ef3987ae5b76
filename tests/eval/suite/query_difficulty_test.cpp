// Easy queries: a curve that needs no planning lands clean. The cases are
// chosen so that each verdict follows from the scene's geometry by hand.
#include <string>
#include <utility>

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

// The two verdicts of a query of `scene_name`: (straight clean, Dubins clean).
std::pair<bool, bool> verdicts(const std::string& scene_name, const Query& q) {
  const Scene scene = load_scene(scene_name);
  const QueryEase ease = query_ease(scene, CollisionWorld(scene), q);
  EXPECT_EQ(ease.easy(), ease.straight_clean || ease.dubins_clean);
  return {ease.straight_clean, ease.dubins_clean};
}

TEST(QueryDifficulty, HeadingTowardsTheGoalWithoutObstaclesIsEasyBothWays) {
  // The paper's start: 28.3 m along its heading, 40 m of reach from z = 10.
  EXPECT_EQ(verdicts("env1", query(20, 20, 10, 5 * kPi / 4, 0, 0)), std::make_pair(true, true));
}

TEST(QueryDifficulty, TheDubinsCurveMustTurnRoundAndThenRunsOutOfAltitude) {
  // Heading away from the goal: the straight segment (heading ignored) is
  // 28.3 m, within the 40 m of reach; turning round on a 5 m radius adds
  // more than 12 m, so the Dubins curve meets the ground first.
  EXPECT_EQ(verdicts("env1", query(20, 20, 10, kPi / 4, 0, 0)), std::make_pair(true, false));
}

TEST(QueryDifficulty, TooLowToReachTheGoalIsHard) {
  // From z = 2 the UAV flies 4 m before the ground; the goal is 20 m away.
  EXPECT_EQ(verdicts("env1", query(20, 0, 2, kPi, 0, 0)), std::make_pair(false, false));
  // From z = 6 it flies 24 m: enough.
  EXPECT_EQ(verdicts("env1", query(20, 0, 6, kPi, 0, 0)), std::make_pair(true, true));
}

TEST(QueryDifficulty, TheDiagonalThroughTheCylindersIsHardAndAnAisleIsEasy) {
  // The paper's query: the diagonal runs through the cylinders at (15, 15),
  // (10, 10) and (5, 5), and so does the Dubins curve, which is that diagonal.
  EXPECT_EQ(verdicts("env2", query(20, 20, 10, 5 * kPi / 4, 0, 0)), std::make_pair(false, false));
  // y = 7.5 runs between the rows at y = 5 and y = 10, 2.5 m from each.
  EXPECT_EQ(verdicts("env2", query(20, 7.5, 10, kPi, 0, 7.5)), std::make_pair(true, true));
  // Shifted to y = 5.5 the aisle passes 0.5 m from the centres at y = 5: inside radius 1 plus the body.
  EXPECT_EQ(verdicts("env2", query(20, 5.5, 10, kPi, 0, 5.5)), std::make_pair(false, false));
}

TEST(QueryDifficulty, EasyQueriesKeepTheOrder) {
  const Scene scene = load_scene("env2");
  const std::vector<Query> queries = {query(20, 20, 10, 5 * kPi / 4, 0, 0), query(20, 7.5, 10, kPi, 0, 7.5)};
  EXPECT_EQ(easy_queries(scene, queries), (std::vector<bool>{false, true}));
}

}  // namespace
}  // namespace uavbench::eval
