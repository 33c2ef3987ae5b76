#include "uavbench/rl/nn/activation.hpp"

#include <cmath>

#include "uavbench/core/error.hpp"

namespace uavbench::rl {

std::string to_string(Activation activation) {
  switch (activation) {
    case Activation::kIdentity: return "identity";
    case Activation::kRelu: return "relu";
    case Activation::kTanh: return "tanh";
  }
  return "identity";
}

Activation parse_activation(const std::string& name) {
  if (name == "identity") return Activation::kIdentity;
  if (name == "relu") return Activation::kRelu;
  if (name == "tanh") return Activation::kTanh;
  throw InputError("unknown activation '" + name + "' (expected identity, relu or tanh)");
}

void apply_activation(Activation activation, Eigen::Ref<Matrix> values) {
  switch (activation) {
    case Activation::kIdentity: return;
    case Activation::kRelu: values = values.cwiseMax(0.0f); return;
    case Activation::kTanh:
      // Scalar std::tanh: tanh layers are small here (DDPG's output), and
      // Eigen's AVX-512 tanh trips GCC 12's false -Wuninitialized under
      // sanitizers (GCC bug 105593).
      for (Eigen::Index j = 0; j < values.cols(); ++j) {
        for (Eigen::Index i = 0; i < values.rows(); ++i) values(i, j) = std::tanh(values(i, j));
      }
      return;
  }
}

void activation_backward(Activation activation, const Eigen::Ref<const Matrix>& output,
                         Eigen::Ref<Matrix> gradient) {
  switch (activation) {
    case Activation::kIdentity: return;
    case Activation::kRelu:
      gradient = (output.array() > 0.0f).select(gradient.array(), 0.0f).matrix();
      return;
    case Activation::kTanh:
      gradient.array() *= 1.0f - output.array().square();
      return;
  }
}

}  // namespace uavbench::rl
