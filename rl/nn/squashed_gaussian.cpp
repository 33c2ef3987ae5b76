#include "uavbench/rl/nn/squashed_gaussian.hpp"

#include <cmath>

namespace uavbench::rl {

SquashedGaussian::SquashedGaussian(int action_size, int batch_size)
    : action_size_(action_size),
      noise_(Matrix::Zero(action_size, batch_size)),
      tanh_l_(Matrix::Zero(action_size, batch_size)),
      sigma_(Matrix::Zero(action_size, batch_size)),
      action_(Matrix::Zero(action_size, batch_size)),
      log_prob_(RowVector::Zero(batch_size)) {}

void SquashedGaussian::forward(const Matrix& actor_output, const Matrix& noise) {
  const int a_size = action_size_;
  const float half_range = 0.5f * (kLogStdMax - kLogStdMin);
  const float half_log_two_pi = 0.5f * std::log(2.0f * static_cast<float>(M_PI));
  noise_ = noise;
  for (Eigen::Index b = 0; b < action_.cols(); ++b) {
    float log_prob = 0.0f;
    for (int j = 0; j < a_size; ++j) {
      const float mu = actor_output(j, b);
      const float t = std::tanh(actor_output(a_size + j, b));
      const float log_sigma = kLogStdMin + half_range * (t + 1.0f);
      const float sigma = std::exp(log_sigma);
      const float eps = noise_(j, b);
      const float a = std::tanh(mu + sigma * eps);  // a = tanh(mu + sigma eps)
      tanh_l_(j, b) = t;
      sigma_(j, b) = sigma;
      action_(j, b) = a;
      // Gaussian density of u, then the change of variables through tanh.
      log_prob += -0.5f * eps * eps - log_sigma - half_log_two_pi - std::log(1.0f - a * a + kSquashEpsilon);
    }
    log_prob_[b] = log_prob;
  }
}

void SquashedGaussian::backward(const Matrix& action_gradient, const RowVector& log_prob_gradient,
                                Matrix* actor_output_gradient) {
  const int a_size = action_size_;
  const float half_range = 0.5f * (kLogStdMax - kLogStdMin);
  for (Eigen::Index b = 0; b < action_.cols(); ++b) {
    const float g_logpi = log_prob_gradient[b];
    for (int j = 0; j < a_size; ++j) {
      const float a = action_(j, b);
      const float one_minus_a2 = 1.0f - a * a;
      const float g_u = action_gradient(j, b) * one_minus_a2 +
                        g_logpi * 2.0f * a * one_minus_a2 / (one_minus_a2 + kSquashEpsilon);
      const float g_log_sigma = g_u * sigma_(j, b) * noise_(j, b) - g_logpi;
      const float t = tanh_l_(j, b);
      (*actor_output_gradient)(j, b) = g_u;
      (*actor_output_gradient)(a_size + j, b) = g_log_sigma * half_range * (1.0f - t * t);
    }
  }
}

}  // namespace uavbench::rl
