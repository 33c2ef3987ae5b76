// The Wilson interval against values worked by hand from
//   centre = (p + z²/2n) / (1 + z²/n),  half = z sqrt(p(1-p)/n + z²/4n²) / (1 + z²/n),
// z = 1.959964: e.g. 171 of 600, p = 0.285: centre 0.288201/1.006402 = 0.286367,
// half 1.959964 × 0.0185011 / 1.006402 = 0.036031.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "uavbench/core/wilson_interval.hpp"

namespace uavbench {
namespace {

TEST(WilsonInterval, MatchesHandComputedValues) {
  const RateInterval a = wilson_interval(171, 600);  // issue 45's sacher-future-gf
  EXPECT_NEAR(a.low, 0.250337, 1e-6);
  EXPECT_NEAR(a.high, 0.322399, 1e-6);
  const RateInterval b = wilson_interval(197, 200);  // its OMPL SST
  EXPECT_NEAR(b.low, 0.956834, 1e-6);
  EXPECT_NEAR(b.high, 0.994886, 1e-6);
  const RateInterval c = wilson_interval(19, 600);
  EXPECT_NEAR(c.low, 0.020365, 1e-6);
  EXPECT_NEAR(c.high, 0.048927, 1e-6);
}

TEST(WilsonInterval, NoneAndAllKeepAWidthAndStayInsideZeroOne) {
  // 0 of n: [0, z²/(n+z²)]; n of n: [n/(n+z²), 1].
  const double z2 = kWilsonZ95 * kWilsonZ95;
  const RateInterval none = wilson_interval(0, 200);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, z2 / (200 + z2), 1e-12);
  EXPECT_NEAR(none.high, 0.018845, 1e-6);
  const RateInterval all = wilson_interval(200, 200);
  EXPECT_NEAR(all.low, 200 / (200 + z2), 1e-12);
  EXPECT_EQ(all.high, 1.0);
  const RateInterval one = wilson_interval(1, 1);
  EXPECT_NEAR(one.low, 1 / (1 + z2), 1e-12);
  EXPECT_EQ(one.high, 1.0);
}

TEST(WilsonInterval, NoTrialsHasNoIntervalAndBadCountsAreRefused) {
  const RateInterval empty = wilson_interval(0, 0);
  EXPECT_TRUE(std::isnan(empty.low));
  EXPECT_TRUE(std::isnan(empty.high));
  EXPECT_EQ(wilson_interval_text(0, 0, 1), "–");
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
  EXPECT_THROW(wilson_interval(-1, 2), std::invalid_argument);
}

TEST(WilsonInterval, TextInPercent) {
  EXPECT_EQ(wilson_interval_text(171, 600, 1), "[25.0, 32.2]%");
  EXPECT_EQ(wilson_interval_text(0, 200, 1), "[0.0, 1.9]%");
}

}  // namespace
}  // namespace uavbench
