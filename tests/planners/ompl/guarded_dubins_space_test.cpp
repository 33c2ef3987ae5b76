#include "uavbench/planners/guarded_dubins_space.hpp"

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

namespace uavbench {
namespace {

namespace ob = ompl::base;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 5.0;  // the Dubins planners' default: v1 2 m/s over a yaw-rate bound of 0.4 rad/s

struct Pose {
  double x, y, yaw;
};

// The pose reached from `from` by a straight of `straight` metres, then an
// arc of `turn` rad (left if > 0) of radius kRadius: from `from` the
// shortest word to it starts with no turn at all.
Pose straight_then_turn(const Pose& from, double straight, double turn) {
  Pose p{from.x + straight * std::cos(from.yaw), from.y + straight * std::sin(from.yaw), from.yaw};
  const double side = turn > 0.0 ? 1.0 : -1.0;  // the arc's centre lies to this side
  const double cx = p.x - side * kRadius * std::sin(p.yaw), cy = p.y + side * kRadius * std::cos(p.yaw);
  const double yaw = p.yaw + turn;
  return {cx + side * kRadius * std::sin(yaw), cy - side * kRadius * std::cos(yaw), std::remainder(yaw, 2.0 * kPi)};
}

class GuardedDubinsStateSpaceTest : public ::testing::Test {
 protected:
  GuardedDubinsStateSpaceTest()
      : guarded_(std::make_shared<GuardedDubinsStateSpace>(kRadius)),
        ompl_(std::make_shared<ob::DubinsStateSpace>(kRadius)) {
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-100.0);
    bounds.setHigh(100.0);
    guarded_->setBounds(bounds);
    ompl_->setBounds(bounds);
  }
  ob::ScopedState<ob::SE2StateSpace> state(const Pose& p) const {
    ob::ScopedState<ob::SE2StateSpace> s(guarded_);
    s->setXY(p.x, p.y);
    s->setYaw(p.yaw);
    return s;
  }

