#pragma once

// Easy and hard queries (docs/generalisation.md, "Easy and hard queries"): a
// query is easy when a curve that needs no planning already lands clean —
// the straight segment from the start to the goal (the heading ignored), or
// the shortest Dubins curve from the start pose to the goal. Checked without
// a replay: the curve is sampled at the scene's step (v1 dt along it, z
// falling by v2 dt a sample, as the UAV's own clock) and each sample's body
// sphere is asked of the scene's FCL collision world; the curve lands clean
// when it enters the landing square before the ground with no sample in
// contact. The rates of the report are given for both parts, so that a
// method's rate is not read as its rate where planning matters.
//
// The Dubins curve is OMPL's (DubinsStateSpace, through the planners' guarded
// space) with turning radius v1 / kEasyQueryYawRate; the goal's heading is
// free, so the shortest is taken over kEasyQueryGoalHeadings final headings.

#include <vector>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/scene.hpp"
#include "uavbench/eval/queries/query_scoring.hpp"

namespace uavbench::eval {

// The dubins planners' default max_yaw_rate [rad/s]: turning radius 5 m at v1 = 2.
inline constexpr double kEasyQueryYawRate = 0.4;
// Final headings tried for the shortest Dubins curve: every 5 degrees.
inline constexpr int kEasyQueryGoalHeadings = 72;

struct QueryEase {
  bool straight_clean = false;
  bool dubins_clean = false;
  bool easy() const { return straight_clean || dubins_clean; }
};

// `world` is the scene's (CollisionWorld(scene)): obstacles are the same for
// every query.
QueryEase query_ease(const Scene& scene, const CollisionWorld& world, const Query& query);

// easy() of every query, in order.
std::vector<bool> easy_queries(const Scene& scene, const std::vector<Query>& queries);

// easy() of the queries of a queries.csv, which keeps each start's x, y
// and psi and the goal: z and psi_dot are the scene's, which the report
// needs fixed (as in every built-in randomised scene). Empty when they
// are not: the split is then unknown.
std::vector<bool> easy_outcomes(const Scene& scene, const std::vector<QueryOutcome>& outcomes);

}  // namespace uavbench::eval
