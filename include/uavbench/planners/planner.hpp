#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "uavbench/env/path.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene.hpp"
#include "uavbench/core/settings.hpp"

namespace uavbench {

enum class PlanStatus {
  kExactSolution,        // the path ends in the landing square
  kApproximateSolution,  // the best path found does not land
  kTimeout,              // nothing usable within the budget
  kInvalidProblem,       // the problem cannot be posed (e.g. start invalid)
};

std::string to_string(PlanStatus status);

// Whether planners may print their libraries' own diagnostics (OMPL's
// warnings) on stderr: off unless a command runs with --verbose, so that
// stderr carries only what uavbench itself has to say.
void set_planner_diagnostics(bool on);
bool planner_diagnostics();

struct PlanBudget {
  double time_limit_s = 10.0;  // every planner stops by then
};

// The longest budget a caller may give (about 11.6 days): planners turn it
// into a clock deadline, and much beyond this the clock's count overflows.
constexpr double kMaxTimeLimitS = 1e6;

// From state `s`: how far the landing square's nearest point is, and how
// far the UAV can fly before z reaches the ground (the last step before it
// still counts). A landing is out of reach when distance > reach.
struct LandingReach {
  double distance = 0.0;  // [m]
  double reach = 0.0;     // [m]
};
LandingReach landing_reach(const Scene& scene, const UavState& s, const Goal& goal);

// Why no path from the scene's nominal start can land ("" when one might):
// the landing_reach of that start. Planners report it as an invalid
// problem, in these words.
std::string landing_out_of_reach(const Scene& scene);

struct PlanResult {
  PlanStatus status = PlanStatus::kTimeout;
  // Replays torque by torque through the scene to the same states (1e-9).
  Path path;
  double planning_time_s = 0.0;
  double time_to_first_solution_s = -1.0;  // -1: no solution found
  // Planner-specific counters for run.json and benchmark logs
  // (iterations, tree size, objective value, ...).
  std::map<std::string, double> statistics;
  std::string message;  // one line for the user when status is not exact
};

// The answer of a planner that flies once instead of searching (a torque
// rule, a fixed profile): the flight's path, exact when it lands without a
// collision (its first solution is then), approximate otherwise, with a
// message naming the flight, e.g. "the constant-torque flight misses the
// landing square"; `statistics["steps"]` is the flight's length.
PlanResult result_of_flight(const Flight& flight, double planning_time_s, const std::string& flight_name);

// A planner turns a scene into a Path within a time budget. Implement plan()
// and declare tunables in the constructor through settings(); register the
// class in planners/planner_registry.cpp (docs/adding-a-planner.md).
class Planner {
 public:
  virtual ~Planner() = default;
  Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  virtual std::string name() const = 0;
  virtual PlanResult plan(const Scene& scene, const PlanBudget& budget, std::uint64_t seed) = 0;

  Settings& settings() { return settings_; }
  const Settings& settings() const { return settings_; }

 protected:
  Settings settings_;
};

}  // namespace uavbench
