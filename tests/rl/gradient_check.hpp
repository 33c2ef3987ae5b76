#pragma once

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "uavbench/rl/nn/tensor.hpp"

namespace uavbench::rl::testing {

// Central finite differences in float32: with a step of 1e-3 the rounding
// of float losses (~1e-7 relative) stays near 1e-4, so analytic and numeric
// gradients agree to a few 1e-3 unless the analytic one is wrong.
inline constexpr float kFiniteDifferenceStep = 1e-3f;
inline constexpr double kGradientAbsoluteTolerance = 2e-3;
inline constexpr double kGradientRelativeTolerance = 2e-2;

// Compares analytic[i] with (loss(p_i + h) - loss(p_i - h)) / 2h for every
// entry of `parameters`; `valid` (optional) may veto an entry whose
// perturbation crosses a kink (a ReLU switching), where central differences
// do not estimate the derivative. Returns the number of entries checked.
inline int expect_gradient_matches(const std::string& what, Vector& parameters, const Vector& analytic,
                                   const std::function<double()>& loss,
                                   const std::function<bool()>& valid = nullptr) {
  int checked = 0;
  for (Eigen::Index i = 0; i < parameters.size(); ++i) {
    const float saved = parameters[i];
    parameters[i] = saved + kFiniteDifferenceStep;
    const double plus = loss();
    const bool plus_valid = !valid || valid();
    parameters[i] = saved - kFiniteDifferenceStep;
    const double minus = loss();
    const bool minus_valid = !valid || valid();
    parameters[i] = saved;
    if (!plus_valid || !minus_valid) continue;
    const double numeric = (plus - minus) / (2.0 * kFiniteDifferenceStep);
    const double tolerance = kGradientAbsoluteTolerance + kGradientRelativeTolerance * std::abs(numeric);
    EXPECT_NEAR(analytic[i], numeric, tolerance) << what << " entry " << i;
    ++checked;
  }
  loss();  // leave the caches as they were for the unperturbed parameters
  return checked;
}

}  // namespace uavbench::rl::testing
