#include "uavbench/planners/trajectory_optimizer.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

#include "uavbench/core/error.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/planners/planner_registry.hpp"

namespace uavbench {
namespace {

// docs/scene.md: zero torque from the default start flies the straight path,
// landing after 141 steps with this return; nothing lands earlier (the
// nearest corner of the square is 28.0014 m away, 140 steps fly 28.0 m).
constexpr double kStraightPathReturn = -28.768296966663634;
constexpr double kReturnTolerance = 1e-6;  // issue 4: "to 1e-6"
constexpr double kReplayTolerance = 1e-9;  // issue 4: replays to the same states
// Budgets large enough never to bind on these settings: the tests check
// what the optimiser finds, not how fast.
constexpr double kGenerousTimeLimit = 120.0;

// A fast configuration for tests: few restarts, no per-step refinement.
std::unique_ptr<Planner> quick_planner(const std::string& name, int starts) {
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(name).make();
  planner->settings().set("starts", std::to_string(starts));
  planner->settings().set("refine", "false");
  return planner;
}

void expect_replays_exactly(const Scene& scene, const PlanResult& result) {
  ASSERT_FALSE(result.path.empty());
  const Flight flight = replay(scene, result.path);
  EXPECT_LE(max_state_difference(flight.path, result.path), kReplayTolerance);
}

TEST(TrajectoryOptimizerTest, RegistersThreeAlgorithms) {
  for (const std::string name : {"nlopt-slsqp", "nlopt-mma", "nlopt-cobyla"}) {
    EXPECT_EQ(PlannerRegistry::instance().find(name).make()->name(), name);
  }
  EXPECT_EQ(PlannerRegistry::instance().find("nlopt-cobyla").make()->settings().get("knots"), "20");
}

TEST(TrajectoryOptimizerTest, SettingsAreSetByString) {
  TrajectoryOptimizer optimizer("slsqp");
  optimizer.settings().set("algorithm", "mma");
  EXPECT_EQ(optimizer.name(), "nlopt-mma");
  optimizer.settings().set("knots", "30");
  EXPECT_EQ(optimizer.settings().get("knots"), "30");
  EXPECT_THROW(optimizer.settings().set("knots", "-1"), InputError);
  EXPECT_THROW(optimizer.settings().set("algorithm", "bfgs"), InputError);
  EXPECT_THROW(TrajectoryOptimizer("bfgs"), InputError);
}

TEST(TrajectoryOptimizerTest, Env1ReachesTheStraightPathOptimum) {
  // Per step, with refinement: the reference optimum of Environment I.
  const Scene scene = load_scene("env1");
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find("nlopt-slsqp").make();
  planner->settings().set("starts", "2");
  const PlanResult result = planner->plan(scene, PlanBudget{kGenerousTimeLimit}, 0);
  ASSERT_EQ(result.status, PlanStatus::kExactSolution) << result.message;
  const Flight flight = replay(scene, result.path);
  EXPECT_TRUE(flight.success);
  EXPECT_EQ(flight.steps, 141);
  EXPECT_GE(flight.total_return, kStraightPathReturn - kReturnTolerance);
  expect_replays_exactly(scene, result);
}

class TrajectoryOptimizerEnv2Test : public ::testing::TestWithParam<std::string> {};

TEST_P(TrajectoryOptimizerEnv2Test, LandsWithoutCollisionAroundTheDiagonalObstacles) {
  // The straight path hits (15, 15), (10, 10) and (5, 5); a detour costs at
  // least a little return and at most a few steps.
  const Scene scene = load_scene("env2");
  std::unique_ptr<Planner> planner = quick_planner(GetParam(), 3);
  const PlanResult result = planner->plan(scene, PlanBudget{kGenerousTimeLimit}, 1);
  ASSERT_EQ(result.status, PlanStatus::kExactSolution) << result.message;
  const Flight flight = replay(scene, result.path);
  EXPECT_TRUE(flight.success);
  EXPECT_FALSE(flight.collided);
  EXPECT_GT(flight.min_clearance, 0.0);
  EXPECT_LT(flight.total_return, kStraightPathReturn);
  EXPECT_GT(flight.total_return, kStraightPathReturn - 1.5);
  EXPECT_LE(flight.steps, 141 + 10);
  expect_replays_exactly(scene, result);
  EXPECT_GE(result.time_to_first_solution_s, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, TrajectoryOptimizerEnv2Test,
                         ::testing::Values("nlopt-slsqp", "nlopt-mma", "nlopt-cobyla"));

TEST(TrajectoryOptimizerTest, RefinementPerStepDoesNotLoseReturn) {
  // The per-step re-solve starts from the best knot solution and keeps it
  // unless its replay is better.
  const Scene scene = load_scene("env2b");
  std::unique_ptr<Planner> coarse = quick_planner("nlopt-slsqp", 2);
  std::unique_ptr<Planner> refined = PlannerRegistry::instance().find("nlopt-slsqp").make();
  refined->settings().set("starts", "2");
  refined->settings().set("max_evaluations", "150");
  const PlanResult a = coarse->plan(scene, PlanBudget{kGenerousTimeLimit}, 4);
  const PlanResult b = refined->plan(scene, PlanBudget{kGenerousTimeLimit}, 4);
  ASSERT_EQ(a.status, PlanStatus::kExactSolution) << a.message;
  ASSERT_EQ(b.status, PlanStatus::kExactSolution) << b.message;
  EXPECT_GE(replay(scene, b.path).total_return, replay(scene, a.path).total_return);
  EXPECT_FALSE(replay(scene, b.path).collided);
}

TEST(TrajectoryOptimizerTest, WarmStartFromALandingPathIsNeverWorse) {
  // A warm start that already lands collision-free is the first candidate,
  // so one restart from it keeps at least its return.
  const Scene scene = load_scene("env2");
  std::unique_ptr<Planner> first = quick_planner("nlopt-slsqp", 2);
  const PlanResult seeded = first->plan(scene, PlanBudget{kGenerousTimeLimit}, 2);
  ASSERT_EQ(seeded.status, PlanStatus::kExactSolution) << seeded.message;
  const testing::TempDir dir;
  const std::string file = dir.file("warm.csv");
  write_path_csv(seeded.path, file);

  TrajectoryOptimizer optimizer("slsqp");
  optimizer.settings().set("starts", "1");
  optimizer.settings().set("refine", "false");
  optimizer.set_warm_start_file(file);
  const PlanResult warm = optimizer.plan(scene, PlanBudget{kGenerousTimeLimit}, 0);
  ASSERT_EQ(warm.status, PlanStatus::kExactSolution) << warm.message;
  EXPECT_GE(replay(scene, warm.path).total_return, replay(scene, seeded.path).total_return);
  EXPECT_FALSE(replay(scene, warm.path).collided);
}

TEST(TrajectoryOptimizerTest, MissingWarmStartFileIsAnInputError) {
  TrajectoryOptimizer optimizer("slsqp");
  optimizer.set_warm_start_file("/nonexistent/path.csv");
  EXPECT_THROW(optimizer.plan(load_scene("env1"), PlanBudget{1.0}, 0), InputError);
}

TEST(TrajectoryOptimizerTest, WalledInGoalIsNotAnExactSolution) {
  // Eighteen cylinders of radius 0.5 on a circle of radius 3 around the
  // goal leave gaps of 5 cm, narrower than the 20 cm body: the square cannot
  // be reached without collision. The planner says so at its time limit.
  Scene scene = load_scene("env1");
  scene.name = "walled";
  for (int i = 0; i < 18; ++i) {
    const double angle = 2.0 * 3.14159265358979323846 * i / 18.0;
    scene.obstacles.push_back({3.0 * std::cos(angle), 3.0 * std::sin(angle), 0.5});
  }
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find("nlopt-slsqp").make();
  planner->settings().set("starts", "2");
  planner->settings().set("max_landing_delay", "3");
  const PlanResult result = planner->plan(scene, PlanBudget{20.0}, 0);
  EXPECT_EQ(result.status, PlanStatus::kApproximateSolution);
  EXPECT_FALSE(result.message.empty());
  const Flight flight = replay(scene, result.path);
  EXPECT_TRUE(!flight.success || flight.collided);
  expect_replays_exactly(scene, result);
}

TEST(TrajectoryOptimizerTest, GoalBeyondTheGroundIsAnInvalidProblem) {
  // 200 steps of 0.2 m reach 40 m; the goal is 170 m away.
  Scene scene = load_scene("env1");
  scene.goal.x = Range::fixed(-100.0);
  scene.goal.y = Range::fixed(-100.0);
  const PlanResult result = PlannerRegistry::instance().find("nlopt-slsqp").make()->plan(scene, PlanBudget{10.0}, 0);
  EXPECT_EQ(result.status, PlanStatus::kInvalidProblem);
  EXPECT_NE(result.message.find("out of reach"), std::string::npos) << result.message;
  expect_replays_exactly(scene, result);
}

TEST(TrajectoryOptimizerTest, StartInCollisionIsAnInvalidProblem) {
  Scene scene = load_scene("env1");
  scene.obstacles.push_back({20.0, 20.0, 1.0});
  const PlanResult result = PlannerRegistry::instance().find("nlopt-slsqp").make()->plan(scene, PlanBudget{10.0}, 0);
  EXPECT_EQ(result.status, PlanStatus::kInvalidProblem);
}

TEST(TrajectoryOptimizerTest, TimeLimitStopsTheRestarts) {
  // Ten thousand restarts take minutes; a 0.3 s limit ends them early and
  // still returns the best path found so far.
  const Scene scene = load_scene("env2b");
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find("nlopt-slsqp").make();
  planner->settings().set("starts", "10000");
  const PlanResult result = planner->plan(scene, PlanBudget{0.3}, 0);
  EXPECT_LT(result.statistics.at("starts"), 10000.0);
  EXPECT_NE(result.status, PlanStatus::kInvalidProblem);
  expect_replays_exactly(scene, result);
}

TEST(TrajectoryOptimizerTest, ZeroTimeLimitTimesOutWithAReplayablePath) {
  const Scene scene = load_scene("env2");
  const PlanResult result = PlannerRegistry::instance().find("nlopt-slsqp").make()->plan(scene, PlanBudget{0.0}, 0);
  EXPECT_EQ(result.status, PlanStatus::kTimeout);
  EXPECT_EQ(result.time_to_first_solution_s, -1.0);
  expect_replays_exactly(scene, result);
}

}  // namespace
}  // namespace uavbench
