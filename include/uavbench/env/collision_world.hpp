#pragma once

#include <memory>
#include <vector>

#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_state.hpp"

namespace uavbench {

// The one collision checker of the project, on FCL: obstacles are cylinders
// in a broadphase manager, the UAV body is a sphere. Used by the
// environment (collision flags), the planners (state and motion validity)
// and the evaluation harness (clearance, tracked-vehicle collisions).
//
// Queries are const but reuse one FCL query object, so one world must not
// be queried from two threads at once; give each thread its own copy.
class CollisionWorld {
 public:
  CollisionWorld(const std::vector<Cylinder>& obstacles, double body_radius, double top_altitude);
  explicit CollisionWorld(const Scene& scene);
  CollisionWorld(const CollisionWorld& other);
  CollisionWorld& operator=(const CollisionWorld& other);
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  ~CollisionWorld();

  // True when the body sphere at (x, y, z) touches any obstacle.
  bool collides(double x, double y, double z) const;
  bool collides(const UavState& s) const { return collides(s.x, s.y, s.z); }

  // FCL distance between the body sphere and the nearest obstacle; 0 in
  // contact, +infinity without obstacles.
  double clearance(double x, double y, double z) const;
  double clearance(const UavState& s) const { return clearance(s.x, s.y, s.z); }

  // clearance() to each obstacle in turn, in the order of the cylinders
  // given: `out` gets obstacle_count() distances (0 in contact).
  void clearances(double x, double y, double z, std::vector<double>* out) const;

  // Checks the straight segment between two states at points no more than
  // `resolution` apart (both ends included). Planners use it with a
  // resolution finer than one environment step.
  bool motion_valid(const UavState& from, const UavState& to, double resolution) const;

  std::size_t obstacle_count() const { return obstacles_.size(); }
  const std::vector<Cylinder>& obstacles() const { return obstacles_; }
  double body_radius() const { return body_radius_; }

 private:
  struct Fcl;  // FCL objects, kept out of this header
  std::vector<Cylinder> obstacles_;
  double body_radius_;
  double top_altitude_;
  std::unique_ptr<Fcl> fcl_;
};

}  // namespace uavbench
