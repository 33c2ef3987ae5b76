#include "uavbench/planners/ompl_control_planner.hpp"

#include <gtest/gtest.h>

#include "planner_test_util.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/reward.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench {
namespace {

constexpr double kReplayTolerance = 1e-9;   // the contract of Path (planner.hpp)
// Planners that stop at their first landing path get a generous limit: on a
// loaded machine they still stop as soon as they land.
constexpr double kFirstSolutionBudget = 20.0;
// Hang guard, not a speed test: a planner with a 0.5 s limit must return long
// before this (it also covers freeing a large tree).
constexpr double kHangGuard = 15.0;

class EveryOmplPlannerTest : public ::testing::TestWithParam<std::string> {};

// Every OMPL planner lands on env2 without collision, and its path replays.
TEST_P(EveryOmplPlannerTest, LandsOnEnv2AndItsPathReplaysExactly) {
  const Scene scene = load_scene("env2");
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(GetParam()).make();
  // Anytime planners stop at their first solution here; their optimisation
  // is measured in bench/ and results/planning/.
  if (planner->settings().has("stop_at_first_solution")) planner->settings().set("stop_at_first_solution", "true");
  const PlanResult result = planner->plan(scene, PlanBudget{kFirstSolutionBudget}, 1);

  ASSERT_EQ(result.status, PlanStatus::kExactSolution) << result.message;
  const Flight flight = replay(scene, result.path);
  EXPECT_LE(max_state_difference(result.path, flight.path), kReplayTolerance);
  EXPECT_TRUE(flight.success);
  EXPECT_FALSE(flight.collided);
  EXPECT_GT(flight.min_clearance, 0.0);
  EXPECT_GE(result.time_to_first_solution_s, 0.0);
  EXPECT_LE(result.time_to_first_solution_s, result.planning_time_s);
  if (result.statistics.count("planned_vs_flown_difference") > 0) {
    // Control planners: OMPL's own states are the flown ones.
    EXPECT_LE(result.statistics.at("planned_vs_flown_difference"), kReplayTolerance);
  }
  if (result.statistics.count("tracking_max_deviation_m") > 0) {
    // Dubins planners: the flight stays within the planning margin of the
    // geometric path (that is what keeps it collision-free).
    EXPECT_LT(result.statistics.at("tracking_max_deviation_m"), 1.0);
  }
}

// A walled-in landing square: a clear "no solution", within the time limit.
TEST_P(EveryOmplPlannerTest, WalledInGoalGivesNoSolutionAndStopsAtTheTimeLimit) {
  const Scene scene = load_scene(testing::walled_goal_scene());
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(GetParam()).make();
  const double limit = 0.5;
  const PlanResult result = planner->plan(scene, PlanBudget{limit}, 3);

  EXPECT_TRUE(result.status == PlanStatus::kApproximateSolution || result.status == PlanStatus::kTimeout)
      << to_string(result.status);
  EXPECT_NE(result.message.find("no"), std::string::npos) << result.message;
  EXPECT_LT(result.time_to_first_solution_s, 0.0);
  EXPECT_GE(result.planning_time_s, 0.0);
  EXPECT_LT(result.planning_time_s, kHangGuard);
  if (!result.path.empty()) {
    // Replay does not stop at collisions: a path may cross the wall and land,
    // but never without colliding.
    const Flight flight = replay(scene, result.path);
    EXPECT_TRUE(!flight.success || flight.collided);
  }
}

// A start inside an obstacle cannot be posed (validate_scene refuses such a
// file, so the scene is built in code).
TEST_P(EveryOmplPlannerTest, StartInAnObstacleIsAnInvalidProblem) {
  Scene scene = load_scene("env2");
  scene.obstacles.push_back({20.0, 20.0, 0.5});
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(GetParam()).make();
  const PlanResult result = planner->plan(scene, PlanBudget{0.5}, 0);
  EXPECT_EQ(result.status, PlanStatus::kInvalidProblem);
  EXPECT_TRUE(result.path.empty());
  EXPECT_NE(result.message.find("obstacle"), std::string::npos) << result.message;
}

// From 1 m up the ground comes after 20 steps, 4 m of flight, and the
// square is 28 m away: the message says so rather than blame the start.
TEST_P(EveryOmplPlannerTest, ALandingOutOfReachIsAnInvalidProblemThatSaysSo) {
  Scene scene = load_scene("env1");
  scene.start.z = Range::fixed(1.0);
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(GetParam()).make();
  const PlanResult result = planner->plan(scene, PlanBudget{0.5}, 0);
  EXPECT_EQ(result.status, PlanStatus::kInvalidProblem);
  EXPECT_NE(result.message.find("out of reach"), std::string::npos) << result.message;
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryOmplPlannerTest, ::testing::ValuesIn(testing::ompl_planner_names()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

TEST(OmplControlPlannerTest, SstCostIsTheNegativeReturnOfItsPath) {
  const Scene scene = load_scene("env2");
  OmplControlPlanner sst(OmplControlPlanner::Algorithm::kSst);
  sst.settings().set("clearance_weight", "0");
  const PlanResult result = sst.plan(scene, PlanBudget{1.0}, 2);
  ASSERT_FALSE(result.path.empty()) << result.message;
  const Flight flight = replay(scene, result.path);
  // The cost counts the states after the start: R = r(s_0) - cost.
  const double start_reward = scene_reward(scene, scene.start.nominal(), scene.goal.nominal());
  EXPECT_NEAR(start_reward - result.statistics.at("ompl_path_cost"), flight.total_return, 1e-9);
}

TEST(OmplControlPlannerTest, SameSeedSamePath) {
  const Scene scene = load_scene("env2");
  OmplControlPlanner first(OmplControlPlanner::Algorithm::kRrt);
  OmplControlPlanner second(OmplControlPlanner::Algorithm::kRrt);
  // Seed 1 lands after a tree of ~2000 motions (0.05 s in Release); seed 5
  // needs ~30000, which under the sanitizers on a loaded machine can take
  // longer than the budget.
  const PlanResult a = first.plan(scene, PlanBudget{kFirstSolutionBudget}, 1);
  const PlanResult b = second.plan(scene, PlanBudget{kFirstSolutionBudget}, 1);
  ASSERT_EQ(a.status, PlanStatus::kExactSolution);
  EXPECT_EQ(a.path.torques(), b.path.torques());
}

TEST(OmplControlPlannerTest, SettingsAreDeclaredWithRanges) {
  OmplControlPlanner sst(OmplControlPlanner::Algorithm::kSst);
  EXPECT_EQ(sst.settings().get("goal_bias"), "0.05");
  sst.settings().set("selection_radius", "2.5");
  EXPECT_EQ(sst.settings().get("selection_radius"), "2.5");
  EXPECT_THROW(sst.settings().set("goal_bias", "1.5"), InputError);
  EXPECT_THROW(sst.settings().set("no_such_setting", "1"), InputError);
  OmplControlPlanner kpiece(OmplControlPlanner::Algorithm::kKpiece1);
  EXPECT_TRUE(kpiece.settings().has("projection_cell"));
  EXPECT_FALSE(kpiece.settings().has("selection_radius"));
}

}  // namespace
}  // namespace uavbench
