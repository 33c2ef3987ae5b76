#include "uavbench/env/collision_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

namespace uavbench {

namespace {

// Cylinders reach this far below the ground and above the top altitude, so
// that the body sphere can never slip under or over one.
constexpr double kCylinderOverhang = 1.0;

}  // namespace

struct CollisionWorld::Fcl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::unique_ptr<fcl::CollisionObjectd> body;

  void move_body(double x, double y, double z) {
    body->setTranslation(fcl::Vector3d(x, y, z));
    // FCL caches the world AABB; without this the broadphase culls against
    // the previous position.
    body->computeAABB();
  }
};

CollisionWorld::CollisionWorld(const std::vector<Cylinder>& obstacles, double body_radius, double top_altitude)
    : obstacles_(obstacles), body_radius_(body_radius), top_altitude_(top_altitude), fcl_(std::make_unique<Fcl>()) {
  const double bottom = -kCylinderOverhang;
  const double top = top_altitude + kCylinderOverhang;
  std::vector<fcl::CollisionObjectd*> registered;
  for (const Cylinder& c : obstacles_) {
    auto shape = std::make_shared<fcl::Cylinderd>(c.radius, top - bottom);
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translation() = fcl::Vector3d(c.x, c.y, 0.5 * (bottom + top));
    auto object = std::make_unique<fcl::CollisionObjectd>(shape, pose);
    object->computeAABB();
    registered.push_back(object.get());
    fcl_->obstacles.push_back(std::move(object));
  }
  fcl_->manager.registerObjects(registered);
  fcl_->manager.setup();
  fcl_->body = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(body_radius_));
}

CollisionWorld::CollisionWorld(const Scene& scene)
    : CollisionWorld(scene.obstacles, scene.body_radius, std::max(scene.bounds.z.hi, scene.start.z.hi)) {}

CollisionWorld::CollisionWorld(const CollisionWorld& other)
    : CollisionWorld(other.obstacles_, other.body_radius_, other.top_altitude_) {}

CollisionWorld& CollisionWorld::operator=(const CollisionWorld& other) {
  if (this != &other) *this = CollisionWorld(other);
  return *this;
}

CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;
CollisionWorld::~CollisionWorld() = default;

bool CollisionWorld::collides(double x, double y, double z) const {
  if (obstacles_.empty()) return false;
  fcl_->move_body(x, y, z);
  fcl::DefaultCollisionData<double> data;
  fcl_->manager.collide(fcl_->body.get(), &data, fcl::DefaultCollisionFunction<double>);
  return data.result.isCollision();
}

double CollisionWorld::clearance(double x, double y, double z) const {
  if (obstacles_.empty()) return std::numeric_limits<double>::infinity();
  fcl_->move_body(x, y, z);
  fcl::DefaultDistanceData<double> data;
  fcl_->manager.distance(fcl_->body.get(), &data, fcl::DefaultDistanceFunction<double>);
  // FCL's sphere-cylinder distance is unsigned: overlap comes back as -1.
  return std::max(0.0, data.result.min_distance);
}

void CollisionWorld::clearances(double x, double y, double z, std::vector<double>* out) const {
  out->resize(obstacles_.size());
  fcl_->move_body(x, y, z);
  const fcl::DistanceRequestd request;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    fcl::DistanceResultd result;
    fcl::distance(fcl_->obstacles[i].get(), fcl_->body.get(), request, result);
    (*out)[i] = std::max(0.0, result.min_distance);  // overlap comes back as -1, as in clearance()
  }
}

bool CollisionWorld::motion_valid(const UavState& from, const UavState& to, double resolution) const {
  if (obstacles_.empty()) return true;
  const double length = std::hypot(to.x - from.x, to.y - from.y, to.z - from.z);
  const int segments = std::max(1, static_cast<int>(std::ceil(length / resolution)));
  for (int i = 0; i <= segments; ++i) {
    const double a = static_cast<double>(i) / segments;
    if (collides(from.x + a * (to.x - from.x), from.y + a * (to.y - from.y), from.z + a * (to.z - from.z))) {
      return false;
    }
  }
  return true;
}

}  // namespace uavbench
