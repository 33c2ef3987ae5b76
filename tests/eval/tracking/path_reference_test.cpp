#include "uavbench/eval/tracking/path_reference.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"
#include "uavbench/env/replay.hpp"

namespace uavbench::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A gently curving env1 path: torque that changes slowly (|tau| <= 0.3).
Path gentle_path() {
  Scene scene;
  std::vector<double> torques;
  for (int k = 0; k < 140; ++k) torques.push_back(0.3 * std::sin(0.08 * k));
  return fly(scene, torques).path;
}

TEST(PathReferenceTest, PassesThroughEverySample) {
  const Path path = gentle_path();
  const PathReference ref(path);
  ReferencePoint p;
  constexpr double kRoundoff = 1e-9;
  for (const PathSample& s : path.samples) {
    ref.evaluate(s.t, &p);
    EXPECT_NEAR(p.position.x(), s.state.x, kRoundoff);
    EXPECT_NEAR(p.position.y(), s.state.y, kRoundoff);
    EXPECT_NEAR(p.position.z(), s.state.z, kRoundoff);
    EXPECT_NEAR(p.yaw, s.state.psi, kRoundoff);
  }
}

TEST(PathReferenceTest, DerivativesMatchFiniteDifferences) {
  const PathReference ref(gentle_path());
  constexpr double kH = 1e-4;
  auto at = [&](double t) {
    ReferencePoint p;
    ref.evaluate(t, &p);
    return p;
  };
  for (double t : {0.37, 2.05, 6.66, 11.1}) {
    const ReferencePoint p = at(t), lo = at(t - kH), hi = at(t + kH);
    // Central differences of each order against the next one: O(h²) + roundoff/h.
    EXPECT_NEAR((hi.position - lo.position).norm() / (2 * kH), p.velocity.norm(), 1e-6) << t;
    EXPECT_LT(((hi.position - lo.position) / (2 * kH) - p.velocity).norm(), 1e-6) << t;
    EXPECT_LT(((hi.velocity - lo.velocity) / (2 * kH) - p.acceleration).norm(), 1e-5) << t;
    EXPECT_LT(((hi.acceleration - lo.acceleration) / (2 * kH) - p.jerk).norm(), 1e-4) << t;
    EXPECT_LT(((hi.jerk - lo.jerk) / (2 * kH) - p.snap).norm(), 1e-3) << t;
    EXPECT_NEAR((hi.yaw - lo.yaw) / (2 * kH), p.yaw_rate, 1e-6) << t;
    EXPECT_NEAR((hi.yaw_rate - lo.yaw_rate) / (2 * kH), p.yaw_acceleration, 1e-5) << t;
  }
}

TEST(PathReferenceTest, MovesWithTheKinematicVelocity) {
  // The path starts straight (tau_0 = 0, psi_dot_0 = 0), so p'(t0) is
  // [v1 cos psi, v1 sin psi, -v2] (equation aa); later the reference keeps
  // the kinematic speed v1 in the plane.
  const Path path = gentle_path();
  const PathReference ref(path);
  ReferencePoint p;
  ref.evaluate(path.samples.front().t, &p);
  const double psi = path.samples.front().state.psi;
  constexpr double kStraightStart = 1e-3;  // [m/s]: the path curves from the 2nd step on
  EXPECT_NEAR((p.velocity - Eigen::Vector3d(2.0 * std::cos(psi), 2.0 * std::sin(psi), -0.5)).norm(), 0.0, kStraightStart);
  EXPECT_NEAR(p.yaw_rate, 0.0, kStraightStart);
  constexpr double kSpeed = 0.01;  // [m/s]
  for (double t = 0.05; t < path.samples.back().t; t += 0.5) {
    ref.evaluate(t, &p);
    EXPECT_NEAR(p.velocity.head<2>().norm(), 2.0, kSpeed) << t;
    EXPECT_NEAR(p.velocity.z(), -0.5, 1e-9) << t;
  }
}

TEST(PathReferenceTest, UnwrapsYawThatAPathWrapped) {
  // A constant left turn with psi wrapped into (-pi, pi]: the reference yaw
  // keeps growing past pi instead of jumping back by 2 pi.
  Scene scene;
  Path path = fly(scene, std::vector<double>(60, 0.5)).path;
  for (PathSample& s : path.samples) s.state.psi = wrap_angle(s.state.psi);
  const PathReference ref(path);
  ReferencePoint previous, p;
  ref.evaluate(0.0, &previous);
  const double start_yaw = previous.yaw;
  constexpr double kStep = 0.01;            // [s]
  constexpr double kLargestYawStep = 0.05;  // [rad] per step: psi_dot stays below 3.1 rad/s
  for (double t = kStep; t <= path.samples.back().t; t += kStep) {
    ref.evaluate(t, &p);
    EXPECT_LT(std::abs(p.yaw - previous.yaw), kLargestYawStep) << t;
    previous = p;
  }
  EXPECT_GT(previous.yaw - start_yaw, kPi);
}

TEST(PathReferenceTest, RefusesPathsItCannotSmooth) {
  Path one;
  one.samples.resize(1);
  EXPECT_THROW(PathReference{one}, InputError);
  Path uneven = gentle_path();
  uneven.samples[5].t += 0.03;
  EXPECT_THROW(PathReference{uneven}, InputError);
  Path broken = gentle_path();
  broken.samples[3].state.x = std::nan("");
  EXPECT_THROW(PathReference{broken}, InputError);
}

TEST(PathReferenceTest, WrapAngleMapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
}

}  // namespace
}  // namespace uavbench::eval
