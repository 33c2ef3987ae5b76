#pragma once

#include "uavbench/rl/nn/tensor.hpp"

namespace uavbench::rl {

// SAC's tanh-squashed Gaussian policy head (Haarnoja et al. 2018, App. C),
// on a batch. The actor network outputs 2A rows per sample: the means mu
// (rows 0..A-1) and unbounded log-std parameters l (rows A..2A-1).
//
//   log_sigma = lmin + (lmax - lmin) (tanh(l) + 1) / 2    (CleanRL's bound)
//   u = mu + sigma eps,  eps ~ N(0, I)                      (reparameterised)
//   a = tanh(u)                                              (in [-1, 1]^A)
//   log pi(a|s) = sum_j [ -eps_j²/2 - log sigma_j - log(2 pi)/2
//                         - log(1 - a_j² + 1e-6) ]          (change of variables)
//
// Actions are in [-1, 1]; the caller scales them to the torque bounds. As in
// SB3, log pi is the density of that normalised action, so the target
// entropy -dim(A) means the same thing as in SB3 whatever the torque range.
//
// The noise eps is passed in, so tests inject it (docs/conventions.md,
// "Noise is passed in").
class SquashedGaussian {
 public:
  static constexpr float kLogStdMin = -5.0f;  // CleanRL's bounds
  static constexpr float kLogStdMax = 2.0f;
  static constexpr float kSquashEpsilon = 1e-6f;  // SB3's, keeps the log finite at |a| = 1

  SquashedGaussian() = default;
  SquashedGaussian(int action_size, int batch_size);

  // Samples a = tanh(mu + sigma eps) and log pi(a|s) for every column.
  void forward(const Matrix& actor_output, const Matrix& noise);

  const Matrix& action() const { return action_; }      // A x B
  const RowVector& log_prob() const { return log_prob_; }  // 1 x B

  // Backward of L(a, log pi) to the actor's output, with eps held fixed:
  //   g_u  = dL/da (1 - a²) + dL/dlogpi · 2a(1 - a²)/(1 - a² + 1e-6)
  //   dL/dmu        = g_u                        (du/dmu = 1)
  //   dL/dlog_sigma = g_u sigma eps - dL/dlogpi   (du/dlog_sigma = sigma eps; d/dlog_sigma of -log sigma = -1)
  //   dL/dl         = dL/dlog_sigma (lmax - lmin)(1 - tanh²(l))/2
  void backward(const Matrix& action_gradient, const RowVector& log_prob_gradient, Matrix* actor_output_gradient);

 private:
  int action_size_ = 0;
  Matrix noise_;
  Matrix tanh_l_;      // tanh of the raw log-std, for its backward
  Matrix sigma_;
  Matrix action_;
  RowVector log_prob_;
};

}  // namespace uavbench::rl
