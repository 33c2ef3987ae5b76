#include "uavbench/eval/tracking/second_order_jet.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace uavbench::eval {
namespace {

// g(t) = atan2(sin(t) * sqrt(t), 2 + cos t) + asin(t / 4) * t: every jet
// operation once. Its derivatives from jets match central differences.
SecondOrderJet composite(const SecondOrderJet& t) {
  const SecondOrderJet two = SecondOrderJet::constant(2.0);
  return atan2(sin(t) * sqrt(t), two + cos(t)) + asin(t / SecondOrderJet::constant(4.0)) * t -
         SecondOrderJet::constant(1.0);
}
double composite_value(double t) { return composite({t, 0.0, 0.0}).value; }

TEST(SecondOrderJetTest, DerivativesMatchCentralDifferences) {
  constexpr double kH = 1e-4;
  constexpr double kFirst = 1e-7;    // O(h²) of the central difference
  constexpr double kSecond = 1e-5;   // O(h²) plus roundoff / h²
  for (double t : {0.3, 1.1, 2.0}) {
    const SecondOrderJet j = composite({t, 1.0, 0.0});
    const double first = (composite_value(t + kH) - composite_value(t - kH)) / (2 * kH);
    const double second = (composite_value(t + kH) - 2 * composite_value(t) + composite_value(t - kH)) / (kH * kH);
    EXPECT_NEAR(j.value, composite_value(t), 1e-15);
    EXPECT_NEAR(j.first, first, kFirst) << "t = " << t;
    EXPECT_NEAR(j.second, second, kSecond) << "t = " << t;
  }
}

TEST(SecondOrderJetTest, QuotientAndProductFollowTheChainRule) {
  // (t²)/(t) = t exactly: first derivative 1, second 0.
  const SecondOrderJet t{1.7, 1.0, 0.0};
  const SecondOrderJet q = (t * t) / t;
  EXPECT_NEAR(q.value, 1.7, 1e-15);
  EXPECT_NEAR(q.first, 1.0, 1e-15);
  EXPECT_NEAR(q.second, 0.0, 1e-15);
}

}  // namespace
}  // namespace uavbench::eval
