#include "uavbench/planners/dubins_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/util/RandomNumbers.h>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/kinematics.hpp"
#include "uavbench/env/reward.hpp"
#include "uavbench/planners/guarded_dubins_space.hpp"
#include "uavbench/planners/ompl_solve.hpp"
#include "uavbench/planners/ompl_state_space.hpp"

namespace uavbench {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kPi = 3.14159265358979323846;

std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

// Distance from (x, y) to the segment a-b.
double segment_distance(double x, double y, const PlanarPoint& a, const PlanarPoint& b) {
  const double ux = b.x - a.x;
  const double uy = b.y - a.y;
  const double length2 = ux * ux + uy * uy;
  double t = length2 > 0.0 ? ((x - a.x) * ux + (y - a.y) * uy) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x - (a.x + t * ux), y - (a.y + t * uy));
}

double polyline_distance(double x, double y, const std::vector<PlanarPoint>& line) {
  if (line.size() == 1) return std::hypot(x - line[0].x, y - line[0].y);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) best = std::min(best, segment_distance(x, y, line[i], line[i + 1]));
  return best;
}

// One closed-loop flight of pure pursuit with look-ahead `lookahead`.
std::vector<double> pursue(const Scene& scene, const std::vector<PlanarPoint>& reference, double lookahead,
                           const TrackingOptions& options) {
  const KinematicParams& k = scene.kinematics;
  const Goal goal = scene.goal.nominal();
  // Arc length along the reference, to find look-ahead points.
  std::vector<double> arc(reference.size(), 0.0);
  for (std::size_t i = 1; i < reference.size(); ++i) {
    arc[i] = arc[i - 1] + std::hypot(reference[i].x - reference[i - 1].x, reference[i].y - reference[i - 1].y);
  }
  std::vector<double> torques;
  UavState s = scene.start.nominal();
  std::size_t nearest = 0;
  const double window = 3.0 * lookahead + 2.0 * k.v1 * k.dt;  // nearest-point search ahead of the last one [m]
  for (int step = 0; step < scene.max_steps(); ++step) {
    if (in_landing_square(scene.landing, s, goal) || reached_ground(s)) break;
    // The nearest reference point, searched forward only so that the
    // tracker never jumps back along a path that passes near itself.
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = nearest; i < reference.size() && arc[i] <= arc[nearest] + window; ++i) {
      const double d = std::hypot(reference[i].x - s.x, reference[i].y - s.y);
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    std::size_t target = nearest;
    while (target + 1 < reference.size() && arc[target] - arc[nearest] < lookahead) ++target;
    const double dx = reference[target].x - s.x;
    const double dy = reference[target].y - s.y;
    const double distance = std::max(std::hypot(dx, dy), 1e-6);
    const double alpha = wrap_angle(std::atan2(dy, dx) - s.psi);
    const double curvature = 2.0 * std::sin(alpha) / distance;
    const double yaw_rate = std::clamp(k.v1 * curvature, -options.max_yaw_rate, options.max_yaw_rate);
    const double tau = clip_torque(k, options.yaw_rate_gain * (yaw_rate - s.psi_dot));
    torques.push_back(tau);
    s = step_kinematics(k, s, tau);
  }
  return torques;
}

// Landed and collision-free first, then landed, then the higher return.
bool better(const Flight& a, const Flight& b) {
  const int rank_a = (a.success ? 2 : 0) + (a.collided ? 0 : 1);
  const int rank_b = (b.success ? 2 : 0) + (b.collided ? 0 : 1);
  if (rank_a != rank_b) return rank_a > rank_b;
  return a.total_return > b.total_return;
}

// The xy distance to the goal centre, within `tolerance`. Goal samples sit
// on the centre, one heading per sector of kGoalHeadings in turn (jittered
// within it): a finite sample count, because BIT* adds every goal sample to
// its graph during setup.
class GoalDisc : public ob::GoalSampleableRegion {
 public:
  GoalDisc(const ob::SpaceInformationPtr& si, const uavbench::Goal& goal, double tolerance)
      : ob::GoalSampleableRegion(si), goal_(goal) {
    setThreshold(tolerance);
  }
  double distanceGoal(const ob::State* state) const override {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return std::hypot(s->getX() - goal_.x, s->getY() - goal_.y);
  }
  void sampleGoal(ob::State* state) const override {
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(goal_.x, goal_.y);
    const double sector = 2.0 * kPi / kGoalHeadings;
    s->setYaw(-kPi + sector * ((samples_++ % kGoalHeadings) + rng_.uniform01()));
  }
  unsigned int maxSampleCount() const override { return kGoalHeadings; }

