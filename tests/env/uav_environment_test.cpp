#include "uavbench/env/uav_environment.hpp"

#include <cmath>

#include <numbers>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/reward.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench {
namespace {

constexpr double kReturnTolerance = 1e-9;

// FCL calls a NaN state a collision: a non-finite torque or start must be
// refused, not scored as one.
TEST(UavEnvironmentTest, NonFiniteTorquesAndStartsAreRefusedNotFlown) {
  const Scene scene = load_scene("env2");
  UavEnvironment env(scene);
  EXPECT_THROW(env.step(std::nan("")), InputError);
  EXPECT_THROW(env.step(INFINITY), InputError);
  EXPECT_THROW(env.reset_to({std::nan(""), 0.0, 5.0, 0.0, 0.0}, scene.goal.nominal()), InputError);
  EXPECT_THROW(fly(scene, {0.1, std::nan("")}), InputError);
}

TEST(UavEnvironmentTest, StraightPathReturnInEnv1MatchesClosedFormSum) {
  // Zero torque from (20, 20, 10) at psi = 5 pi / 4 flies the diagonal: each
  // step moves b = v1 dt / sqrt(2) in x and y, and z falls 0.05. State n has
  // x_n = y_n = 20 - b n and z_n = 10 - 0.05 n. It first enters the square
  // |x| <= 0.2 at n >= 19.8 / b = 140.007, so T = 141, and
  //   R = sum_{n=0..T} (-k1 2 x_n² - k2 z_n²) + c1
  // with sum (a - c n)² = N a² - 2 a c S1 + c² S2, S1 = sum n, S2 = sum n².
  const double b = 0.2 / std::sqrt(2.0);
  const int T = 141;
  const double N = T + 1;
  const double S1 = T * (T + 1) / 2.0;
  const double S2 = T * (T + 1) * (2.0 * T + 1) / 6.0;
  auto sum_of_squares = [&](double a, double c) { return N * a * a - 2.0 * a * c * S1 + c * c * S2; };
  const double expected = -1e-3 * 2.0 * sum_of_squares(20.0, b) - 1e-4 * sum_of_squares(10.0, 0.05) + 10.0;

  const Flight flight = fly(load_scene("env1"), {});
  EXPECT_EQ(flight.steps, T);
  EXPECT_TRUE(flight.success);
  EXPECT_NEAR(flight.total_return, expected, kReturnTolerance);
  EXPECT_NEAR(flight.total_return, -28.768, 1e-3);  // the paper prints -28.7854 from its own sum
}

TEST(UavEnvironmentTest, StepRewardsPlusStartRewardAddUpToTheReportedReturn) {
  UavEnvironment env(load_scene("env2"));
  env.reset(0);
  double total = env.start_reward();
  int steps = 0;
  for (bool done = false; !done; ++steps) {
    const StepResult r = env.step(0.1 * std::sin(0.05 * steps));
    total += r.reward;
    done = r.done;
  }
  std::vector<double> torques;
  for (int i = 0; i < steps; ++i) torques.push_back(0.1 * std::sin(0.05 * i));
  EXPECT_NEAR(total, fly(load_scene("env2"), torques).total_return, kReturnTolerance);
}

TEST(UavEnvironmentTest, EpisodeEndsOnTheGroundWhenTheSquareIsMissed) {
  // Heading away from the goal: z = 10 falls 0.05 per step, ground after 200.
  Scene scene = load_scene("env1");
  scene.start.psi = Range::fixed(0.0);
  const Flight flight = fly(scene, {});
  EXPECT_EQ(flight.steps, 200);
  EXPECT_FALSE(flight.success);
  EXPECT_TRUE(reached_ground(flight.path.samples.back().state));
  EXPECT_FALSE(reached_ground(flight.path.samples[199].state));
}

TEST(UavEnvironmentTest, LandingEndsTheEpisodeWithTheBonus) {
  UavEnvironment env(load_scene("env1"));
  env.reset_to({0.5, 0.0, 5.0, std::numbers::pi, 0.0}, {0.0, 0.0});
  const StepResult first = env.step(0.0);  // x = 0.3: outside
  EXPECT_FALSE(first.done);
  const StepResult second = env.step(0.0);  // x = 0.1: inside
  EXPECT_TRUE(second.done);
  EXPECT_TRUE(second.success);
  EXPECT_NEAR(second.reward, -1e-3 * 0.01 - 1e-4 * 4.9 * 4.9 + 10.0, 1e-12);
}

TEST(UavEnvironmentTest, CollisionIsFlaggedAndEndsTheEpisodeOnlyWhenTheSceneSaysSo) {
  Scene scene = load_scene("env2");
  UavEnvironment free_flight(scene);
  free_flight.reset_to({6.2, 5.0, 5.0, std::numbers::pi, 0.0}, {0.0, 0.0});
  const StepResult hit = free_flight.step(0.0);  // x = 6.0: 1.0 from the centre, inside radius + body
  EXPECT_TRUE(hit.collision);
  EXPECT_FALSE(hit.done);

  scene.terminate_on_collision = true;
  UavEnvironment strict(scene);
  strict.reset_to({6.2, 5.0, 5.0, std::numbers::pi, 0.0}, {0.0, 0.0});
  EXPECT_TRUE(strict.step(0.0).done);
}

TEST(UavEnvironmentTest, RewardAndDoneArePureFunctionsOfStateAndGoal) {
  // Hindsight relabelling asks for r(s, g') and done(s, g') at any goal.
  UavEnvironment env(load_scene("env1"));
  const UavState s{3.0, 4.0, 2.0, 0.0, 0.0};
  EXPECT_TRUE(env.done(s, {3.1, 3.9}));
  EXPECT_TRUE(env.success(s, {3.1, 3.9}));
  EXPECT_FALSE(env.done(s, {0.0, 0.0}));
  EXPECT_NEAR(env.reward(s, {3.0, 4.0}), -1e-4 * 4.0 + 10.0, 1e-12);
  EXPECT_NEAR(env.reward(s, {0.0, 0.0}), -1e-3 * 25.0 - 1e-4 * 4.0, 1e-12);
  EXPECT_EQ(env.state(), env.scene().start.nominal());  // none of it moved the environment
}

TEST(UavEnvironmentTest, RandomisedStartsAndGoalsAreReproducibleFromTheSeed) {
  Scene scene = load_scene("env1");
  scene.start.x = {15.0, 20.0};
  scene.start.psi = {0.0, 6.0};
  scene.goal.x = {-1.0, 1.0};
  UavEnvironment a(scene), b(scene);
  const UavState sa = a.reset(42);
  const UavState sb = b.reset(42);
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(a.goal(), b.goal());
  EXPECT_GE(sa.x, 15.0);
  EXPECT_LE(sa.x, 20.0);
  EXPECT_EQ(sa.y, 20.0);  // fixed coordinates stay fixed
  EXPECT_NE(a.reset(43), sa);
}

}  // namespace
}  // namespace uavbench
