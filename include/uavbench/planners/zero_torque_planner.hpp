#pragma once

#include "uavbench/planners/planner.hpp"

namespace uavbench {

// The reference flight of the paper (Fig. 2): a constant torque, zero by
// default, from the start until the UAV lands or reaches the ground. From
// the default start it flies straight at the goal, the optimum of env1;
// elsewhere it is the floor every planner must beat. Also the worked example
// of docs/adding-a-planner.md.
class ZeroTorquePlanner : public Planner {
 public:
  ZeroTorquePlanner();

  std::string name() const override { return "zero-torque"; }
  PlanResult plan(const Scene& scene, const PlanBudget& budget, std::uint64_t seed) override;

 private:
  double torque_ = 0.0;  // held for the whole flight [N m]; clipped to the scene's bounds
};

}  // namespace uavbench
