#include "uavbench/eval/tracking/path_tracker.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/tracking/path_reference.hpp"
#include "uavbench/eval/tracking/tracking_csv.hpp"

namespace uavbench::eval {
namespace {

// The project's tracking requirement for gentle kinematic paths (issue 5,
// the paper's Fig. 7 "negligible" errors).
constexpr double kRmsPositionRequired = 0.05;  // [m]
constexpr double kRmsYawRequired = 0.05;       // [rad]

TrackingResult track(const Scene& scene, const Path& path, const TrackerOptions& options = {}) {
  const PathReference reference(path);
  const CollisionWorld world(scene);
  TrackingResult result;
  PathTracker(HexarotorParams{}, options).track(reference, &world, &result);
  return result;
}

TEST(PathTrackerTest, ZeroTorqueEnv1PathIsTrackedExactly) {
  // The straight diagonal of env1: 141 steps from (20, 20, 10) to the
  // landing square, constant velocity, so the vehicle that starts on the
  // reference stays on it.
  const Scene scene = load_scene("env1");
  const Flight flight = fly(scene, {});
  ASSERT_EQ(flight.steps, 141);
  ASSERT_TRUE(flight.success);
  const TrackingResult r = track(scene, flight.path);
  constexpr double kStraight = 1e-6;
  EXPECT_LT(r.rms_position_error, kStraight);
  EXPECT_LT(r.rms_yaw_error, kStraight);
  EXPECT_EQ(r.saturated_fraction, 0.0);
  EXPECT_FALSE(r.collided);
  EXPECT_FALSE(r.lost);
  EXPECT_NEAR(r.duration, 14.1, 1e-9);
  EXPECT_EQ(r.control_ticks, 3526);  // 14.1 s at 250 Hz, both ends included
}

TEST(PathTrackerTest, GentlyCurvingEnv1PathsMeetTheRequirement) {
  // Torques that change slowly, as the learners' and planners' paths do,
  // flown in both control modes.
  const Scene scene = load_scene("env1");
  for (double amplitude : {0.1, 0.3, 0.5}) {
    std::vector<double> torques;
    for (int k = 0; k < 200; ++k) torques.push_back(amplitude * std::sin(0.15 * k));
    const Flight flight = fly(scene, torques);
    for (ControlMode mode : {ControlMode::kCascade, ControlMode::kFullyActuated}) {
      TrackerOptions options;
      options.mode = mode;
      const TrackingResult r = track(scene, flight.path, options);
      EXPECT_LT(r.rms_position_error, kRmsPositionRequired) << amplitude << " " << to_string(mode);
      EXPECT_LT(r.rms_yaw_error, kRmsYawRequired) << amplitude << " " << to_string(mode);
      EXPECT_FALSE(r.collided);
    }
  }
}

// env2a (v1 = 8): torque 0.5 until the yaw rate reaches `yaw_rate`, then
// a steady turn with lateral acceleration v1 * yaw_rate.
Path env2a_turn(const Scene& scene, double yaw_rate) {
  const auto ramp = static_cast<std::size_t>(std::lround(yaw_rate / (0.5 * scene.kinematics.dt)));
  std::vector<double> torques(ramp, 0.5);
  torques.resize(200, 0.0);
  return fly(scene, torques).path;
}

TEST(PathTrackerTest, Env2aTurnsAreTrackedUpToTheTiltLimit) {
  // At v1 = 8 a steady turn needs tan(tilt) = v1 psi_dot / g. Up to the
  // default 60° cap (psi_dot < 2.12 rad/s) the path is tracked; beyond it
  // the tracker reports the capped tilt and errors of metres.
  const Scene scene = load_scene("env2a");
  const TrackingResult gentle = track(scene, env2a_turn(scene, 2.0));
  EXPECT_LT(gentle.rms_position_error, kRmsPositionRequired);
  EXPECT_LT(gentle.rms_yaw_error, kRmsYawRequired);
  EXPECT_EQ(gentle.tilt_limited_fraction, 0.0);
  EXPECT_EQ(gentle.saturated_fraction, 0.0);
  const TrackingResult sharp = track(scene, env2a_turn(scene, 2.5));
  EXPECT_GT(sharp.tilt_limited_fraction, 0.5);
  EXPECT_GT(sharp.rms_position_error, 1.0);
}

TEST(PathTrackerTest, TrackedVehicleCollisionIsDetected) {
  // env2's zero-torque diagonal crosses the obstacles at (15, 15), (10, 10)
  // and (5, 5): the tracked vehicle hits them too.
  const Scene scene = load_scene("env2");
  const Flight flight = fly(scene, {});
  ASSERT_TRUE(flight.collided);
  const TrackingResult r = track(scene, flight.path);
  EXPECT_TRUE(r.collided);
  EXPECT_GT(r.collision_ticks, 0);
  EXPECT_EQ(r.min_clearance, 0.0);
  EXPECT_TRUE(r.reference_collided);
}

TEST(PathTrackerTest, ReferenceCheckedBetweenSamples) {
  // A straight path is tracked exactly, so the vehicle and the reference
  // agree on collision and clearance tick by tick; env1 has no obstacles.
  const Scene env2 = load_scene("env2");
  std::vector<double> torques(20, 0.3);  // turn away from the obstacle diagonal first
  const TrackingResult r = track(env2, fly(env2, torques).path);
  EXPECT_EQ(r.collided, r.reference_collided);
  EXPECT_NEAR(r.min_clearance, r.reference_min_clearance, 0.01);
  const Scene env1 = load_scene("env1");
  const TrackingResult free = track(env1, fly(env1, {}).path);
  EXPECT_FALSE(free.reference_collided);
  EXPECT_TRUE(std::isinf(free.reference_min_clearance));
}

TEST(PathTrackerTest, TimeSeriesHasTheRecordRate) {
  const Scene scene = load_scene("env1");
  const TrackingResult r = track(scene, fly(scene, {}).path);
  ASSERT_FALSE(r.series.empty());
  EXPECT_EQ(r.series.size(), 706u);  // 14.1 s at 50 Hz, both ends
  EXPECT_NEAR(r.series[1].t - r.series[0].t, 0.02, 1e-12);
  const std::string csv = tracking_csv(r.series);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), tracking_csv_header());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 707);
}

TEST(PathTrackerTest, StartFromHoverCatchesUpWithThePath) {
  // From rest the vehicle first lags the 2 m/s reference, then joins it.
  const Scene scene = load_scene("env1");
  TrackerOptions options;
  options.start_from_hover = true;
  const TrackingResult r = track(scene, fly(scene, {}).path, options);
  EXPECT_GT(r.max_position_error, 0.2);
  constexpr double kJoined = 0.001;  // [m] at the end, 14 s later
  EXPECT_LT(r.series.back().position_error.norm(), kJoined);
}

}  // namespace
}  // namespace uavbench::eval
