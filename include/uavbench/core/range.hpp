#pragma once

#include <algorithm>
#include <cmath>

namespace uavbench {

// A closed interval; lo == hi is a fixed value.
struct Range {
  double lo = 0.0;
  double hi = 0.0;

  static Range fixed(double v) { return {v, v}; }
  bool is_fixed() const { return lo == hi; }
  double mid() const { return 0.5 * (lo + hi); }
  bool contains(double v) const { return v >= lo && v <= hi; }
  // Inside, give or take the rounding of a value written to a file and
  // read back: a fixed range accepts its value printed to 17 digits.
  bool contains_to_rounding(double v) const {
    const double tolerance = 1e-9 * (1.0 + std::max(std::abs(lo), std::abs(hi)));
    return v >= lo - tolerance && v <= hi + tolerance;
  }
  bool operator==(const Range&) const = default;
};

}  // namespace uavbench
