#include "uavbench/eval/tracking/rotor_allocation.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "uavbench/eval/tracking/hexarotor_model.hpp"

namespace uavbench::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(RotorAllocationTest, VerticalForceRowIsKCosAlphaForEveryRotor) {
  // Check value of docs/hexarotor.md ("Rotors and allocation"): alpha = 13.6°,
  // beta = 0 gives f_z = 5.443e-5 per u_i.
  const RotorAllocation allocation{HexarotorParams{}};
  constexpr double kFourDigits = 0.0005e-5;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(allocation.matrix()(2, i), 5.443e-5, kFourDigits) << "rotor " << i + 1;
}

TEST(RotorAllocationTest, ColumnsFollowTheDocumentedGeometry) {
  // Rotor 1: gamma = -30°, alpha_1 = -alpha, spin +1; e_1 = [sα sγ, -sα cγ, cα] with sα < 0.
  const HexarotorParams p;
  const RotorAllocation allocation{p};
  const double g = -kPi / 6.0, a = -p.tilt_alpha;
  const Eigen::Vector3d e(std::sin(a) * std::sin(g), -std::sin(a) * std::cos(g), std::cos(a));
  const Eigen::Vector3d r = p.arm_length * Eigen::Vector3d(std::cos(g), std::sin(g), 0.0);
  const Eigen::Vector3d moment = p.thrust_coefficient * r.cross(e) + p.drag_coefficient * e;
  constexpr double kRoundoff = 1e-15;
  EXPECT_TRUE(allocation.matrix().col(0).head<3>().isApprox(p.thrust_coefficient * e, kRoundoff));
  EXPECT_TRUE(allocation.matrix().col(0).tail<3>().isApprox(moment, kRoundoff));
  // Rotor 2 spins the other way and tilts the other way.
  EXPECT_GT(allocation.thrust_axis(1).dot(Eigen::Vector3d(std::sin(kPi / 6), -std::cos(kPi / 6), 0.0)), 0.0);
}

TEST(RotorAllocationTest, InverseIsExactForTheTiltedVehicle) {
  const RotorAllocation allocation{HexarotorParams{}};
  constexpr double kConditioned = 1e-9;  // A has entries ~1e-5; its inverse ~1e5
  EXPECT_TRUE((allocation.inverse() * allocation.matrix()).isApprox(AllocationMatrix::Identity(), kConditioned));
}

TEST(RotorAllocationTest, EqualSpeedsGiveOnlyVerticalForce) {
  // Alternating tilt and spin cancel every lateral force and every moment.
  const RotorAllocation allocation{HexarotorParams{}};
  const Wrench w = allocation.wrench(RotorVector::Constant(400.0));
  constexpr double kRoundoff = 1e-12;
  EXPECT_NEAR(w[0], 0.0, kRoundoff);
  EXPECT_NEAR(w[1], 0.0, kRoundoff);
  EXPECT_NEAR(w.tail<3>().norm(), 0.0, kRoundoff);
  EXPECT_NEAR(w[2], 6.0 * 5.6e-5 * std::cos(13.6 * kPi / 180.0) * 400.0 * 400.0, 1e-9);
}

TEST(RotorAllocationTest, HoverSpeedIs381Point7) {
  // docs/hexarotor.md ("Rotors and allocation"): level hover at 4.85 kg needs
  // omega ≈ 381.7 rad/s on all six.
  const HexarotorModel model{HexarotorParams{}};
  constexpr double kQuoted = 0.05;
  EXPECT_NEAR(model.hover_rotor_speed(), 381.7, kQuoted);
  RotorVector omega;
  Wrench hover = Wrench::Zero();
  hover[2] = 4.85 * 9.81;
  EXPECT_FALSE(model.allocation().rotor_speeds_for(hover, &omega));
  EXPECT_NEAR((omega.array() - model.hover_rotor_speed()).abs().maxCoeff(), 0.0, 1e-9);
}

TEST(RotorAllocationTest, UntiltedPseudoInverseRealisesThrustAndTorques) {
  // alpha = 0: A has rank 4, but thrust plus three torques are still exact.
  HexarotorParams p;
  p.tilt_alpha = 0.0;
  const RotorAllocation allocation{p};
  Wrench request;
  request << 0.0, 0.0, 50.0, 0.3, -0.2, 0.1;
  RotorVector omega;
  EXPECT_FALSE(allocation.rotor_speeds_for(request, &omega));
  constexpr double kRoundoff = 1e-9;
  EXPECT_TRUE(allocation.wrench(omega).isApprox(request, kRoundoff));
}

TEST(RotorAllocationTest, ImpossibleRequestsAreFlaggedAsSaturated) {
  const HexarotorParams p;
  const RotorAllocation allocation{p};
  RotorVector omega;
  Wrench too_much_thrust = Wrench::Zero();
  too_much_thrust[2] = 500.0;  // more than six rotors at omega_max (about 142 N)
  EXPECT_TRUE(allocation.rotor_speeds_for(too_much_thrust, &omega));
  EXPECT_DOUBLE_EQ(omega.maxCoeff(), p.omega_max);
  Wrench sideways = Wrench::Zero();
  sideways[0] = 30.0;  // lateral force with no lift needs negative u on some rotors
  EXPECT_TRUE(allocation.rotor_speeds_for(sideways, &omega));
  EXPECT_DOUBLE_EQ(omega.minCoeff(), 0.0);
}

}  // namespace
}  // namespace uavbench::eval
