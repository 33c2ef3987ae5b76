#include "uavbench/planners/planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace uavbench {

LandingReach landing_reach(const Scene& scene, const UavState& s, const Goal& goal) {
  const double dx = std::max(0.0, std::abs(s.x - goal.x) - scene.landing.lx);
  const double dy = std::max(0.0, std::abs(s.y - goal.y) - scene.landing.ly);
  const KinematicParams& k = scene.kinematics;
  // z falls by v2 per second: the last step before the ground still counts.
  return {std::hypot(dx, dy), k.v1 * s.z / k.v2 + k.v1 * k.dt};
}

std::string landing_out_of_reach(const Scene& scene) {
  const auto [distance, reach] = landing_reach(scene, scene.start.nominal(), scene.goal.nominal());
  if (distance <= reach) return "";
  char text[160];
  std::snprintf(text, sizeof text, "the landing square is out of reach: it is %.1f m away, and the ground comes after %.1f m",
                distance, reach);
  return text;
}

PlanResult result_of_flight(const Flight& flight, double planning_time_s, const std::string& flight_name) {
  PlanResult result;
  result.path = flight.path;
  result.planning_time_s = planning_time_s;
  result.statistics["steps"] = flight.steps;
  if (flight.success && !flight.collided) {
    result.status = PlanStatus::kExactSolution;
    result.time_to_first_solution_s = planning_time_s;
  } else {
    result.status = PlanStatus::kApproximateSolution;
    result.message = "no solution: the " + flight_name + " flight " +
                     (flight.success ? "lands but collides" : "misses the landing square");
  }
  return result;
}

std::string to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExactSolution: return "exact";
    case PlanStatus::kApproximateSolution: return "approximate";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kInvalidProblem: return "invalid_problem";
  }
  return "unknown";
}

namespace {
bool g_planner_diagnostics = false;
}  // namespace

void set_planner_diagnostics(bool on) { g_planner_diagnostics = on; }
bool planner_diagnostics() { return g_planner_diagnostics; }

}  // namespace uavbench
