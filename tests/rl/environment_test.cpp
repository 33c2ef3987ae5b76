// The training loop's environment interface (rl/training/environment.hpp): the UAV
// scene and the MuJoCo tasks behind it score a step as their own
// environments do, and the registry finds them (and one added from outside).
#include "uavbench/rl/training/environment.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/mujoco/velocity_goal.hpp"
#include "uavbench/rl/training/environment_registry.hpp"
#include "uavbench/rl/training/mujoco_task.hpp"
#include "uavbench/rl/training/uav_task.hpp"

namespace uavbench::rl {
namespace {

constexpr double kSumOrderTolerance = 1e-12;  // the same terms added in another order

TEST(UavTaskTest, ComputeRewardAndTerminatedAreTheScenesRewardAndDoneOfTheStateReached) {
  const Scene scene = load_scene("env2");
  UavTask task(scene, ObservationNormalizer::for_scene(scene), ActionScaling::for_scene(scene));
  UavEnvironment reference(scene);
  std::vector<float> observation(static_cast<std::size_t>(task.observation_size()));
  std::vector<double> info(static_cast<std::size_t>(task.info_size())), achieved(2), desired(2);
  task.reset(0, observation.data());
  reference.reset(0);
  int steps = 0;
  for (bool ended = false; !ended; ++steps) {
    const float action = steps % 3 == 0 ? 0.4f : -0.2f;
    const EnvironmentStep step = task.step(&action, observation.data(), info.data());
    const StepResult expected = reference.step(ActionScaling::for_scene(scene).torque(action));
    task.achieved_goal(achieved.data());
    task.desired_goal(desired.data());
    EXPECT_EQ(step.reward, expected.reward) << "step " << steps;
    EXPECT_EQ(step.terminated, expected.done) << "step " << steps;
    EXPECT_FALSE(step.truncated);
    EXPECT_EQ(task.compute_reward(achieved.data(), desired.data(), info.data()), expected.reward) << "step " << steps;
    EXPECT_EQ(task.compute_terminated(achieved.data(), desired.data(), info.data()), expected.done);
    EXPECT_EQ(achieved[0], expected.state.x);
    EXPECT_EQ(achieved[1], expected.state.y);
    EXPECT_EQ(info[UavTask::kInfoCollision] != 0.0, expected.collision);
    // Another goal: the scene's reward of the same state towards it.
    const Goal elsewhere{expected.state.x, expected.state.y};
    const double goal[2] = {elsewhere.x, elsewhere.y};
    EXPECT_EQ(task.compute_reward(achieved.data(), goal, info.data()), reference.reward(expected.state, elsewhere));
    EXPECT_TRUE(task.compute_terminated(achieved.data(), goal, info.data()));  // a state is in its own square
    ended = step.terminated;
  }
  EXPECT_GT(steps, 10);
}

TEST(MujocoTaskTest, TheVelocityGoalsComputeRewardIsVelocityGoalRewardAndTheStepsReward) {
  MujocoTask task(mujoco::find_locomotion_task("hopper"), 1000, /*velocity_goal=*/true);
  mujoco::MujocoEnvironment reference(mujoco::find_locomotion_task("hopper"), 1000);
  ASSERT_NE(task.goals(), nullptr);
  EXPECT_EQ(task.observation_size(), reference.observation_size() + 1);
  const double target = 1.25;
  std::vector<float> observation(static_cast<std::size_t>(task.observation_size()));
  std::vector<double> reference_observation(static_cast<std::size_t>(reference.observation_size()));
  std::vector<double> info(static_cast<std::size_t>(task.info_size())), action(3);
  task.reset(7, observation.data());
  task.set_desired_goal(&target, observation.data());
  reference.reset(7, reference_observation.data());
  EXPECT_EQ(observation.back(), static_cast<float>(target));
  for (int t = 0; t < 30; ++t) {
    const float agent_action[3] = {0.3f, -0.5f, 0.1f * static_cast<float>(t % 5)};
    for (int i = 0; i < 3; ++i) action[i] = agent_action[i];
    const EnvironmentStep step = task.step(agent_action, observation.data(), info.data());
    const mujoco::LocomotionStep expected = reference.step(action.data(), reference_observation.data());
    const double velocity_goal_reward = mujoco::velocity_goal_reward(expected.terms, expected.forward_velocity, target);
    EXPECT_EQ(step.reward, velocity_goal_reward) << "step " << t;
    double achieved = 0.0, desired = 0.0;
    task.achieved_goal(&achieved);
    task.desired_goal(&desired);
    EXPECT_EQ(achieved, expected.forward_velocity);
    EXPECT_EQ(desired, target);
    EXPECT_NEAR(task.compute_reward(&achieved, &desired, info.data()), velocity_goal_reward, kSumOrderTolerance);
    EXPECT_EQ(task.compute_terminated(&achieved, &desired, info.data()), expected.terminated);
    for (std::size_t i = 0; i < reference_observation.size(); ++i) {
      EXPECT_EQ(observation[i], static_cast<float>(reference_observation[i]));
    }
    if (expected.terminated) break;
  }
}

TEST(MujocoTaskTest, ATaskWithoutGoalsHasNoGoalConditionedFormAndTheTasksReward) {
  MujocoTask task(mujoco::find_locomotion_task("halfcheetah"), 5, /*velocity_goal=*/false);
  EXPECT_EQ(task.goals(), nullptr);
  std::vector<float> observation(static_cast<std::size_t>(task.observation_size()));
  std::vector<double> info(static_cast<std::size_t>(task.info_size()));
  task.reset(1, observation.data());
  const float action[6] = {0.1f, 0.2f, 0.3f, -0.1f, -0.2f, -0.3f};
  EnvironmentStep step;
  for (int t = 0; t < 5; ++t) step = task.step(action, observation.data(), info.data());
  EXPECT_TRUE(step.truncated);  // the time limit, apart from termination
  EXPECT_FALSE(step.terminated);
}

TEST(EnvironmentRegistryTest, FindsTheUavScenesByFallbackAndTheMujocoTasksByPrefix) {
  EXPECT_EQ(find_environment("env2").kind, "uav");
  EXPECT_EQ(find_environment("some/scene.yaml").kind, "uav");
  EXPECT_EQ(find_environment("mujoco:hopper").kind, "mujoco");
  EXPECT_TRUE(find_environment("env2").capabilities.flyable_scene);
  EXPECT_FALSE(find_environment("mujoco:ant").capabilities.flyable_scene);
  EXPECT_EQ(find_environment("env1").loop.budget, LoopDefaults::Unit::kEpisode);
  EXPECT_EQ(find_environment("mujoco:ant").loop.train_freq, LoopDefaults::Unit::kStep);
  EXPECT_TRUE(scene_has_goals("env2"));
  EXPECT_TRUE(scene_has_goals("mujoco:hopper-velocity"));
  EXPECT_FALSE(scene_has_goals("mujoco:hopper"));
  const std::unique_ptr<Environment> hopper = make_environment("mujoco:hopper-velocity");
  EXPECT_EQ(hopper->observation_size(), 12);
  EXPECT_EQ(hopper->action_size(), 3);
  const std::unique_ptr<Environment> uav = make_environment("env2", {{"goal_features", "0.5"}});
  EXPECT_EQ(uav->observation_size(), 9);  // the seven inputs and two goal features
  EXPECT_THROW(make_environment("mujoco:nosuchtask"), InputError);
}

// A task from outside the tree: one line registers it.
class Coin final : public Environment {
 public:
  int observation_size() const override { return 1; }
  int action_size() const override { return 1; }
  void reset(std::uint64_t, float* observation) override { observation[0] = 0.0f; }
  EnvironmentStep step(const float* action, float* observation, double*) override {
    observation[0] = action[0];
    return {static_cast<double>(action[0]), true, false};
  }
};
const EnvironmentRegistration coin_registration{
    {"coin:", "coin", "a one-step toy", [](const std::string&, const SettingList&) -> std::unique_ptr<Environment> {
       return std::make_unique<Coin>();
     }}};

TEST(EnvironmentRegistryTest, AnEnvironmentAddedInOneLineIsFoundAndAPrefixIsTakenOnce) {
  EXPECT_EQ(find_environment("coin:heads").kind, "coin");
  std::unique_ptr<Environment> coin = make_environment("coin:heads");
  float observation = 1.0f;
  coin->reset(0, &observation);
  const float action = 0.5f;
  EXPECT_EQ(coin->step(&action, &observation, nullptr).reward, 0.5);
  EXPECT_EQ(observation, 0.5f);
  EXPECT_THROW(EnvironmentRegistry::instance().add({"coin:", "again", "", find_environment("coin:").make}), InputError);
}

}  // namespace
}  // namespace uavbench::rl
