#include "uavbench/eval/tracking/hexarotor_model.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace uavbench::eval {
namespace {

constexpr double kDt = 1e-3;  // the tracker's physics step

TEST(HexarotorModelTest, FreeFallIsAParabolaAndConservesEnergy) {
  // Rotors stopped: p(t) = p0 + v0 t - ½ g t² e3, and RK4 is exact for it.
  const HexarotorModel model{HexarotorParams{}};
  HexarotorState x;
  x.position = {1.0, 2.0, 100.0};
  x.velocity = {0.5, -0.3, 2.0};
  const double energy0 = model.kinetic_energy(x) + model.potential_energy(x);
  const int steps = 2000;
  for (int i = 0; i < steps; ++i) model.step(RotorVector::Zero(), kDt, &x);
  const double t = steps * kDt, g = 9.81;
  constexpr double kRk4Exact = 1e-9;
  EXPECT_NEAR(x.position.x(), 1.0 + 0.5 * t, kRk4Exact);
  EXPECT_NEAR(x.position.y(), 2.0 - 0.3 * t, kRk4Exact);
  EXPECT_NEAR(x.position.z(), 100.0 + 2.0 * t - 0.5 * g * t * t, kRk4Exact);
  EXPECT_NEAR(model.kinetic_energy(x) + model.potential_energy(x), energy0, kRk4Exact * 1e3);
  EXPECT_LT(x.body_rates.norm(), 1e-15);
}

TEST(HexarotorModelTest, PureYawTorqueSpinsAboutBodyZOnly) {
  // tau_B = [0, 0, tau_z]: w_z = tau_z t / J_zz, yaw = ½ tau_z t² / J_zz,
  // and the kinetic energy equals the work tau_z * yaw.
  const HexarotorParams p;
  const HexarotorModel model{p};
  HexarotorState x;
  Wrench w = Wrench::Zero();
  w[2] = p.mass * p.gravity;  // hold altitude so the check is purely rotational
  w[5] = 0.2;
  const int steps = 1000;
  for (int i = 0; i < steps; ++i) model.step_rigid_body(w, kDt, &x);
  const double t = steps * kDt, jz = p.inertia_diagonal.z();
  constexpr double kTight = 1e-9;
  EXPECT_NEAR(x.body_rates.z(), 0.2 * t / jz, kTight);
  EXPECT_NEAR(x.body_rates.head<2>().norm(), 0.0, kTight);
  const double yaw = 0.5 * 0.2 * t * t / jz;
  EXPECT_NEAR(euler_angles(x.rotation())[2], std::remainder(yaw, 2.0 * 3.14159265358979323846), 1e-8);
  EXPECT_NEAR(model.kinetic_energy(x), 0.2 * yaw, 1e-8);
  EXPECT_NEAR(x.position.norm(), 0.0, kTight);
}

TEST(HexarotorModelTest, TorqueFreeTumblingConservesMomentumAndEnergy) {
  // Off-axis spin of an asymmetric body in free fall: w changes (the
  // w × J w term), the world-frame angular momentum R J w and the
  // rotational energy ½ wᵀ J w do not.
  const HexarotorParams p;
  const HexarotorModel model{p};
  HexarotorState x;
  x.body_rates = {1.0, 0.5, 2.0};
  const Eigen::Matrix3d j = p.inertia();
  auto rotational_energy = [&](const HexarotorState& s) { return 0.5 * s.body_rates.dot(j * s.body_rates); };
  const Eigen::Vector3d momentum0 = model.angular_momentum_world(x);
  const double energy0 = rotational_energy(x);
  for (int i = 0; i < 5000; ++i) model.step_rigid_body(Wrench::Zero(), kDt, &x);
  constexpr double kRk4Drift = 1e-9;  // RK4 error at dt = 1 ms over 5 s
  EXPECT_GT((x.body_rates - Eigen::Vector3d(1.0, 0.5, 2.0)).norm(), 0.1) << "the gyroscopic term must act";
  EXPECT_NEAR((model.angular_momentum_world(x) - momentum0).norm(), 0.0, kRk4Drift);
  EXPECT_NEAR(rotational_energy(x), energy0, kRk4Drift);
  EXPECT_NEAR(x.attitude.norm(), 1.0, 1e-12);
}

TEST(HexarotorModelTest, HoverIsAnEquilibrium) {
  // Level, at rest, all rotors at the hover speed: nothing moves for 10 s.
  const HexarotorModel model{HexarotorParams{}};
  HexarotorState x;
  x.position = {3.0, -2.0, 5.0};
  x.attitude = attitude_from_euler({0.0, 0.0, 0.7});
  x.rotor_speeds.setConstant(model.hover_rotor_speed());
  const HexarotorState x0 = x;
  const RotorVector command = x.rotor_speeds;
  for (int i = 0; i < 10000; ++i) model.step(command, kDt, &x);
  constexpr double kEquilibrium = 1e-9;
  EXPECT_NEAR((x.position - x0.position).norm(), 0.0, kEquilibrium);
  EXPECT_NEAR(x.velocity.norm(), 0.0, kEquilibrium);
  EXPECT_NEAR(x.body_rates.norm(), 0.0, kEquilibrium);
  EXPECT_NEAR(x.attitude.angularDistance(x0.attitude), 0.0, kEquilibrium);
}

TEST(HexarotorModelTest, MotorsReach63PercentAfterOneTimeConstant) {
  // omega' = (omega_cmd - omega) / T_m: a step reaches 1 - 1/e after T_m.
  const HexarotorParams p;
  const HexarotorModel model{p};
  HexarotorState x;
  x.position.z() = 1000.0;
  const RotorVector command = RotorVector::Constant(500.0);
  const int steps = static_cast<int>(std::lround(p.motor_time_constant / kDt));
  for (int i = 0; i < steps; ++i) model.step(command, kDt, &x);
  constexpr double kRk4 = 1e-6;  // [rad/s] RK4 on the exponential, h / T_m = 0.02, 50 steps
  EXPECT_NEAR(x.rotor_speeds[0], 500.0 * (1.0 - std::exp(-1.0)), kRk4);
}

TEST(HexarotorModelTest, EulerAnglesRoundTrip) {
  const Eigen::Vector3d e(0.3, -0.4, 2.5);
  constexpr double kRoundoff = 1e-12;
  EXPECT_TRUE(euler_angles(attitude_from_euler(e).toRotationMatrix()).isApprox(e, kRoundoff));
}

}  // namespace
}  // namespace uavbench::eval
