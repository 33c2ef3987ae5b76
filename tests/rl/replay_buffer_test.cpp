#include "uavbench/rl/replay/replay_buffer.hpp"

#include <random>
#include <set>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"

namespace uavbench::rl {
namespace {

// Transition i is tagged by reward i and observation (i, -i).
void add_tagged(ReplayBuffer& buffer, int i) {
  const float obs[2] = {static_cast<float>(i), static_cast<float>(-i)};
  const float next[2] = {static_cast<float>(i + 1), 0.0f};
  const float action[1] = {0.5f};
  buffer.add(obs, action, static_cast<float>(i), next, i % 2 == 0);
}

TEST(ReplayBufferTest, RingOverwritesTheOldestTransition) {
  ReplayBuffer buffer(3, 2, 1);
  for (int i = 0; i < 5; ++i) add_tagged(buffer, i);
  EXPECT_EQ(buffer.size(), 3);
  // Slots 0 and 1 were overwritten by transitions 3 and 4.
  EXPECT_EQ(buffer.reward(0), 3.0f);
  EXPECT_EQ(buffer.reward(1), 4.0f);
  EXPECT_EQ(buffer.reward(2), 2.0f);
}

TEST(ReplayBufferTest, SamplesKeepTransitionsWhole) {
  ReplayBuffer buffer(100, 2, 1);
  for (int i = 0; i < 50; ++i) add_tagged(buffer, i);
  Batch batch(2, 1, 64);
  std::mt19937_64 rng(1);
  buffer.sample(rng, &batch);
  for (int b = 0; b < 64; ++b) {
    const float i = batch.rewards[b];
    EXPECT_EQ(batch.observations(0, b), i);
    EXPECT_EQ(batch.observations(1, b), -i);
    EXPECT_EQ(batch.next_observations(0, b), i + 1);
    EXPECT_EQ(batch.dones[b], static_cast<int>(i) % 2 == 0 ? 1.0f : 0.0f);
  }
}

TEST(ReplayBufferTest, SamplingIsUniformAndSeeded) {
  // 10 transitions, 20000 draws: each is drawn 2000 ± 5 sigma (sigma ~ 42).
  ReplayBuffer buffer(10, 2, 1);
  for (int i = 0; i < 10; ++i) add_tagged(buffer, i);
  Batch batch(2, 1, 20000);
  std::mt19937_64 rng(2);
  buffer.sample(rng, &batch);
  std::vector<int> counts(10, 0);
  for (int b = 0; b < batch.size(); ++b) ++counts[static_cast<int>(batch.rewards[b])];
  for (int c : counts) EXPECT_NEAR(c, 2000, 5 * 42);

  Batch again(2, 1, 20000);
  std::mt19937_64 same_seed(2);
  buffer.sample(same_seed, &again);
  EXPECT_EQ(again.rewards, batch.rewards);
}

TEST(ReplayBufferTest, SaveLoadRestoresContentsAndRefusesAnotherCapacity) {
  ReplayBuffer buffer(8, 2, 1);
  for (int i = 0; i < 11; ++i) add_tagged(buffer, i);
  BinaryWriter out;
  buffer.save(out);
  ReplayBuffer copy(8, 2, 1);
  BinaryReader in(out.bytes(), "test");
  copy.load(in);
  ASSERT_EQ(copy.size(), 8);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(copy.reward(i), buffer.reward(i));
  add_tagged(buffer, 11);
  add_tagged(copy, 11);  // the ring position was restored too
  for (int i = 0; i < 8; ++i) EXPECT_EQ(copy.reward(i), buffer.reward(i));

  ReplayBuffer other(9, 2, 1);
  BinaryReader again(out.bytes(), "test");
  EXPECT_THROW(other.load(again), InputError);
}

}  // namespace
}  // namespace uavbench::rl
