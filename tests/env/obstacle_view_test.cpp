#include "uavbench/env/obstacle_view.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"

namespace uavbench {
namespace {

// FCL's sphere-cylinder distance is closed-form: it agrees with the
// analytic one to near machine precision.
constexpr double kTolerance = 1e-6;

UavState at(double x, double y, double psi) {
  UavState s;
  s.x = x;
  s.y = y;
  s.z = 5.0;
  s.psi = psi;
  return s;
}

std::vector<double> view_of(const CollisionWorld& world, const UavState& s, int count, double far = 50.0) {
  const ObstacleView view(count, far);
  std::vector<double> out(view.size(), std::nan(""));
  view.observe(world, s, out.data());
  return out;
}

TEST(ObstacleViewTest, NearestFirstWithClearanceBearingAndRadiusThenPadding) {
  // Body radius 0.1: the cylinder ahead is 3 - 1 - 0.1 = 1.9 m clear, the
  // one to the right 5 - 0.5 - 0.1 = 4.4 m.
  const CollisionWorld world({{0.0, -5.0, 0.5}, {3.0, 0.0, 1.0}}, 0.1, 10.0);
  const std::vector<double> v = view_of(world, at(0.0, 0.0, 0.0), 3);
  ASSERT_EQ(v.size(), 12U);
  EXPECT_NEAR(v[0], 1.9, kTolerance);
  EXPECT_NEAR(v[1], 1.0, 1e-12);
  EXPECT_NEAR(v[2], 0.0, 1e-12);
  EXPECT_EQ(v[3], 1.0);
  EXPECT_NEAR(v[4], 4.4, kTolerance);
  EXPECT_NEAR(v[5], 0.0, 1e-12);
  EXPECT_NEAR(v[6], -1.0, 1e-12);
  EXPECT_EQ(v[7], 0.5);
  EXPECT_EQ(std::vector<double>(v.begin() + 8, v.end()), (std::vector<double>{50.0, 1.0, 0.0, 0.0}));
}

TEST(ObstacleViewTest, TheBearingTurnsWithTheHeading) {
  const CollisionWorld world({{3.0, 0.0, 1.0}}, 0.1, 10.0);
  // Heading north (psi = pi/2): the cylinder to the east is on the right.
  const std::vector<double> v = view_of(world, at(0.0, 0.0, std::numbers::pi / 2), 1);
  EXPECT_NEAR(v[1], 0.0, 1e-12);
  EXPECT_NEAR(v[2], -1.0, 1e-12);
}

TEST(ObstacleViewTest, OnlyTheNearestAreShownAndContactIsZero) {
  const CollisionWorld world({{10.0, 0.0, 1.0}, {0.5, 0.0, 1.0}, {-4.0, 0.0, 1.0}}, 0.1, 10.0);
  const std::vector<double> v = view_of(world, at(0.0, 0.0, 0.0), 2);
  ASSERT_EQ(v.size(), 8U);
  EXPECT_EQ(v[0], 0.0);  // inside the cylinder at 0.5 m
  EXPECT_NEAR(v[4], 4.0 - 1.0 - 0.1, kTolerance);
  EXPECT_NEAR(v[5], -1.0, 1e-12);  // behind
}

TEST(ObstacleViewTest, TiesGoToTheEarlierCylinderAndFarCylindersAreCappedAtThePadding) {
  const CollisionWorld world({{0.0, 3.0, 1.0}, {0.0, -3.0, 1.0}, {100.0, 0.0, 2.0}}, 0.1, 10.0);
  const std::vector<double> v = view_of(world, at(0.0, 0.0, 0.0), 3, 20.0);
  EXPECT_NEAR(v[2], 1.0, 1e-12);   // (0, 3) first: the scene's order
  EXPECT_NEAR(v[6], -1.0, 1e-12);
  EXPECT_EQ(v[8], 20.0);
  EXPECT_EQ(v[11], 2.0);  // still a cylinder, of its radius
}

TEST(ObstacleViewTest, ClearancesAgreeWithTheWorldsOwnClearance) {
  std::vector<Cylinder> cylinders;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) cylinders.push_back({5.0 * (i + 1), 5.0 * (j + 1), 1.0});
  }
  const CollisionWorld world(cylinders, 0.1, 10.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> where(-2.0, 22.0);
  std::vector<double> each;
  for (int trial = 0; trial < 200; ++trial) {
    const double x = where(rng), y = where(rng);
    world.clearances(x, y, 5.0, &each);
    ASSERT_EQ(each.size(), cylinders.size());
    double nearest = each[0];
    for (std::size_t i = 0; i < each.size(); ++i) {
      const Cylinder& c = cylinders[i];
      EXPECT_NEAR(each[i], std::max(0.0, std::hypot(x - c.x, y - c.y) - c.radius - 0.1), kTolerance);
      nearest = std::min(nearest, each[i]);
    }
    EXPECT_NEAR(nearest, world.clearance(x, y, 5.0), kTolerance);
    EXPECT_NEAR(view_of(world, at(x, y, 0.0), 1)[0], nearest, kTolerance);
  }
}

TEST(ObstacleViewTest, AViewOfNoCylindersOrNoPaddingIsRefused) {
  EXPECT_THROW(ObstacleView(0, 10.0), InputError);
  EXPECT_THROW(ObstacleView(2, 0.0), InputError);
  EXPECT_THROW(ObstacleView(2, std::nan("")), InputError);
}

}  // namespace
}  // namespace uavbench
