#include "uavbench/eval/tracking/quintic_spline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>


namespace uavbench::eval {

namespace {

// Every row couples at most 4 unknowns on either side of the diagonal (the
// end-derivative rows included).
constexpr Eigen::Index kBandwidth = 4;

// Gaussian elimination with partial pivoting restricted to a band of `band`
// below and above the diagonal (pivoting widens the upper band to 2 band):
// O(N band²) for the spline's N + 4 unknowns.
Eigen::MatrixXd solve_banded(Eigen::MatrixXd a, Eigen::MatrixXd b, Eigen::Index band) {
  const Eigen::Index n = a.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index last_row = std::min(n - 1, i + band);
    const Eigen::Index last_col = std::min(n - 1, i + 2 * band);
    Eigen::Index pivot = i;
    for (Eigen::Index r = i + 1; r <= last_row; ++r) {
      if (std::abs(a(r, i)) > std::abs(a(pivot, i))) pivot = r;
    }
    if (a(pivot, i) == 0.0) throw std::runtime_error("UniformQuinticSpline: singular interpolation system");
    if (pivot != i) {
      a.row(i).swap(a.row(pivot));
      b.row(i).swap(b.row(pivot));
    }
    for (Eigen::Index r = i + 1; r <= last_row; ++r) {
      const double factor = a(r, i) / a(i, i);
      if (factor == 0.0) continue;
      for (Eigen::Index c = i; c <= last_col; ++c) a(r, c) -= factor * a(i, c);
      for (Eigen::Index c = 0; c < b.cols(); ++c) b(r, c) -= factor * b(i, c);
    }
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    const Eigen::Index last_col = std::min(n - 1, i + 2 * band);
    for (Eigen::Index c = 0; c < b.cols(); ++c) {
      double sum = b(i, c);
      for (Eigen::Index k = i + 1; k <= last_col; ++k) sum -= a(i, k) * b(k, c);
      b(i, c) = sum / a(i, i);
    }
  }
  return b;
}

}  // namespace

double UniformQuinticSpline::cardinal_basis(double x, int order) {
  if (!(x > 0.0 && x < 6.0)) return 0.0;
  // B5 is symmetric about 3; evaluating on [0, 3] keeps the truncated-power
  // sum free of large cancelling terms. d^r/dx^r B5(x) = (-1)^r B5^(r)(6 - x).
  double sign = 1.0;
  if (x > 3.0) {
    x = 6.0 - x;
    if (order % 2 == 1) sign = -1.0;
  }
  // B5(x) = (1/120) sum_j (-1)^j C(6, j) (x - j)_+^5 (de Boor, ch. IX).
  static constexpr double kBinomial[7] = {1, 6, 15, 20, 15, 6, 1};
  static constexpr double kFalling[5] = {1, 5, 20, 60, 120};  // 5!/(5-r)!
  const int power = 5 - order;
  double sum = 0.0;
  for (int j = 0; j <= 3 && x > j; ++j) {
    sum += (j % 2 == 0 ? 1.0 : -1.0) * kBinomial[j] * std::pow(x - j, power);
  }
  return sign * kFalling[order] * sum / 120.0;
}

UniformQuinticSpline::UniformQuinticSpline(double t0, double h, const Eigen::MatrixXd& samples,
                                           const Eigen::RowVectorXd& first_at_start,
                                           const Eigen::RowVectorXd& second_at_start,
                                           const Eigen::RowVectorXd& first_at_end,
                                           const Eigen::RowVectorXd& second_at_end)
    : t0_(t0), h_(h), sample_count_(samples.rows()) {
  const Eigen::Index n = samples.rows();
  const Eigen::Index d = samples.cols();
  if (n < 2) throw std::invalid_argument("UniformQuinticSpline: needs at least 2 samples");
  if (!(h > 0.0)) throw std::invalid_argument("UniformQuinticSpline: needs a spacing h > 0");
  for (const auto* row : {&first_at_start, &second_at_start, &first_at_end, &second_at_end}) {
    if (row->size() != d) throw std::invalid_argument("UniformQuinticSpline: end derivative of the wrong size");
  }
  // Unknown j = 0..n+3 is c_{j-2}; at knot k the basis of c_m is B5(k - m + 3).
  const Eigen::Index unknowns = n + 4;
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(unknowns, unknowns);
  Eigen::MatrixXd rhs(unknowns, d);
  auto add_row = [&](Eigen::Index row, double knot, int order) {
    const double scale = std::pow(h, -order);
    const auto k = static_cast<Eigen::Index>(std::floor(knot));
    for (Eigen::Index m = k - 3; m <= k + 3; ++m) {
      const double b = cardinal_basis(knot - static_cast<double>(m) + 3.0, order);
      if (b != 0.0 && m + 2 >= 0 && m + 2 < unknowns) system(row, m + 2) = b * scale;
    }
  };
  const double last = static_cast<double>(n - 1);
  add_row(0, 0.0, 1);
  rhs.row(0) = first_at_start;
  add_row(1, 0.0, 2);
  rhs.row(1) = second_at_start;
  for (Eigen::Index k = 0; k < n; ++k) {
    add_row(k + 2, static_cast<double>(k), 0);
    rhs.row(k + 2) = samples.row(k);
  }
  add_row(n + 2, last, 1);
  rhs.row(n + 2) = first_at_end;
  add_row(n + 3, last, 2);
  rhs.row(n + 3) = second_at_end;
  control_points_ = solve_banded(system, rhs, kBandwidth);
}

Eigen::RowVectorXd UniformQuinticSpline::evaluate(double t, int order) const {
  if (order < 0 || order > 4) throw std::invalid_argument("UniformQuinticSpline::evaluate: order must be 0..4");
  const double last = static_cast<double>(sample_count_ - 1);
  const double x = std::clamp((t - t0_) / h_, 0.0, last);
  const auto k = std::min(static_cast<Eigen::Index>(std::floor(x)), sample_count_ - 2);
  Eigen::RowVectorXd value = Eigen::RowVectorXd::Zero(control_points_.cols());
  for (Eigen::Index m = k - 2; m <= k + 3; ++m) {
    const double b = cardinal_basis(x - static_cast<double>(m) + 3.0, order);
    if (b != 0.0) value += b * control_points_.row(m + 2);
  }
  return value * std::pow(h_, -order);
}

}  // namespace uavbench::eval
