#include "uavbench/planners/ompl_solve.hpp"

#include <chrono>
#include <cstdlib>

#include <ompl/base/PlannerTerminationCondition.h>

namespace uavbench::ompl_uav {

namespace ob = ompl::base;

SolveRecord solve_with_record(ob::Planner& planner, const ob::ProblemDefinitionPtr& pdef, double time_limit_s) {
  using Clock = std::chrono::steady_clock;
  SolveRecord record;
  Clock::time_point begin = Clock::now();
  auto elapsed = [&begin] { return std::chrono::duration<double>(Clock::now() - begin).count(); };

  pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
        const double now = elapsed();
        if (record.improvements == 0) record.time_to_first_solution_s = now;
        record.time_to_best_solution_s = now;
        record.best_cost = cost.value();
        ++record.improvements;
      });
  planner.setProblemDefinition(pdef);
  begin = Clock::now();
  planner.setup();
  record.status = planner.solve(ob::timedPlannerTerminationCondition(time_limit_s));
  record.planning_time_s = elapsed();
  pdef->setIntermediateSolutionCallback(nullptr);

  const bool exact = record.status == ob::PlannerStatus::EXACT_SOLUTION;
  if (exact && record.time_to_first_solution_s < 0.0) {
    record.time_to_first_solution_s = record.planning_time_s;
    record.time_to_best_solution_s = record.planning_time_s;
  }
  if (!exact) {
    record.time_to_first_solution_s = -1.0;
    record.time_to_best_solution_s = -1.0;
  }

  for (const auto& [name, get] : planner.getPlannerProgressProperties()) {
    char* end = nullptr;
    const std::string text = get();
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str()) continue;
    // "best cost REAL" -> "best_cost": drop the type, join the words.
    std::string key = name.substr(0, name.rfind(' '));
    for (char& c : key) c = c == ' ' ? '_' : c;
    record.progress[key] = value;
  }
  return record;
}

void add_solve_statistics(const SolveRecord& record, std::map<std::string, double>* statistics) {
  (*statistics)["solutions_reported"] = record.improvements;
  if (record.time_to_best_solution_s >= 0.0) (*statistics)["time_to_best_solution_s"] = record.time_to_best_solution_s;
  for (const auto& [key, value] : record.progress) (*statistics)["ompl_" + key] = value;
}

}  // namespace uavbench::ompl_uav