 private:
  static constexpr unsigned kGoalHeadings = 24;
  uavbench::Goal goal_;
  mutable unsigned samples_ = 0;
  mutable ompl::RNG rng_;
};

// FCL with the body sphere grown by the clearance margin; the cylinders
// span every altitude, so the check is made at the start altitude.
class GrownBodyValidity : public ob::StateValidityChecker {
 public:
  GrownBodyValidity(const ob::SpaceInformationPtr& si, const Scene& scene, double margin)
      : ob::StateValidityChecker(si),
        world_(scene.obstacles, scene.body_radius + margin, std::max(scene.bounds.z.hi, scene.start.z.hi)),
        z_(scene.start.nominal().z) {}
  bool isValid(const ob::State* state) const override {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return si_->satisfiesBounds(state) && !world_.collides(s->getX(), s->getY(), z_);
  }

 private:
  CollisionWorld world_;
  double z_;
};

}  // namespace

Tracking track_reference(const Scene& scene, const std::vector<PlanarPoint>& reference,
                         const TrackingOptions& options) {
  Tracking best;
  bool have = false;
  if (reference.empty()) {
    best.flight = fly(scene, {});
    best.max_deviation = std::numeric_limits<double>::infinity();
    best.rms_deviation = std::numeric_limits<double>::infinity();
    return best;
  }
  // Past its end the reference goes straight on along its last heading, so
  // that the look-ahead point does not pull the UAV round at the goal.
  std::vector<PlanarPoint> extended = reference;
  if (reference.size() >= 2) {
    const PlanarPoint& a = reference[reference.size() - 2];
    const PlanarPoint& b = reference.back();
    const double length = std::max(std::hypot(b.x - a.x, b.y - a.y), 1e-12);
    const double extension = 2.0 * *std::max_element(options.lookaheads.begin(), options.lookaheads.end()) + 1.0;
    extended.push_back({b.x + extension * (b.x - a.x) / length, b.y + extension * (b.y - a.y) / length});
  }
  for (double lookahead : options.lookaheads) {
    Tracking candidate;
    candidate.lookahead = lookahead;
    candidate.flight = fly(scene, pursue(scene, extended, lookahead, options));
    if (have && !better(candidate.flight, best.flight)) continue;
    double worst = 0.0;
    double sum2 = 0.0;
    for (const PathSample& sample : candidate.flight.path.samples) {
      const double d = polyline_distance(sample.state.x, sample.state.y, reference);
      worst = std::max(worst, d);
      sum2 += d * d;
    }
    candidate.max_deviation = worst;
    candidate.rms_deviation = std::sqrt(sum2 / static_cast<double>(candidate.flight.path.size()));
    best = std::move(candidate);
    have = true;
  }
  return best;
}

DubinsPlanner::DubinsPlanner(Algorithm algorithm) : algorithm_(algorithm) {
  Settings& s = settings_;
  s.declare("max_yaw_rate", &max_yaw_rate_,
            "yaw-rate bound of the geometric path: turning radius v1 / max_yaw_rate; lower is gentler to track "
            "(tau_max limits how fast the yaw rate changes) but needs wider gaps [rad/s]",
            0.01, 10.0);
  s.declare("clearance_margin", &clearance_margin_,
            "obstacles grown by this for planning: room for the tracking error [m]", 0.0, 5.0);
  s.declare("goal_tolerance", &goal_tolerance_, "the geometric path ends this close to the goal centre [m]", 0.001,
            10.0);
  s.declare("check_resolution", &check_resolution_, "FCL checks along a Dubins curve at most this far apart [m]",
            0.001, 1.0);
  s.declare("first_lookahead", &first_lookahead_, "shortest pure-pursuit look-ahead tried [m]", 0.05, 50.0);
  s.declare("lookahead_step", &lookahead_step_, "spacing of the look-aheads tried [m]", 0.0, 50.0);
  s.declare("lookahead_count", &lookahead_count_, "number of look-aheads tried; the best flight is kept", 1, 100);
  s.declare("stop_at_first_solution", &stop_at_first_solution_,
            "stop at the first geometric solution instead of optimising until the time limit");
  s.declare("tracking_max_yaw_rate", &tracking_.max_yaw_rate,
            "tracker: |desired yaw rate| bound; above max_yaw_rate so that it can correct on the tightest arc [rad/s]",
            0.01, 10.0);
  s.declare("yaw_rate_gain", &tracking_.yaw_rate_gain, "tracker: tau = gain (psi_dot_desired - psi_dot) [1/s]",
            0.01, 100.0);
  switch (algorithm_) {
    case Algorithm::kRrtStar:
    case Algorithm::kSst:
      s.declare("range", &range_, "longest extension of the tree [m of Dubins length]", 0.01, 100.0);
      s.declare("goal_bias", &goal_bias_, "fraction of samples drawn at the goal", 0.0, 1.0);
      break;
    case Algorithm::kBitStar:
    case Algorithm::kAbitStar:
      s.declare("samples_per_batch", &samples_per_batch_, "states sampled per batch", 1, 1000000);
      break;
  }
  if (algorithm_ == Algorithm::kSst) {
    s.declare("selection_radius", &selection_radius_, "the best node within this distance is extended [m]", 0.0,
              100.0);
    s.declare("pruning_radius", &pruning_radius_, "one witness per ball of this radius [m]", 0.0, 100.0);
  }
}

