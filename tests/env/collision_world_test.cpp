#include "uavbench/env/collision_world.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace uavbench {
namespace {

// FCL's sphere-cylinder distance is closed-form; it should agree with the
// analytic point-to-circle distance to near machine precision.
constexpr double kDistanceTolerance = 1e-6;

double analytic_clearance(const std::vector<Cylinder>& obstacles, double body_radius, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  for (const Cylinder& o : obstacles) {
    best = std::min(best, std::hypot(x - o.x, y - o.y) - o.radius - body_radius);
  }
  return std::max(0.0, best);
}

std::vector<Cylinder> grid_obstacles(int per_side, double spacing, double radius) {
  std::vector<Cylinder> obstacles;
  for (int i = 0; i < per_side; ++i) {
    for (int j = 0; j < per_side; ++j) obstacles.push_back({spacing * (i + 1), spacing * (j + 1), radius});
  }
  return obstacles;
}

TEST(CollisionWorldTest, ClearanceMatchesAnalyticDistanceAtRandomPoints) {
  const std::vector<Cylinder> obstacles = grid_obstacles(3, 5.0, 1.0);
  const CollisionWorld world(obstacles, 0.1, 10.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-2.0, 22.0), z(0.0, 10.0);
  int in_contact = 0;
  for (int i = 0; i < 2000; ++i) {
    const double px = xy(rng), py = xy(rng), pz = z(rng);
    const double expected = analytic_clearance(obstacles, 0.1, px, py);
    ASSERT_NEAR(world.clearance(px, py, pz), expected, kDistanceTolerance) << "at (" << px << ", " << py << ")";
    ASSERT_EQ(world.collides(px, py, pz), expected <= 0.0) << "at (" << px << ", " << py << ")";
    in_contact += expected <= 0.0;
  }
  EXPECT_GT(in_contact, 10);  // the sample really tested both sides
}

TEST(CollisionWorldTest, ContactStartsAtRadiusPlusBodyRadius) {
  const CollisionWorld world({{0.0, 0.0, 1.0}}, 0.25, 10.0);
  EXPECT_TRUE(world.collides(1.2499, 0.0, 5.0));
  EXPECT_FALSE(world.collides(1.2501, 0.0, 5.0));
  EXPECT_NEAR(world.clearance(2.25, 0.0, 5.0), 1.0, kDistanceTolerance);
}

TEST(CollisionWorldTest, CylindersReachFromBelowTheGroundToAboveTheTop) {
  const CollisionWorld world({{0.0, 0.0, 1.0}}, 0.1, 10.0);
  EXPECT_TRUE(world.collides(0.5, 0.0, 0.0));
  EXPECT_TRUE(world.collides(0.5, 0.0, 10.0));
}

TEST(CollisionWorldTest, EmptyWorldNeverCollidesAndHasInfiniteClearance) {
  const CollisionWorld world({}, 0.1, 10.0);
  EXPECT_FALSE(world.collides(0.0, 0.0, 1.0));
  EXPECT_TRUE(std::isinf(world.clearance(0.0, 0.0, 1.0)));
}

TEST(CollisionWorldTest, MotionValidationCatchesAnObstacleBetweenTwoFreeStates) {
  const CollisionWorld world({{5.0, 0.0, 0.5}}, 0.1, 10.0);
  const UavState a{3.0, 0.0, 5.0, 0.0, 0.0}, b{7.0, 0.0, 5.0, 0.0, 0.0}, c{3.0, 3.0, 5.0, 0.0, 0.0};
  EXPECT_FALSE(world.collides(a));
  EXPECT_FALSE(world.collides(b));
  EXPECT_FALSE(world.motion_valid(a, b, 0.05));
  EXPECT_TRUE(world.motion_valid(a, c, 0.05));
  // A resolution coarser than the obstacle skips it: resolution matters.
  EXPECT_TRUE(world.motion_valid(a, b, 4.0));
}

TEST(CollisionWorldTest, BroadphaseAgreesWithAnalyticOnFourHundredObstacles) {
  const std::vector<Cylinder> obstacles = grid_obstacles(20, 1.5, 0.4);
  const CollisionWorld world(obstacles, 0.1, 10.0);
  EXPECT_EQ(world.obstacle_count(), 400u);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(0.0, 32.0);
  for (int i = 0; i < 500; ++i) {
    const double px = xy(rng), py = xy(rng);
    ASSERT_NEAR(world.clearance(px, py, 5.0), analytic_clearance(obstacles, 0.1, px, py), kDistanceTolerance);
  }
}

TEST(CollisionWorldTest, CopiesAreIndependent) {
  CollisionWorld original({{0.0, 0.0, 1.0}}, 0.1, 10.0);
  const CollisionWorld copy = original;
  original = CollisionWorld({}, 0.1, 10.0);
  EXPECT_TRUE(copy.collides(0.0, 0.0, 5.0));
  EXPECT_FALSE(original.collides(0.0, 0.0, 5.0));
}

}  // namespace
}  // namespace uavbench
