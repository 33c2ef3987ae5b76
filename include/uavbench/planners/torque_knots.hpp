#pragma once

#include <vector>

namespace uavbench {

// A coarse control parameterisation for direct shooting: K knot values,
// spread evenly over the steps 0..T-1 and joined by straight lines, give one
// torque per step. With K = 0 (or K >= T) every step is its own variable.
//
// Linear interpolation is a convex combination of neighbouring knots, so
// knots inside [tau_min, tau_max] give torques inside it too: the box
// bounds of the decision vector are the torque bounds, as the solvers need.
// Derivative-free solvers (COBYLA) scale badly with the dimension, which is
// what the knots are for (issue 4: about 20 knots instead of 200 steps).
class TorqueKnots {
 public:
  TorqueKnots(int steps, int knots);

  int steps() const { return steps_; }
  // Length of the decision vector: the knot count, or `steps` when per step.
  int variables() const { return variables_; }
  bool per_step() const { return variables_ == steps_; }

  // tau[t] for t = 0..steps-1 from the knot values u (size variables()).
  void expand(const double* u, double* tau) const;
  // Chain rule through expand(): grad_u = Phi^T grad_tau, with Phi the
  // (steps x variables) interpolation matrix.
  void pull_back(const double* grad_tau, double* grad_u) const;
  // Knot values that reproduce a per-step torque sequence at the knot
  // times (missing steps are 0); exact when per step.
  std::vector<double> fit(const std::vector<double>& torques) const;

 private:
  // Step t lies between knot left_[t] and left_[t] + 1 with weight
  // weight_[t] on the right one.
  int steps_;
  int variables_;
  std::vector<int> left_;
  std::vector<double> weight_;
};

}  // namespace uavbench
