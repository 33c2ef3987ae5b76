#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "uavbench/core/count_of.hpp"

namespace uavbench::report {

// Mean and sample standard deviation over seeds; NaN entries (not measured)
// are left out and counted apart.
struct Summary {
  double mean = std::nan("");
  double std = 0.0;
  int n = 0;
};

inline Summary summarise(const std::vector<double>& values) {
  Summary s;
  double sum = 0.0;
  for (double v : values) {
    if (std::isnan(v)) continue;
    sum += v;
    ++s.n;
  }
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  if (s.n > 1) {
    // An explicit fused multiply-add: the same bits on every x86-64 (the
    // hardware instruction or glibc's exact fallback), where `squares += d * d`
    // is fused by the compiler only when it targets a CPU with FMA, so that
    // committed tables differed between builds. (std::fma is also what the
    // -march=native build that made the committed tables computed.)
    double squares = 0.0;
    for (double v : values) {
      if (std::isnan(v)) continue;
      const double d = v - s.mean;
      squares = std::fma(d, d, squares);
    }
    s.std = std::sqrt(squares / (s.n - 1));
  }
  return s;
}

// Median of the measured (non-NaN) values; NaN when there are none.
inline double median(std::vector<double> values) {
  std::erase_if(values, [](double v) { return std::isnan(v); });
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

inline std::string fixed(double value, int decimals) {
  if (std::isnan(value)) return "–";
  if (std::isinf(value)) return value > 0 ? "∞" : "−∞";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

using uavbench::count_of;

// "mean ± std" (just "mean" for a single seed), "–" when nothing was measured.
inline std::string plus_minus(const Summary& s, int decimals) {
  if (s.n == 0) return "–";
  if (s.n == 1 || std::isinf(s.mean)) return fixed(s.mean, decimals);
  return fixed(s.mean, decimals) + " ± " + fixed(s.std, decimals);
}

// plus_minus over `cells` seeds, saying "(n of N)" when only n of them had
// a value (a planner that found no path on some seeds), so that a mean over
// fewer seeds is not read as one over all.
inline std::string plus_minus_of(const Summary& s, std::size_t cells, int decimals) {
  const std::string text = plus_minus(s, decimals);
  if (s.n == 0 || static_cast<std::size_t>(s.n) == cells) return text;
  return text + " (" + std::to_string(s.n) + " of " + std::to_string(cells) + ")";
}

}  // namespace uavbench::report
