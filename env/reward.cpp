#include "uavbench/env/reward.hpp"

#include <algorithm>
#include <cmath>

namespace uavbench {

namespace reward_terms {

double shaping(const RewardParams& p, const UavState& s, const Goal& g) {
  const double dx = s.x - g.x;
  const double dy = s.y - g.y;
  return -p.k1 * (dx * dx + dy * dy) - p.k2 * s.z * s.z;
}

double landing_bonus(const RewardParams& p, const LandingSquare& l, const UavState& s, const Goal& g) {
  if (!in_landing_square(l, s, g)) return 0.0;
  return p.centring > 0.0 ? p.c1 + p.centring * landing_centring(l, s, g) : p.c1;
}

double landing_centring(const LandingSquare& l, const UavState& s, const Goal& g) {
  const double across = std::abs(-std::sin(s.psi) * (s.x - g.x) + std::cos(s.psi) * (s.y - g.y));
  const double half_width = l.lx * std::abs(std::sin(s.psi)) + l.ly * std::abs(std::cos(s.psi));
  return std::max(0.0, 1.0 - across / half_width);
}

double obstacle_penalty(const RewardParams& p, const std::vector<Cylinder>& obstacles, const UavState& s) {
  // A plain loop beats the broadphase here: one multiply-add per obstacle,
  // no branches to mispredict until the margin is entered.
  double penalty = 0.0;
  for (const Cylinder& o : obstacles) {
    const double dx = s.x - o.x;
    const double dy = s.y - o.y;
    if (dx * dx + dy * dy - o.radius * o.radius <= p.c3) penalty -= p.c2;
  }
  return penalty;
}

}  // namespace reward_terms

bool in_landing_square(const LandingSquare& l, const UavState& s, const Goal& g) {
  return std::abs(s.x - g.x) <= l.lx && std::abs(s.y - g.y) <= l.ly;
}

bool reached_ground(const UavState& s) { return s.z <= kGroundTolerance; }

double scene_reward(const Scene& scene, const UavState& s, const Goal& g) {
  return reward_terms::shaping(scene.reward, s, g) +
         reward_terms::landing_bonus(scene.reward, scene.landing, s, g) +
         reward_terms::obstacle_penalty(scene.reward, scene.obstacles, s);
}

}  // namespace uavbench
