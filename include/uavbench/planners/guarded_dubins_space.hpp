#pragma once

#include <atomic>

#include <ompl/base/spaces/DubinsStateSpace.h>

namespace uavbench {

// OMPL's Dubins space with the one pair of states that aborts OMPL 1.5.2
// steered round.
//
// OMPL rounds the first turn of a Dubins word to 0 when it comes out less
// than 5e-7 rad short of a whole turn (its mod2pi), then asserts that the
// rounded word still reaches the other state within 2e-6 turning radii.
// The word's straight then leaves up to 5e-7 rad off its tangent, and
// misses by that angle times its length: past 4 turning radii the assertion
// fails, and Debian's OMPL keeps its assertions, so the planner aborts the
// program (1 to 2 seeds in 10 of a 10 s dubins-sst run on env2: a tree
// makes millions of distance calls, and one pair in some 10^7 is that
// close to a tangent).
//
// Every pair of states is tested first: when no word of the four with a
// straight (LSL, RSR, LSR, RSL) or the two of three turns (RLR, LRL) has
// its first turn in that window with a miss that could reach the
// tolerance, the call is OMPL's own, bit for bit. Otherwise the word is
// computed from the start state turned by 3e-6 rad towards a short first
// turn (out of the window): the distance changes by about that angle times
// the path length, the interpolated path starts at the given state and ends
// within a few 1e-5 turning radii of the other (at t = 1 exactly on it).
class GuardedDubinsStateSpace : public ompl::base::DubinsStateSpace {
 public:
  explicit GuardedDubinsStateSpace(double turning_radius) : DubinsStateSpace(turning_radius) {}

  double distance(const ompl::base::State* from, const ompl::base::State* to) const override;
  // OMPL's interpolate(from, to, t, state) calls the one below.
  using DubinsStateSpace::interpolate;
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t, bool& first_time,
                   DubinsPath& path, ompl::base::State* state) const override;

  // The heading change (rad) that takes `from` out of OMPL's window
  // towards `to`, 0 when OMPL can be called as it is. Public for the tests.
  double heading_nudge(const ompl::base::State* from, const ompl::base::State* to) const;

  // A rounded word that misses by less is left to OMPL: three quarters of
  // its 2e-6, the rest a margin for rounding in its assertion [turning radii].
  static constexpr double kSafeMiss = 1.5e-6;
  // OMPL's rounding window below a whole turn, widened for this test's
  // arithmetic, which differs from OMPL's in the last bits [rad].
  static constexpr double kWindow = 5e-7 + 1e-9;
  // How far the start heading is turned: out of the window by a margin [rad].
  static constexpr double kNudge = 3e-6;

  // Calls answered from a turned start so far: 0 means every answer was
  // OMPL's own (the planner reports it as `dubins_turned_pairs`).
  long turned_pairs() const { return turned_pairs_.load(std::memory_order_relaxed); }

 private:
  // `from` turned by `nudge` into `scratch` (an allocated state).
  void turned(const ompl::base::State* from, double nudge, ompl::base::State* scratch) const;

  mutable std::atomic<long> turned_pairs_{0};
};

}  // namespace uavbench
