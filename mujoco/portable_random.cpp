#include "uavbench/mujoco/portable_random.hpp"

#include <cmath>
#include <numbers>

namespace uavbench::mujoco {
namespace {

// [0, 1) in steps of 2^-53: every value is a double exactly.
double unit_draw(std::mt19937_64& random) { return static_cast<double>(random() >> 11) * 0x1.0p-53; }

}  // namespace

double uniform_draw(std::mt19937_64& random, double low, double high) {
  return low + (high - low) * unit_draw(random);
}

double standard_normal_draw(std::mt19937_64& random) {
  // 1 - u lies in (0, 1], so the logarithm is finite.
  const double radius_draw = 1.0 - unit_draw(random);
  const double angle_draw = unit_draw(random);
  return std::sqrt(-2.0 * std::log(radius_draw)) * std::cos(2.0 * std::numbers::pi * angle_draw);
}

}  // namespace uavbench::mujoco
