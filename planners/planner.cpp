#include "uavbench/planners/planner.hpp"

namespace uavbench {

std::string to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExactSolution: return "exact";
    case PlanStatus::kApproximateSolution: return "approximate";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kInvalidProblem: return "invalid_problem";
  }
  return "unknown";
}

}  // namespace uavbench
