// learning_rate_half_life reaches every Adam of every agent (critics, actor,
// SAC's temperature): with a half-life far below one step, every step after
// the first of each optimiser has a step size of 2^-1e6 lr = 0, so the policy stops moving;
// without it, the same updates keep moving it. And a run records the
// setting only when it is on, so runs without it are what they were.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "random_batch.hpp"
#include "registry_param.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/rl/training/trainer.hpp"

namespace uavbench::rl {
namespace {

constexpr int kObservation = 7;
constexpr int kAction = 1;

// The deterministic action at a fixed observation after two updates (TD3's
// delayed actor takes its first step in the second) and after five more,
// with `half_life` as the agent's setting.
std::pair<float, float> actions_after_updates(const std::string& agent_name, const std::string& half_life) {
  const std::unique_ptr<Agent> agent = AgentRegistry::instance().find(agent_name).make();
  agent->settings().set("hidden_units", "16");
  agent->settings().set("batch_size", "32");
  agent->settings().set("learning_rate_half_life", half_life);
  agent->setup({kObservation, kAction, 5});
  const Batch batch = testing::random_batch(kObservation, kAction, agent->batch_size(), 3);
  const float observation[kObservation] = {0.1f, -0.2f, 0.3f, 0.0f, 0.2f, -0.4f, 0.5f};
  agent->update(batch);
  agent->update(batch);
  float first = 0.0f;
  agent->act(observation, true, &first);
  for (int i = 0; i < 5; ++i) agent->update(batch);
  float later = 0.0f;
  agent->act(observation, true, &later);
  return {first, later};
}

class LearningRateDecayTest : public ::testing::TestWithParam<std::string> {};

TEST_P(LearningRateDecayTest, AVanishingHalfLifeStopsThePolicyAfterTheFirstStep) {
  const auto [first, later] = actions_after_updates(GetParam(), "1e-6");
  EXPECT_EQ(first, later);
}

TEST_P(LearningRateDecayTest, WithoutAHalfLifeTheSameUpdatesKeepMovingIt) {
  const auto [first, later] = actions_after_updates(GetParam(), "0");
  EXPECT_NE(first, later);
}

INSTANTIATE_TEST_SUITE_P(Registry, LearningRateDecayTest, ::testing::ValuesIn(AgentRegistry::instance().names()),
                         testing::registry_test_name);

TEST(LearningRateDecayRecordTest, TheSettingIsRecordedOnlyWhenOn) {
  const std::unique_ptr<Agent> agent = AgentRegistry::instance().find("sac").make();
  auto recorded = [&] {
    for (const auto& [key, value] : recorded_agent_settings(agent->settings())) {
      if (key == "learning_rate_half_life") return value;
    }
    return std::string("absent");
  };
  EXPECT_EQ(recorded(), "absent");
  agent->settings().set("learning_rate_half_life", "1e5");
  EXPECT_EQ(recorded(), "1e+05");
}

}  // namespace
}  // namespace uavbench::rl
