#include "uavbench/planners/zero_torque_planner.hpp"

#include <gtest/gtest.h>

#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/planners/planner_registry.hpp"

namespace uavbench {
namespace {

TEST(ZeroTorquePlannerTest, IsTheStraightFlightOnEnv1) {
  const Scene scene = load_scene("env1");
  const PlanResult result = PlannerRegistry::instance().find("zero-torque").make()->plan(scene, PlanBudget{1.0}, 0);
  EXPECT_EQ(result.status, PlanStatus::kExactSolution);
  EXPECT_DOUBLE_EQ(replay(scene, result.path).total_return, fly(scene, {}).total_return);
}

TEST(ZeroTorquePlannerTest, CollidesOnEnv2SoItIsNoSolution) {
  // The straight line from (20, 20) to (0, 0) runs through three cylinders.
  const PlanResult result = PlannerRegistry::instance().find("zero-torque").make()->plan(load_scene("env2"), PlanBudget{1.0}, 0);
  EXPECT_EQ(result.status, PlanStatus::kApproximateSolution);
  EXPECT_NE(result.message.find("collides"), std::string::npos);
}

}  // namespace
}  // namespace uavbench
