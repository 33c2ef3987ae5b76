#pragma once

#include <cstdint>

#include "uavbench/rl/nn/binary_io.hpp"
#include "uavbench/rl/nn/tensor.hpp"

namespace uavbench::rl {

struct AdamConfig {
  double learning_rate = 3e-4;  // paper, Table II (lambda_Q, lambda_pi, lambda)
  double beta1 = 0.9;           // Kingma & Ba 2015 defaults, as PyTorch
  double beta2 = 0.999;
  double epsilon = 1e-8;
  // Not in the paper: > 0 halves the step size every `half_life` steps,
  // from lr at the first step; 0 keeps it constant (the paper's).
  double half_life = 0.0;
};

// Adam (Kingma & Ba 2015) over one flat parameter vector, in PyTorch's form:
//   m <- b1 m + (1 - b1) g          v <- b2 v + (1 - b2) g²
//   theta <- theta - (lr_t / (1 - b1^t)) m / (sqrt(v / (1 - b2^t)) + eps)
// with lr_t = lr, or lr 2^(-(t - 1) / half_life) when it decays. The schedule
// depends on t alone, which the saved state holds, so a resumed run decays on.
// Moments are sized once; step() allocates nothing.
class Adam {
 public:
  Adam() = default;
  Adam(Eigen::Index parameter_count, AdamConfig config);

  void step(Vector& parameters, const Vector& gradients);

  std::uint64_t steps() const { return steps_; }
  const AdamConfig& config() const { return config_; }
  double next_learning_rate() const;  // lr_t of the coming step: lr at the first

  void save(BinaryWriter& out) const;
  void load(BinaryReader& in, const std::string& name);

 private:
  AdamConfig config_;
  Vector first_moment_;
  Vector second_moment_;
  std::uint64_t steps_ = 0;
};

}  // namespace uavbench::rl
