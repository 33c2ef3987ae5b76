#include "uavbench/env/kinematics.hpp"

#include <cmath>

#include <numbers>

#include <gtest/gtest.h>

namespace uavbench {
namespace {

constexpr double kExact = 1e-15;

TEST(KinematicsTest, OneStepMatchesEquationAaByHand) {
  // Hand-computed from eq. (aa) with v1 = 2, v2 = 0.5, dt = 0.1:
  // x' = 1 + 2 cos(0) 0.1 = 1.2, y' = 2 + 0 = 2, z' = 3 - 0.05 = 2.95,
  // psi' = 0 + 0.3 * 0.1 = 0.03, psi_dot' = 0.3 + 0.5 * 0.1 = 0.35.
  const KinematicParams k;
  const UavState next = step_kinematics(k, {1.0, 2.0, 3.0, 0.0, 0.3}, 0.5);
  EXPECT_NEAR(next.x, 1.2, kExact);
  EXPECT_NEAR(next.y, 2.0, kExact);
  EXPECT_NEAR(next.z, 2.95, kExact);
  EXPECT_NEAR(next.psi, 0.03, kExact);
  EXPECT_NEAR(next.psi_dot, 0.35, kExact);
}

TEST(KinematicsTest, PositionUsesTheYawBeforeTheStep) {
  // Explicit Euler: the step moves along psi_t, not psi_{t+1}.
  const KinematicParams k;
  const UavState next = step_kinematics(k, {0.0, 0.0, 1.0, std::numbers::pi / 2, 10.0}, 0.0);
  EXPECT_NEAR(next.x, 0.0, 1e-15);
  EXPECT_NEAR(next.y, 0.2, kExact);
  EXPECT_NEAR(next.psi, std::numbers::pi / 2 + 1.0, kExact);
}

TEST(KinematicsTest, TwoStepsOfTorqueTurnTheHeadingQuadratically) {
  // psi_2 = psi_0 + psi_dot_0 dt + (psi_dot_0 + tau dt) dt = tau dt² from rest.
  const KinematicParams k;
  UavState s{0.0, 0.0, 5.0, 0.0, 0.0};
  s = step_kinematics(k, s, 0.5);
  s = step_kinematics(k, s, 0.5);
  EXPECT_NEAR(s.psi, 0.5 * 0.1 * 0.1, kExact);
  EXPECT_NEAR(s.psi_dot, 0.1, kExact);
  EXPECT_NEAR(s.x, 0.4, kExact);  // both steps at psi = 0 and psi = 0 (psi_1 = 0)
}

TEST(KinematicsTest, TorqueIsClippedToTheSceneBounds) {
  const KinematicParams k;
  EXPECT_EQ(clip_torque(k, 3.0), 0.5);
  EXPECT_EQ(clip_torque(k, -3.0), -0.5);
  EXPECT_EQ(clip_torque(k, 0.25), 0.25);
}

}  // namespace
}  // namespace uavbench
