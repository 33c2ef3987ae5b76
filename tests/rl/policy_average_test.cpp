// SAC's optional averaged deterministic policy (policy_average_tau): off, it
// is the paper's SAC; on, evaluations use a Polyak average of the actor that
// moves by exactly tau per update and survives a save/load.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "uavbench/rl/agents/sac.hpp"

namespace uavbench::rl {
namespace {

constexpr int kObservation = 3;
constexpr int kBatch = 16;

Batch random_batch(std::mt19937_64& rng) {
  std::normal_distribution<float> normal(0.0f, 1.0f);
  Batch batch(kObservation, 1, kBatch);
  for (Eigen::Index i = 0; i < batch.observations.size(); ++i) batch.observations.data()[i] = normal(rng);
  for (Eigen::Index i = 0; i < batch.next_observations.size(); ++i) batch.next_observations.data()[i] = normal(rng);
  for (int b = 0; b < kBatch; ++b) {
    batch.actions(0, b) = std::tanh(normal(rng));
    batch.rewards(0, b) = normal(rng);
    batch.dones[b] = 0.0f;
  }
  return batch;
}

void configure(Sac& sac, const std::string& average_tau) {
  sac.settings().set("hidden_units", "16");
  sac.settings().set("batch_size", std::to_string(kBatch));
  sac.settings().set("policy_average_tau", average_tau);
  sac.setup({kObservation, 1, 5});
}

float deterministic_action(Sac& sac, const float* observation) {
  float action = 0.0f;
  sac.act(observation, true, &action);
  return action;
}

// Trains `sac` for `updates` steps on fixed random batches.
void train(Sac& sac, int updates) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < updates; ++i) sac.update(random_batch(rng));
}

const float kObservationA[kObservation] = {0.3f, -0.8f, 0.5f};

TEST(PolicyAverageTest, RateOneIsTheCurrentActorAndZeroIsThePapersSac) {
  Sac averaged, plain, current;
  configure(averaged, "1");  // the average is the actor after every update
  configure(plain, "0");
  configure(current, "0");
  train(averaged, 20);
  train(plain, 20);
  EXPECT_TRUE(averaged.averages_policy());
  EXPECT_FALSE(plain.averages_policy());
  // Same seed and batches: same actor, so tau = 1 acts exactly like the plain agent.
  EXPECT_EQ(deterministic_action(averaged, kObservationA), deterministic_action(plain, kObservationA));
  // And training moved the policy (the comparison above is not trivially true).
  EXPECT_NE(deterministic_action(plain, kObservationA), deterministic_action(current, kObservationA));
}

TEST(PolicyAverageTest, ASmallRateLagsBehindTheActorAndExplorationUsesTheActor) {
  Sac slow, plain;
  configure(slow, "0.01");
  configure(plain, "0");
  const float before = deterministic_action(slow, kObservationA);
  train(slow, 50);
  train(plain, 50);
  const float averaged = deterministic_action(slow, kObservationA);
  const float current = deterministic_action(plain, kObservationA);
  ASSERT_NE(current, before);
  // After 50 updates at 1% the average has moved about 1 - 0.99^50 = 40% of
  // the way: strictly between the initial and the current policy's action.
  EXPECT_GT(std::abs(averaged - before), 0.0f);
  EXPECT_LT(std::abs(averaged - before), std::abs(current - before));
  // Exploration samples around the current actor: same noise, same action as the plain agent.
  float a = 0.0f, b = 0.0f;
  slow.act(kObservationA, false, &a);
  plain.act(kObservationA, false, &b);
  EXPECT_EQ(a, b);
}

// Two agents alike but for explore_with_average (on in the first), both
// averaging at `tau` and trained `updates` steps on the same batches.
void train_pair(Sac& average, Sac& current, const std::string& tau, int updates) {
  average.settings().set("explore_with_average", "true");
  configure(average, tau);
  configure(current, tau);
  train(average, updates);
  train(current, updates);
}

float sampled_action(Sac& sac) {
  float action = 0.0f;
  sac.act(kObservationA, false, &action);
  return action;
}

TEST(PolicyAverageTest, ExploringWithTheAverageSamplesAroundItAndChangesNoUpdate) {
  // At rate 1 the average is the actor: the same samples from the same noise.
  Sac same_a, same_b;
  train_pair(same_a, same_b, "1", 20);
  EXPECT_EQ(sampled_action(same_a), sampled_action(same_b));
  // At 1% the average lags: other samples, but the same updates (the flag
  // only chooses which actor flies), so the trained policies stay equal.
  Sac average, current;
  train_pair(average, current, "0.01", 50);
  EXPECT_NE(sampled_action(average), sampled_action(current));
  train(average, 10);
  train(current, 10);
  EXPECT_EQ(deterministic_action(average, kObservationA), deterministic_action(current, kObservationA));
}

TEST(PolicyAverageTest, TheAverageSurvivesSaveAndLoad) {
  Sac trained;
  configure(trained, "0.05");
  train(trained, 30);
  BinaryWriter out;
  trained.save_state(out);
  Sac restored;
  configure(restored, "0.05");
  BinaryReader in(out.bytes(), "test");
  restored.load_state(in);
  EXPECT_EQ(deterministic_action(restored, kObservationA), deterministic_action(trained, kObservationA));
}

}  // namespace
}  // namespace uavbench::rl
