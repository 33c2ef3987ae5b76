#pragma once

#include "uavbench/rl/nn/activation.hpp"
#include "uavbench/rl/nn/tensor.hpp"

namespace uavbench::rl {

// A fully connected layer on a batch (one sample per column):
//
//   Z = W X + b 1^T,   Y = f(Z)                      W: out x in, X: in x B
//
// Backward, from G = dL/dY (out x B), with the activation folded in first
// (activation.hpp: f' is read from Y, so the layer keeps only its output):
//
//   dL/dZ = G ∘ f'(Z)
//   dL/dW = dL/dZ X^T        dL/db = dL/dZ 1        dL/dX = W^T dL/dZ
//
// Every product writes into preallocated storage (noalias), so neither
// function allocates.
using WeightMap = Eigen::Map<Matrix>;
using ConstWeightMap = Eigen::Map<const Matrix>;
using BiasMap = Eigen::Map<Vector>;
using ConstBiasMap = Eigen::Map<const Vector>;

void dense_forward(const ConstWeightMap& weight, const ConstBiasMap& bias, Activation activation,
                   const Matrix& input, Matrix* output);

// `output_gradient` holds dL/dY on entry and dL/dZ on return. Any of the
// three results may be skipped by passing nullptr.
void dense_backward(const ConstWeightMap& weight, Activation activation, const Matrix& input,
                    const Matrix& output, Matrix* output_gradient, WeightMap* weight_gradient,
                    BiasMap* bias_gradient, Matrix* input_gradient);

}  // namespace uavbench::rl
