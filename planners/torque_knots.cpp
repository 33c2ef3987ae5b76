#include "uavbench/planners/torque_knots.hpp"

#include <algorithm>
#include <cmath>

#include "uavbench/core/error.hpp"

namespace uavbench {

TorqueKnots::TorqueKnots(int steps, int knots) : steps_(steps) {
  if (steps < 1) throw InputError("torque knots: need at least one step, got " + std::to_string(steps));
  if (knots < 0 || knots == 1) throw InputError("torque knots: need 0 (one per step) or at least 2 knots, got " +
                                                std::to_string(knots));
  variables_ = (knots == 0 || knots >= steps) ? steps : knots;
  if (per_step()) return;
  left_.resize(steps_);
  weight_.resize(steps_);
  // Knot k sits at step k (T-1)/(K-1): the first on step 0, the last on T-1.
  const double spacing = static_cast<double>(steps_ - 1) / (variables_ - 1);
  for (int t = 0; t < steps_; ++t) {
    const double position = t / spacing;
    const int left = std::min(static_cast<int>(std::floor(position)), variables_ - 2);
    left_[t] = left;
    weight_[t] = position - left;
  }
}

void TorqueKnots::expand(const double* u, double* tau) const {
  if (per_step()) {
    std::copy(u, u + steps_, tau);
    return;
  }
  for (int t = 0; t < steps_; ++t) tau[t] = (1.0 - weight_[t]) * u[left_[t]] + weight_[t] * u[left_[t] + 1];
}

void TorqueKnots::pull_back(const double* grad_tau, double* grad_u) const {
  if (per_step()) {
    std::copy(grad_tau, grad_tau + steps_, grad_u);
    return;
  }
  std::fill(grad_u, grad_u + variables_, 0.0);
  for (int t = 0; t < steps_; ++t) {
    grad_u[left_[t]] += (1.0 - weight_[t]) * grad_tau[t];
    grad_u[left_[t] + 1] += weight_[t] * grad_tau[t];
  }
}

std::vector<double> TorqueKnots::fit(const std::vector<double>& torques) const {
  auto torque_at = [&](int t) { return t < static_cast<int>(torques.size()) ? torques[t] : 0.0; };
  std::vector<double> u(variables_);
  if (per_step()) {
    for (int t = 0; t < steps_; ++t) u[t] = torque_at(t);
    return u;
  }
  const double spacing = static_cast<double>(steps_ - 1) / (variables_ - 1);
  for (int k = 0; k < variables_; ++k) {
    // Knot times fall between steps; interpolate the sequence there.
    const double time = k * spacing;
    const int before = static_cast<int>(std::floor(time));
    const double a = time - before;
    u[k] = (1.0 - a) * torque_at(before) + a * torque_at(before + 1);
  }
  return u;
}

}  // namespace uavbench
