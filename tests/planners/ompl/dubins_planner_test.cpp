#include "uavbench/planners/dubins_planner.hpp"

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "uavbench/env/query.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/planners/planner_registry.hpp"

namespace uavbench {
namespace {

// A straight reference from the start to the goal of env1 (the start
// already heads there): the tracker flies it with zero torque.
TEST(TrackReferenceTest, StraightReferenceIsFlownStraightAndLands) {
  const Scene scene = load_scene("env1");
  const UavState start = scene.start.nominal();
  std::vector<PlanarPoint> reference;
  for (int i = 0; i <= 100; ++i) {
    const double a = i / 100.0;
    reference.push_back({start.x * (1.0 - a), start.y * (1.0 - a)});
  }
  const Tracking tracking = track_reference(scene, reference, TrackingOptions{});
  EXPECT_TRUE(tracking.flight.success);
  EXPECT_LT(tracking.max_deviation, 1e-9);
  for (double tau : tracking.flight.path.torques()) EXPECT_NEAR(tau, 0.0, 1e-9);
}

// An L-shaped reference: a corner of infinite curvature. The torques stay
// within their bounds (they are clipped), the flight cuts the corner by a
// bounded amount and still lands.
TEST(TrackReferenceTest, CornerIsCutWithinBoundsAndTheFlightLands) {
  Scene scene = load_scene("env1");
  scene.start.psi = Range::fixed(3.14159265358979323846);  // heading -x
  scene.start.x = Range::fixed(15.0);
  scene.start.y = Range::fixed(8.0);
  std::vector<PlanarPoint> reference;
  for (int i = 0; i <= 150; ++i) reference.push_back({15.0 - 0.1 * i, 8.0});  // to (0, 8)
  for (int i = 1; i <= 80; ++i) reference.push_back({0.0, 8.0 - 0.1 * i});    // then down to (0, 0)
  TrackingOptions options;
  const Tracking tracking = track_reference(scene, reference, options);
  for (double tau : tracking.flight.path.torques()) {
    EXPECT_LE(std::abs(tau), scene.kinematics.tau_max);
  }
  EXPECT_TRUE(tracking.flight.success);
  EXPECT_GT(tracking.max_deviation, 0.05) << "a corner cannot be flown exactly";
  EXPECT_LT(tracking.max_deviation, 3.0);
}

TEST(DubinsPlannerTest, TurningRadiusFollowsSpeedAndYawRateBound) {
  const Scene scene = load_scene("env2");
  DubinsPlanner planner(DubinsPlanner::Algorithm::kBitStar);
  planner.settings().set("max_yaw_rate", "0.25");
  planner.settings().set("stop_at_first_solution", "true");
  const PlanResult result = planner.plan(scene, PlanBudget{20.0}, 0);
  EXPECT_DOUBLE_EQ(result.statistics.at("turning_radius_m"), scene.kinematics.v1 / 0.25);
}

TEST(DubinsPlannerTest, AStartHeadingOfExactlyPiIsAValidStart) {
  // env1-random's start heading spans [0, 2 pi): its nominal heading is pi,
  // which OMPL's SE(2) refuses unless it is brought into [-pi, pi) first.
  const Scene scene = load_scene("env1-random");
  ASSERT_EQ(scene.start.nominal().psi, 3.14159265358979323846);
  DubinsPlanner planner(DubinsPlanner::Algorithm::kBitStar);
  const PlanResult result = planner.plan(scene, PlanBudget{1.0}, 1);
  EXPECT_EQ(result.status, PlanStatus::kExactSolution) << result.message;
}

TEST(DubinsPlannerTest, BitStarSurvivesAFreeDirectCurveIntoTheGoal) {
  // Query 7 of suites/queries/env1-random-200.csv with its suite seed: the
  // direct Dubins curve into the goal disc is free, and with OMPL 1.5.2's
  // graph pruning BIT* crashed publishing that solution.
  const Query query{0, UavState{15.292806290578032, 19.163795536488905, 10, 1.1236317401772118, 0},
                    Goal{3.5836108042515447, -1.1904216089210897}};
  const Scene scene = scene_for_query(load_scene("env1-random"), query);
  for (const auto algorithm : {DubinsPlanner::Algorithm::kBitStar, DubinsPlanner::Algorithm::kAbitStar}) {
    DubinsPlanner planner(algorithm);
    const PlanResult result = planner.plan(scene, PlanBudget{5.0}, 8);
    // It answers with a path (whether its tracked flight lands is the
    // planner's quality, not this test's concern).
    EXPECT_TRUE(result.status == PlanStatus::kExactSolution || result.status == PlanStatus::kApproximateSolution)
        << planner.name() << ": " << result.message;
    EXPECT_FALSE(result.path.samples.empty()) << planner.name();
  }
}

// Every Dubins planner on seeds 0-9 of env2 and env2b and on ten env2-random
// queries, 0.2 s each. Before the guarded Dubins space (issue 44),
// dubins-sst seed 7 aborted the program inside OMPL's Dubins words within
// 0.2 s on env2 and on env2b.
TEST(DubinsPlannerTest, NoDubinsPlannerAbortsOnAnySeedOrQuery) {
  std::vector<std::pair<Scene, std::uint64_t>> problems;
  for (const char* name : {"env2", "env2b"}) {
    for (std::uint64_t seed = 0; seed < 10; ++seed) problems.push_back({load_scene(name), seed});
  }
  const Scene random = load_scene("env2-random");
  for (const Query& query : draw_queries(random, 10, 44)) {
    problems.push_back({scene_for_query(random, query), static_cast<std::uint64_t>(query.id)});
  }
  int planners = 0;
  for (const PlannerRegistry::Entry& entry : PlannerRegistry::instance().entries()) {
    if (entry.name.rfind("dubins-", 0) != 0) continue;
    ++planners;
    for (const auto& [scene, seed] : problems) {
      const PlanResult result = entry.make()->plan(scene, PlanBudget{0.2}, seed);
      if (result.path.empty()) continue;
      // The answer is a flight: its torques replay to its states.
      EXPECT_EQ(max_state_difference(result.path, replay(scene, result.path).path), 0.0)
          << entry.name << " " << scene.name << " seed " << seed;
    }
  }
  EXPECT_EQ(planners, 4);
}

}  // namespace
}  // namespace uavbench
