#include "uavbench/eval/tracking/quintic_spline.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace uavbench::eval {
namespace {

// q(t) = 1 - 2t + 0.5t² + 0.3t³ - 0.1t⁴ + 0.02t⁵ and its derivatives.
double q(double t, int order) {
  const double c[6] = {1.0, -2.0, 0.5, 0.3, -0.1, 0.02};
  double sum = 0.0;
  for (int k = order; k <= 5; ++k) {
    double factor = 1.0;
    for (int j = 0; j < order; ++j) factor *= (k - j);
    sum += c[k] * factor * std::pow(t, k - order);
  }
  return sum;
}

UniformQuinticSpline spline_of_q(double t0, double h, int n) {
  Eigen::MatrixXd samples(n, 1);
  for (int k = 0; k < n; ++k) samples(k, 0) = q(t0 + k * h, 0);
  const double t1 = t0 + (n - 1) * h;
  auto row = [](double v) { return Eigen::RowVectorXd::Constant(1, v); };
  return UniformQuinticSpline(t0, h, samples, row(q(t0, 1)), row(q(t0, 2)), row(q(t1, 1)), row(q(t1, 2)));
}

TEST(UniformQuinticSplineTest, BasisIsAPartitionOfUnityWithKnownKnotValues) {
  // B5 at the integers 1..5: 1, 26, 66, 26, 1 over 120.
  constexpr double kRoundoff = 1e-14;
  EXPECT_NEAR(UniformQuinticSpline::cardinal_basis(1.0, 0), 1.0 / 120, kRoundoff);
  EXPECT_NEAR(UniformQuinticSpline::cardinal_basis(2.0, 0), 26.0 / 120, kRoundoff);
  EXPECT_NEAR(UniformQuinticSpline::cardinal_basis(3.0, 0), 66.0 / 120, kRoundoff);
  EXPECT_NEAR(UniformQuinticSpline::cardinal_basis(4.0, 0), 26.0 / 120, kRoundoff);
  for (double x : {0.0, 0.37, 0.81}) {
    double sum = 0.0, derivative_sum = 0.0;
    for (int m = 0; m < 6; ++m) {
      sum += UniformQuinticSpline::cardinal_basis(x + m, 0);
      derivative_sum += UniformQuinticSpline::cardinal_basis(x + m, 3);
    }
    EXPECT_NEAR(sum, 1.0, kRoundoff);
    EXPECT_NEAR(derivative_sum, 0.0, 1e-12);
  }
}

TEST(UniformQuinticSplineTest, ReproducesAQuinticWithAllFourDerivatives) {
  // A quintic lies in the spline space and the clamped interpolation problem
  // has one solution, so the spline is the polynomial itself.
  const UniformQuinticSpline s = spline_of_q(-1.0, 0.1, 31);
  constexpr double kConditioned = 1e-9;
  for (double t : {-1.0, -0.73, 0.0, 0.55, 1.3, 2.0}) {
    for (int order = 0; order <= 4; ++order) {
      EXPECT_NEAR(s.evaluate(t, order)[0], q(t, order), kConditioned * std::pow(10.0, order)) << "t " << t << " order " << order;
    }
  }
}

TEST(UniformQuinticSplineTest, InterpolatesEverySampleAndIsC4AtKnots) {
  Eigen::MatrixXd samples(12, 2);
  for (int k = 0; k < 12; ++k) samples.row(k) << std::sin(0.7 * k) + 0.1 * (k % 3), std::cos(0.3 * k);
  const Eigen::RowVectorXd zero = Eigen::RowVectorXd::Zero(2);
  const UniformQuinticSpline s(0.0, 0.1, samples, zero, zero, zero, zero);
  constexpr double kRoundoff = 1e-12;
  for (int k = 0; k < 12; ++k) EXPECT_NEAR((s.evaluate(0.1 * k, 0) - samples.row(k)).norm(), 0.0, kRoundoff);
  // Across an interior knot the fourth derivative has no jump.
  constexpr double kEps = 1e-9;
  for (int k = 1; k < 11; ++k) {
    const double left = s.evaluate(0.1 * k - kEps, 4)[0], right = s.evaluate(0.1 * k + kEps, 4)[0];
    EXPECT_NEAR(left, right, 1e-4 * std::max(1.0, std::abs(left))) << "knot " << k;
  }
}

TEST(UniformQuinticSplineTest, TwoSamplesSuffice) {
  Eigen::MatrixXd samples(2, 1);
  samples << 0.0, 1.0;
  const Eigen::RowVectorXd one = Eigen::RowVectorXd::Ones(1), zero = Eigen::RowVectorXd::Zero(1);
  const UniformQuinticSpline s(0.0, 1.0, samples, one, zero, one, zero);
  EXPECT_NEAR(s.evaluate(0.5, 0)[0], 0.5, 1e-12);  // the straight line t
  EXPECT_NEAR(s.evaluate(0.5, 1)[0], 1.0, 1e-12);
}

}  // namespace
}  // namespace uavbench::eval
