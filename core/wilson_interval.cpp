#include "uavbench/core/wilson_interval.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace uavbench {

RateInterval wilson_interval(int successes, int trials, double z) {
  if (trials < 0 || successes < 0 || successes > trials) {
    throw std::invalid_argument("wilson_interval: " + std::to_string(successes) + " successes of " +
                                std::to_string(trials) + " trials");
  }
  if (trials == 0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  // At 0 of n and n of n the bound is exactly 0 (1) on paper; keep it so
  // rather than a rounding step away.
  return {successes == 0 ? 0.0 : centre - half, successes == trials ? 1.0 : centre + half};
}

std::string wilson_interval_text(int successes, int trials, int decimals) {
  if (trials == 0) return "–";
  const RateInterval ci = wilson_interval(successes, trials);
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "[%.*f, %.*f]%%", decimals, 100.0 * ci.low, decimals, 100.0 * ci.high);
  return buffer;
}

}  // namespace uavbench
