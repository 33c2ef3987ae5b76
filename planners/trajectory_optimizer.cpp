#include "uavbench/planners/trajectory_optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <nlopt.hpp>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/env/kinematics.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/reward.hpp"
#include "uavbench/planners/shooting_problem.hpp"
#include "uavbench/planners/torque_knots.hpp"

namespace uavbench {

namespace {

using Clock = std::chrono::steady_clock;

nlopt::algorithm nlopt_algorithm(const std::string& name) {
  if (name == "slsqp") return nlopt::LD_SLSQP;
  if (name == "mma") return nlopt::LD_MMA;
  if (name == "cobyla") return nlopt::LN_COBYLA;
  throw InputError("nlopt planner: unknown algorithm '" + name + "' (known: slsqp, mma, cobyla)");
}

// NLopt's C callbacks; `data` is the ShootingProblem of the run.
double cost_callback(unsigned, const double* u, double* gradient, void* data) {
  return static_cast<ShootingProblem*>(data)->cost(u, gradient);
}

void constraints_callback(unsigned, double* values, unsigned, const double* u, double* jacobian, void* data) {
  static_cast<ShootingProblem*>(data)->evaluate_constraints(u, values, jacobian);
}

// Solutions compared by what the scoring says: a collision-free landing
// beats a colliding one, which beats not landing; then the higher return.
int rank(const Flight& f) { return f.success ? (f.collided ? 1 : 2) : 0; }
bool better(const Flight& a, const Flight& b) {
  if (rank(a) != rank(b)) return rank(a) > rank(b);
  return a.total_return > b.total_return;
}

// Steps until the ground is reached from `start`, whatever the torques:
// z is a clock.
int steps_to_ground(const Scene& scene, const UavState& start) {
  UavState s = start;
  int steps = 0;
  while (!reached_ground(s) && steps < 1000000) {
    s = step_kinematics(scene.kinematics, s, 0.0);
    ++steps;
  }
  return steps;
}

}  // namespace

struct TrajectoryOptimizer::Candidate {
  std::vector<double> torques;  // per step, the flown ones
  Flight flight;                // fly() of `torques`: what is scored
  double predicted_return = 0.0;  // -J at the solution
  double max_violation = 0.0;     // largest constraint value at the solution
  int landing_step = 0;
  int evaluations = 0;
  bool valid = false;
};

struct TrajectoryOptimizer::Search {
  Search(const Scene& s, const UavState& from, const Goal& to) : scene(s), start(from), goal(to) {}

  const Scene& scene;
  UavState start;
  Goal goal;
  Clock::time_point began;
  Clock::time_point deadline;         // of the whole plan
  Clock::time_point search_deadline;  // of the restarts, leaving time to refine
  Candidate best;
  int earliest_landing = 1;
  int latest_landing = 1;
  int best_start = -1;
  int solves = 0;
  long evaluations = 0;
  double time_to_first_solution_s = -1.0;

  double remaining_s() const { return std::chrono::duration<double>(deadline - Clock::now()).count(); }
  // The restarts leave time for the refinement only once there is
  // something to refine.
  Clock::time_point restart_deadline() const { return rank(best.flight) == 2 ? search_deadline : deadline; }
  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - began).count(); }
};

