#include "uavbench/env/reward.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace uavbench {
namespace {

constexpr double kTolerance = 1e-12;

TEST(RewardTest, ShapingIsQuadraticInDistanceAndAltitude) {
  // -k1 (3² + 4²) - k2 2² = -0.025 - 0.0004.
  const RewardParams p;
  EXPECT_NEAR(reward_terms::shaping(p, {4.0, 5.0, 2.0, 0.0, 0.0}, {1.0, 1.0}), -0.0254, kTolerance);
}

TEST(RewardTest, LandingBonusHoldsOnTheSquareEdgeAndNotBeyond) {
  const RewardParams p;
  const LandingSquare l{0.25, 0.5};
  const Goal g{1.0, 2.0};
  EXPECT_EQ(reward_terms::landing_bonus(p, l, {1.25, 2.5, 1.0, 0.0, 0.0}, g), 10.0);  // corner: |dx| = lx, |dy| = ly
  EXPECT_EQ(reward_terms::landing_bonus(p, l, {1.2500001, 2.0, 1.0, 0.0, 0.0}, g), 0.0);
  EXPECT_EQ(reward_terms::landing_bonus(p, l, {1.0, 1.4999, 1.0, 0.0, 0.0}, g), 0.0);
}

TEST(RewardTest, LandingCentringIsOneOnTheCentreLineAndFallsToZeroWhereTheLineGrazesTheSquare) {
  const LandingSquare l{0.25, 0.5};
  const Goal g{1.0, 2.0};
  // Flying along +x the square is 2 ly = 1 m wide across the line; where
  // along the line the state is does not matter.
  EXPECT_NEAR(reward_terms::landing_centring(l, {0.9, 2.0, 1.0, 0.0, 0.0}, g), 1.0, kTolerance);
  EXPECT_NEAR(reward_terms::landing_centring(l, {1.2, 2.0, 1.0, 0.0, 0.0}, g), 1.0, kTolerance);
  EXPECT_NEAR(reward_terms::landing_centring(l, {0.9, 2.25, 1.0, 0.0, 0.0}, g), 0.5, kTolerance);
  EXPECT_NEAR(reward_terms::landing_centring(l, {0.9, 1.5, 1.0, 0.0, 0.0}, g), 0.0, kTolerance);
  EXPECT_NEAR(reward_terms::landing_centring(l, {0.9, 3.0, 1.0, 0.0, 0.0}, g), 0.0, kTolerance);  // floored, not negative
  // Along +y it is 2 lx = 0.5 m wide.
  EXPECT_NEAR(reward_terms::landing_centring(l, {1.125, 1.8, 1.0, M_PI / 2, 0.0}, g), 0.5, 1e-12);
  // Along the diagonal the line (0.1, -0.1) off the goal is 0.1 sqrt 2 from
  // it, and the square is (lx + ly) / sqrt 2 wide on either side.
  EXPECT_NEAR(reward_terms::landing_centring(l, {1.1, 1.9, 1.0, M_PI / 4, 0.0}, g), 1.0 - 0.2 / 0.75, 1e-12);
}

TEST(RewardTest, LandingBonusPaysTheCentringShareOnTopOfC1OnlyInsideTheSquare) {
  RewardParams p;
  p.centring = 4.0;
  const LandingSquare l{0.25, 0.5};
  const Goal g{1.0, 2.0};
  EXPECT_NEAR(reward_terms::landing_bonus(p, l, {1.0, 2.0, 1.0, 0.0, 0.0}, g), 14.0, kTolerance);
  EXPECT_NEAR(reward_terms::landing_bonus(p, l, {1.0, 2.25, 1.0, 0.0, 0.0}, g), 12.0, kTolerance);
  EXPECT_EQ(reward_terms::landing_bonus(p, l, {0.7, 2.0, 1.0, 0.0, 0.0}, g), 0.0);  // on the line, not yet inside
}

TEST(RewardTest, ObstaclePenaltyStartsExactlyAtTheMargin) {
  // Radius 1, c3 = 0.25: (1, 0.5) has d² - r² = 1.25 - 1 = 0.25 exactly (all
  // binary fractions), so it is on the margin boundary and is penalised.
  RewardParams p;
  p.c3 = 0.25;
  const std::vector<Cylinder> obstacles{{0.0, 0.0, 1.0}};
  EXPECT_EQ(reward_terms::obstacle_penalty(p, obstacles, {1.0, 0.5, 5.0, 0.0, 0.0}), -10.0);
  EXPECT_EQ(reward_terms::obstacle_penalty(p, obstacles, {1.0, 0.5000001, 5.0, 0.0, 0.0}), 0.0);
}

TEST(RewardTest, ObstaclePenaltyCountsEveryObstacleWhoseMarginIsEntered) {
  const RewardParams p;
  const std::vector<Cylinder> obstacles{{0.0, 0.0, 1.0}, {1.5, 0.0, 1.0}, {10.0, 10.0, 1.0}};
  EXPECT_EQ(reward_terms::obstacle_penalty(p, obstacles, {0.75, 0.0, 5.0, 0.0, 0.0}), -20.0);
}

TEST(RewardTest, SceneRewardIsTheSumOfItsTerms) {
  Scene scene;
  scene.obstacles = {{0.5, 0.0, 0.3}};
  const UavState s{0.1, -0.1, 3.0, 0.0, 0.0};
  const Goal g{0.0, 0.0};
  const double expected = -1e-3 * (0.01 + 0.01) - 1e-4 * 9.0 + 10.0 - 10.0;
  EXPECT_NEAR(scene_reward(scene, s, g), expected, kTolerance);
}

TEST(RewardTest, GroundIsReachedWithinTheFloatingTolerance) {
  EXPECT_TRUE(reached_ground({0.0, 0.0, 5e-10, 0.0, 0.0}));
  EXPECT_TRUE(reached_ground({0.0, 0.0, -0.01, 0.0, 0.0}));
  EXPECT_FALSE(reached_ground({0.0, 0.0, 1e-6, 0.0, 0.0}));
}

}  // namespace
}  // namespace uavbench
