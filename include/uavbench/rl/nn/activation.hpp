#pragma once

#include <string>

#include "uavbench/rl/nn/tensor.hpp"

namespace uavbench::rl {

enum class Activation { kIdentity, kRelu, kTanh };

std::string to_string(Activation activation);
// "identity", "relu" or "tanh"; throws InputError otherwise.
Activation parse_activation(const std::string& name);

// y = f(z), in place on the layer's output.
void apply_activation(Activation activation, Eigen::Ref<Matrix> values);

// Turns dL/dy into dL/dz in place, from the activation's OUTPUT y only, so a
// layer keeps nothing but its output for the backward pass:
//   ReLU:  f'(z) = [z > 0] = [y > 0]
//   tanh:  f'(z) = 1 - tanh(z)^2 = 1 - y^2
void activation_backward(Activation activation, const Eigen::Ref<const Matrix>& output,
                         Eigen::Ref<Matrix> gradient);

}  // namespace uavbench::rl
