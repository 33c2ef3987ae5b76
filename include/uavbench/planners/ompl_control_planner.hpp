#pragma once

#include <functional>
#include <memory>
#include <string>

#include "uavbench/planners/ompl_state_space.hpp"
#include "uavbench/planners/planner.hpp"

namespace uavbench {

// OMPL's kinodynamic (control-based) planners on the exact discrete UAV
// kinematics: the state propagator is the environment's step, so the
// planned torques replay to the planned states (ompl_state_space.hpp).
//
// - rrt: kinodynamic RRT (LaValle & Kuffner, "Randomized kinodynamic
//   planning", IJRR 2001); extends towards samples with the best of
//   `directed_samples` random controls.
// - sst: Stable Sparse RRT (Li, Littlefield & Bekris, "Asymptotically
//   optimal sampling-based kinodynamic planning", IJRR 2016); minimises the
//   negative return (NegativeReturnObjective) and runs until the time limit.
// - kpiece1: KPIECE (Sucan & Kavraki, "A sampling-based tree planner for
//   systems with complex dynamics", IEEE T-RO 2012), on the (x, y)
//   projection.
// - est: Expansive Space Trees (Hsu, Latombe & Motwani, "Path planning in
//   expansive configuration spaces", IJCGA 1999), on the (x, y) projection.
// - pdst: Path-Directed Subdivision Trees (Ladd & Kavraki, "Motion planning
//   in the presence of drift, underactuation and discrete system changes",
//   RSS 2005), on the (x, y) projection.
//
// All but SST stop at their first solution. The returned Path is the flight
// of the planned torques (replay()); `planned_vs_flown_difference` in the
// statistics checks that OMPL's states are exactly the flown ones.
class OmplControlPlanner : public Planner {
 public:
  enum class Algorithm { kRrt, kSst, kKpiece1, kEst, kPdst };

  explicit OmplControlPlanner(Algorithm algorithm);

  std::string name() const override;
  PlanResult plan(const Scene& scene, const PlanBudget& budget, std::uint64_t seed) override;

 private:
  // The configured OMPL planner of algorithm_ and how to read its tree size.
  struct ConfiguredPlanner {
    std::shared_ptr<ompl::base::Planner> planner;
    std::function<double()> tree_size;
  };
  ConfiguredPlanner make_ompl_planner(const ompl_uav::ControlProblem& problem) const;

  Algorithm algorithm_;
  ompl_uav::ControlProblemOptions problem_;
  double goal_bias_ = 0.05;           // all: fraction of samples drawn in the landing square
  int directed_samples_ = 10;         // rrt: controls tried per extension, best kept
  double selection_radius_ = 1.0;     // sst: best-cost node within this radius is extended
  double pruning_radius_ = 0.3;       // sst: one witness (representative) per ball of this radius
  bool stop_at_first_solution_ = false;  // sst: stop at the first landing path instead of optimising
  double border_fraction_ = 0.8;      // kpiece1: share of expansions from border cells
};

}  // namespace uavbench
