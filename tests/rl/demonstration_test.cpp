#include "uavbench/rl/training/demonstration.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench::rl {
namespace {

TEST(DemonstrationSourceTest, PlannerSpecsNameThePlannerAndItsTime) {
  const DemonstrationSource a = parse_demonstration_source("planner:nlopt-slsqp");
  EXPECT_TRUE(a.from_planner());
  EXPECT_EQ(a.planner, "nlopt-slsqp");
  EXPECT_EQ(a.seconds, kDefaultDemonstrationSeconds);
  const DemonstrationSource b = parse_demonstration_source("planner:ompl-rrt:2.5");
  EXPECT_EQ(b.planner, "ompl-rrt");
  EXPECT_EQ(b.seconds, 2.5);
  const DemonstrationSource c = parse_demonstration_source("runs/plan/path.csv");
  EXPECT_FALSE(c.from_planner());
  EXPECT_EQ(c.file, "runs/plan/path.csv");
}

TEST(DemonstrationSourceTest, PlannerSettingsFollowTheNameOrTheSeconds) {
  const DemonstrationSource a = parse_demonstration_source("planner:nlopt-slsqp:clearance_margin=0.2");
  EXPECT_EQ(a.planner, "nlopt-slsqp");
  EXPECT_EQ(a.seconds, kDefaultDemonstrationSeconds);
  ASSERT_EQ(a.planner_settings.size(), 1u);
  EXPECT_EQ(a.planner_settings[0].first, "clearance_margin");
  EXPECT_EQ(a.planner_settings[0].second, "0.2");
  const DemonstrationSource b = parse_demonstration_source("planner:nlopt-slsqp:4:clearance_margin=0.1:knots=30");
  EXPECT_EQ(b.seconds, 4.0);
  ASSERT_EQ(b.planner_settings.size(), 2u);
  EXPECT_EQ(b.planner_settings[1].first, "knots");
  EXPECT_EQ(b.planner_settings[1].second, "30");
  EXPECT_TRUE(parse_demonstration_source("planner:sst").planner_settings.empty());
}

TEST(DemonstrationSourceTest, BadSpecsAreRefusedWithTheReason) {
  for (const char* spec : {"", "planner:", "planner::3", "planner:sst:", "planner:sst:abc", "planner:sst:-1",
                           "planner:sst:inf", "planner:sst:2s", "planner:sst:=1", "planner:sst:a=1:2",
                           "planner:sst:2:3", "planner:sst:2:"}) {
    EXPECT_THROW(parse_demonstration_source(spec), InputError) << spec;
  }
}

// A path that turns: the planner-like torque sequence a demonstration brings.
Path weaving_path(const Scene& scene) {
  std::vector<double> torques;
  for (int t = 0; t < 60; ++t) torques.push_back(0.3 * std::sin(0.2 * t));
  return fly(scene, torques).path;
}

TEST(DemonstrationTest, ReplayIsTheRolloutOfTheSameTorquesBitForBit) {
  const Scene scene = load_scene("env2");
  const Path path = weaving_path(scene);
  UavEnvironment environment(scene);
  const Demonstration demo =
      replay_demonstration(parse_demonstration_source("path.csv"), path, environment, ActionScaling::for_scene(scene));
  const Flight rollout = fly(scene, path.torques());
  ASSERT_EQ(demo.episode.states.size(), rollout.path.size());
  for (std::size_t i = 0; i < rollout.path.size(); ++i) {
    EXPECT_EQ(demo.episode.states[i], rollout.path.samples[i].state) << "state " << i;
  }
  EXPECT_EQ(demo.episode_return, rollout.total_return);
  EXPECT_EQ(demo.landed, rollout.success);
  EXPECT_EQ(demo.collided, rollout.collided);
  EXPECT_EQ(demo.steps, rollout.steps);
}

TEST(DemonstrationTest, ActionsAreTheTorquesNormalisedLikeTheAgentsOwn) {
  const Scene scene = load_scene("env2");
  const Path path = weaving_path(scene);
  UavEnvironment environment(scene);
  const ActionScaling scaling = ActionScaling::for_scene(scene);
  const Demonstration demo = replay_demonstration(parse_demonstration_source("p.csv"), path, environment, scaling);
  const std::vector<double> torques = path.torques();
  for (std::size_t t = 0; t < torques.size(); ++t) {
    EXPECT_NEAR(scaling.torque(demo.episode.actions[t]), torques[t], 1e-7) << "action " << t;
    EXPECT_LE(std::abs(demo.episode.actions[t]), 1.0f);
  }
}

TEST(DemonstrationTest, TheZeroTorqueFlightOfEnv1LandsWithThePapersReturn) {
  const Scene scene = load_scene("env1");
  const Path path = fly(scene, std::vector<double>{}).path;
  UavEnvironment environment(scene);
  const Demonstration demo =
      replay_demonstration(parse_demonstration_source("p.csv"), path, environment, ActionScaling::for_scene(scene));
  EXPECT_TRUE(demo.landed);
  EXPECT_FALSE(demo.collided);
  EXPECT_EQ(demo.steps, 141);
  EXPECT_NEAR(demo.episode_return, -28.768, 1e-3);  // the straight ideal path of Fig. 2
}

// A planner plans a randomised scene's nominal query; the replay must fly to
// that goal, not to one a reset would draw (it then "missed" a path that lands).
TEST(DemonstrationTest, OnARandomisedSceneTheReplayFliesToTheNominalGoal) {
  const Scene scene = load_scene("env1-random");
  ASSERT_FALSE(scene.goal.is_fixed());
  // Straight at the nominal goal from a start 10 m east of it, heading west.
  const Goal goal = scene.goal.nominal();
  const UavState start{goal.x + 10.0, goal.y, scene.start.nominal().z, 3.141592653589793, 0.0};
  const Flight flight = fly(scene, start, goal, std::vector<double>{});
  ASSERT_TRUE(flight.success);
  UavEnvironment environment(scene);
  const Demonstration demo =
      replay_demonstration(parse_demonstration_source("p.csv"), flight.path, environment, ActionScaling::for_scene(scene));
  EXPECT_EQ(demo.episode.goal.x, goal.x);
  EXPECT_EQ(demo.episode.goal.y, goal.y);
  EXPECT_TRUE(demo.landed);
  EXPECT_EQ(demo.episode_return, flight.total_return);
}

}  // namespace
}  // namespace uavbench::rl
