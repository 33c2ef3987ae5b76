#include "uavbench/env/obstacle_view.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {

ObstacleView::ObstacleView(int count, double far) : count_(count), far_(far) {
  if (count < 1) throw InputError("obstacle view: needs at least one cylinder, got " + std::to_string(count));
  if (!(far > 0.0) || !std::isfinite(far)) {
    throw InputError("obstacle view: the padding's clearance must be a positive number, got " + format_double(far));
  }
}

void ObstacleView::observe(const CollisionWorld& world, const UavState& state, double* out) const {
  world.clearances(state.x, state.y, state.z, &clearances_);
  const std::vector<Cylinder>& cylinders = world.obstacles();
  order_.resize(cylinders.size());
  std::iota(order_.begin(), order_.end(), 0);
  // Ties (two cylinders at the same clearance) go to the earlier one in the
  // scene, so that the view is the same on every machine.
  const int shown = std::min<int>(count_, static_cast<int>(order_.size()));
  std::partial_sort(order_.begin(), order_.begin() + shown, order_.end(), [&](int a, int b) {
    return clearances_[a] < clearances_[b] || (clearances_[a] == clearances_[b] && a < b);
  });
  for (int k = 0; k < count_; ++k) {
    double* block = out + k * kPerObstacle;
    if (k >= shown) {
      block[0] = far_;
      block[1] = 1.0;
      block[2] = 0.0;
      block[3] = 0.0;
      continue;
    }
    const Cylinder& c = cylinders[order_[k]];
    const double bearing = std::atan2(c.y - state.y, c.x - state.x) - state.psi;
    block[0] = std::min(clearances_[order_[k]], far_);
    block[1] = std::cos(bearing);
    block[2] = std::sin(bearing);
    block[3] = c.radius;
  }
}

}  // namespace uavbench
