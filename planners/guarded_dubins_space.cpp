#include "uavbench/planners/guarded_dubins_space.hpp"

#include <algorithm>
#include <cmath>

namespace uavbench {

namespace {

namespace ob = ompl::base;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// OMPL 1.5.2's reduction of an angle into [0, 2 pi), which also sets 0 for
// a value less than 1e-7 below 0 or less than 5e-7 below 2 pi. It is
// applied to the headings before any word is computed, so the test below
// must see the same headings OMPL sees.
double ompl_mod2pi(double x) {
  if (x < 0.0 && x > -1e-7) return 0.0;
  double reduced = x - kTwoPi * std::floor(x / kTwoPi);
  if (kTwoPi - reduced < 0.5e-6) reduced = 0.0;
  return reduced;
}

struct Miss {
  double turning_radii = 0.0;  // largest miss of a rounded word
  double nudge_sign = 0.0;     // the heading change that shortens its first turn: -1 left, +1 right
};

// The largest miss a rounded first turn can give among the six words from
// (0, 0, alpha) to (d, 0, beta), in turning radii (OMPL's frame: the start
// at the origin, the other state on the x axis). The turning circles'
// centres give each word's straight or middle circle; the first turn is
// the heading change onto it, and it is rounded when it comes out just
// below a whole turn (within kWindow below 0, modulo 2 pi). A rounded turn
// of e rad leaves the rest of the word rotated by e: its end moves by e
// times the word's lever (the centre distance for the four words with a
// straight, at most 4 for the two of three turns).
Miss rounding_miss(double d, double alpha, double beta) {
  const double sa = std::sin(alpha), ca = std::cos(alpha), sb = std::sin(beta), cb = std::cos(beta);
  struct Vec {
    double x, y;
  };
  const Vec left1{-sa, ca}, right1{sa, -ca}, left2{d - sb, cb}, right2{d + sb, -cb};
  const auto between = [](Vec a, Vec b) { return Vec{b.x - a.x, b.y - a.y}; };
  const auto angle = [](Vec v) { return std::atan2(v.y, v.x); };
  const auto norm2 = [](Vec v) { return v.x * v.x + v.y * v.y; };
  Miss worst;
  const auto consider = [&](double first_turn, double lever, double sign) {
    const double below = -std::remainder(first_turn, kTwoPi);  // short of a whole turn by this [rad]
    if (!(below > -1e-12 && below < GuardedDubinsStateSpace::kWindow)) return;
    const double miss = (std::max(below, 0.0) + 1e-9) * lever;
    if (miss > worst.turning_radii) worst = {miss, sign};
  };
  // LSL and RSR: the straight joins the two centres.
  const Vec ll = between(left1, left2), rr = between(right1, right2);
  consider(angle(ll) - alpha, std::sqrt(norm2(ll)), -1.0);
  consider(alpha - angle(rr), std::sqrt(norm2(rr)), +1.0);
  // LSR and RSL: the straight crosses between centres D apart, length sqrt(D^2 - 4).
  const Vec lr = between(left1, right2), rl = between(right1, left2);
  if (norm2(lr) >= 4.0 - 1e-6) {
    const double straight = std::sqrt(std::max(norm2(lr) - 4.0, 0.0));
    consider(angle(lr) + std::atan2(2.0, straight) - alpha, std::sqrt(norm2(lr)), -1.0);
  }
  if (norm2(rl) >= 4.0 - 1e-6) {
    const double straight = std::sqrt(std::max(norm2(rl) - 4.0, 0.0));
    consider(alpha - angle(rl) + std::atan2(2.0, straight), std::sqrt(norm2(rl)), +1.0);
  }
  // RLR and LRL: a middle circle touches both, centres D < 4 apart; OMPL
  // takes its long arc, 2 pi - gamma with cos(gamma) = 1 - D^2 / 8.
  if (norm2(rr) > 0.0 && norm2(rr) < 16.0) {
    const double gamma = std::acos(1.0 - norm2(rr) / 8.0);
    consider(alpha - angle(rr) + kPi - 0.5 * gamma, 4.0, +1.0);
  }
  if (norm2(ll) > 0.0 && norm2(ll) < 16.0) {
    const double gamma = std::acos(1.0 - norm2(ll) / 8.0);
    consider(angle(ll) - alpha + kPi - 0.5 * gamma, 4.0, -1.0);
  }
  return worst;
}

}  // namespace

double GuardedDubinsStateSpace::heading_nudge(const ob::State* from, const ob::State* to) const {
  const auto* a = from->as<StateType>();
  const auto* b = to->as<StateType>();
  // OMPL's frame and headings (DubinsStateSpace::dubins).
  const double dx = b->getX() - a->getX(), dy = b->getY() - a->getY();
  const double d = std::sqrt(dx * dx + dy * dy) / rho_;
  const double th = std::atan2(dy, dx);
  // OMPL's answer without a word: the same place and heading.
  if (d < 1e-6 && std::abs(ompl_mod2pi(a->getYaw() - th) - ompl_mod2pi(b->getYaw() - th)) < 1e-6) return 0.0;
  const auto miss_with = [&](double nudge) {
    return rounding_miss(d, ompl_mod2pi(a->getYaw() + nudge - th), ompl_mod2pi(b->getYaw() - th));
  };
  const Miss miss = miss_with(0.0);
  if (!(miss.turning_radii > kSafeMiss)) return 0.0;
  // Towards a short first turn first; the other way only if that lands
  // another word in the window.
  for (int k = 1; k <= 8; ++k) {
    for (double sign : {miss.nudge_sign, -miss.nudge_sign}) {
      const double nudge = sign * k * kNudge;
      if (!(miss_with(nudge).turning_radii > kSafeMiss)) return nudge;
    }
  }
  return miss.nudge_sign * 9 * kNudge;  // not reached: each step moves every word's first turn by about kNudge
}

void GuardedDubinsStateSpace::turned(const ob::State* from, double nudge, ob::State* scratch) const {
  turned_pairs_.fetch_add(1, std::memory_order_relaxed);
  copyState(scratch, from);
  auto* s = scratch->as<StateType>();
  s->setYaw(s->getYaw() + nudge);
}

double GuardedDubinsStateSpace::distance(const ob::State* from, const ob::State* to) const {
  const double nudge = heading_nudge(from, to);
  if (nudge == 0.0) return DubinsStateSpace::distance(from, to);
  ob::State* start = allocState();
  turned(from, nudge, start);
  const double length = DubinsStateSpace::distance(start, to);
  freeState(start);
  return length;
}

void GuardedDubinsStateSpace::interpolate(const ob::State* from, const ob::State* to, double t, bool& first_time,
                                          DubinsPath& path, ob::State* state) const {
  // Once the word is known, and at the ends, OMPL computes no word.
  if (!first_time || t <= 0.0 || t >= 1.0) {
    DubinsStateSpace::interpolate(from, to, t, first_time, path, state);
    return;
  }
  const double nudge = heading_nudge(from, to);
  if (nudge == 0.0) {
    DubinsStateSpace::interpolate(from, to, t, first_time, path, state);
    return;
  }
  ob::State* start = allocState();
  turned(from, nudge, start);
  path = dubins(start, to);
  freeState(start);
  first_time = false;
  DubinsStateSpace::interpolate(from, path, t, state);  // flown from the given state
}

}  // namespace uavbench
