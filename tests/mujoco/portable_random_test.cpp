#include "uavbench/mujoco/portable_random.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include <gtest/gtest.h>

namespace uavbench::mujoco {
namespace {

// The C++ standard fixes std::mt19937_64's first output for its default
// seed 5489; our conversion of it is written out here by hand.
constexpr std::uint64_t kFirstOutputOfDefaultSeed = 14514284786278117030ULL;

TEST(PortableRandomTest, AUniformDrawIsTheTop53BitsOfOneOutputScaled) {
  std::mt19937_64 random;
  const double unit = static_cast<double>(kFirstOutputOfDefaultSeed >> 11) / 9007199254740992.0;  // 2^53
  EXPECT_EQ(uniform_draw(random, -0.1, 0.1), -0.1 + 0.2 * unit);
}

TEST(PortableRandomTest, ANormalDrawIsBoxMullerOfTwoUniformDraws) {
  std::mt19937_64 random(42);
  std::mt19937_64 copy(42);
  const double u1 = 1.0 - uniform_draw(copy, 0.0, 1.0);
  const double u2 = uniform_draw(copy, 0.0, 1.0);
  EXPECT_EQ(standard_normal_draw(random), std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2));
  EXPECT_EQ(random(), copy());  // exactly two outputs used
}

TEST(PortableRandomTest, DrawsHaveTheirDistributionsMoments) {
  // 1e5 draws: the standard error of a mean is 0.3 % of the spread, so these
  // bounds are five standard errors wide.
  constexpr int kDraws = 100000;
  std::mt19937_64 random(7);
  double uniform_sum = 0.0, normal_sum = 0.0, normal_square_sum = 0.0;
  double lowest = 1.0, highest = -1.0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = uniform_draw(random, -1.0, 1.0);
    lowest = std::min(lowest, u);
    highest = std::max(highest, u);
    uniform_sum += u;
    const double z = standard_normal_draw(random);
    normal_sum += z;
    normal_square_sum += z * z;
  }
  EXPECT_GE(lowest, -1.0);
  EXPECT_LT(highest, 1.0);
  EXPECT_NEAR(uniform_sum / kDraws, 0.0, 5.0 * 0.577 / std::sqrt(kDraws));
  EXPECT_NEAR(normal_sum / kDraws, 0.0, 5.0 / std::sqrt(kDraws));
  EXPECT_NEAR(normal_square_sum / kDraws, 1.0, 5.0 * std::sqrt(2.0) / std::sqrt(kDraws));
}

}  // namespace
}  // namespace uavbench::mujoco
