#pragma once

#include <vector>

#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_state.hpp"
#include "uavbench/planners/torque_knots.hpp"

namespace uavbench {

// Direct shooting of the scene's landing problem for a fixed landing step T:
// the decision vector u (torques per step or knots, TorqueKnots) is flown
// through step_kinematics() from the start, and
//
//   minimise  J(u) = sum_{t=0..T} (k1 |p_t - g|^2 + k2 z_t^2) - c1
//   subject to, for every obstacle i,
//     KS_i(u) = (1/beta) log sum_{t=1..T} exp(beta (rho_i - |p_t - o_i|)) <= 0
//   and the landing box at step T,
//     |x_T - gx| <= lx - delta,  |y_T - gy| <= ly - delta,
//   with tau_min <= u <= tau_max,
//
// where p_t = (x_t, y_t) and rho_i = max(r_i + body radius, sqrt(r_i^2 + c3))
// + clearance margin: outside rho_i the state neither collides (FCL) nor pays
// the reward's margin penalty c2.
//
// Why this is the return: the indicator terms of the reward (landing bonus,
// margin penalties) are not differentiable, so they become constraints. On
// the feasible set the episode lands at T (or earlier, which only drops
// negative terms) and pays no penalty, so -J is exactly the return
// sum_t r(s_t, g) = sum_t shaping(s_t) + c1. "Land as early as possible" is
// the discrete choice of T, searched by the caller (TrajectoryOptimizer).
//
// KS_i is the Kreisselmeier-Steinhauser smooth maximum over time of the
// penetration rho_i - d_it: one constraint per obstacle instead of one per
// (obstacle, step). It bounds the true maximum from above (by at most
// log(T)/beta), so KS_i <= 0 guarantees clearance at every state.
//
// Gradients are exact: the adjoint of the Euler steps (shooting_problem.cpp).
// Not thread-safe: evaluations share one cached forward pass.
class ShootingProblem {
 public:
  struct Options {
    int landing_step = 141;         // T: the step that must be in the landing square
    int knots = 0;                  // TorqueKnots: 0 = one variable per step
    double sharpness = 40.0;        // beta of the smooth maximum [1/m]
    double clearance_margin = 0.01; // added to rho_i [m]
    double landing_margin = 0.01;   // delta: how far inside the landing square [m]
  };

  ShootingProblem(const Scene& scene, const UavState& start, const Goal& goal, const Options& options);

  int variables() const { return knots_.variables(); }
  int steps() const { return knots_.steps(); }
  // Obstacle constraints first (one per obstacle, scene order), then the
  // four landing constraints (x upper, x lower, y upper, y lower).
  int constraints() const { return static_cast<int>(obstacles_.size()) + 4; }
  const TorqueKnots& knots() const { return knots_; }
  const Options& options() const { return options_; }

  // J(u); writes dJ/du (size variables()) when `gradient` is not null.
  double cost(const double* u, double* gradient);
  // All constraint values c(u) <= 0 (size constraints()); writes the
  // Jacobian row-major, jacobian[i * variables() + j] = dc_i/du_j, when
  // `jacobian` is not null (NLopt's mconstraint layout).
  void evaluate_constraints(const double* u, double* values, double* jacobian);

  // Per-step torques of u, clipped to the scene's bounds: what is flown.
  std::vector<double> torques(const double* u) const;
  // States s_0..s_T of the last evaluation's u.
  const std::vector<UavState>& states() const { return states_; }
  // Largest constraint value at u (<= 0 when feasible).
  double max_violation(const double* u);

  // Number of forward passes run (cache misses), for statistics.
  long forward_passes() const { return forward_passes_; }

 private:
  struct Obstacle {
    double x, y, rho;
  };

  // Flies u unless it is the u of the cached pass.
  void simulate(const double* u);
  // Reverse pass of the Euler steps: given dF/dx_t and dF/dy_t of a function
  // F of the positions (t = 0..T), writes dF/du.
  void backpropagate(const std::vector<double>& dx, const std::vector<double>& dy, double* gradient);

  Scene scene_;
  UavState start_;
  Goal goal_;
  Options options_;
  TorqueKnots knots_;
  std::vector<Obstacle> obstacles_;

  // Cache and scratch, sized once.
  std::vector<double> cached_u_;
  bool cache_valid_ = false;
  std::vector<double> tau_;
  std::vector<UavState> states_;
  std::vector<double> seed_x_, seed_y_, grad_tau_, penetration_, exponential_;
  std::vector<double> sin_psi_, cos_psi_;  // of states s_0..s_{T-1}
  long forward_passes_ = 0;
};

}  // namespace uavbench
