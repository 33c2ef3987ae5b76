#include "uavbench/rl/replay/demonstration_buffer.hpp"

#include <set>

#include <gtest/gtest.h>

namespace uavbench::rl {
namespace {

// A transition whose every field is `id`, so a column says where it came from.
void add(ReplayBuffer* buffer, float id) {
  const float observation[2] = {id, id};
  const float action[1] = {id};
  buffer->add(observation, action, id, observation, false);
}

TEST(DemonstrationBufferTest, SurvivesAFullRingOfTheExperienceBuffer) {
  DemonstrationBuffer demos(3, 2, 1, 0.25);
  for (float id : {-1.0f, -2.0f, -3.0f}) add(&demos.transitions(), id);
  ReplayBuffer experience(10, 2, 1);
  for (int i = 0; i < 35; ++i) add(&experience, static_cast<float>(i));  // three and a half rings
  Batch batch(2, 1, 8);
  std::mt19937_64 rng(5);
  std::set<float> demo_ids;
  for (int draw = 0; draw < 50; ++draw) {
    demos.sample(experience, rng, &batch);
    ASSERT_EQ(batch.demonstrations, 2);  // round(0.25 * 8)
    for (int b = 0; b < 8; ++b) {
      const float id = batch.rewards[b];
      if (b < 2) {
        EXPECT_LT(id, 0.0f) << "column " << b << " should be a demonstration";
        demo_ids.insert(id);
      } else {
        EXPECT_GE(id, 25.0f) << "column " << b << " should be recent experience";
      }
      EXPECT_EQ(batch.actions(0, b), id);
      EXPECT_EQ(batch.observations(1, b), id);
    }
  }
  EXPECT_EQ(demo_ids, (std::set<float>{-3.0f, -2.0f, -1.0f}));
}

TEST(DemonstrationBufferTest, WithoutDemonstrationsAMinibatchIsTheExperienceAlone) {
  const DemonstrationBuffer none(4, 2, 1, 0.5);
  ReplayBuffer experience(10, 2, 1);
  for (int i = 0; i < 10; ++i) add(&experience, static_cast<float>(i));
  Batch mixed(2, 1, 6), plain(2, 1, 6);
  std::mt19937_64 a(9), b(9);
  none.sample(experience, a, &mixed);
  experience.sample(b, &plain);
  EXPECT_EQ(mixed.demonstrations, 0);
  EXPECT_EQ(mixed.rewards, plain.rewards);  // same draws from the same generator
  EXPECT_EQ(a(), b());
}

TEST(DemonstrationBufferTest, TheShareIsRoundedAndBounded) {
  DemonstrationBuffer demos(4, 2, 1, 0.1);
  add(&demos.transitions(), -1.0f);
  EXPECT_EQ(demos.columns(256), 26);
  EXPECT_EQ(DemonstrationBuffer(4, 2, 1, 1.0).columns(256), 0);  // empty
  EXPECT_THROW(DemonstrationBuffer(4, 2, 1, 1.5), std::exception);
}

}  // namespace
}  // namespace uavbench::rl
