#include "uavbench/planners/ompl_state_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/ScopedState.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "uavbench/env/kinematics.hpp"
#include "uavbench/env/reward.hpp"
#include "uavbench/planners/planner.hpp"

namespace uavbench::ompl_uav {

namespace {

using RealState = ob::RealVectorStateSpace::StateType;
using RealControl = oc::RealVectorControlSpace::ControlType;

// The cost coordinate is bookkeeping: its bounds only have to hold any
// return the scene can produce (|r| is at most a few hundred per step).
constexpr double kCostBound = 1e9;

bool terminal(const Scene& scene, const UavState& s, const Goal& g) {
  return in_landing_square(scene.landing, s, g) || reached_ground(s);
}

int steps_of(double duration, double dt) { return static_cast<int>(std::lround(duration / dt)); }

}  // namespace

UavStateSpace::UavStateSpace(const Scene& scene, const ControlProblemOptions& options)
    : ob::RealVectorStateSpace(kDimension),
      weights_{1.0, 1.0, options.z_weight, options.psi_weight, options.psi_dot_weight} {
  setName("UavState");
  const UavState start = scene.start.nominal();
  ob::RealVectorBounds bounds(kDimension);
  bounds.setLow(kX, scene.bounds.x.lo);
  bounds.setHigh(kX, scene.bounds.x.hi);
  bounds.setLow(kY, scene.bounds.y.lo);
  bounds.setHigh(kY, scene.bounds.y.hi);
  bounds.setLow(kZ, 0.0);
  bounds.setHigh(kZ, std::max(scene.bounds.z.hi, scene.start.z.hi));
  bounds.setLow(kPsi, start.psi - options.psi_span);
  bounds.setHigh(kPsi, start.psi + options.psi_span);
  bounds.setLow(kPsiDot, -options.psi_dot_bound);
  bounds.setHigh(kPsiDot, options.psi_dot_bound);
  bounds.setLow(kCostToCome, -kCostBound);
  bounds.setHigh(kCostToCome, kCostBound);
  setBounds(bounds);
}

double UavStateSpace::distance(const ob::State* a, const ob::State* b) const {
  const double* va = a->as<RealState>()->values;
  const double* vb = b->as<RealState>()->values;
  double sum = 0.0;
  for (unsigned i = 0; i < kCostToCome; ++i) {
    const double d = weights_[i] * (va[i] - vb[i]);
    sum += d * d;
  }
  return std::sqrt(sum);
}

double UavStateSpace::getMaximumExtent() const {
  double sum = 0.0;
  for (unsigned i = 0; i < kCostToCome; ++i) {
    const double d = weights_[i] * (bounds_.high[i] - bounds_.low[i]);
    sum += d * d;
  }
  return std::sqrt(sum);
}

UavState UavStateSpace::to_uav_state(const ob::State* state) {
  const double* v = state->as<RealState>()->values;
  return {v[kX], v[kY], v[kZ], v[kPsi], v[kPsiDot]};
}

double UavStateSpace::cost_to_come(const ob::State* state) { return state->as<RealState>()->values[kCostToCome]; }

void UavStateSpace::set(ob::State* state, const UavState& s, double cost_to_come) {
  double* v = state->as<RealState>()->values;
  v[kX] = s.x;
  v[kY] = s.y;
  v[kZ] = s.z;
  v[kPsi] = s.psi;
  v[kPsiDot] = s.psi_dot;
  v[kCostToCome] = cost_to_come;
}

UavStatePropagator::UavStatePropagator(const oc::SpaceInformationPtr& si, const Scene& scene,
                                       const ControlProblemOptions& options)
    : oc::StatePropagator(si),
      scene_(scene),
      goal_(scene.goal.nominal()),
      world_(scene),
      clearance_weight_(options.clearance_weight),
      clearance_distance_(options.clearance_distance) {}

void UavStatePropagator::propagate(const ob::State* state, const oc::Control* control, double duration,
                                   ob::State* result) const {
  // `state` and `result` may be the same object: read everything first.
  UavState s = UavStateSpace::to_uav_state(state);
  double cost = UavStateSpace::cost_to_come(state);
  const double tau = clip_torque(scene_.kinematics, control->as<RealControl>()->values[0]);
  const int steps = steps_of(duration, scene_.kinematics.dt);
  for (int i = 0; i < steps && !terminal(scene_, s, goal_); ++i) {
    s = step_kinematics(scene_.kinematics, s, tau);
    cost -= scene_reward(scene_, s, goal_);
    if (clearance_weight_ > 0.0) {
      cost += clearance_weight_ * std::max(0.0, clearance_distance_ - world_.clearance(s));
    }
  }
  UavStateSpace::set(result, s, cost);
}

UavValidityChecker::UavValidityChecker(const ob::SpaceInformationPtr& si, const Scene& scene, bool prune_unreachable)
    : ob::StateValidityChecker(si),
      scene_(scene),
      goal_(scene.goal.nominal()),
      world_(scene),
      prune_unreachable_(prune_unreachable) {}

bool UavValidityChecker::isValid(const ob::State* state) const {
  const UavState s = UavStateSpace::to_uav_state(state);
  const bool landed = in_landing_square(scene_.landing, s, goal_);
  if (!landed && reached_ground(s)) return false;
  if (!landed && prune_unreachable_) {
    const LandingReach r = landing_reach(scene_, s, goal_);
    if (r.distance > r.reach) return false;
  }
  return si_->satisfiesBounds(state) && !world_.collides(s);
}

LandingSquareGoal::LandingSquareGoal(const ob::SpaceInformationPtr& si, const Scene& scene)
    : ob::GoalSampleableRegion(si), scene_(scene), goal_(scene.goal.nominal()), sampler_(si->allocStateSampler()) {
  setThreshold(0.0);
}

bool LandingSquareGoal::isSatisfied(const ob::State* state) const {
  const bool landed = in_landing_square(scene_.landing, UavStateSpace::to_uav_state(state), goal_);
  if (landed && !first_satisfied_) first_satisfied_ = std::chrono::steady_clock::now();
  return landed;
}

bool LandingSquareGoal::isSatisfied(const ob::State* state, double* distance) const {
  if (distance != nullptr) *distance = distanceGoal(state);
  return isSatisfied(state);
}

double LandingSquareGoal::distanceGoal(const ob::State* state) const {
  const UavState s = UavStateSpace::to_uav_state(state);
  return std::max({std::abs(s.x - goal_.x) - scene_.landing.lx, std::abs(s.y - goal_.y) - scene_.landing.ly, 0.0});
}

void LandingSquareGoal::sampleGoal(ob::State* state) const {
  sampler_->sampleUniform(state);
  double* v = state->as<RealState>()->values;
  // Inside the square, strictly, so that in_landing_square() holds.
  v[kX] = goal_.x + 0.99 * scene_.landing.lx * (2.0 * rng_.uniform01() - 1.0);
  v[kY] = goal_.y + 0.99 * scene_.landing.ly * (2.0 * rng_.uniform01() - 1.0);
  v[kCostToCome] = 0.0;
}

XyProjection::XyProjection(const ob::StateSpace* space, double cell_size)
    : ob::ProjectionEvaluator(space), cell_size_(cell_size) {}

void XyProjection::defaultCellSizes() { cellSizes_ = {cell_size_, cell_size_}; }

void XyProjection::project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const {
  const double* v = state->as<RealState>()->values;
  projection(0) = v[kX];
  projection(1) = v[kY];
}

NegativeReturnObjective::NegativeReturnObjective(const ob::SpaceInformationPtr& si) : ob::OptimizationObjective(si) {
  description_ = "negative return (cost to come accumulated by the propagator)";
  setCostThreshold(ob::Cost(-std::numeric_limits<double>::infinity()));
}

ob::Cost NegativeReturnObjective::stateCost(const ob::State*) const { return identityCost(); }

ob::Cost NegativeReturnObjective::motionCost(const ob::State* from, const ob::State* to) const {
  return ob::Cost(UavStateSpace::cost_to_come(to) - UavStateSpace::cost_to_come(from));
}

ControlProblem make_control_problem(const Scene& scene, const ControlProblemOptions& options) {
  auto space = std::make_shared<UavStateSpace>(scene, options);
  space->registerDefaultProjection(std::make_shared<XyProjection>(space.get(), options.projection_cell));

  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 1);
  ob::RealVectorBounds torque_bounds(1);
  torque_bounds.setLow(scene.kinematics.tau_min);
  torque_bounds.setHigh(scene.kinematics.tau_max);
  controls->setBounds(torque_bounds);

