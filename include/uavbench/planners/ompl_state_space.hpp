#pragma once

#include <chrono>
#include <memory>
#include <optional>

#include <ompl/base/Goal.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/util/RandomNumbers.h>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_state.hpp"

// The UAV scene posed as an OMPL control problem: the pieces every OMPL
// control planner of uavbench shares (ompl_control_planner.hpp uses them).
//
// - State: the paper's (x, y, z, psi, psi_dot) plus one bookkeeping
//   coordinate, the cost to come (the negative return accumulated by the
//   propagator). That coordinate has weight 0 in the distance and is never
//   tested by validity or the goal: the search runs in the 5-D kinematic
//   space, and SST's objective (OMPL 1.5.2 computes motion costs from the
//   two end states only) reads the exact return from it.
// - psi is a plain real coordinate, not SO2: step_kinematics never wraps
//   it, so the planned states equal the replayed ones bit for bit.
// - Control: tau in [tau_min, tau_max]; the propagator is step_kinematics,
//   one call per propagation step (setPropagationStepSize(dt)).
// - Terminal states are absorbing, as in the environment: once in the
//   landing square (or on the ground) a state no longer moves, so a motion
//   that crosses the landing square mid-way ends in the goal.
// - Validity: FCL (CollisionWorld), z above the ground unless landed,
//   inside the planning bounds (the search region; replay has no walls),
//   and (by default) the landing square still within reach of the clock.
namespace uavbench::ompl_uav {

namespace ob = ompl::base;
namespace oc = ompl::control;

enum Coordinate : unsigned { kX = 0, kY, kZ, kPsi, kPsiDot, kCostToCome, kDimension };

struct ControlProblemOptions {
  double psi_dot_bound = 0.8;       // |psi_dot| covered by sampling and validity [rad/s]
  double psi_span = 6.283185307179586;  // psi sampled within start psi +- span [rad]
  double z_weight = 0.5;            // distance weights; x and y have weight 1
  double psi_weight = 1.0;
  double psi_dot_weight = 1.0;
  double projection_cell = 1.0;     // (x, y) cell size for KPIECE1, EST, PDST [m]
  int min_control_steps = 1;        // a control is held for this many dt ...
  int max_control_steps = 20;       // ... up to this many
  // Extra cost per step w * max(0, d - clearance) near obstacles; 0 keeps
  // the SST cost equal to the negative return exactly.
  double clearance_weight = 0.0;
  double clearance_distance = 0.3;
  // Treat states from which the landing square is out of reach before the
  // ground as invalid: the xy distance left to the square exceeds
  // v1 z / v2, the farthest the UAV can still fly. A necessary condition for
  // landing, so no landing path is lost; the search stops wasting states
  // the clock has already doomed.
  bool prune_unreachable = true;
};

// 6-D real vector space with a weighted Euclidean distance on the first five
// coordinates (x, y, z, psi, psi_dot); the cost-to-come coordinate is ignored.
class UavStateSpace : public ob::RealVectorStateSpace {
 public:
  UavStateSpace(const Scene& scene, const ControlProblemOptions& options);

  double distance(const ob::State* a, const ob::State* b) const override;
  double getMaximumExtent() const override;

  static UavState to_uav_state(const ob::State* state);
  static double cost_to_come(const ob::State* state);
  static void set(ob::State* state, const UavState& s, double cost_to_come);

 private:
  double weights_[kCostToCome];
};

// The environment's step (step_kinematics) as OMPL's state propagator, with
// the cost to come advanced by -r(s_{t+1}, g) per step.
class UavStatePropagator : public oc::StatePropagator {
 public:
  UavStatePropagator(const oc::SpaceInformationPtr& si, const Scene& scene, const ControlProblemOptions& options);
  void propagate(const ob::State* state, const oc::Control* control, double duration, ob::State* result) const override;
  bool canPropagateBackward() const override { return false; }

 private:
  Scene scene_;
  uavbench::Goal goal_;
  CollisionWorld world_;  // only for the optional clearance cost
  double clearance_weight_;
  double clearance_distance_;
};

class UavValidityChecker : public ob::StateValidityChecker {
 public:
  UavValidityChecker(const ob::SpaceInformationPtr& si, const Scene& scene, bool prune_unreachable);
  bool isValid(const ob::State* state) const override;

 private:
  Scene scene_;
  uavbench::Goal goal_;
  CollisionWorld world_;
  bool prune_unreachable_;
};

// The landing square as a goal region: satisfied exactly when the
// environment's in_landing_square() holds; distance is the Chebyshev
// distance to the square (0 inside). Goal samples lie in the square.
class LandingSquareGoal : public ob::GoalSampleableRegion {
 public:
  LandingSquareGoal(const ob::SpaceInformationPtr& si, const Scene& scene);
  bool isSatisfied(const ob::State* state) const override;
  bool isSatisfied(const ob::State* state, double* distance) const override;
  double distanceGoal(const ob::State* state) const override;
  void sampleGoal(ob::State* state) const override;
  unsigned int maxSampleCount() const override { return 1000000000u; }

  // When a state first satisfied the goal: planners test only the states
  // they add, so this is the time of the first solution even for planners
  // that report no intermediate solutions (SST in OMPL 1.5.2).
  std::optional<std::chrono::steady_clock::time_point> first_satisfied() const { return first_satisfied_; }

 private:
  mutable std::optional<std::chrono::steady_clock::time_point> first_satisfied_;
  Scene scene_;
  uavbench::Goal goal_;
  ob::StateSamplerPtr sampler_;
  mutable ompl::RNG rng_;
};

// (x, y) projection for KPIECE1, EST and PDST.
class XyProjection : public ob::ProjectionEvaluator {
 public:
  XyProjection(const ob::StateSpace* space, double cell_size);
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override;
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override;

 private:
  double cell_size_;
};

// Cost = the negative return of the states a motion adds, read from the
// cost-to-come coordinate: minimising it maximises the paper's return
// (shorter flights accumulate less -k1 d² - k2 z², landing gives -c1,
// entering an obstacle margin costs c2), plus the optional clearance term.
// The threshold is -infinity so that SST uses its whole time budget.
class NegativeReturnObjective : public ob::OptimizationObjective {
 public:
  explicit NegativeReturnObjective(const ob::SpaceInformationPtr& si);
  ob::Cost stateCost(const ob::State* state) const override;
  ob::Cost motionCost(const ob::State* from, const ob::State* to) const override;
};

struct ControlProblem {
  oc::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
};

// Builds the space information (space, controls, propagator, validity,
// projection, step size dt) and the problem (start, landing-square goal,
// negative-return objective) for the scene's nominal start and goal.
ControlProblem make_control_problem(const Scene& scene, const ControlProblemOptions& options);

// The torques of a control path, one per dt step.
std::vector<double> path_torques(const oc::PathControl& path, double dt);

// Largest difference between the states OMPL stored at the control
// boundaries of `path` and the flown states at the same steps (a boundary
// after the flight's terminal state is compared with that state: terminal
// states are absorbing). Tests that the planner's propagator is the
// environment's step.
double planned_vs_flown_difference(const oc::PathControl& path, const Flight& flight, double dt);

// Seeds OMPL's global seed generator (every RNG created afterwards draws
// from it) and keeps OMPL's console quiet below warnings, or silent
// without planner_diagnostics().
void seed_ompl(std::uint64_t seed);

}  // namespace uavbench::ompl_uav
