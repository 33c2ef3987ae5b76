// bang-bang: a planner registered from outside the uavbench tree. This file
// is the whole method; CMakeLists.txt links it with uavbench::cli_main, which
// makes the program a full `uavbench` (train, plan, suite, report, ...) that
// also knows `bang-bang`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "uavbench/env/kinematics.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/planners/planner.hpp"
#include "uavbench/planners/planner_registry.hpp"

namespace {

using uavbench::PlanResult;
using uavbench::PlanStatus;

// Heading control with the largest torque (time-optimal for the double
// integrator psi'' = tau, Pontryagin's bang-bang): at every step, turn toward
// the bearing of the goal at full torque while the heading error is larger
// than the angle needed to stop the yaw rate at full torque, psi_dot² / (2
// tau_max); brake at full torque once it is not; inside `heading_tolerance`
// cancel the yaw rate and hold the heading. Obstacles are ignored: on a
// clear scene it flies the shortest turn to the goal, elsewhere it is a floor
// that the search-based planners must beat.
class BangBangPlanner : public uavbench::Planner {
 public:
  BangBangPlanner() {
    settings_.declare("torque_fraction", &torque_fraction_,
                      "fraction of the scene's torque bound used; less turns slower but overshoots less", 0.01, 1.0);
    settings_.declare("heading_tolerance", &heading_tolerance_,
                      "heading error [rad] within which the turn ends and the heading is held", 0.0, 1.0);
  }

  std::string name() const override { return "bang-bang"; }

  PlanResult plan(const uavbench::Scene& scene, const uavbench::PlanBudget& /*budget*/,
                  std::uint64_t /*seed*/) override {
    const auto begin = std::chrono::steady_clock::now();
    if (const std::string reason = uavbench::landing_out_of_reach(scene); !reason.empty()) {
      PlanResult invalid;
      invalid.status = PlanStatus::kInvalidProblem;
      invalid.message = reason;
      return invalid;
    }
    const uavbench::KinematicParams& k = scene.kinematics;
    const uavbench::Goal goal = scene.goal.nominal();
    const double max_torque = torque_fraction_ * std::min(-k.tau_min, k.tau_max);

    // The rule, state by state along the exact kinematics; fly() then scores
    // the torques, so the path replays by construction.
    std::vector<double> torques;
    uavbench::UavState s = scene.start.nominal();
    int switches = 0;
    for (int step = 0; step < scene.max_steps(); ++step) {
      const double tau = uavbench::clip_torque(k, torque_toward(s, goal, k.dt, max_torque));
      if (!torques.empty() && std::signbit(tau) != std::signbit(torques.back())) ++switches;
      torques.push_back(tau);
      s = uavbench::step_kinematics(k, s, tau);
    }
    const uavbench::Flight flight = uavbench::fly(scene, torques);
    PlanResult result = uavbench::result_of_flight(
        flight, std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(), "bang-bang");
    result.statistics["torque_sign_changes"] = switches;
    return result;
  }

 private:
  double torque_toward(const uavbench::UavState& s, const uavbench::Goal& goal, double dt, double max_torque) const {
    const double bearing = std::atan2(goal.y - s.y, goal.x - s.x);
    const double error = std::remainder(bearing - s.psi, 2.0 * std::numbers::pi);  // in [-pi, pi]
    if (std::abs(error) <= heading_tolerance_) return -s.psi_dot / dt;  // hold: cancel the yaw rate in one step
    const double stopping_angle = s.psi_dot * s.psi_dot / (2.0 * max_torque);
    const bool turning_toward = s.psi_dot * error > 0.0;
    if (turning_toward && stopping_angle >= std::abs(error)) return -std::copysign(max_torque, s.psi_dot);  // brake
    return std::copysign(max_torque, error);  // accelerate the turn
  }

  double torque_fraction_ = 1.0;     // of the scene's smaller torque bound
  double heading_tolerance_ = 0.01;  // [rad]
};

// One entry, added to the planner registry before main() runs.
const uavbench::PlannerRegistration bang_bang{{
    "bang-bang",
    "full torque toward the goal's bearing, braking on the switching curve, then hold (ignores obstacles)",
    [] { return std::make_unique<BangBangPlanner>(); },
}};

}  // namespace
