// What a method can run against what an environment kind offers
// (eval/suite/method_environment.hpp, rl/agents/environment_kind.hpp).
#include "support/mujoco.hpp"
#include "uavbench/eval/suite/method_environment.hpp"

#include <gtest/gtest.h>

#include "uavbench/planners/planner_registry.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/rl/agents/environment_kind.hpp"

namespace uavbench {
namespace {

using rl::EnvironmentKind;

SuiteMethod planner(const std::string& name) { return {SuiteMethod::Kind::kPlanner, name, name, 0, 0, 1.0, {}, {}, {}, {}, ""}; }
SuiteMethod learner(const std::string& name) { return {SuiteMethod::Kind::kLearner, name, name, 10, 500, 0.0, {}, {}, {}, {}, ""}; }

// The name's form decides the kind; what exists is checked where it is loaded.
TEST(EnvironmentKindTest, TheSceneNameGivesTheKind) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  EXPECT_EQ(rl::environment_kind("env2"), EnvironmentKind::kUavScene);
  EXPECT_EQ(rl::environment_kind("scenes/my-mujoco:scene.yaml"), EnvironmentKind::kUavScene);
  EXPECT_EQ(rl::environment_kind("mujoco:hopper"), EnvironmentKind::kMujocoTask);
  EXPECT_EQ(rl::environment_kind("mujoco:ant-velocity"), EnvironmentKind::kMujocoGoalTask);
}

TEST(EnvironmentKindTest, OnlyTheUavSceneHasAPathToPlanAndOnlyMujocoCountsSteps) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  const rl::EnvironmentKindTraits& uav = rl::environment_kind_traits("env1");
  EXPECT_TRUE(uav.uav_scene);
  EXPECT_TRUE(uav.goals);
  EXPECT_EQ(uav.budget, rl::TrainingBudget::kEpisodes);
  const rl::EnvironmentKindTraits& task = rl::environment_kind_traits("mujoco:hopper");
  EXPECT_FALSE(task.uav_scene);
  EXPECT_FALSE(task.goals);
  EXPECT_EQ(task.budget, rl::TrainingBudget::kEnvironmentSteps);
  EXPECT_TRUE(rl::environment_kind_traits("mujoco:hopper-velocity").goals);
  EXPECT_EQ(rl::goal_conditioned_environment_kinds(),
            (std::vector<EnvironmentKind>{EnvironmentKind::kUavScene, EnvironmentKind::kMujocoGoalTask}));
}

TEST(MethodEnvironmentTest, PlannersNeedAUavSceneAndAgentsRunWhatTheirEntrySays) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  EXPECT_TRUE(method_can_run(planner("ompl-sst"), "env2"));
  EXPECT_EQ(why_method_cannot_run(planner("ompl-sst"), "mujoco:hopper").value_or(""),
            "a planner cannot run the MuJoCo task mujoco:hopper (it plans in a UAV scene)");
  EXPECT_TRUE(method_can_run(learner("sac"), "mujoco:hopper"));
  EXPECT_TRUE(method_can_run(learner("sacher"), "mujoco:hopper-velocity"));
  EXPECT_EQ(why_method_cannot_run(learner("ddpg-her"), "mujoco:walker2d").value_or(""),
            "agent 'ddpg-her' cannot run the MuJoCo task mujoco:walker2d (it runs UAV scenes and MuJoCo velocity-goal tasks)");
}

// The entries state it: every planner needs the UAV scene, and only the
// zero-torque flight flies without aiming at the goal.
TEST(MethodEnvironmentTest, PlannerEntriesSayWhatTheyNeed) {
  for (const PlannerRegistry::Entry& entry : PlannerRegistry::instance().entries()) {
    EXPECT_TRUE(entry.capabilities.needs_uav_scene) << entry.name;
    EXPECT_EQ(entry.capabilities.needs_goal_region, entry.name != "zero-torque") << entry.name;
  }
}

TEST(MethodEnvironmentTest, ALearnersBudgetIsTheOneItsSceneCounts) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  EXPECT_EQ(learner_budget(learner("sac"), "env1").episodes, 10);
  EXPECT_EQ(learner_budget(learner("sac"), "env1").steps, 0u);
  EXPECT_EQ(learner_budget(learner("sac"), "mujoco:ant").episodes, 0);
  EXPECT_EQ(learner_budget(learner("sac"), "mujoco:ant").steps, 500u);
  EXPECT_EQ(learner_budget(planner("ompl-sst"), "env1").episodes, 0);
}

}  // namespace
}  // namespace uavbench
