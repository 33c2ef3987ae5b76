#include "uavbench/rl/nn/squashed_gaussian.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "gradient_check.hpp"

namespace uavbench::rl {
namespace {

constexpr float kTolerance = 1e-5f;

TEST(SquashedGaussianTest, LogProbOfTheMeanWithUnitSigmaIsTheNormalDensityAtZero) {
  // mu = 0, sigma = 1 (log sigma = 0), eps = 0: a = 0 and
  // log pi = -log(2 pi)/2 - log(1 + 1e-6).
  SquashedGaussian policy(1, 1);
  Matrix out(2, 1);
  const float half_range = 0.5f * (SquashedGaussian::kLogStdMax - SquashedGaussian::kLogStdMin);
  out << 0.0f, std::atanh(-SquashedGaussian::kLogStdMin / half_range - 1.0f);
  policy.forward(out, Matrix::Zero(1, 1));
  EXPECT_NEAR(policy.action()(0, 0), 0.0f, kTolerance);
  EXPECT_NEAR(policy.log_prob()[0], -0.5f * std::log(2.0f * static_cast<float>(M_PI)) - std::log(1.0f + 1e-6f),
              kTolerance);
}

TEST(SquashedGaussianTest, LogStdStaysWithinItsBounds) {
  // A huge raw log-std is squashed to lmax: sigma = e^2, so a = tanh(mu + e^2 eps).
  SquashedGaussian policy(1, 1);
  Matrix out(2, 1);
  out << 0.1f, 50.0f;
  Matrix eps(1, 1);
  eps << 0.2f;
  policy.forward(out, eps);
  EXPECT_NEAR(policy.action()(0, 0), std::tanh(0.1f + std::exp(2.0f) * 0.2f), kTolerance);
}

TEST(SquashedGaussianTest, BackwardMatchesFiniteDifferences) {
  // L = sum(c_a ∘ a) + sum(c_lp ∘ log pi) over a batch of 6 two-dimensional
  // actions, with the noise eps held fixed (the reparameterisation).
  constexpr int kActions = 2, kBatch = 6;
  std::mt19937_64 rng(17);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  auto random = [&](int r, int c, float scale) {
    Matrix m(r, c);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = scale * normal(rng);
    return m;
  };
  // Moderate outputs keep |u| small: near |a| = 1 float32 cannot resolve
  // 1 - a² finely enough for finite differences (the analytic form is fine).
  Matrix out = random(2 * kActions, kBatch, 0.3f);
  const Matrix eps = random(kActions, kBatch, 1.0f);
  const Matrix c_action = random(kActions, kBatch, 1.0f);
  const RowVector c_log_prob = random(1, kBatch, 1.0f);
  SquashedGaussian policy(kActions, kBatch);
  auto loss = [&] {
    policy.forward(out, eps);
    return (c_action.cast<double>().array() * policy.action().cast<double>().array()).sum() +
           (c_log_prob.cast<double>().array() * policy.log_prob().cast<double>().array()).sum();
  };
  loss();
  Matrix gradient(2 * kActions, kBatch);
  policy.backward(c_action, c_log_prob, &gradient);
  Vector flat = Eigen::Map<const Vector>(out.data(), out.size());
  const Vector analytic = Eigen::Map<const Vector>(gradient.data(), gradient.size());
  auto flat_loss = [&] {
    out = Eigen::Map<const Matrix>(flat.data(), 2 * kActions, kBatch);
    return loss();
  };
  EXPECT_EQ(testing::expect_gradient_matches("actor output", flat, analytic, flat_loss), 2 * kActions * kBatch);
}

}  // namespace
}  // namespace uavbench::rl
