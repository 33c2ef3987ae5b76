#pragma once

#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_state.hpp"

namespace uavbench {

// Ground is reached at z <= kGroundTolerance; the tolerance absorbs the
// floating error of subtracting v2 dt a hundred times.
inline constexpr double kGroundTolerance = 1e-9;

// The reward terms of the paper, each a pure function of (state, goal) so
// that hindsight relabelling can recompute them for any goal.
namespace reward_terms {

// Equation (quad): -k1 ((x-gx)² + (y-gy)²) - k2 z².
double shaping(const RewardParams& p, const UavState& s, const Goal& g);

// Equation (r2): c1 inside the landing square, else 0; plus, inside, the
// learner's centring pay (0 in every scene) times landing_centring().
double landing_bonus(const RewardParams& p, const LandingSquare& l, const UavState& s, const Goal& g);

// How near the line of flight through s passes the goal, across the square:
// 1 - e / w, floored at 0, where e is the goal's distance from the line and
// w the square's half-width seen across it (lx |sin psi| + ly |cos psi|).
// 1 on the centre line, 0 on a line that only grazes a corner or an edge;
// so a landing with a share near 1 still lands when its path drifts sideways.
double landing_centring(const LandingSquare& l, const UavState& s, const Goal& g);

// Equation (123): -c2 for every obstacle whose margin d² - r² <= c3 is entered.
double obstacle_penalty(const RewardParams& p, const std::vector<Cylinder>& obstacles, const UavState& s);

}  // namespace reward_terms

bool in_landing_square(const LandingSquare& l, const UavState& s, const Goal& g);
bool reached_ground(const UavState& s);

// r(s, g): the sum of the three terms above.
double scene_reward(const Scene& scene, const UavState& s, const Goal& g);

}  // namespace uavbench
