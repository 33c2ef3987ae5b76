#include "uavbench/planners/shooting_problem.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench {
namespace {

// Central differences of a smooth function with step h have error O(h^2)
// plus rounding O(eps |f| / h); h = 1e-6 gives about 1e-8 on these sizes.
constexpr double kFiniteDifferenceStep = 1e-6;
constexpr double kGradientTolerance = 1e-6;  // relative to the largest entry, or absolute below 1

std::vector<double> random_torques(int n, std::uint64_t seed, double amplitude) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-amplitude, amplitude);
  std::vector<double> u(n);
  for (double& v : u) v = unit(rng);
  return u;
}

ShootingProblem make_problem(const Scene& scene, int landing_step, int knots, double sharpness = 40.0) {
  ShootingProblem::Options options;
  options.landing_step = landing_step;
  options.knots = knots;
  options.sharpness = sharpness;
  return ShootingProblem(scene, scene.start.nominal(), scene.goal.nominal(), options);
}

void expect_close(const std::vector<double>& analytic, const std::vector<double>& numeric, const std::string& what) {
  ASSERT_EQ(analytic.size(), numeric.size());
  double scale = 1.0;
  for (double v : numeric) scale = std::max(scale, std::abs(v));
  for (std::size_t j = 0; j < analytic.size(); ++j) {
    EXPECT_NEAR(analytic[j], numeric[j], kGradientTolerance * scale) << what << ", variable " << j;
  }
}

TEST(ShootingProblemTest, StatesAreTheEnvironmentsReplay) {
  // The optimiser flies the same Euler step as the scoring, bit for bit.
  const Scene scene = load_scene("env2");
  ShootingProblem problem = make_problem(scene, 120, 0);
  const std::vector<double> u = random_torques(problem.variables(), 1, 0.05);
  problem.cost(u.data(), nullptr);
  const Flight flight = fly(scene, u);
  ASSERT_GE(flight.path.size(), problem.states().size());
  for (std::size_t t = 0; t < problem.states().size(); ++t) {
    EXPECT_EQ(problem.states()[t], flight.path.samples[t].state) << "step " << t;
  }
}

TEST(ShootingProblemTest, CostOfTheStraightLineIsMinusItsReturn) {
  // Zero torque lands at step 141 on env1 (docs/scene.md: the straight path),
  // where the surrogate is exact: J = -(sum of shaping + c1) = -return.
  const Scene scene = load_scene("env1");
  ShootingProblem problem = make_problem(scene, 141, 0);
  const std::vector<double> zero(problem.variables(), 0.0);
  const Flight flight = fly(scene, zero);
  ASSERT_TRUE(flight.success);
  ASSERT_EQ(flight.steps, 141);
  EXPECT_NEAR(-problem.cost(zero.data(), nullptr), flight.total_return, 1e-12);
  EXPECT_NEAR(flight.total_return, -28.768296966663634, 1e-9);
  EXPECT_LE(problem.max_violation(zero.data()), 0.0) << "the straight line lands inside the square's margin";
}

class ShootingGradientTest : public ::testing::TestWithParam<int> {};

TEST_P(ShootingGradientTest, CostGradientMatchesCentralDifferences) {
  const Scene scene = load_scene("env2b");
  ShootingProblem problem = make_problem(scene, 142, GetParam());
  const int n = problem.variables();
  std::vector<double> u = random_torques(n, 7, 0.05);
  std::vector<double> analytic(n), numeric(n);
  problem.cost(u.data(), analytic.data());
  for (int j = 0; j < n; ++j) {
    const double saved = u[j];
    u[j] = saved + kFiniteDifferenceStep;
    const double plus = problem.cost(u.data(), nullptr);
    u[j] = saved - kFiniteDifferenceStep;
    const double minus = problem.cost(u.data(), nullptr);
    u[j] = saved;
    numeric[j] = (plus - minus) / (2.0 * kFiniteDifferenceStep);
  }
  expect_close(analytic, numeric, "cost");
}