TrajectoryOptimizer::TrajectoryOptimizer(const std::string& algorithm) : algorithm_(algorithm) {
  nlopt_algorithm(algorithm);  // refuse an unknown name now
  if (algorithm == "cobyla") {
    knots_ = 20;               // issue 4: COBYLA is slow at n = 200
    refine_ = false;           // ... and so would the per-step refinement be
    max_evaluations_ = 20000;  // one evaluation is one forward pass: cheap
  }
  settings_.declare("algorithm", &algorithm_, "NLopt algorithm: LD_SLSQP, LD_MMA or LN_COBYLA",
                    {"slsqp", "mma", "cobyla"});
  settings_.declare("knots", &knots_,
                    "Torque knots of the restarts, joined linearly over the steps; 0 = one variable per step", 0, 1000);
  settings_.declare_text("warm_start", &warm_start_file_,
                         "path.csv of any planner or agent whose torques are the first start (empty: zero torque)");
  settings_.declare("starts", &starts_, "Restarts: the warm start, then seeded random torque profiles", 1, 10000);
  settings_.declare("random_start_scale", &random_start_scale_,
                    "Random start torques lie within this share of the torque bounds", 0.0, 1.0);
  settings_.declare("random_start_knots", &random_start_knots_, "Knots of a random start's torque profile", 2, 200);
  settings_.declare("sharpness", &sharpness_,
                    "beta of the smooth maximum over time of obstacle penetration [1/m]; larger is tighter "
                    "(over-estimate <= log(T)/beta) but less smooth",
                    1.0, 1e4);
  settings_.declare("clearance_margin", &clearance_margin_,
                    "Clearance kept beyond FCL contact and the reward's margin test [m]", 0.0, 1.0);
  settings_.declare("landing_margin", &landing_margin_, "How far inside the landing square the landing step must be [m]",
                    0.0, 1.0);
  settings_.declare("max_landing_delay", &max_landing_delay_,
                    "Landing steps one restart may add after failing to land collision-free", 0, 100000);
  settings_.declare("refine", &refine_,
                    "After the restarts on knots, re-solve the best landing with one variable per step");
  settings_.declare("refine_sharpness", &refine_sharpness_,
                    "beta of the smooth maximum in the refinement [1/m]: tighter than the restarts'", 1.0, 1e5);
  settings_.declare("refine_share", &refine_share_, "Share of the time limit kept for the refinement", 0.0, 1.0);
  settings_.declare("max_evaluations", &max_evaluations_, "Objective evaluations per NLopt run", 1, 100000000);
  settings_.declare("mma_dual_ftol_rel", &mma_dual_ftol_rel_, "MMA restarts: relative tolerance of the dual subproblem (NLopt: 1e-14)", 0.0,
                    1.0);
  settings_.declare("mma_dual_maxeval", &mma_dual_maxeval_, "MMA restarts: iterations of the dual subproblem (NLopt: 100000)", 1, 1000000);
  settings_.declare("trace", &trace_, "Print one line per NLopt run on standard error");
  settings_.declare("xtol_rel", &xtol_rel_, "NLopt relative tolerance on the decision vector", 0.0, 1.0);
  settings_.declare("ftol_rel", &ftol_rel_, "NLopt relative tolerance on the objective", 0.0, 1.0);
}

TrajectoryOptimizer::Candidate TrajectoryOptimizer::solve(Search& search, int landing_step, int knots, double sharpness,
                                                          const std::vector<double>& initial_torques,
                                                          Clock::time_point deadline) const {
  ShootingProblem::Options options;
  options.landing_step = landing_step;
  options.knots = knots;
  options.sharpness = sharpness;
  options.clearance_margin = clearance_margin_;
  options.landing_margin = landing_margin_;
  ShootingProblem problem(search.scene, search.start, search.goal, options);

  const KinematicParams& k = search.scene.kinematics;
  const int n = problem.variables();
  std::vector<double> u = problem.knots().fit(initial_torques);
  for (double& value : u) value = clip_torque(k, value);

  nlopt::opt opt(nlopt_algorithm(algorithm_), static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, k.tau_min));
  opt.set_upper_bounds(std::vector<double>(n, k.tau_max));
  opt.set_min_objective(cost_callback, &problem);
  // Feasibility tolerance in metres of penetration: far below the margins.
  opt.add_inequality_mconstraint(constraints_callback, &problem, std::vector<double>(problem.constraints(), 1e-9));
  if (algorithm_ == "mma" && knots != 0) {
    // MMA solves a dual subproblem per iteration, by default to 1e-14 with
    // up to 100000 steps: most of its time here. The restarts only need to
    // find the homotopy and the landing step, so they solve it loosely; the
    // refinement keeps NLopt's defaults, which end at a better optimum.
    opt.set_param("dual_ftol_rel", mma_dual_ftol_rel_);
    opt.set_param("dual_maxeval", mma_dual_maxeval_);
  }
  opt.set_xtol_rel(xtol_rel_);
  opt.set_ftol_rel(ftol_rel_);
  opt.set_maxeval(max_evaluations_);
  opt.set_maxtime(std::max(1e-3, std::chrono::duration<double>(deadline - Clock::now()).count()));
  double objective = 0.0;
  try {
    opt.optimize(u, objective);
  } catch (const nlopt::roundoff_limited&) {
    // The iterate is still usable: it is scored by its replay below.
  } catch (const nlopt::forced_stop&) {
  } catch (const std::runtime_error&) {
    // NLOPT_FAILURE (e.g. SLSQP's singular line search): same.
  }

  Candidate candidate;
  candidate.torques = problem.torques(u.data());
  candidate.predicted_return = -problem.cost(u.data(), nullptr);
  candidate.max_violation = problem.max_violation(u.data());
  candidate.flight = fly(search.scene, search.start, search.goal, candidate.torques);
  candidate.landing_step = landing_step;
  candidate.evaluations = opt.get_numevals();
  candidate.valid = true;
  ++search.solves;
  if (trace_) {
    std::fprintf(stderr,
                 "%s: run %d T=%d n=%d evaluations=%d violation=%.3g predicted=%.6f return=%.6f steps=%d "
                 "landed=%d collisions=%d t=%.3fs\n",
                 name().c_str(), search.solves, landing_step, n, candidate.evaluations, candidate.max_violation,
                 candidate.predicted_return, candidate.flight.total_return, candidate.flight.steps,
                 static_cast<int>(candidate.flight.success), candidate.flight.collision_steps, search.elapsed_s());
  }
  search.evaluations += candidate.evaluations;
  return candidate;
}

