// An agent's update() allocates nothing (docs/conventions.md, "Buffers sized
// once; no allocation in an update"): this test is
// built against a copy of the update path compiled with
// EIGEN_RUNTIME_NO_MALLOC and live asserts (tests/rl/CMakeLists.txt), so any
// Eigen heap allocation inside an update aborts it. With Eigen's packing
// buffers on the stack (EIGEN_STACK_ALLOCATION_LIMIT) that includes the
// matrix products at the paper's sizes.
//
// On one math thread (the default of `uavbench train`). With several OpenMP
// threads Eigen 3.4 itself heap-allocates the packed left-hand block that
// its threads share, once per product (gemm_functor::initParallelSession ->
// gemm_blocking_space::allocateA), which no caller can avoid.
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "random_batch.hpp"
#include "registry_param.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/rl/agents/sac.hpp"

namespace uavbench::rl {
namespace {

constexpr int kObservation = 7;
constexpr int kAction = 1;

// Runs `update` twice with allocation forbidden; an Eigen allocation would
// fail an eigen_assert and abort the test.
void expect_update_without_allocation(const std::string& name, const SettingList& settings = {},
                                      int demonstrations = 0) {
  Eigen::setNbThreads(1);
  const std::unique_ptr<Agent> made = AgentRegistry::instance().find(name).make();
  Agent& agent = *made;  // Table II sizes: 2 x 256, batch 256
  for (const auto& [key, value] : settings) agent.settings().set(key, value);
  agent.setup({kObservation, kAction, 3});
  Batch batch = testing::random_batch(kObservation, kAction, agent.batch_size(), 1);
  batch.demonstrations = demonstrations;
  agent.update(batch);  // warm: nothing is lazily sized on a first call either
  Eigen::internal::set_is_malloc_allowed(false);
  const UpdateLosses losses = agent.update(batch);
  agent.update(batch);
  float observation[kObservation] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f};
  float action = 0.0f;
  agent.act(observation, false, &action);
  agent.act(observation, true, &action);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(losses.finite());
}

class AgentNoAllocationTest : public ::testing::TestWithParam<std::string> {};

TEST_P(AgentNoAllocationTest, UpdateAndActAllocateNothing) { expect_update_without_allocation(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Registry, AgentNoAllocationTest, ::testing::ValuesIn(AgentRegistry::instance().names()),
                         testing::registry_test_name);

// With the behaviour-cloning term on a quarter of the columns.
TEST_P(AgentNoAllocationTest, UpdateWithBehaviourCloningAllocatesNothing) {
  const std::unique_ptr<Agent> probe = AgentRegistry::instance().find(GetParam()).make();
  if (!probe->settings().has("bc_weight")) GTEST_SKIP() << GetParam() << " has no behaviour-cloning term";
  expect_update_without_allocation(GetParam(), {{"bc_weight", "1"}}, 64);
}

TEST(NoAllocationTest, SacWithAnAveragedPolicyAllocatesNothing) {
  expect_update_without_allocation("sac", {{"policy_average_tau", "0.001"}});
}

TEST_P(AgentNoAllocationTest, UpdateWithNormalizedCriticsAllocatesNothing) {
  const std::unique_ptr<Agent> probe = AgentRegistry::instance().find(GetParam()).make();
  if (!probe->settings().has("critic_layer_norm")) GTEST_SKIP() << GetParam() << " has no critic";
  expect_update_without_allocation(GetParam(), {{"critic_layer_norm", "true"}});
}

TEST(NoAllocationTest, ReplaySamplingAllocatesNothing) {
  ReplayBuffer buffer(1000, kObservation, kAction);
  const float obs[kObservation] = {};
  const float act[kAction] = {0.5f};
  for (int i = 0; i < 300; ++i) buffer.add(obs, act, 1.0f, obs, false);
  Batch batch(kObservation, kAction, 256);
  std::mt19937_64 rng(2);
  Eigen::internal::set_is_malloc_allowed(false);
  buffer.sample(rng, &batch);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(batch.actions(0, 255), 0.5f);
}

TEST(NoAllocationDeathTest, TheAllocationCheckIsLive) {
  // Without this the test above could pass vacuously (e.g. asserts compiled out).
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        Sac sac;
        sac.setup({kObservation, kAction, 3});
      },
      "heap allocation is forbidden");
}

}  // namespace
}  // namespace uavbench::rl
