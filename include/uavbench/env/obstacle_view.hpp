#pragma once

// What a policy may see of the cylinders (issue 47, point 2; opt-in, the
// paper's observation has none of it): the `count` cylinders nearest to
// the vehicle, nearest first, each as four numbers
//
//   clearance [m]            FCL's distance from the body sphere to the
//                            cylinder (CollisionWorld, the checker that
//                            scores the flight; 0 in contact),
//   cos b, sin b             b: the bearing of the cylinder's axis from the
//                            vehicle's heading, counter-clockwise (the
//                            nearest point of a vertical cylinder lies on
//                            that line, so it is the bearing of the surface),
//   radius [m].
//
// With fewer cylinders than `count` the rest are padding: clearance
// `far`, bearing 0 (cos 1, sin 0), radius 0, as a cylinder of no size out
// of reach. The block depends on the state alone, not on the goal, so a
// hindsight relabelling keeps it as it is.

#include <vector>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/uav_state.hpp"

namespace uavbench {

class ObstacleView {
 public:
  static constexpr int kPerObstacle = 4;

  // `count` >= 1 cylinders, padding at clearance `far` > 0 [m].
  ObstacleView(int count, double far);

  int size() const { return count_ * kPerObstacle; }

  // size() numbers of the view from `state` into `out`.
  void observe(const CollisionWorld& world, const UavState& state, double* out) const;

 private:
  int count_;
  double far_;
  // Scratch, reused so that a step allocates nothing; one view per thread.
  mutable std::vector<double> clearances_;
  mutable std::vector<int> order_;
};

}  // namespace uavbench
