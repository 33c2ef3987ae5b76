// Gradient checks of every loss of every registered agent against central
// finite differences (Agent::loss_probes): the critic losses, SAC's actor
// loss through the twin critics and the squashed Gaussian, the temperature
// loss, the deterministic actors' losses through their critic. Small tanh networks (smooth, so finite differences
// are exact up to rounding) with the noise injected.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "registry_param.hpp"
#include "gradient_check.hpp"
#include "uavbench/rl/agents/actor_critic.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/rl/agents/ddpg.hpp"
#include "uavbench/rl/agents/sac.hpp"

namespace uavbench::rl {
namespace {

using testing::expect_gradient_matches;

constexpr int kObservation = 3;
constexpr int kAction = 1;
constexpr int kBatch = 8;

Matrix random_matrix(int rows, int cols, std::mt19937_64& rng, float scale = 1.0f) {
  std::normal_distribution<float> normal(0.0f, scale);
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

Batch random_batch(std::mt19937_64& rng) {
  Batch batch(kObservation, kAction, kBatch);
  batch.observations = random_matrix(kObservation, kBatch, rng);
  batch.actions = random_matrix(kAction, kBatch, rng, 0.5f);
  for (Eigen::Index i = 0; i < batch.actions.size(); ++i) batch.actions.data()[i] = std::tanh(batch.actions.data()[i]);
  batch.rewards = random_matrix(1, kBatch, rng);
  batch.next_observations = random_matrix(kObservation, kBatch, rng);
  for (int b = 0; b < kBatch; ++b) batch.dones[b] = b % 3 == 0 ? 1.0f : 0.0f;
  return batch;
}

void configure_small(Agent& agent) {
  agent.settings().set("hidden_units", "12");
  agent.settings().set("activation", "tanh");
  agent.settings().set("batch_size", std::to_string(kBatch));
  agent.setup({kObservation, kAction, 99});
}

class AgentGradientTest : public ::testing::TestWithParam<std::string> {};

// Every probe's analytic gradient against central differences of its loss,
// parameter by parameter.
void expect_every_probe_matches(const std::vector<LossProbe>& probes) {
  for (const LossProbe& probe : probes) {
    probe.loss(true);
    const Vector analytic = *probe.gradients;
    const int checked =
        expect_gradient_matches(probe.name, *probe.parameters, analytic, [&] { return probe.loss(false); });
    EXPECT_EQ(checked, probe.parameters->size()) << probe.name;
  }
}

// Every loss of every registered agent (critics, actor, SAC's temperature)
// has the gradient of its finite differences, on small tanh networks with
// the noise drawn once.
TEST_P(AgentGradientTest, EveryLossGradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(1);
  auto agent = AgentRegistry::instance().find(GetParam()).make();
  configure_small(*agent);
  const Batch batch = random_batch(rng);
  const std::vector<LossProbe> probes = agent->loss_probes(batch);
  EXPECT_GE(probes.size(), 2u) << "a critic and an actor at least";
  expect_every_probe_matches(probes);
}

// The same with the behaviour-cloning term on (bc_weight > 0, half the
// columns demonstrations): its gradient, which flows into the actor only,
// matches finite differences too.
TEST_P(AgentGradientTest, WithBehaviourCloningEveryLossGradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(2);
  auto agent = AgentRegistry::instance().find(GetParam()).make();
  if (!agent->settings().has("bc_weight")) GTEST_SKIP() << GetParam() << " has no behaviour-cloning term";
  agent->settings().set("bc_weight", "2");
  configure_small(*agent);
  Batch batch = random_batch(rng);
  batch.demonstrations = kBatch / 2;
  const std::vector<LossProbe> probes = agent->loss_probes(batch);
  expect_every_probe_matches(probes);
}

// With bc_weight 2 and demonstration columns, the actor's loss differs from
// the one without (the term is on), and equals it with bc_weight 0.
TEST_P(AgentGradientTest, BehaviourCloningChangesOnlyTheActorLoss) {
  auto agent = AgentRegistry::instance().find(GetParam()).make();
  if (!agent->settings().has("bc_weight")) GTEST_SKIP() << GetParam() << " has no behaviour-cloning term";
  auto cloning = AgentRegistry::instance().find(GetParam()).make();
  cloning->settings().set("bc_weight", "2");
  configure_small(*agent);
  configure_small(*cloning);
  std::mt19937_64 rng(3);
  Batch batch = random_batch(rng);
  batch.demonstrations = kBatch;
  const std::vector<LossProbe> plain = agent->loss_probes(batch);
  const std::vector<LossProbe> cloned = cloning->loss_probes(batch);
  ASSERT_EQ(plain.size(), cloned.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    const double a = plain[i].loss(false), b = cloned[i].loss(false);
    if (plain[i].name.find("actor") == std::string::npos) {
      EXPECT_EQ(a, b) << plain[i].name;
    } else {
      EXPECT_GT(b, a) << plain[i].name;  // L_BC > 0 is added: some column passes the filter
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, AgentGradientTest, ::testing::ValuesIn(AgentRegistry::instance().names()),
                         testing::registry_test_name);

// The Q-filter (Nair et al. 2018): with the linear critic Q(s, a) = -a, a
// demonstrated a = 0 is preferred to pi = 0.5 (Q 0 > -0.5), so column 0 is
// cloned with dL/dpi = 2 w / k (pi - a); it is not preferred to pi = -0.5
// (Q(s, pi) = 0.5 >= 0), so column 1 gets no gradient; column 2 is no
// demonstration.
TEST(BehaviourCloningTest, TheQFilterKeepsTheGradientOffWhereTheCriticPrefersThePolicy) {
  MlpSpec spec;
  spec.sizes = {kObservation + kAction, 1};
  spec.output = Activation::kIdentity;
  Mlp q1(spec);
  q1.parameters().setZero();
  q1.weight(0)(0, kObservation) = -1.0f;
  Batch batch(kObservation, kAction, 3);
  batch.observations.setOnes();
  batch.actions.setZero();
  batch.demonstrations = 2;
  Matrix pi(kAction, 3);
  pi << 0.5f, -0.5f, 0.9f;
  BehaviourCloning cloning(spec, kAction, 3);
  constexpr float kWeight = 3.0f;
  const double loss = cloning.loss(q1, batch, pi, kWeight, true);
  constexpr double kTolerance = 1e-6;
  EXPECT_NEAR(loss, kWeight / 2 * 0.25, kTolerance);  // w / k |0.5 - 0|², column 0 only
  EXPECT_NEAR(cloning.action_gradient(0, 0), 2 * kWeight / 2 * 0.5, kTolerance);
  EXPECT_EQ(cloning.action_gradient(0, 1), 0.0f);  // Q(s, pi) >= Q(s, a_demo): filtered off
  EXPECT_EQ(cloning.action_gradient(0, 2), 0.0f);  // not a demonstration column
  EXPECT_EQ(cloning.cloned, 1);                     // losses.csv's share: 1 of the 2 demonstration columns
  EXPECT_DOUBLE_EQ(cloning.cloned_share(kWeight, batch), 0.5);
  EXPECT_DOUBLE_EQ(cloning.cloned_share(0.0f, batch), 0.0);  // not cloning at all
}

TEST(SacTest, SoftTargetOfATerminalTransitionIsItsReward) {
  // y = r + gamma (1 - d)(...): with d = 1 nothing is bootstrapped.
  std::mt19937_64 rng(4);
  Sac sac;
  configure_small(sac);
  const Batch batch = random_batch(rng);
  sac.compute_soft_target(batch, random_matrix(kAction, kBatch, rng));
  for (int b = 0; b < kBatch; ++b) {
    if (batch.dones[b] == 1.0f) {
      EXPECT_FLOAT_EQ(sac.soft_target()[b], batch.rewards[b]) << "sample " << b;
    } else {
      EXPECT_NE(sac.soft_target()[b], batch.rewards[b]) << "sample " << b;
    }
  }
}

TEST(SacTest, SoftTargetSubtractsTheEntropyTermWithAlpha) {
  // Same batch and noise, alpha raised by 1: y changes by -gamma (1-d) log pi(a'|s'),
  // so the difference over two alphas is linear in alpha.
  std::mt19937_64 rng(5);
  Sac sac;
  configure_small(sac);
  const Batch batch = random_batch(rng);
  const Matrix noise = random_matrix(kAction, kBatch, rng);
  sac.log_alpha()[0] = std::log(1.0f);
  sac.compute_soft_target(batch, noise);
  const RowVector y1 = sac.soft_target();
  sac.log_alpha()[0] = std::log(2.0f);
  sac.compute_soft_target(batch, noise);
  const RowVector y2 = sac.soft_target();
  sac.log_alpha()[0] = std::log(3.0f);
  sac.compute_soft_target(batch, noise);
  const RowVector y3 = sac.soft_target();
  for (int b = 0; b < kBatch; ++b) EXPECT_NEAR(y2[b] - y1[b], y3[b] - y2[b], 1e-5f);
}

TEST(SacTest, TargetCriticsMoveByTauTowardsTheCritics) {
  std::mt19937_64 rng(6);
  Sac sac;
  sac.settings().set("tau", "0.5");
  configure_small(sac);
  const Batch batch = random_batch(rng);
  const Vector target_before = sac.q1_target().parameters();
  sac.update(batch);
  const Vector expected = 0.5f * sac.q1().parameters() + 0.5f * target_before;
  EXPECT_LT((sac.q1_target().parameters() - expected).norm(), 1e-5f);
}

TEST(DdpgTest, ExplorationNoiseKeepsActionsInRange) {
  Ddpg ddpg;
  ddpg.settings().set("exploration_noise", "3");
  configure_small(ddpg);
  const float observation[kObservation] = {0.1f, -0.2f, 0.3f};
  float deterministic = 0.0f;
  ddpg.act(observation, true, &deterministic);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    float action = 0.0f;
    ddpg.act(observation, false, &action);
    EXPECT_LE(std::abs(action), 1.0f);
    differs = differs || action != deterministic;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace uavbench::rl

namespace uavbench::rl {
namespace {

// Every registered agent (including docs/adding-an-agent.md's TD3) acts in
// [-1, 1], updates to finite losses, and its saved state loads back to the
// same deterministic and stochastic actions.
TEST(AgentRegistryTest, EveryAgentUpdatesAndRoundTripsItsState) {
  std::mt19937_64 rng(9);
  for (const AgentRegistry::Entry& entry : AgentRegistry::instance().entries()) {
    auto agent = entry.make();
    agent->settings().set("hidden_units", "12");
    agent->settings().set("batch_size", std::to_string(kBatch));
    agent->setup({kObservation, kAction, 4});
    const Batch batch = random_batch(rng);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(agent->update(batch).finite()) << entry.name;
    const float observation[kObservation] = {0.2f, -0.1f, 0.4f};
    float action = 0.0f;
    agent->act(observation, false, &action);
    EXPECT_LE(std::abs(action), 1.0f) << entry.name;
    BinaryWriter out;
    agent->save_state(out);
    auto copy = entry.make();
    copy->settings().set("hidden_units", "12");
    copy->settings().set("batch_size", std::to_string(kBatch));
    copy->setup({kObservation, kAction, 5});
    BinaryReader in(out.bytes(), entry.name);
    copy->load_state(in);
    EXPECT_EQ(in.remaining(), 0u) << entry.name;
    float a = 0.0f, b = 1.0f;
    agent->act(observation, true, &a);
    copy->act(observation, true, &b);
    EXPECT_EQ(a, b) << entry.name;
    // The exploring action too: one draw before saving left a normal
    // distribution holding its cached second value, which must carry over.
    agent->act(observation, false, &a);
    copy->act(observation, false, &b);
    EXPECT_EQ(a, b) << entry.name << " (stochastic)";
  }
}

}  // namespace
}  // namespace uavbench::rl