TEST_P(ShootingGradientTest, ConstraintJacobianMatchesCentralDifferences) {
  // A path that weaves through env2b, so that several obstacles' smooth
  // maxima have weight on several steps.
  const Scene scene = load_scene("env2b");
  ShootingProblem problem = make_problem(scene, 142, GetParam());
  const int n = problem.variables();
  const int m = problem.constraints();
  std::vector<double> u = random_torques(n, 11, 0.05);
  std::vector<double> values(m), jacobian(m * n), plus(m), minus(m);
  problem.evaluate_constraints(u.data(), values.data(), jacobian.data());
  std::vector<std::vector<double>> numeric(m, std::vector<double>(n));
  for (int j = 0; j < n; ++j) {
    const double saved = u[j];
    u[j] = saved + kFiniteDifferenceStep;
    problem.evaluate_constraints(u.data(), plus.data(), nullptr);
    u[j] = saved - kFiniteDifferenceStep;
    problem.evaluate_constraints(u.data(), minus.data(), nullptr);
    u[j] = saved;
    for (int i = 0; i < m; ++i) numeric[i][j] = (plus[i] - minus[i]) / (2.0 * kFiniteDifferenceStep);
  }
  for (int i = 0; i < m; ++i) {
    const std::vector<double> row(jacobian.begin() + i * n, jacobian.begin() + (i + 1) * n);
    expect_close(row, numeric[i], "constraint " + std::to_string(i));
  }
}

// One variable per step (n = 142) and 20 knots (COBYLA's parameterisation).
INSTANTIATE_TEST_SUITE_P(PerStepAndKnots, ShootingGradientTest, ::testing::Values(0, 20));

TEST(ShootingProblemTest, SmoothMaximumBoundsThePenetrationFromAbove) {
  // KS_i lies in [max_t h_t, max_t h_t + log(T)/beta].
  const Scene scene = load_scene("env2");
  const double beta = 40.0;
  ShootingProblem problem = make_problem(scene, 142, 0, beta);
  const std::vector<double> u = random_torques(problem.variables(), 5, 0.03);
  std::vector<double> values(problem.constraints());
  problem.evaluate_constraints(u.data(), values.data(), nullptr);
  const double rho = 1.0 + scene.body_radius + problem.options().clearance_margin;  // contact beats the margin test
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    double largest = -1e300;
    for (std::size_t t = 1; t < problem.states().size(); ++t) {
      const UavState& s = problem.states()[t];
      largest = std::max(largest, rho - std::hypot(s.x - scene.obstacles[i].x, s.y - scene.obstacles[i].y));
    }
    EXPECT_GE(values[i], largest) << "obstacle " << i;
    EXPECT_LE(values[i], largest + std::log(142.0) / beta) << "obstacle " << i;
  }
}

TEST(ShootingProblemTest, LandingConstraintsMeasureTheFinalPositionInTheSquare) {
  // Zero torque at T = 141 on env1 ends at x = y = 0.0598 (28.2 m flown of
  // 28.284): inside by lx - margin - x on one side.
  const Scene scene = load_scene("env1");
  ShootingProblem problem = make_problem(scene, 141, 0);
  const std::vector<double> zero(problem.variables(), 0.0);
  std::vector<double> values(problem.constraints());
  problem.evaluate_constraints(zero.data(), values.data(), nullptr);
  const UavState& last = problem.states().back();
  const double half = scene.landing.lx - problem.options().landing_margin;
  ASSERT_EQ(values.size(), 4u);  // env1 has no obstacles
  EXPECT_NEAR(values[0], last.x - half, 1e-15);
  EXPECT_NEAR(values[1], -last.x - half, 1e-15);
  EXPECT_NEAR(values[2], last.y - half, 1e-15);
  EXPECT_NEAR(values[3], -last.y - half, 1e-15);
  EXPECT_NEAR(last.x, 20.0 - 141 * 0.2 * std::cos(3.14159265358979323846 / 4.0), 1e-9);
}

}  // namespace
}  // namespace uavbench
