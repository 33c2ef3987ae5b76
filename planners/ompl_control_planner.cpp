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
  switch (algorithm_) {
    case Algorithm::kRrt: return "ompl-rrt";
    case Algorithm::kSst: return "ompl-sst";
    case Algorithm::kKpiece1: return "ompl-kpiece1";
    case Algorithm::kEst: return "ompl-est";
    case Algorithm::kPdst: return "ompl-pdst";
  }
  return "unknown";
}

PlanResult OmplControlPlanner::plan(const Scene& scene, const PlanBudget& budget, std::uint64_t seed) {
  PlanResult result;
  if (problem_.min_control_steps > problem_.max_control_steps) {
    result.status = PlanStatus::kInvalidProblem;
    result.message = "min_control_steps > max_control_steps";
    return result;
  }
  // Every RNG of OMPL is created below this line, from this seed.
  ompl_uav::seed_ompl(seed);
  const ompl_uav::ControlProblem problem = ompl_uav::make_control_problem(scene, problem_);
  if (!problem.si->isValid(problem.pdef->getStartState(0))) {
    // Say which of the validity checker's tests the start fails.
    const UavState start = scene.start.nominal();
    result.status = PlanStatus::kInvalidProblem;
    if (CollisionWorld(scene).collides(start)) {
      result.message = "the start state collides with an obstacle";
    } else if (!problem.si->satisfiesBounds(problem.pdef->getStartState(0))) {
      result.message = "the start state is outside the planning bounds";
    } else {
      result.message = landing_out_of_reach(scene);
      if (result.message.empty()) result.message = "the start state is invalid";
    }
    return result;
  }

  std::shared_ptr<ob::Planner> planner;
  std::function<double()> tree_size;
  switch (algorithm_) {
    case Algorithm::kRrt: {
      const unsigned samples = static_cast<unsigned>(directed_samples_);
      problem.si->setDirectedControlSamplerAllocator([samples](const oc::SpaceInformation* si) {
        return std::make_shared<oc::SimpleDirectedControlSampler>(si, samples);
      });
      auto rrt = std::make_shared<Rrt>(problem.si);
      tree_size = [rrt] { return rrt->tree_size(); };
      rrt->setGoalBias(goal_bias_);
      planner = rrt;
      break;
    }
    case Algorithm::kSst: {
      auto sst = std::make_shared<Sst>(problem.si);
      tree_size = [sst] { return sst->tree_size(); };
      sst->setGoalBias(goal_bias_);
      sst->setSelectionRadius(selection_radius_);
      sst->setPruningRadius(pruning_radius_);
      if (stop_at_first_solution_) {
        // Any finite cost satisfies an infinite threshold: SST stops there.
        problem.pdef->getOptimizationObjective()->setCostThreshold(
            ob::Cost(std::numeric_limits<double>::infinity()));
      }
      planner = sst;
      break;
    }
    case Algorithm::kKpiece1: {
      auto kpiece = std::make_shared<Kpiece1>(problem.si);
      tree_size = [kpiece] { return kpiece->tree_size(); };
      kpiece->setGoalBias(goal_bias_);
      kpiece->setBorderFraction(border_fraction_);
      planner = kpiece;
      break;
    }
    case Algorithm::kEst: {
      auto est = std::make_shared<Est>(problem.si);
      tree_size = [est] { return est->tree_size(); };
      est->setGoalBias(goal_bias_);
      planner = est;
      break;
    }
    case Algorithm::kPdst: {
      auto pdst = std::make_shared<Pdst>(problem.si);
      tree_size = [pdst] { return pdst->tree_size(); };
      pdst->setGoalBias(goal_bias_);
      planner = pdst;
      break;
    }
  }

  const auto begin = std::chrono::steady_clock::now();
  const ompl_uav::SolveRecord record = ompl_uav::solve_with_record(*planner, problem.pdef, budget.time_limit_s);
  result.planning_time_s = record.planning_time_s;
  result.time_to_first_solution_s = record.time_to_first_solution_s;
  const auto* goal = problem.pdef->getGoal()->as<ompl_uav::LandingSquareGoal>();
  if (record.time_to_first_solution_s >= 0.0 && goal->first_satisfied()) {
    result.time_to_first_solution_s = std::chrono::duration<double>(*goal->first_satisfied() - begin).count();
  }
  result.statistics["tree_size"] = tree_size();
  result.statistics["solutions_reported"] = record.improvements;
  if (record.time_to_best_solution_s >= 0.0) result.statistics["time_to_best_solution_s"] = record.time_to_best_solution_s;
  for (const auto& [key, value] : record.progress) result.statistics["ompl_" + key] = value;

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

  const auto& path = *problem.pdef->getSolutionPath()->as<oc::PathControl>();
  const double dt = scene.kinematics.dt;
  const Flight flight = fly(scene, ompl_uav::path_torques(path, dt));
  result.path = flight.path;
  result.statistics["planned_vs_flown_difference"] = ompl_uav::planned_vs_flown_difference(path, flight, dt);
  result.statistics["ompl_path_cost"] = ompl_uav::UavStateSpace::cost_to_come(path.getState(path.getStateCount() - 1));
  result.statistics["path_controls"] = static_cast<double>(path.getControlCount());

  // The replay is the judge, as for every method: OMPL's goal test sees its
  // own propagation, which can differ from the replay's by rounding either
  // way (a kept "approximate" path may land clean, an "exact" one clip).
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION && !problem.pdef->hasApproximateSolution();
  if (flight.success && !flight.collided) {
    result.status = PlanStatus::kExactSolution;
    // When OMPL never saw a solution, the first landing one is known only at the end.
    if (!exact || result.time_to_first_solution_s < 0.0) result.time_to_first_solution_s = result.planning_time_s;
  } else {
    result.status = PlanStatus::kApproximateSolution;
    result.time_to_first_solution_s = -1.0;
    result.message = flight.success ? "no solution: the best path lands after hitting an obstacle"
                                    : "no solution: no path lands within " + short_number(budget.time_limit_s) +
                                          " s; the best one ends " + short_number(problem.pdef->getSolutionDifference()) +
                                          " m from the landing square";
  }
  return result;
}

}  // namespace uavbench
