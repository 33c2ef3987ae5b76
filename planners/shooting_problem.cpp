#include "uavbench/planners/shooting_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "uavbench/core/error.hpp"
#include "uavbench/env/kinematics.hpp"

namespace uavbench {

ShootingProblem::ShootingProblem(const Scene& scene, const UavState& start, const Goal& goal, const Options& options)
    : scene_(scene), start_(start), goal_(goal), options_(options), knots_(options.landing_step, options.knots) {
  if (options.sharpness <= 0.0) throw InputError("shooting problem: sharpness must be positive");
  const RewardParams& reward = scene.reward;
  for (const Cylinder& c : scene.obstacles) {
    // Clear of both the FCL contact distance and the reward's margin test.
    const double contact = c.radius + scene.body_radius;
    const double margin = std::sqrt(c.radius * c.radius + reward.c3);
    obstacles_.push_back({c.x, c.y, std::max(contact, margin) + options.clearance_margin});
  }
  const int T = options.landing_step;
  cached_u_.resize(variables());
  tau_.resize(T);
  states_.resize(T + 1);
  seed_x_.resize(T + 1);
  seed_y_.resize(T + 1);
  grad_tau_.resize(T);
  penetration_.resize(T + 1);
  exponential_.resize(T + 1);
  sin_psi_.resize(T);
  cos_psi_.resize(T);
}

std::vector<double> ShootingProblem::torques(const double* u) const {
  std::vector<double> tau(steps());
  knots_.expand(u, tau.data());
  for (double& t : tau) t = clip_torque(scene_.kinematics, t);
  return tau;
}

void ShootingProblem::simulate(const double* u) {
  const std::size_t bytes = sizeof(double) * variables();
  if (cache_valid_ && std::memcmp(cached_u_.data(), u, bytes) == 0) return;
  std::memcpy(cached_u_.data(), u, bytes);
  cache_valid_ = true;
  ++forward_passes_;
  knots_.expand(u, tau_.data());
  states_[0] = start_;
  // The environment's own step, so that the optimised torques replay to
  // exactly these states.
  for (int t = 0; t < steps(); ++t) {
    tau_[t] = clip_torque(scene_.kinematics, tau_[t]);
    states_[t + 1] = step_kinematics(scene_.kinematics, states_[t], tau_[t]);
    // Kept for the reverse passes: one per constraint, each needing them.
    sin_psi_[t] = std::sin(states_[t].psi);
    cos_psi_[t] = std::cos(states_[t].psi);
  }
}

// Adjoint of the Euler steps (eq. aa). With s_t = (x, y, psi, w), w = psi_dot
// (z does not depend on the torques), and
//   x_{t+1} = x_t + v dt cos psi_t,   y_{t+1} = y_t + v dt sin psi_t,
//   psi_{t+1} = psi_t + dt w_t,       w_{t+1} = w_t + dt tau_t,
// let F = sum_t f_t(x_t, y_t) and lambda_t = dF/ds_t, the total derivative
// through s_t, ..., s_T. Then lambda_T = (df_T/dx, df_T/dy, 0, 0) and
//   lambda_t = grad f_t + (ds_{t+1}/ds_t)^T lambda_{t+1}, i.e.
//   lx_t   = df_t/dx_t + lx_{t+1}
//   ly_t   = df_t/dy_t + ly_{t+1}
//   lpsi_t = lpsi_{t+1} + v dt (-sin psi_t lx_{t+1} + cos psi_t ly_{t+1})
//   lw_t   = lw_{t+1} + dt lpsi_{t+1}
// and, since tau_t enters only w_{t+1}, dF/dtau_t = dt lw_{t+1}.
// One O(T) sweep per function; the knots add dF/du = Phi^T dF/dtau.
void ShootingProblem::backpropagate(const std::vector<double>& dx, const std::vector<double>& dy, double* gradient) {
  const double v_dt = scene_.kinematics.v1 * scene_.kinematics.dt;
  const double dt = scene_.kinematics.dt;
  const int T = steps();
  double lx = dx[T], ly = dy[T], lpsi = 0.0, lw = 0.0;  // lambda_{t+1} in the loop
  for (int t = T - 1; t >= 0; --t) {
    grad_tau_[t] = dt * lw;
    const double lpsi_t = lpsi + v_dt * (-sin_psi_[t] * lx + cos_psi_[t] * ly);
    const double lw_t = lw + dt * lpsi;
    lx += dx[t];
    ly += dy[t];
    lpsi = lpsi_t;
    lw = lw_t;
  }
  knots_.pull_back(grad_tau_.data(), gradient);
}

double ShootingProblem::cost(const double* u, double* gradient) {
  simulate(u);
  const RewardParams& r = scene_.reward;
  double J = -r.c1;
  for (int t = 0; t <= steps(); ++t) {
    const UavState& s = states_[t];
    const double ex = s.x - goal_.x;
    const double ey = s.y - goal_.y;
    J += r.k1 * (ex * ex + ey * ey) + r.k2 * s.z * s.z;
    seed_x_[t] = 2.0 * r.k1 * ex;
    seed_y_[t] = 2.0 * r.k1 * ey;
  }
  if (gradient != nullptr) backpropagate(seed_x_, seed_y_, gradient);
  return J;
}

void ShootingProblem::evaluate_constraints(const double* u, double* values, double* jacobian) {
  simulate(u);
  const int T = steps();
  const int n = variables();
  const double beta = options_.sharpness;
  // Obstacles: KS_i = max_t h_t + (1/beta) log sum_t exp(beta (h_t - max h)),
  // shifted by the maximum so that exp never overflows. dKS/dh_t is the
  // softmax weight of step t; dh_t/dp_t = -(p_t - o)/d_t.
  std::vector<double>& penetration = penetration_;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    double largest = -std::numeric_limits<double>::infinity();
    for (int t = 1; t <= T; ++t) {
      const double ex = states_[t].x - o.x;
      const double ey = states_[t].y - o.y;
      penetration[t] = o.rho - std::sqrt(ex * ex + ey * ey);
      largest = std::max(largest, penetration[t]);
    }
    double sum = 0.0;
    for (int t = 1; t <= T; ++t) {
      exponential_[t] = std::exp(beta * (penetration[t] - largest));
      sum += exponential_[t];
    }
    values[i] = largest + std::log(sum) / beta;
    if (jacobian == nullptr) continue;
    seed_x_[0] = seed_y_[0] = 0.0;  // the start is fixed
    for (int t = 1; t <= T; ++t) {
      const double weight = exponential_[t] / sum;
      const double ex = states_[t].x - o.x;
      const double ey = states_[t].y - o.y;
      // At the centre the direction is undefined; 0 is a subgradient.
      const double d = std::max(o.rho - penetration[t], 1e-12);
      seed_x_[t] = -weight * ex / d;
      seed_y_[t] = -weight * ey / d;
    }
    backpropagate(seed_x_, seed_y_, jacobian + i * n);
  }
  // Landing box at step T: four linear functions of the final position.
  const std::size_t first = obstacles_.size();
  const double ex = states_[T].x - goal_.x;
  const double ey = states_[T].y - goal_.y;
  const double half_x = scene_.landing.lx - options_.landing_margin;
  const double half_y = scene_.landing.ly - options_.landing_margin;
  values[first + 0] = ex - half_x;
  values[first + 1] = -ex - half_x;
  values[first + 2] = ey - half_y;
  values[first + 3] = -ey - half_y;
  if (jacobian == nullptr) return;
  // The lower bounds' rows are the upper bounds' negated.
  std::fill(seed_x_.begin(), seed_x_.end(), 0.0);
  std::fill(seed_y_.begin(), seed_y_.end(), 0.0);
  seed_x_[T] = 1.0;
  double* row_x = jacobian + first * n;
  backpropagate(seed_x_, seed_y_, row_x);
  seed_x_[T] = 0.0;
  seed_y_[T] = 1.0;
  double* row_y = jacobian + (first + 2) * n;
  backpropagate(seed_x_, seed_y_, row_y);
  for (int j = 0; j < n; ++j) {
    row_x[n + j] = -row_x[j];
    row_y[n + j] = -row_y[j];
  }
}

double ShootingProblem::max_violation(const double* u) {
  std::vector<double> values(constraints());
  evaluate_constraints(u, values.data(), nullptr);
  return *std::max_element(values.begin(), values.end());
}

}  // namespace uavbench
