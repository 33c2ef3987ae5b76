#include "uavbench/rl/nn/adam.hpp"

#include <cmath>

namespace uavbench::rl {

Adam::Adam(Eigen::Index parameter_count, AdamConfig config)
    : config_(config),
      first_moment_(Vector::Zero(parameter_count)),
      second_moment_(Vector::Zero(parameter_count)) {}

void Adam::step(Vector& parameters, const Vector& gradients) {
  const double learning_rate = next_learning_rate();
  ++steps_;
  const float beta1 = static_cast<float>(config_.beta1);
  const float beta2 = static_cast<float>(config_.beta2);
  const double t = static_cast<double>(steps_);
  const float step_size = static_cast<float>(learning_rate / (1.0 - std::pow(config_.beta1, t)));
  const float inverse_sqrt_bias2 = static_cast<float>(1.0 / std::sqrt(1.0 - std::pow(config_.beta2, t)));
  const float epsilon = static_cast<float>(config_.epsilon);
  first_moment_ = beta1 * first_moment_ + (1.0f - beta1) * gradients;
  second_moment_ = beta2 * second_moment_ + (1.0f - beta2) * gradients.cwiseAbs2();
  parameters.array() -=
      step_size * first_moment_.array() / (second_moment_.array().sqrt() * inverse_sqrt_bias2 + epsilon);
}

double Adam::next_learning_rate() const {
  if (config_.half_life <= 0.0) return config_.learning_rate;
  return config_.learning_rate * std::exp2(-static_cast<double>(steps_) / config_.half_life);
}

void Adam::save(BinaryWriter& out) const {
  out.write_u64(steps_);
  out.write_vector(first_moment_);
  out.write_vector(second_moment_);
}

void Adam::load(BinaryReader& in, const std::string& name) {
  steps_ = in.read_u64();
  in.read_vector(&first_moment_, name + " Adam first moment");
  in.read_vector(&second_moment_, name + " Adam second moment");
}

}  // namespace uavbench::rl
