#include "uavbench/eval/tracking/backstepping_controller.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "analytic_references.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/eval/tracking/hexarotor_model.hpp"
#include "uavbench/eval/tracking/path_reference.hpp"

namespace uavbench::eval {
namespace {

constexpr double kControlDt = 0.004;  // 250 Hz
constexpr int kPhysicsSteps = 4;      // 1 kHz RK4

// Flies `reference` from `x` under the controller and calls visit(output)
// at every tick, for checks the tracker's summary does not expose.
template <typename Visit>
HexarotorState fly_closed_loop(const HexarotorParams& params, ControlMode mode, const Reference& reference,
                               HexarotorState x, Visit visit) {
  const HexarotorModel model(params);
  BacksteppingController controller(params, ControllerGains{}, mode);
  ControlOutput out;
  ReferencePoint ref;
  for (double t = reference.start_time(); t <= reference.end_time(); t += kControlDt) {
    reference.evaluate(t, &ref);
    controller.compute(ref, x, kControlDt, &out);
    visit(out);
    for (int i = 0; i < kPhysicsSteps; ++i) model.step(out.rotor_speed_command, kControlDt / kPhysicsSteps, &x);
  }
  return x;
}

Path gentle_env1_path() {
  std::vector<double> torques;
  for (int k = 0; k < 140; ++k) torques.push_back(0.2 * std::sin(0.1 * k));
  return fly(Scene{}, torques).path;
}

TEST(BacksteppingControllerTest, OnAHoverReferenceItCommandsHoverSpeeds) {
  const HexarotorParams p;
  const HexarotorModel model(p);
  for (ControlMode mode : {ControlMode::kCascade, ControlMode::kFullyActuated}) {
    BacksteppingController controller(p, ControllerGains{}, mode);
    ReferencePoint ref;
    ref.position = {1.0, 2.0, 3.0};
    ref.yaw = 0.4;
    const HexarotorState x = controller.state_on_reference(ref);
    ControlOutput out;
    controller.compute(ref, x, kControlDt, &out);
    constexpr double kRoundoff = 1e-9;
    EXPECT_NEAR((out.rotor_speed_command.array() - model.hover_rotor_speed()).abs().maxCoeff(), 0.0, kRoundoff);
    EXPECT_FALSE(out.saturated);
    EXPECT_NEAR(out.position_lyapunov, 0.0, kRoundoff);
  }
}

TEST(BacksteppingControllerTest, StepReferenceConverges) {
  // From hover at the origin to a point 1 m away on every axis, yaw +0.5 rad.
  const HexarotorParams p;
  const testing::PointReference target({1.0, -1.0, 1.0}, 0.5, 15.0);
  HexarotorState start;
  start.rotor_speeds.setConstant(HexarotorModel(p).hover_rotor_speed());
  // The slowest mode of the position loop (s = -0.54 with the default
  // lambda = 1) leaves well under a centimetre after 15 s.
  double error_at_5s = 0.0, error_at_end = 0.0, t = 0.0;
  const HexarotorState x = fly_closed_loop(p, ControlMode::kCascade, target, start, [&](const ControlOutput& out) {
    t += kControlDt;
    if (std::abs(t - 5.0) < 0.5 * kControlDt) error_at_5s = out.position_error.norm();
    error_at_end = out.position_error.norm();
  });
  constexpr double kAfterTransient = 0.10;  // [m] at 5 s, from 1.73 m
  constexpr double kConverged = 0.001;      // [m] at 15 s
  EXPECT_LT(error_at_5s, kAfterTransient);
  EXPECT_LT(error_at_end, kConverged);
  EXPECT_NEAR(wrap_angle(euler_angles(x.rotation())[2] - 0.5), 0.0, 1e-3);
  EXPECT_LT(x.velocity.norm(), 1e-3);
}

TEST(BacksteppingControllerTest, CircleReferenceConverges) {
  // A 3 m circle at 1 rad/s (3 m/s, 3 m/s² centripetal), yaw along the
  // flight direction, started from hover 0.5 m off the circle.
  const HexarotorParams p;
  const testing::CircleReference circle({0.0, 0.0, 5.0}, 3.0, 1.0, 30.0);
  HexarotorState start;
  start.position = {3.5, 0.0, 5.0};
  start.attitude = attitude_from_euler({0.0, 0.0, 1.5707963267948966});
  start.rotor_speeds.setConstant(HexarotorModel(p).hover_rotor_speed());
  for (ControlMode mode : {ControlMode::kCascade}) {
    double late_max_error = 0.0, late_max_yaw = 0.0, t = 0.0;
    fly_closed_loop(p, mode, circle, start, [&](const ControlOutput& out) {
      t += kControlDt;
      if (t > 20.0) late_max_error = std::max(late_max_error, out.position_error.norm());
      if (t > 20.0) late_max_yaw = std::max(late_max_yaw, std::sqrt(2.0 * out.attitude_lyapunov));
    });
    constexpr double kCircleTracked = 0.001;  // [m] after 20 s
    EXPECT_LT(late_max_error, kCircleTracked);
    EXPECT_LT(late_max_yaw, 0.001);
  }
}

TEST(BacksteppingControllerTest, LyapunovFunctionDecreasesWithIdealMotorsFullyActuated) {
  // With ideal motors the fully actuated vehicle realises f_W exactly, so
  // V = ½|e1|² + ½ lambda|chi|² + ½|e2|² obeys V' = -c1|e1|² - c2|e2|² < 0:
  // along a gentle env1 path started 0.2 m off, V never rises from one
  // tick to the next (up to the zero-order hold's O(dt²) per tick).
  HexarotorParams p;
  p.motor_time_constant = 0.0;
  const PathReference reference(gentle_env1_path());
  const BacksteppingController shaper(p, ControllerGains{}, ControlMode::kFullyActuated);
  ReferencePoint r0;
  reference.evaluate(reference.start_time(), &r0);
  HexarotorState start = shaper.state_on_reference(r0);
  start.position += Eigen::Vector3d(0.2, -0.1, 0.1);
  double previous = std::numeric_limits<double>::infinity(), first = -1.0, last = 0.0, worst_rise = 0.0;
  fly_closed_loop(p, ControlMode::kFullyActuated, reference, start, [&](const ControlOutput& out) {
    if (first < 0.0) first = out.position_lyapunov;
    worst_rise = std::max(worst_rise, out.position_lyapunov - previous);
    previous = last = out.position_lyapunov;
  });
  // The hold and the Euler update of chi may raise V by O(dt²) in a tick;
  // the Lyapunov decrease at the start is about 3e-3 V(0) per tick.
  constexpr double kHoldError = 1e-5;
  EXPECT_LT(worst_rise, kHoldError * first);
  EXPECT_LT(last, 1e-4 * first);
}

TEST(BacksteppingControllerTest, LyapunovFunctionDecaysInTheDefaultCascade) {
  // Cascade with lagged motors: the attitude has to turn before the force
  // follows, so V may rise for a moment, but it stays near V(0) and decays.
  const HexarotorParams p;
  const PathReference reference(gentle_env1_path());
  const BacksteppingController shaper(p, ControllerGains{}, ControlMode::kCascade);
  ReferencePoint r0;
  reference.evaluate(reference.start_time(), &r0);
  HexarotorState start = shaper.state_on_reference(r0);
  start.position += Eigen::Vector3d(0.2, -0.1, 0.1);
  double first = -1.0, peak = 0.0, last = 0.0, attitude_last = 0.0;
  fly_closed_loop(p, ControlMode::kCascade, reference, start, [&](const ControlOutput& out) {
    if (first < 0.0) first = out.position_lyapunov;
    peak = std::max(peak, out.position_lyapunov);
    last = out.position_lyapunov;
    attitude_last = out.attitude_lyapunov;
  });
  EXPECT_LT(peak, 1.1 * first);
  EXPECT_LT(last, 1e-4 * first);
  EXPECT_LT(attitude_last, 1e-6);
}

TEST(BacksteppingControllerTest, ControlModesParseByName) {
  ControlMode mode = ControlMode::kCascade;
  EXPECT_TRUE(parse_control_mode("fully_actuated", &mode));
  EXPECT_EQ(mode, ControlMode::kFullyActuated);
  EXPECT_EQ(to_string(mode), "fully_actuated");
  EXPECT_FALSE(parse_control_mode("cascaded", &mode));
}

TEST(BacksteppingControllerTest, EulerRateMatrixDerivativeMatchesFiniteDifference) {
  const Eigen::Vector3d eta(0.2, -0.3, 1.0), rate(0.5, -0.7, 0.3);
  constexpr double kH = 1e-6;
  const Eigen::Matrix3d numeric = (euler_rate_matrix(eta + kH * rate) - euler_rate_matrix(eta - kH * rate)) / (2 * kH);
  EXPECT_LT((numeric - euler_rate_matrix_derivative(eta, rate)).norm(), 1e-8);
}

}  // namespace
}  // namespace uavbench::eval