  ControlProblem problem;
  problem.si = std::make_shared<oc::SpaceInformation>(space, controls);
  problem.si->setStateValidityChecker(std::make_shared<UavValidityChecker>(problem.si, scene, options.prune_unreachable));
  problem.si->setStatePropagator(std::make_shared<UavStatePropagator>(problem.si, scene, options));
  problem.si->setPropagationStepSize(scene.kinematics.dt);
  problem.si->setMinMaxControlDuration(options.min_control_steps, options.max_control_steps);
  problem.si->setup();

  problem.pdef = std::make_shared<ob::ProblemDefinition>(problem.si);
  ob::ScopedState<> start(space);
  UavStateSpace::set(start.get(), scene.start.nominal(), 0.0);
  problem.pdef->addStartState(start);
  problem.pdef->setGoal(std::make_shared<LandingSquareGoal>(problem.si, scene));
  problem.pdef->setOptimizationObjective(std::make_shared<NegativeReturnObjective>(problem.si));
  return problem;
}

std::vector<double> path_torques(const oc::PathControl& path, double dt) {
  std::vector<double> torques;
  for (std::size_t i = 0; i < path.getControlCount(); ++i) {
    const double tau = path.getControl(i)->as<RealControl>()->values[0];
    torques.insert(torques.end(), steps_of(path.getControlDuration(i), dt), tau);
  }
  return torques;
}

double planned_vs_flown_difference(const oc::PathControl& path, const Flight& flight, double dt) {
  if (flight.path.empty() || path.getStateCount() == 0) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  std::size_t step = 0;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    if (i > 0) step += steps_of(path.getControlDuration(i - 1), dt);
    const auto planned = UavStateSpace::to_uav_state(path.getState(i)).to_array();
    const auto flown = flight.path.samples[std::min(step, flight.path.size() - 1)].state.to_array();
    for (std::size_t k = 0; k < planned.size(); ++k) worst = std::max(worst, std::abs(planned[k] - flown[k]));
  }
  return worst;
}

void seed_ompl(std::uint64_t seed) {
  // setSeed() reseeds the generator of seeds even after RNGs exist, but
  // reports an error then: silence it. Seed 0 is not allowed, hence + 1.
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed % 4294967291ULL) + 1);
  ompl::msg::setLogLevel(planner_diagnostics() ? ompl::msg::LOG_WARN : ompl::msg::LOG_NONE);
}

}  // namespace uavbench::ompl_uav
