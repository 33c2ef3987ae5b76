#include "uavbench/planners/ompl_state_space.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "uavbench/env/kinematics.hpp"
#include "uavbench/env/reward.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench::ompl_uav {
namespace {

constexpr double kExact = 0.0;  // same operations in the same order: bit for bit

struct Fixture {
  Scene scene = load_scene("env2");
  ControlProblem problem = make_control_problem(scene, ControlProblemOptions{});
  ob::ScopedState<> state{problem.si->getStateSpace()};
  oc::Control* control = problem.si->allocControl();
  ~Fixture() { problem.si->freeControl(control); }
  void set_tau(double tau) { control->as<oc::RealVectorControlSpace::ControlType>()->values[0] = tau; }
};

TEST(OmplStateSpaceTest, PropagatorIsTheEnvironmentStepAndAccumulatesTheNegativeReturn) {
  Fixture f;
  UavStateSpace::set(f.state.get(), f.scene.start.nominal(), 0.0);
  f.set_tau(0.3);
  ob::ScopedState<> result(f.problem.si->getStateSpace());
  f.problem.si->propagate(f.state.get(), f.control, 7, result.get());

  UavState expected = f.scene.start.nominal();
  double cost = 0.0;
  for (int i = 0; i < 7; ++i) {
    expected = step_kinematics(f.scene.kinematics, expected, 0.3);
    cost -= scene_reward(f.scene, expected, f.scene.goal.nominal());
  }
  const UavState planned = UavStateSpace::to_uav_state(result.get());
  EXPECT_EQ(planned, expected);
  EXPECT_NEAR(UavStateSpace::cost_to_come(result.get()), cost, kExact);
}

TEST(OmplStateSpaceTest, PropagatorClipsTheTorqueLikeTheEnvironment) {
  Fixture f;
  UavStateSpace::set(f.state.get(), f.scene.start.nominal(), 0.0);
  f.set_tau(7.0);
  ob::ScopedState<> result(f.problem.si->getStateSpace());
  f.problem.si->propagate(f.state.get(), f.control, 1, result.get());
  EXPECT_EQ(UavStateSpace::to_uav_state(result.get()).psi_dot, f.scene.kinematics.tau_max * f.scene.kinematics.dt);
}

TEST(OmplStateSpaceTest, LandedStatesAreAbsorbing) {
  Fixture f;
  const UavState landed{0.05, -0.05, 3.0, 1.0, 0.2};
  UavStateSpace::set(f.state.get(), landed, 4.0);
  f.set_tau(0.5);
  ob::ScopedState<> result(f.problem.si->getStateSpace());
  f.problem.si->propagate(f.state.get(), f.control, 10, result.get());
  EXPECT_EQ(UavStateSpace::to_uav_state(result.get()), landed);
  EXPECT_EQ(UavStateSpace::cost_to_come(result.get()), 4.0);
  EXPECT_TRUE(f.problem.pdef->getGoal()->isSatisfied(result.get()));
}

TEST(OmplStateSpaceTest, ValidityFollowsFclTheClockAndReach) {
  Fixture f;
  auto valid = [&](const UavState& s) {
    UavStateSpace::set(f.state.get(), s, 0.0);
    return f.problem.si->isValid(f.state.get());
  };
  EXPECT_TRUE(valid(f.scene.start.nominal()));
  EXPECT_FALSE(valid({10.0, 10.0, 5.0, 0.0, 0.0})) << "inside the cylinder at (10, 10)";
  EXPECT_FALSE(valid({10.0, 11.05, 5.0, 0.0, 0.0})) << "body sphere (0.1) touches the cylinder (radius 1)";
  EXPECT_TRUE(valid({10.0, 11.2, 5.0, 0.0, 0.0}));
  EXPECT_FALSE(valid({3.0, 3.0, 0.0, 0.0, 0.0})) << "on the ground";
  // 10 m from the goal with 0.25 s left: the square is out of reach.
  EXPECT_FALSE(valid({7.0, 7.0, 0.125, 0.0, 0.0}));
  EXPECT_TRUE(valid({0.0, 0.0, 0.0, 0.0, 0.0})) << "landed on the last step";
}

TEST(OmplStateSpaceTest, GoalIsTheLandingSquareAndItsSamplesLieInIt) {
  Fixture f;
  const auto* goal = f.problem.pdef->getGoal()->as<LandingSquareGoal>();
  for (int i = 0; i < 100; ++i) {
    goal->sampleGoal(f.state.get());
    EXPECT_TRUE(in_landing_square(f.scene.landing, UavStateSpace::to_uav_state(f.state.get()), f.scene.goal.nominal()));
  }
  UavStateSpace::set(f.state.get(), {1.2, 0.0, 3.0, 0.0, 0.0}, 0.0);
  double distance = 0.0;
  EXPECT_FALSE(goal->isSatisfied(f.state.get(), &distance));
  EXPECT_NEAR(distance, 1.0, 1e-12) << "Chebyshev distance to the square of half-width 0.2";
}

TEST(OmplStateSpaceTest, DistanceIgnoresTheCostCoordinate) {
  Fixture f;
  ob::ScopedState<> other(f.problem.si->getStateSpace());
  UavStateSpace::set(f.state.get(), {1.0, 2.0, 3.0, 0.5, 0.1}, 0.0);
  UavStateSpace::set(other.get(), {1.0, 2.0, 3.0, 0.5, 0.1}, 123.0);
  EXPECT_EQ(f.problem.si->distance(f.state.get(), other.get()), 0.0);
}

}  // namespace
}  // namespace uavbench::ompl_uav
