#include "uavbench/planners/ompl_control_planner.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include <ompl/control/SimpleDirectedControlSampler.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>

#include <cstdio>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/planners/ompl_solve.hpp"

namespace uavbench {

namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;

std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// OMPL keeps its trees protected; these expose their size (getPlannerData()
// would copy a tree of 10^5 states, slower than planning it).
struct Rrt : oc::RRT {
  using oc::RRT::RRT;
  double tree_size() const { return nn_ ? static_cast<double>(nn_->size()) : 0.0; }
};
struct Sst : oc::SST {
  using oc::SST::SST;
  double tree_size() const { return nn_ ? static_cast<double>(nn_->size()) : 0.0; }
};
struct Kpiece1 : oc::KPIECE1 {
  using oc::KPIECE1::KPIECE1;
  double tree_size() const { return tree_.size; }
};
struct Est : oc::EST {
  using oc::EST::EST;
  double tree_size() const { return tree_.size; }
};
struct Pdst : oc::PDST {
  using oc::PDST::PDST;
  double tree_size() const { return static_cast<double>(priorityQueue_.size()); }
};

}  // namespace

OmplControlPlanner::OmplControlPlanner(Algorithm algorithm) : algorithm_(algorithm) {
  Settings& s = settings_;
  s.declare("goal_bias", &goal_bias_, "fraction of samples drawn in the landing square", 0.0, 1.0);
  s.declare("min_control_steps", &problem_.min_control_steps, "shortest time a sampled torque is held [dt steps]", 1,
            200);
  s.declare("max_control_steps", &problem_.max_control_steps,
            "longest time a sampled torque is held [dt steps]; longer motions explore faster, shorter ones steer finer",
            1, 200);
  s.declare("prune_unreachable", &problem_.prune_unreachable,
            "treat states that can no longer reach the landing square before the ground as invalid (loses no path)");
  s.declare("psi_dot_bound", &problem_.psi_dot_bound, "|yaw rate| the search covers [rad/s]", 0.01, 100.0);
  s.declare("z_weight", &problem_.z_weight, "weight of z (the clock) in the state distance", 0.0, 100.0);
  s.declare("psi_weight", &problem_.psi_weight, "weight of yaw in the state distance [m/rad]", 0.0, 100.0);
  s.declare("psi_dot_weight", &problem_.psi_dot_weight, "weight of yaw rate in the state distance [m s/rad]", 0.0,
            100.0);
  switch (algorithm_) {
    case Algorithm::kRrt:
      s.declare("directed_samples", &directed_samples_,
                "random controls tried per extension towards a sample; the closest is kept", 1, 1000);
      break;
    case Algorithm::kSst:
      s.declare("selection_radius", &selection_radius_,
                "the lowest-cost node within this distance of a sample is extended (larger: greedier in cost)", 0.0,
                100.0);
      s.declare("pruning_radius", &pruning_radius_,
                "one witness keeps the best node per ball of this radius (larger: sparser tree, faster, coarser)",
                0.0, 100.0);
      s.declare("stop_at_first_solution", &stop_at_first_solution_,
                "stop at the first landing path instead of optimising until the time limit");
      s.declare("clearance_weight", &problem_.clearance_weight,
                "extra cost per step w * max(0, clearance_distance - clearance); 0: the cost is exactly -return",
                0.0, 1000.0);
      s.declare("clearance_distance", &problem_.clearance_distance,
                "clearance below which the clearance cost applies [m]", 0.0, 10.0);
      break;
    case Algorithm::kKpiece1:
      s.declare("border_fraction", &border_fraction_, "share of expansions started from border cells", 0.0, 1.0);
      [[fallthrough]];
    case Algorithm::kEst:
    case Algorithm::kPdst:
      s.declare("projection_cell", &problem_.projection_cell, "cell size of the (x, y) projection [m]", 0.01, 100.0);
      break;
  }
}

std::string OmplControlPlanner::name() const {
  static const char* const names[] = {"ompl-rrt", "ompl-sst", "ompl-kpiece1", "ompl-est", "ompl-pdst"};
  return names[static_cast<int>(algorithm_)];
}

namespace {

// Which of the validity checker's tests the start fails ("" when it passes).
std::string invalid_start_reason(const Scene& scene, const ompl_uav::ControlProblem& problem) {
  if (problem.si->isValid(problem.pdef->getStartState(0))) return "";
  if (CollisionWorld(scene).collides(scene.start.nominal())) return "the start state collides with an obstacle";
  if (!problem.si->satisfiesBounds(problem.pdef->getStartState(0))) {
    return "the start state is outside the planning bounds";
  }
  const std::string reason = landing_out_of_reach(scene);
  return reason.empty() ? "the start state is invalid" : reason;
}

// The replay is the judge, as for every method: OMPL's goal test sees its
// own propagation, which can differ from the replay's by rounding either
// way (a kept "approximate" path may land clean, an "exact" one clip).
void judge_flight(const Flight& flight, bool exact, double best_difference, const PlanBudget& budget,
                  PlanResult* result) {
  if (flight.success && !flight.collided) {
    result->status = PlanStatus::kExactSolution;
    // When OMPL never saw a solution, the first landing one is known only at the end.
    if (!exact || result->time_to_first_solution_s < 0.0) result->time_to_first_solution_s = result->planning_time_s;
    return;
  }
  result->status = PlanStatus::kApproximateSolution;
  result->time_to_first_solution_s = -1.0;
  result->message = flight.success ? "no solution: the best path lands after hitting an obstacle"
                                   : "no solution: no path lands within " + short_number(budget.time_limit_s) +
                                         " s; the best one ends " + short_number(best_difference) +
                                         " m from the landing square";
}

}  // namespace

