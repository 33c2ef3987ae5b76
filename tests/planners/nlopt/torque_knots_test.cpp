#include "uavbench/planners/torque_knots.hpp"

#include <random>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"

namespace uavbench {
namespace {

constexpr double kExact = 1e-15;

TEST(TorqueKnotsTest, ZeroKnotsIsOneVariablePerStep) {
  const TorqueKnots knots(5, 0);
  EXPECT_TRUE(knots.per_step());
  EXPECT_EQ(knots.variables(), 5);
  const std::vector<double> u = {0.1, -0.2, 0.3, -0.4, 0.5};
  std::vector<double> tau(5);
  knots.expand(u.data(), tau.data());
  EXPECT_EQ(tau, u);
  // More knots than steps is per step as well.
  EXPECT_TRUE(TorqueKnots(5, 9).per_step());
}

TEST(TorqueKnotsTest, ThreeKnotsOverFiveStepsInterpolateLinearly) {
  // Knots on steps 0, 2 and 4.
  const TorqueKnots knots(5, 3);
  const std::vector<double> u = {0.4, -0.2, 0.1};
  std::vector<double> tau(5);
  knots.expand(u.data(), tau.data());
  const std::vector<double> expected = {0.4, 0.1, -0.2, -0.05, 0.1};
  for (int t = 0; t < 5; ++t) EXPECT_NEAR(tau[t], expected[t], kExact) << "step " << t;
}

TEST(TorqueKnotsTest, PullBackIsTheTransposeOfExpand) {
  // <Phi u, g> = <u, Phi^T g> for any u and g.
  const TorqueKnots knots(37, 7);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  std::vector<double> u(7), g(37), tau(37), pulled(7);
  for (double& v : u) v = normal(rng);
  for (double& v : g) v = normal(rng);
  knots.expand(u.data(), tau.data());
  knots.pull_back(g.data(), pulled.data());
  double left = 0.0, right = 0.0;
  for (int t = 0; t < 37; ++t) left += tau[t] * g[t];
  for (int k = 0; k < 7; ++k) right += u[k] * pulled[k];
  EXPECT_NEAR(left, right, 1e-12);
}

TEST(TorqueKnotsTest, FitRecoversTheKnotsOfAnInterpolatedSequence) {
  // 51 steps, 6 knots: one every 10 steps, so each knot time is a step.
  const TorqueKnots knots(51, 6);
  const std::vector<double> u = {0.1, 0.3, -0.2, 0.0, 0.25, -0.5};
  std::vector<double> tau(51);
  knots.expand(u.data(), tau.data());
  const std::vector<double> fitted = knots.fit(tau);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(fitted[k], u[k], 1e-12) << "knot " << k;
}

TEST(TorqueKnotsTest, OneKnotIsRefused) {
  EXPECT_THROW(TorqueKnots(10, 1), InputError);
  EXPECT_THROW(TorqueKnots(0, 0), InputError);
}

}  // namespace
}  // namespace uavbench
