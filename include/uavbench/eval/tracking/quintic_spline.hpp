#pragma once

#include <Eigen/Core>

namespace uavbench::eval {

// Interpolating quintic spline on uniformly spaced samples, C4 everywhere:
// s(t) = sum_m c_m B5((t - t0)/h - m + 3), with B5 the cardinal quintic
// B-spline on [0, 6] (de Boor, "A Practical Guide to Splines", ch. IX).
// The N + 4 control points solve the N interpolation conditions s(t_k) =
// y_k plus four end conditions: the first and second derivatives given at
// both ends ("clamped"). Each column of the sample matrix is one
// independent component (x, y, z, yaw).
class UniformQuinticSpline {
 public:
  // samples: N x D values at t0 + k h (N >= 2); the end derivatives are
  // 1 x D rows. Throws std::invalid_argument for N < 2 or h <= 0.
  UniformQuinticSpline(double t0, double h, const Eigen::MatrixXd& samples, const Eigen::RowVectorXd& first_at_start,
                       const Eigen::RowVectorXd& second_at_start, const Eigen::RowVectorXd& first_at_end,
                       const Eigen::RowVectorXd& second_at_end);

  double start_time() const { return t0_; }
  double end_time() const { return t0_ + h_ * static_cast<double>(sample_count_ - 1); }
  int dimension() const { return static_cast<int>(control_points_.cols()); }

  // d^order s / dt^order at t (order 0..4), clamped to the spline's span.
  Eigen::RowVectorXd evaluate(double t, int order) const;

  // d^order B5 / dx^order (order 0..4); zero outside (0, 6).
  static double cardinal_basis(double x, int order);

 private:
  double t0_;
  double h_;
  Eigen::Index sample_count_;
  Eigen::MatrixXd control_points_;  // (N + 4) x D, row j is c_{j-2}
};

}  // namespace uavbench::eval
