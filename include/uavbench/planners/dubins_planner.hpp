#pragma once

#include <memory>
#include <string>
#include <vector>

#include "uavbench/env/replay.hpp"
#include "uavbench/planners/planner.hpp"

namespace ompl::base {
class Planner;
class ProblemDefinition;
class SpaceInformation;
}  // namespace ompl::base

namespace uavbench {

// A point of a geometric reference path in the plane.
struct PlanarPoint {
  double x = 0.0;
  double y = 0.0;
};

struct TrackingOptions {
  std::vector<double> lookaheads{2.0, 2.5, 3.0, 3.5, 4.0};  // tried in turn, the best flight kept [m]
  double yaw_rate_gain = 2.0;  // tau = gain (psi_dot_desired - psi_dot), clipped [1/s]
  double max_yaw_rate = 1.0;   // |psi_dot_desired| bound [rad/s]
};

struct Tracking {
  Flight flight;                 // the replayed flight of the tracker's torques
  double lookahead = 0.0;        // the look-ahead distance that flew it [m]
  double max_deviation = 0.0;    // largest xy distance of a flown state from the reference [m]
  double rms_deviation = 0.0;    // its root mean square [m]
};

// Turns a geometric path into torques: pure pursuit (Coulter, "Implementation
// of the pure pursuit path tracking algorithm", CMU-RI-TR-92-01, 1992) on
// the reference polyline sets a desired yaw rate v1 * 2 sin(alpha) / L, and a
// proportional yaw-rate loop turns it into a clipped torque. The yaw rate
// is a state, so a Dubins corner (a jump in curvature) cannot be flown as
// is; the look-ahead starts every turn early. Each look-ahead of `options`
// is flown from the scene's start through fly(); the kept flight is the
// best: landed and collision-free first, then the highest return.
Tracking track_reference(const Scene& scene, const std::vector<PlanarPoint>& reference,
                         const TrackingOptions& options);

// OMPL geometric planners on a Dubins state space (x, y, psi) with turning
// radius v1 / max_yaw_rate (Dubins, "On curves of minimal length with a
// constraint on average curvature", Am. J. Math. 1957), obstacles grown by
// `clearance_margin` and checked with FCL along the Dubins curves; the
// objective is path length (= flight time / v1). The geometric path is then
// tracked (track_reference) and the flown path is the result; its deviation
// from the geometric path is reported (`tracking_max_deviation_m`).
//
// - dubins-rrtstar: RRT* (Karaman & Frazzoli, "Sampling-based algorithms for
//   optimal motion planning", IJRR 2011).
// - dubins-bitstar: Batch Informed Trees (Gammell, Barfoot & Srinivasa,
//   "Batch Informed Trees (BIT*)", IJRR 2020).
// - dubins-abitstar: Advanced BIT* (Strub & Gammell, ICRA 2020).
// - dubins-sst: geometric Stable Sparse RRT (Li, Littlefield & Bekris 2016).
//
// All are anytime: they use the whole time limit. (Informed RRT*, AIT*,
// PRM* and FMT* are left out: OMPL 1.5 requires a symmetric distance for
// them, and Dubins distance is not.)
class DubinsPlanner : public Planner {
 public:
  enum class Algorithm { kRrtStar, kBitStar, kAbitStar, kSst };

  explicit DubinsPlanner(Algorithm algorithm);

  std::string name() const override;
  PlanResult plan(const Scene& scene, const PlanBudget& budget, std::uint64_t seed) override;

 private:
  using SpaceInformationPtr = std::shared_ptr<ompl::base::SpaceInformation>;
  // The steps of plan(): the Dubins space with the grown-body checker, the
  // problem with its length objective, the planner of algorithm_, and the
  // pure-pursuit flight along the dense geometric reference.
  SpaceInformationPtr make_space_information(const Scene& scene) const;
  std::shared_ptr<ompl::base::ProblemDefinition> make_problem(const SpaceInformationPtr& si, const Scene& scene,
                                                              PlanResult* result) const;
  std::shared_ptr<ompl::base::Planner> make_geometric_planner(const SpaceInformationPtr& si) const;
  Tracking track(const Scene& scene, const std::vector<PlanarPoint>& reference) const;

  Algorithm algorithm_;
  double max_yaw_rate_ = 0.4;       // turning radius v1 / max_yaw_rate; lower: gentler, easier to track
  double clearance_margin_ = 0.5;   // obstacles grown by this for planning, room for tracking error [m]
  double goal_tolerance_ = 0.1;     // the geometric path ends this close to the goal centre [m]
  double check_resolution_ = 0.1;   // FCL checks along a Dubins curve at most this far apart [m]
  double range_ = 10.0;             // rrtstar, informed-rrtstar, sst: longest extension [m]
  double goal_bias_ = 0.1;          // rrtstar, informed-rrtstar, sst
  int samples_per_batch_ = 200;     // bitstar, abitstar
  double selection_radius_ = 1.0;   // sst
  double pruning_radius_ = 0.3;     // sst
  bool stop_at_first_solution_ = false;  // stop at the first geometric solution instead of optimising
  TrackingOptions tracking_;
  double first_lookahead_ = 2.0;    // look-aheads tried: first_lookahead + k * lookahead_step, k < lookahead_count
  double lookahead_step_ = 0.5;
  int lookahead_count_ = 5;
};

}  // namespace uavbench
