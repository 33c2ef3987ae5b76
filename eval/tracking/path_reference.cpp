#include "uavbench/eval/tracking/path_reference.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench::eval {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Relative tolerance on the spacing of time stamps: CSV round trips are
// exact, but a producer may accumulate t += dt.
constexpr double kSpacingTolerance = 1e-6;

// First and second derivative at x = 0 of the polynomial through
// (x_j, y_j), j < m, with nodes x_j = j (or -j) in units of the spacing h:
// L_j(x) = prod_{k != j} (x - x_k) / (x_j - x_k), expanded to coefficients.
void end_derivatives(const Eigen::MatrixXd& samples, bool at_start, double h, Eigen::RowVectorXd* first,
                     Eigen::RowVectorXd* second) {
  const Eigen::Index n = samples.rows();
  const int m = static_cast<int>(std::min<Eigen::Index>(n, 6));
  const double direction = at_start ? 1.0 : -1.0;
  first->setZero(samples.cols());
  second->setZero(samples.cols());
  for (int j = 0; j < m; ++j) {
    double coefficients[6] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0};  // of L_j, lowest degree first
    double denominator = 1.0;
    int degree = 0;
    for (int k = 0; k < m; ++k) {
      if (k == j) continue;
      const double node = direction * k;
      for (int d = degree + 1; d >= 1; --d) coefficients[d] = coefficients[d - 1] - node * coefficients[d];
      coefficients[0] *= -node;
      ++degree;
      denominator *= direction * j - node;
    }
    const Eigen::RowVectorXd y = samples.row(at_start ? j : n - 1 - j);
    *first += (coefficients[1] / denominator / h) * y;
    *second += (2.0 * coefficients[2] / denominator / (h * h)) * y;
  }
}

UniformQuinticSpline make_spline(const Path& path) {
  const auto n = static_cast<Eigen::Index>(path.size());
  if (n < 2) throw InputError("path: needs at least 2 samples to build a reference, got " + std::to_string(n));
  const double t0 = path.samples.front().t;
  const double h = (path.samples.back().t - t0) / static_cast<double>(n - 1);
  if (!(std::isfinite(h) && h > 0.0)) throw InputError("path: time stamps must increase");
  Eigen::MatrixXd samples(n, 4);
  Eigen::VectorXd yaw(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const PathSample& s = path.samples[static_cast<std::size_t>(i)];
    for (double v : {s.t, s.state.x, s.state.y, s.state.z, s.state.psi}) {
      if (!std::isfinite(v)) throw InputError("path: sample " + std::to_string(i) + " has a non-finite value");
    }
    if (std::abs(s.t - (t0 + h * static_cast<double>(i))) > kSpacingTolerance * std::max(1.0, h * static_cast<double>(n))) {
      throw InputError("path: sample " + std::to_string(i) + " at t = " + format_double(s.t) +
                       " breaks the even spacing of " + format_double(h) + " s that a reference needs");
    }
    samples.row(i) << s.state.x, s.state.y, s.state.z, 0.0;
    yaw[i] = s.state.psi;
  }
  samples.col(3) = unwrap_angles(yaw);
  Eigen::RowVectorXd first_at_start, second_at_start, first_at_end, second_at_end;
  end_derivatives(samples, true, h, &first_at_start, &second_at_start);
  end_derivatives(samples, false, h, &first_at_end, &second_at_end);
  return UniformQuinticSpline(t0, h, samples, first_at_start, second_at_start, first_at_end, second_at_end);
}

}  // namespace

double wrap_angle(double angle) {
  double a = std::remainder(angle, 2.0 * kPi);  // [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

Eigen::VectorXd unwrap_angles(const Eigen::VectorXd& angles) {
  Eigen::VectorXd out = angles;
  for (Eigen::Index i = 1; i < angles.size(); ++i) out[i] = out[i - 1] + wrap_angle(angles[i] - angles[i - 1]);
  return out;
}

PathReference::PathReference(const Path& path)
    : Reference(path.empty() ? 0.0 : path.samples.front().t, path.empty() ? 0.0 : path.samples.back().t),
      spline_(make_spline(path)) {}

void PathReference::DoEvaluate(double t, ReferencePoint* point) const {
  point->t = t;
  Eigen::RowVectorXd d[5];
  for (int order = 0; order <= 4; ++order) d[order] = spline_.evaluate(t, order);
  point->position = d[0].head<3>().transpose();
  point->velocity = d[1].head<3>().transpose();
  point->acceleration = d[2].head<3>().transpose();
  point->jerk = d[3].head<3>().transpose();
  point->snap = d[4].head<3>().transpose();
  point->yaw = d[0][3];
  point->yaw_rate = d[1][3];
  point->yaw_acceleration = d[2][3];
}

}  // namespace uavbench::eval
