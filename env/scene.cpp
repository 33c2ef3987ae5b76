#include "uavbench/env/scene.hpp"

#include <cmath>

#include "uavbench/env/reward.hpp"

namespace uavbench {

int Scene::max_steps() const {
  // The highest start altitude reaches the ground after this many steps.
  return static_cast<int>(std::ceil((start.z.hi - kGroundTolerance) / (kinematics.v2 * kinematics.dt))) + 1;
}

}  // namespace uavbench
