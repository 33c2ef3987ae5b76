#include "uavbench/rl/nn/dense_layer.hpp"

namespace uavbench::rl {

void dense_forward(const ConstWeightMap& weight, const ConstBiasMap& bias, Activation activation,
                   const Matrix& input, Matrix* output) {
  output->noalias() = weight * input;  // Z = W X
  output->colwise() += bias;           //   + b 1^T
  apply_activation(activation, *output);
}

void dense_backward(const ConstWeightMap& weight, Activation activation, const Matrix& input,
                    const Matrix& output, Matrix* output_gradient, WeightMap* weight_gradient,
                    BiasMap* bias_gradient, Matrix* input_gradient) {
  activation_backward(activation, output, *output_gradient);  // dL/dZ = G ∘ f'
  const Matrix& dz = *output_gradient;
  if (weight_gradient) weight_gradient->noalias() = dz * input.transpose();  // dL/dW = dZ X^T
  if (bias_gradient) bias_gradient->noalias() = dz.rowwise().sum();        // dL/db = dZ 1
  if (input_gradient) input_gradient->noalias() = weight.transpose() * dz;  // dL/dX = W^T dZ
}

}  // namespace uavbench::rl
