#pragma once

#include <cmath>

namespace uavbench::eval {

// A value with its first and second time derivatives, propagated exactly by
// the chain rule (forward-mode differentiation to second order). The
// backstepping controller needs eta_d' and eta_d'' of the desired attitude,
// which is a nonlinear function (asin, atan2) of the desired force; pushing
// the force's derivatives through that function with jets gives them without
// hand-expanding the chain rule or differencing noisy signals.
struct SecondOrderJet {
  double value = 0.0;
  double first = 0.0;   // d/dt
  double second = 0.0;  // d²/dt²

  static SecondOrderJet constant(double v) { return {v, 0.0, 0.0}; }
};

inline SecondOrderJet operator+(const SecondOrderJet& a, const SecondOrderJet& b) {
  return {a.value + b.value, a.first + b.first, a.second + b.second};
}
inline SecondOrderJet operator-(const SecondOrderJet& a, const SecondOrderJet& b) {
  return {a.value - b.value, a.first - b.first, a.second - b.second};
}
inline SecondOrderJet operator*(const SecondOrderJet& a, const SecondOrderJet& b) {
  return {a.value * b.value, a.first * b.value + a.value * b.first,
          a.second * b.value + 2.0 * a.first * b.first + a.value * b.second};
}
inline SecondOrderJet operator*(double s, const SecondOrderJet& a) { return {s * a.value, s * a.first, s * a.second}; }
inline SecondOrderJet operator/(const SecondOrderJet& a, const SecondOrderJet& b) {
  const double q = a.value / b.value;
  const double q1 = (a.first - q * b.first) / b.value;
  const double q2 = (a.second - 2.0 * q1 * b.first - q * b.second) / b.value;
  return {q, q1, q2};
}

// f(a) for a scalar function with derivatives f1 = f'(a), f2 = f''(a).
inline SecondOrderJet chain(const SecondOrderJet& a, double f, double f1, double f2) {
  return {f, f1 * a.first, f2 * a.first * a.first + f1 * a.second};
}
inline SecondOrderJet sin(const SecondOrderJet& a) {
  return chain(a, std::sin(a.value), std::cos(a.value), -std::sin(a.value));
}
inline SecondOrderJet cos(const SecondOrderJet& a) {
  return chain(a, std::cos(a.value), -std::sin(a.value), -std::cos(a.value));
}
inline SecondOrderJet sqrt(const SecondOrderJet& a) {
  const double r = std::sqrt(a.value);
  return chain(a, r, 0.5 / r, -0.25 / (r * a.value));
}
// Valid for |a| < 1 (the controller keeps the tilt below its limit).
inline SecondOrderJet asin(const SecondOrderJet& a) {
  const double one_minus = 1.0 - a.value * a.value;
  const double root = std::sqrt(one_minus);
  return chain(a, std::asin(a.value), 1.0 / root, a.value / (one_minus * root));
}
// atan2(y, x): theta' = (x y' - y x') / (x² + y²), differentiated once more.
inline SecondOrderJet atan2(const SecondOrderJet& y, const SecondOrderJet& x) {
  const double d = x.value * x.value + y.value * y.value;
  const double n = x.value * y.first - y.value * x.first;
  const double n1 = x.value * y.second - y.value * x.second;  // the x' y' terms cancel
  const double d1 = 2.0 * (x.value * x.first + y.value * y.first);
  return {std::atan2(y.value, x.value), n / d, (n1 * d - n * d1) / (d * d)};
}

}  // namespace uavbench::eval