std::string DubinsPlanner::name() const {
  static const char* const names[] = {"dubins-rrtstar", "dubins-bitstar", "dubins-abitstar", "dubins-sst"};
  return names[static_cast<int>(algorithm_)];
}

DubinsPlanner::SpaceInformationPtr DubinsPlanner::make_space_information(const Scene& scene) const {
  // OMPL's Dubins space, less the state pairs on which OMPL 1.5.2 aborts.
  auto space = std::make_shared<GuardedDubinsStateSpace>(scene.kinematics.v1 / max_yaw_rate_);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, scene.bounds.x.lo);
  bounds.setHigh(0, scene.bounds.x.hi);
  bounds.setLow(1, scene.bounds.y.lo);
  bounds.setHigh(1, scene.bounds.y.hi);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<GrownBodyValidity>(si, scene, clearance_margin_));
  si->setStateValidityCheckingResolution(check_resolution_ / space->getMaximumExtent());
  si->setup();
  return si;
}

ob::ProblemDefinitionPtr DubinsPlanner::make_problem(const SpaceInformationPtr& si, const Scene& scene,
                                                     PlanResult* result) const {
  const UavState start = scene.start.nominal();
  ob::ScopedState<ob::SE2StateSpace> start_state(si->getStateSpace());
  start_state->setXY(start.x, start.y);
  start_state->setYaw(start.psi);
  // Into OMPL's own [-pi, pi): its bounds check refuses a yaw of exactly pi,
  // the nominal heading of a scene whose start heading spans [0, 2 pi).
  si->enforceBounds(start_state.get());
  if (!si->isValid(start_state.get())) {
    result->status = PlanStatus::kInvalidProblem;
    result->message = "the start is within clearance_margin of an obstacle or outside the bounds";
    return nullptr;
  }
  if (const std::string why = landing_out_of_reach(scene); !why.empty()) {
    result->status = PlanStatus::kInvalidProblem;
    result->message = why;
    return nullptr;
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start_state);
  pdef->setGoal(std::make_shared<GoalDisc>(si, scene.goal.nominal(), goal_tolerance_));
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  // A threshold of 0 is never met: use the whole time limit. To stop at the
  // first solution, the threshold is the longest path the clock allows
  // (v1 z0 / v2, less 3 % for tracking): a longer one reaches the ground
  // before the goal, so it is no solution of ours.
  const double longest_flyable = 0.97 * scene.kinematics.v1 * start.z / scene.kinematics.v2;
  result->statistics["longest_flyable_length_m"] = longest_flyable;
  objective->setCostThreshold(ob::Cost(stop_at_first_solution_ ? longest_flyable : 0.0));
  pdef->setOptimizationObjective(objective);
  return pdef;
}

std::shared_ptr<ob::Planner> DubinsPlanner::make_geometric_planner(const SpaceInformationPtr& si) const {
  switch (algorithm_) {
    case Algorithm::kRrtStar: {
      auto p = std::make_shared<og::RRTstar>(si);
      p->setRange(range_);
      p->setGoalBias(goal_bias_);
      return p;
    }
    case Algorithm::kBitStar: {
      auto p = std::make_shared<og::BITstar>(si);
      p->setSamplesPerBatch(static_cast<unsigned>(samples_per_batch_));
      // OMPL 1.5.2's pruning can remove the start and goal of a solution
      // whose cost equals the heuristic (a free direct Dubins curve into the
      // goal disc), and publishing it then dereferences a freed vertex: a
      // segfault on 6 of the 200 env1-random queries. OMPL issue #949, fixed
      // by PR #1070 in 1.7; Debian 12 has 1.5.2.
      p->setPruning(false);
      return p;
    }
    case Algorithm::kAbitStar: {
      // OMPL 1.5.2's ABIT* is k-nearest by default, and renames itself with a
      // warning on every construction unless it has the k-nearest name.
      auto p = std::make_shared<og::ABITstar>(si, "kABITstar");
      p->setSamplesPerBatch(static_cast<unsigned>(samples_per_batch_));
      p->setPruning(false);  // the same pruning as BIT*'s, above
      return p;
    }
    case Algorithm::kSst: break;
  }
  auto p = std::make_shared<og::SST>(si);
  p->setRange(range_);
  p->setGoalBias(goal_bias_);
  p->setSelectionRadius(selection_radius_);
  p->setPruningRadius(pruning_radius_);
  return p;
}