void TrajectoryOptimizer::consider(Search& search, int start_index, Candidate candidate) const {
  if (rank(candidate.flight) == 2 && search.time_to_first_solution_s < 0.0) {
    search.time_to_first_solution_s = search.elapsed_s();
  }
  if (!search.best.valid || better(candidate.flight, search.best.flight)) {
    search.best = std::move(candidate);
    search.best_start = start_index;
  }
}

void TrajectoryOptimizer::run_start(Search& search, int start_index, int first_landing_step,
                                    const std::vector<double>& torques) const {
  int landing_step = std::clamp(first_landing_step, search.earliest_landing, search.latest_landing);
  std::vector<double> initial = torques;
  bool shrinking = false;
  int delay = 0;
  while (Clock::now() < search.restart_deadline()) {
    Candidate candidate = solve(search, landing_step, knots_, sharpness_, initial, search.restart_deadline());
    const bool solved = rank(candidate.flight) == 2;
    const int landed_at = candidate.flight.steps;
    initial = candidate.torques;
    consider(search, start_index, std::move(candidate));
    if (solved) {
      // Landing earlier is better (fewer negative rewards): try one step
      // less from this solution, or from where its replay already landed.
      // Stops at the first failure.
      const int next = std::min(landing_step, landed_at) - 1;
      if (next < search.earliest_landing) return;
      shrinking = true;
      landing_step = next;
      continue;
    }
    // No collision-free landing at this step: allow one more, up to the
    // delay limit of this start.
    if (shrinking || landing_step >= search.latest_landing || ++delay > max_landing_delay_) return;
    ++landing_step;
  }
}

std::string TrajectoryOptimizer::invalid_problem_reason(const Search& search) const {
  const Scene& scene = search.scene;
  const double half_width = std::min(scene.landing.lx, scene.landing.ly);
  if (landing_margin_ >= half_width) {
    return "landing_margin " + std::to_string(landing_margin_) + " m leaves no room in the landing square";
  }
  if (CollisionWorld(scene).collides(search.start)) return "the start state collides with an obstacle";
  return "";
}

std::string TrajectoryOptimizer::set_landing_window(Search& search) const {
  const Scene& scene = search.scene;
  const KinematicParams& k = scene.kinematics;
  const UavState& start = search.start;
  const Goal& goal = search.goal;
  // The earliest landing step: the square's nearest corner is at least
  // |start - goal| - |(lx, ly)| away and each step covers v1 dt.
  const int horizon = steps_to_ground(scene, start);
  const double distance = std::hypot(start.x - goal.x, start.y - goal.y);
  const double reach = std::hypot(scene.landing.lx, scene.landing.ly);
  search.earliest_landing = std::max(1, static_cast<int>(std::ceil((distance - reach) / (k.v1 * k.dt) - 1e-9)));
  if (search.earliest_landing > horizon) {
    return "the landing square is out of reach: it needs at least " + std::to_string(search.earliest_landing) +
           " steps, the ground comes after " + std::to_string(horizon);
  }
  search.latest_landing = horizon;
  search.search_deadline =
      refine_ && knots_ != 0
          ? search.began + std::chrono::duration_cast<Clock::duration>((search.deadline - search.began) *
                                                                          (1.0 - refine_share_))
          : search.deadline;
  return "";
}

std::vector<double> TrajectoryOptimizer::run_first_start(Search& search) const {
  // Start 0: the warm start (a path file) or zero torque, the straight line.
  std::vector<double> warm_torques;
  int warm_landing_step = search.earliest_landing;
  if (!warm_start_file_.empty()) {
    const Path warm_path = read_path_csv(warm_start_file_);
    check_path_sampling(warm_path, search.scene.kinematics.dt, warm_start_file_);
    warm_torques = warm_path.torques();
    const Flight warm = fly(search.scene, search.start, search.goal, warm_torques);
    if (warm.success) warm_landing_step = warm.steps;
  }
  run_start(search, 0, warm_landing_step, warm_torques);
  return warm_torques;
}

