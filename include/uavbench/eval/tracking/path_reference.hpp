#pragma once

#include <memory>

#include "uavbench/env/path.hpp"
#include "uavbench/eval/tracking/quintic_spline.hpp"
#include "uavbench/eval/tracking/reference.hpp"

namespace uavbench::eval {

// The smooth reference (p_d, psi_d)(t) through the samples of any Path
// (docs/hexarotor.md, "Reference"): a clamped quintic spline through
// every sample's (x, y, z) and its unwrapped yaw, C4 so that the cascade
// controller's attitude feed-forward (which needs p_d'''') is continuous.
// The end conditions are the first and second derivatives, at each end, of
// the polynomial through the six samples nearest that end. They are
// consistent with the samples; the kinematic model's own derivatives
// (x' = v1 cos psi, psi'' = tau) are not, because its Euler step moves
// along psi_k for a whole step, so the chord through two samples points
// along psi at mid-step, not at the sample: forcing psi'(t0) = psi_dot_0
// made the spline wiggle inside the first step.
class PathReference final : public Reference {
 public:
  // Throws InputError when the path has fewer than 2 samples, non-finite
  // values, or time stamps that are not evenly spaced.
  explicit PathReference(const Path& path);

  const UniformQuinticSpline& spline() const { return spline_; }

 private:
  void DoEvaluate(double t, ReferencePoint* point) const override;

  UniformQuinticSpline spline_;
};

// Yaw angles made continuous: each step is the wrapped difference to the
// previous one, so that a path which wraps psi into (-pi, pi] is not
// turned into a spline through a 2 pi jump.
Eigen::VectorXd unwrap_angles(const Eigen::VectorXd& angles);

// Wraps an angle into (-pi, pi].
double wrap_angle(double angle);

}  // namespace uavbench::eval
