#pragma once

// The 95% Wilson score interval of a rate of k successes in n trials
// (Wilson 1927; docs/generalisation.md, "Statistics"): the one interval the
// project puts beside every clean-landing rate. Unlike the normal
// approximation p ± 1.96 sqrt(p(1-p)/n) it stays inside [0, 1] and does not
// shrink to a point at 0 of n or n of n, which are common here (a planner
// that lands every query, a learner that lands none).

#include <string>

namespace uavbench {

struct RateInterval {
  double low = 0.0;
  double high = 0.0;
};

// z of the two-sided 95% interval: the 0.975 quantile of the standard normal.
inline constexpr double kWilsonZ95 = 1.959963984540054;

// The interval of `successes` of `trials`; NaN bounds when trials is 0.
// Throws std::invalid_argument when successes is outside [0, trials].
RateInterval wilson_interval(int successes, int trials, double z = kWilsonZ95);

// "[25.0, 32.2]%" at `decimals` decimals; "–" when trials is 0.
std::string wilson_interval_text(int successes, int trials, int decimals);

}  // namespace uavbench