int TrajectoryOptimizer::run_random_starts(Search& search, std::uint64_t seed) const {
  // Seeded random restarts: smooth torque profiles that bend the first
  // guess to either side of each obstacle.
  const KinematicParams& k = search.scene.kinematics;
  const int horizon = search.latest_landing;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double middle = 0.5 * (k.tau_min + k.tau_max);
  const double half_range = 0.5 * (k.tau_max - k.tau_min) * random_start_scale_;
  const TorqueKnots profile(horizon, random_start_knots_);
  std::vector<double> knot_values(profile.variables());
  std::vector<double> random_torques(horizon);
  int starts_run = 1;
  for (; starts_run < starts_ && Clock::now() < search.restart_deadline(); ++starts_run) {
    for (double& value : knot_values) value = middle + half_range * unit(rng);
    profile.expand(knot_values.data(), random_torques.data());
    run_start(search, starts_run, search.earliest_landing, random_torques);
  }
  return starts_run;
}

bool TrajectoryOptimizer::refine_best(Search& search) const {
  // Refine the best landing with one variable per step and a tighter
  // smooth maximum: the knots only found the homotopy and the landing step.
  if (!(refine_ && knots_ != 0 && rank(search.best.flight) == 2 && search.remaining_s() > 0.0)) return false;
  // At the step its replay lands at: a knot solution that misses the
  // square at its own T by a little may still land one step later.
  const Candidate& coarse = search.best;
  Candidate refined = solve(search, coarse.flight.steps, 0, refine_sharpness_, coarse.torques, search.deadline);
  consider(search, search.best_start, std::move(refined));
  return true;
}

PlanResult TrajectoryOptimizer::plan(const Scene& scene, const PlanBudget& budget, std::uint64_t seed) {
  nlopt_algorithm(algorithm_);
  Search search{scene, scene.start.nominal(), scene.goal.nominal()};
  search.began = Clock::now();
  search.deadline = search.began + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(std::max(0.0, budget.time_limit_s)));

  PlanResult result;
  auto finish = [&](PlanStatus status, const Flight& flight, const std::string& message) {
    result.status = status;
    result.path = flight.path;
    result.message = message;
    result.planning_time_s = search.elapsed_s();
    result.time_to_first_solution_s = search.time_to_first_solution_s;
    result.statistics["solves"] = search.solves;
    result.statistics["evaluations"] = static_cast<double>(search.evaluations);
    return result;
  };

  // 1. The problem and the landing steps to search.
  if (const std::string reason = invalid_problem_reason(search); !reason.empty()) {
    return finish(PlanStatus::kInvalidProblem, fly(scene, {}), reason);
  }
  if (in_landing_square(scene.landing, search.start, search.goal)) {
    return finish(PlanStatus::kExactSolution, fly(scene, {}), "");
  }
  if (const std::string reason = set_landing_window(search); !reason.empty()) {
    return finish(PlanStatus::kInvalidProblem, fly(scene, {}), reason);
  }

  // 2. Start 0, the seeded restarts, and the refinement of the best.
  const std::vector<double> warm_torques = run_first_start(search);
  const int starts_run = run_random_starts(search, seed);
  if (refine_best(search)) result.statistics["refined"] = 1;

  // 3. The best replay decides.
  result.statistics["starts"] = starts_run;
  result.statistics["earliest_landing_step"] = search.earliest_landing;
  if (!search.best.valid) {
    return finish(PlanStatus::kTimeout, fly(scene, search.start, search.goal, warm_torques),
                  "the time limit ended before the first NLopt run");
  }
  const Candidate& best = search.best;
  result.statistics["best_start"] = search.best_start;
  result.statistics["landing_step"] = best.landing_step;
  result.statistics["predicted_return"] = best.predicted_return;
  result.statistics["max_constraint_violation"] = best.max_violation;
  if (rank(best.flight) == 2) return finish(PlanStatus::kExactSolution, best.flight, "");
  if (rank(best.flight) == 1) {
    return finish(PlanStatus::kApproximateSolution, best.flight,
                  "the best path lands but collides in " + std::to_string(best.flight.collision_steps) + " states");
  }
  return finish(PlanStatus::kApproximateSolution, best.flight,
                "no start reached the landing square within the time limit");
}

}  // namespace uavbench