namespace {

// The geometric solution densely interpolated (every 2 cm) as the tracker's reference.
std::vector<PlanarPoint> dense_reference(const ob::ProblemDefinition& pdef, PlanResult* result) {
  auto geometric = *pdef.getSolutionPath()->as<og::PathGeometric>();
  const double length = geometric.length();
  result->statistics["geometric_length_m"] = length;
  geometric.interpolate(std::max<unsigned>(2, static_cast<unsigned>(std::ceil(length / 0.02))));
  std::vector<PlanarPoint> reference;
  for (std::size_t i = 0; i < geometric.getStateCount(); ++i) {
    const auto* s = geometric.getState(i)->as<ob::SE2StateSpace::StateType>();
    reference.push_back({s->getX(), s->getY()});
  }
  return reference;
}

}  // namespace

Tracking DubinsPlanner::track(const Scene& scene, const std::vector<PlanarPoint>& reference) const {
  TrackingOptions tracking = tracking_;
  tracking.lookaheads.clear();
  for (int i = 0; i < lookahead_count_; ++i) tracking.lookaheads.push_back(first_lookahead_ + i * lookahead_step_);
  return track_reference(scene, reference, tracking);
}

PlanResult DubinsPlanner::plan(const Scene& scene, const PlanBudget& budget, std::uint64_t seed) {
  PlanResult result;
  // 1. The geometric problem. Every RNG of OMPL is created below this line, from this seed.
  ompl_uav::seed_ompl(seed);
  const SpaceInformationPtr si = make_space_information(scene);
  const ob::ProblemDefinitionPtr pdef = make_problem(si, scene, &result);
  if (!pdef) return result;

  // 2. Solve.
  const std::shared_ptr<ob::Planner> planner = make_geometric_planner(si);
  const ompl_uav::SolveRecord record = ompl_uav::solve_with_record(*planner, pdef, budget.time_limit_s);
  result.planning_time_s = record.planning_time_s;
  result.statistics["turning_radius_m"] = scene.kinematics.v1 / max_yaw_rate_;
  result.statistics["dubins_turned_pairs"] =
      static_cast<double>(si->getStateSpace()->as<GuardedDubinsStateSpace>()->turned_pairs());
  ompl_uav::add_solve_statistics(record, &result.statistics);
  if (!pdef->hasSolution()) {
    result.status = PlanStatus::kTimeout;
    result.message = "no geometric path within " + short_number(budget.time_limit_s) + " s";
    return result;
  }
  const bool geometric_exact = record.status == ob::PlannerStatus::EXACT_SOLUTION && !pdef->hasApproximateSolution();

  // 3. Track the geometric path by pure pursuit: the flight is the path.
  const Tracking tracked = track(scene, dense_reference(*pdef, &result));
  result.path = tracked.flight.path;
  result.statistics["tracking_max_deviation_m"] = tracked.max_deviation;
  result.statistics["tracking_rms_deviation_m"] = tracked.rms_deviation;
  result.statistics["tracking_lookahead_m"] = tracked.lookahead;

  // 4. Judge the flight.
  if (geometric_exact && tracked.flight.success && !tracked.flight.collided) {
    result.status = PlanStatus::kExactSolution;
    result.time_to_first_solution_s = record.time_to_first_solution_s;
    return result;
  }
  result.status = PlanStatus::kApproximateSolution;
  if (!geometric_exact) {
    result.message = "no solution: no geometric path reaches the goal within " + short_number(budget.time_limit_s) +
                     " s; the best ends " + short_number(pdef->getSolutionDifference()) + " m from it";
  } else {
    result.message = std::string("no solution: the tracked flight of the geometric path ") +
                     (tracked.flight.collided ? "collides" : "misses the landing square") + " (max deviation " +
                     short_number(tracked.max_deviation) + " m)";
  }
  return result;
}

}  // namespace uavbench
