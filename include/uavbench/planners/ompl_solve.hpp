#pragma once

#include <map>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/base/ProblemDefinition.h>

namespace uavbench::ompl_uav {

// What one OMPL solve() call did, for PlanResult and the benchmark log.
struct SolveRecord {
  ompl::base::PlannerStatus status;
  double planning_time_s = 0.0;
  double time_to_first_solution_s = -1.0;  // first exact solution (-1: none)
  double time_to_best_solution_s = -1.0;   // last improvement: the time to convergence within the budget
  double best_cost = 0.0;                  // objective value of the last reported solution
  int improvements = 0;                    // intermediate solutions reported
  std::map<std::string, double> progress;  // the planner's numeric progress properties at the end
};

// Sets up `planner` on `pdef` and solves until an exact solution is found
// (planners that stop there) or `time_limit_s` elapses, recording the time
// of every intermediate solution the planner reports. Planners that report
// none get their first solution time from the end of solve(). (Tree sizes
// are the caller's: getPlannerData() takes longer than planning on big trees.)
SolveRecord solve_with_record(ompl::base::Planner& planner, const ompl::base::ProblemDefinitionPtr& pdef,
                              double time_limit_s);

// The record's counters as PlanResult statistics: solutions_reported,
// time_to_best_solution_s (when there was one) and the planner's progress
// properties as ompl_<name>.
void add_solve_statistics(const SolveRecord& record, std::map<std::string, double>* statistics);

}  // namespace uavbench::ompl_uav
