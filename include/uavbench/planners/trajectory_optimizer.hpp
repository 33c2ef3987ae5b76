#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "uavbench/env/path.hpp"
#include "uavbench/planners/planner.hpp"

namespace uavbench {

// Trajectory optimisation by direct shooting with NLopt (issue 4, item 4):
// the torque sequence is the decision vector, the return the objective and
// obstacle clearance and landing the inequality constraints
// (ShootingProblem), with exact adjoint gradients for the gradient-based
// algorithms.
//
//   slsqp   LD_SLSQP  sequential quadratic programming (Kraft 1988)
//   mma     LD_MMA    method of moving asymptotes (Svanberg 2002)
//   cobyla  LN_COBYLA derivative-free linear approximations (Powell 1994),
//                     on 20 knots by default: it scales badly with dimension
//
// The problem is non-convex twice over. The landing step T is discrete, so
// every start searches it upwards from the earliest step the landing square
// can be reached at, until a solution lands collision-free (a warm start that
// already lands searches downwards from its own landing step). And the side
// on which each obstacle is passed is discrete, so the planner restarts from
// several seeded random torque profiles besides the warm start and keeps the
// best replayed result.
//
// The returned Path is fly() of the optimised torques, so it replays exactly;
// the status is exact only when that replay lands without collision. The
// planner stops at the time limit (NLopt's maxtime, per solve, from what is
// left of the budget).
class TrajectoryOptimizer : public Planner {
 public:
  // `algorithm` is slsqp, mma or cobyla; it sets the defaults below.
  explicit TrajectoryOptimizer(const std::string& algorithm = "slsqp");

  std::string name() const override { return "nlopt-" + algorithm_; }
  PlanResult plan(const Scene& scene, const PlanBudget& budget, std::uint64_t seed) override;

  // Start the first restart from this path's torques instead of zero torque
  // (a path.csv of any planner or agent). Empty: zero torque.
  void set_warm_start_file(const std::string& file) { warm_start_file_ = file; }
  const std::string& warm_start_file() const { return warm_start_file_; }

 private:
  struct Candidate;
  struct Search;

  // One NLopt run at landing step `landing_step` on `knots` (0: per step)
  // with smooth-maximum sharpness `sharpness`
  // from per-step torques, stopped by `deadline`.
  Candidate solve(Search& search, int landing_step, int knots, double sharpness,
                  const std::vector<double>& initial_torques, std::chrono::steady_clock::time_point deadline) const;
  // Keeps `candidate` when its replay beats the best so far.
  void consider(Search& search, int start_index, Candidate candidate) const;
  // Searches the landing step from one initial torque sequence: upwards
  // until a collision-free landing, then downwards while one is found.
  void run_start(Search& search, int start_index, int first_landing_step, const std::vector<double>& torques) const;

  // The steps of plan(). Why the problem cannot be posed ("" when it can);
  // the landing steps to search (earliest, latest = the horizon) and the
  // deadlines, or why the square is out of reach; start 0 (its torques);
  // the seeded random restarts (how many starts ran); the refinement of
  // the best landing (whether it ran).
  std::string invalid_problem_reason(const Search& search) const;
  std::string set_landing_window(Search& search) const;
  std::vector<double> run_first_start(Search& search) const;
  int run_random_starts(Search& search, std::uint64_t seed) const;
  bool refine_best(Search& search) const;

  std::string algorithm_;
  std::string warm_start_file_;
  // Tunables (declared in the constructor with their ranges and help).
  int knots_ = 40;                    // of the restarts; 0: one variable per step
  bool refine_ = true;                // re-solve the best per step afterwards
  double refine_share_ = 0.3;         // of the time limit, kept for refine
  double refine_sharpness_ = 400.0;   // beta of the refinement [1/m]
  int starts_ = 8;                    // warm start + seeded random restarts
  double random_start_scale_ = 0.05;  // random torque knots within this share of the bounds
  int random_start_knots_ = 6;        // knots of a random start profile
  double sharpness_ = 40.0;           // beta of the smooth maximum over time [1/m]
  double clearance_margin_ = 0.002;   // extra clearance beyond contact and reward margin [m]
  double landing_margin_ = 0.01;      // how far inside the landing square step T must be [m]
  int max_landing_delay_ = 10;        // landing steps one restart may add
  int max_evaluations_ = 1000;        // per NLopt run
  double xtol_rel_ = 1e-8;            // NLopt's relative step tolerance
  double ftol_rel_ = 1e-12;           // NLopt's relative objective tolerance
  double mma_dual_ftol_rel_ = 1e-8;   // of the restarts (NLopt: 1e-14)
  int mma_dual_maxeval_ = 1000;       // of the restarts (NLopt: 100000)
  bool trace_ = false;                // one line per NLopt run on stderr
};

}  // namespace uavbench
