#pragma once

namespace uavbench {

// A closed interval; lo == hi is a fixed value.
struct Range {
  double lo = 0.0;
  double hi = 0.0;

  static Range fixed(double v) { return {v, v}; }
  bool is_fixed() const { return lo == hi; }
  double mid() const { return 0.5 * (lo + hi); }
  bool operator==(const Range&) const = default;
};

}  // namespace uavbench