OmplControlPlanner::ConfiguredPlanner OmplControlPlanner::make_ompl_planner(
    const ompl_uav::ControlProblem& problem) const {
  switch (algorithm_) {
    case Algorithm::kRrt: {
      const unsigned samples = static_cast<unsigned>(directed_samples_);
      problem.si->setDirectedControlSamplerAllocator([samples](const oc::SpaceInformation* si) {
        return std::make_shared<oc::SimpleDirectedControlSampler>(si, samples);
      });
      auto rrt = std::make_shared<Rrt>(problem.si);
      rrt->setGoalBias(goal_bias_);
      return {rrt, [rrt] { return rrt->tree_size(); }};
    }
    case Algorithm::kSst: {
      auto sst = std::make_shared<Sst>(problem.si);
      sst->setGoalBias(goal_bias_);
      sst->setSelectionRadius(selection_radius_);
      sst->setPruningRadius(pruning_radius_);
      if (stop_at_first_solution_) {
        // Any finite cost satisfies an infinite threshold: SST stops there.
        problem.pdef->getOptimizationObjective()->setCostThreshold(
            ob::Cost(std::numeric_limits<double>::infinity()));
      }
      return {sst, [sst] { return sst->tree_size(); }};
    }
    case Algorithm::kKpiece1: {
      auto kpiece = std::make_shared<Kpiece1>(problem.si);
      kpiece->setGoalBias(goal_bias_);
      kpiece->setBorderFraction(border_fraction_);
      return {kpiece, [kpiece] { return kpiece->tree_size(); }};
    }
    case Algorithm::kEst: {
      auto est = std::make_shared<Est>(problem.si);
      est->setGoalBias(goal_bias_);
      return {est, [est] { return est->tree_size(); }};
    }
    case Algorithm::kPdst: break;
  }
  auto pdst = std::make_shared<Pdst>(problem.si);
  pdst->setGoalBias(goal_bias_);
  return {pdst, [pdst] { return pdst->tree_size(); }};
}

PlanResult OmplControlPlanner::plan(const Scene& scene, const PlanBudget& budget, std::uint64_t seed) {
  PlanResult result;
  if (problem_.min_control_steps > problem_.max_control_steps) {
    result.status = PlanStatus::kInvalidProblem;
    result.message = "min_control_steps > max_control_steps";
    return result;
  }
  // 1. The problem. Every RNG of OMPL is created below this line, from this seed.
  ompl_uav::seed_ompl(seed);
  const ompl_uav::ControlProblem problem = ompl_uav::make_control_problem(scene, problem_);
  if (const std::string reason = invalid_start_reason(scene, problem); !reason.empty()) {
    result.status = PlanStatus::kInvalidProblem;
    result.message = reason;
    return result;
  }

  // 2. Solve, timing the first landing from the goal test itself.
  const ConfiguredPlanner configured = make_ompl_planner(problem);
  const auto begin = std::chrono::steady_clock::now();
  const ompl_uav::SolveRecord record = ompl_uav::solve_with_record(*configured.planner, problem.pdef, budget.time_limit_s);
  result.planning_time_s = record.planning_time_s;
  result.time_to_first_solution_s = record.time_to_first_solution_s;
  const auto* goal = problem.pdef->getGoal()->as<ompl_uav::LandingSquareGoal>();
  if (record.time_to_first_solution_s >= 0.0 && goal->first_satisfied()) {
    result.time_to_first_solution_s = std::chrono::duration<double>(*goal->first_satisfied() - begin).count();
  }
  result.statistics["tree_size"] = configured.tree_size();
  ompl_uav::add_solve_statistics(record, &result.statistics);

  const ob::PlannerStatus::StatusType status = record.status;
  if (status == ob::PlannerStatus::INVALID_START || status == ob::PlannerStatus::INVALID_GOAL ||
      status == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE) {
    result.status = PlanStatus::kInvalidProblem;
    result.message = "OMPL: " + record.status.asString();
    return result;
  }
  if (!problem.pdef->hasSolution()) {
    result.status = PlanStatus::kTimeout;
    result.message = "no path within " + short_number(budget.time_limit_s) + " s";
    return result;
  }

  // 3. Fly the planned torques.
  const auto& path = *problem.pdef->getSolutionPath()->as<oc::PathControl>();
  const double dt = scene.kinematics.dt;
  const Flight flight = fly(scene, ompl_uav::path_torques(path, dt));
  result.path = flight.path;
  result.statistics["planned_vs_flown_difference"] = ompl_uav::planned_vs_flown_difference(path, flight, dt);
  result.statistics["ompl_path_cost"] = ompl_uav::UavStateSpace::cost_to_come(path.getState(path.getStateCount() - 1));
  result.statistics["path_controls"] = static_cast<double>(path.getControlCount());

  // 4. Judge the flight.
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION && !problem.pdef->hasApproximateSolution();
  judge_flight(flight, exact, problem.pdef->getSolutionDifference(), budget, &result);
  return result;
}

}  // namespace uavbench