  std::shared_ptr<GuardedDubinsStateSpace> guarded_;
  std::shared_ptr<ob::DubinsStateSpace> ompl_;
};

// Start headings 4.5e-7 rad off the tangent of the word that begins with
// its straight, 30 and 40 m (6 and 8 turning radii) from the other state:
// OMPL rounds the first turn of a word to 0 (the one that would otherwise
// be a whole turn less 4.5e-7 rad), and its rounded word misses by more
// than its assertion's 2e-6 turning radii.
std::vector<std::pair<Pose, Pose>> pairs_that_abort_ompl() {
  std::vector<std::pair<Pose, Pose>> pairs;
  for (double straight : {30.0, 40.0}) {
    for (double turn : {-2.0, -0.7, 0.9, 2.5}) {
      for (double off : {-4.5e-7, 4.5e-7}) {
        const Pose from{1.0, -2.0, 0.4};
        pairs.push_back({{from.x, from.y, from.yaw + off}, straight_then_turn(from, straight, turn)});
      }
    }
  }
  return pairs;
}

TEST_F(GuardedDubinsStateSpaceTest, APairThatAbortsOmplIsAnsweredAndTheCurveEndsOnTheOtherState) {
  for (const auto& [from_pose, to_pose] : pairs_that_abort_ompl()) {
    const auto from = state(from_pose), to = state(to_pose);
    EXPECT_NE(guarded_->heading_nudge(from.get(), to.get()), 0.0) << from_pose.yaw << " to " << to_pose.x;
    EXPECT_TRUE(std::isfinite(guarded_->distance(from.get(), to.get())));
    ob::ScopedState<ob::SE2StateSpace> end(guarded_), near_end(guarded_), start(guarded_);
    guarded_->interpolate(from.get(), to.get(), 1.0, end.get());
    EXPECT_EQ(end->getX(), to_pose.x);
    EXPECT_EQ(end->getY(), to_pose.y);
    // The curve of the turned start, flown from the given one: within a
    // heading change of 3e-6 rad over 40 m of the other state.
    guarded_->interpolate(from.get(), to.get(), 1.0 - 1e-9, near_end.get());
    EXPECT_NEAR(near_end->getX(), to_pose.x, 1e-3);
    EXPECT_NEAR(near_end->getY(), to_pose.y, 1e-3);
    guarded_->interpolate(from.get(), to.get(), 1e-9, start.get());
    EXPECT_NEAR(start->getX(), from_pose.x, 1e-6);
    EXPECT_NEAR(start->getY(), from_pose.y, 1e-6);
  }
}

TEST_F(GuardedDubinsStateSpaceTest, OmplItselfAbortsOnThosePairs) {
  // What the guard is for: Debian's OMPL 1.5.2 keeps its assertions.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const auto pairs = pairs_that_abort_ompl();
  for (std::size_t i = 0; i < pairs.size(); i += 3) {  // each death test forks: a few suffice
    const auto from = state(pairs[i].first), to = state(pairs[i].second);
    EXPECT_DEATH(ompl_->distance(from.get(), to.get()), "Assertion") << i;
  }
}

TEST_F(GuardedDubinsStateSpaceTest, ARoundedWordThatMissesWithinTheToleranceIsLeftToOmpl) {
  // 10 m: 2 turning radii, a miss of at most 1.3e-6 turning radii.
  const Pose from{1.0, -2.0, 0.4};
  for (double turn : {-2.0, 0.9}) {
    for (double off : {-4.5e-7, 4.5e-7}) {
      const auto a = state({from.x, from.y, from.yaw + off}), b = state(straight_then_turn(from, 10.0, turn));
      EXPECT_EQ(guarded_->heading_nudge(a.get(), b.get()), 0.0);
      EXPECT_EQ(guarded_->distance(a.get(), b.get()), ompl_->distance(a.get(), b.get()));
    }
  }
}

TEST_F(GuardedDubinsStateSpaceTest, TheDistanceOfTheTurnedWordIsTheStraightAndTheTurn) {
  for (double straight : {22.0, 35.0}) {
    for (double turn : {-1.5, 1.5}) {
      const Pose from{0.0, 0.0, 1.0};
      const Pose to = straight_then_turn(from, straight, turn);
      for (double off : {-4e-7, 4e-7}) {
        const auto a = state({from.x, from.y, from.yaw + off}), b = state(to);
        // Within the heading change times the lever (3e-6 rad over 40 m).
        EXPECT_NEAR(guarded_->distance(a.get(), b.get()), straight + kRadius * std::abs(turn), 1e-3)
            << straight << " " << turn << " " << off;
      }
    }
  }
}

TEST_F(GuardedDubinsStateSpaceTest, EveryOtherPairIsOmplsOwnAnswerBitForBit) {
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> position(-5.0, 25.0), heading(-kPi, kPi), fraction(0.0, 1.0);
  int nudged = 0;
  for (int i = 0; i < 200000; ++i) {
    const auto a = state({position(rng), position(rng), heading(rng)});
    const auto b = state({position(rng), position(rng), heading(rng)});
    if (guarded_->heading_nudge(a.get(), b.get()) != 0.0) {
      ++nudged;
      continue;
    }
    const double guarded = guarded_->distance(a.get(), b.get()), own = ompl_->distance(a.get(), b.get());
    ASSERT_EQ(std::memcmp(&guarded, &own, sizeof guarded), 0) << i;
    if (i % 10 != 0) continue;
    const double t = fraction(rng);
    ob::ScopedState<ob::SE2StateSpace> mine(guarded_), theirs(ompl_);
    guarded_->interpolate(a.get(), b.get(), t, mine.get());
    ompl_->interpolate(a.get(), b.get(), t, theirs.get());
    ASSERT_EQ(mine->getX(), theirs->getX()) << i;
    ASSERT_EQ(mine->getY(), theirs->getY()) << i;
    ASSERT_EQ(mine->getYaw(), theirs->getYaw()) << i;
  }
  // One random pair in about 10^7 is that close to a tangent.
  EXPECT_LE(nudged, 2);
}

TEST_F(GuardedDubinsStateSpaceTest, AStateIsNoDistanceFromItself) {
  const auto a = state({3.0, 4.0, 0.5});
  EXPECT_EQ(guarded_->heading_nudge(a.get(), a.get()), 0.0);
  EXPECT_EQ(guarded_->distance(a.get(), a.get()), 0.0);
}

}  // namespace
}  // namespace uavbench
