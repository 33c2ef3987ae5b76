#include "uavbench/rl/nn/mlp.hpp"

#include <cmath>
#include <utility>

#include "uavbench/core/error.hpp"
#include "uavbench/rl/nn/layer_norm.hpp"

namespace uavbench::rl {

MlpSpec MlpSpec::uniform(int input, int hidden_layers, int hidden_units, int output, Activation hidden,
                         Activation output_activation) {
  MlpSpec spec;
  spec.sizes.push_back(input);
  for (int l = 0; l < hidden_layers; ++l) spec.sizes.push_back(hidden_units);
  spec.sizes.push_back(output);
  spec.hidden = hidden;
  spec.output = output_activation;
  return spec;
}

MlpWorkspace::MlpWorkspace(const MlpSpec& spec, int batch_size) : batch_size_(batch_size) {
  for (std::size_t l = 0; l < spec.sizes.size(); ++l) {
    const int size = spec.sizes[l];
    outputs_.emplace_back(Matrix::Zero(size, batch_size));
    gradients_.emplace_back(Matrix::Zero(size, batch_size));
    const bool normalized = l > 0 && spec.normalizes(static_cast<int>(l) - 1);
    normalized_.emplace_back(normalized ? Matrix::Zero(size, batch_size) : Matrix());
    inverse_std_.emplace_back(normalized ? RowVector::Zero(batch_size) : RowVector());
  }
}

Mlp::Mlp(MlpSpec spec) : spec_(std::move(spec)) {
  if (spec_.sizes.size() < 2) throw InputError("an MLP needs at least an input and an output size");
  for (int size : spec_.sizes) {
    if (size <= 0) throw InputError("MLP layer sizes must be positive");
  }
  Eigen::Index offset = 0;
  for (int l = 0; l < layer_count(); ++l) {
    weight_offsets_.push_back(offset);
    offset += static_cast<Eigen::Index>(spec_.sizes[l + 1]) * spec_.sizes[l];
    bias_offsets_.push_back(offset);
    offset += spec_.sizes[l + 1];
  }
  parameters_ = Vector::Zero(offset);
  gradients_ = Vector::Zero(offset);
}

void Mlp::initialize(std::mt19937_64& rng) {
  for (int l = 0; l < layer_count(); ++l) {
    const float bound = 1.0f / std::sqrt(static_cast<float>(spec_.sizes[l]));
    std::uniform_real_distribution<float> uniform(-bound, bound);
    WeightMap w = weight(l);
    for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = uniform(rng);
    BiasMap b = bias(l);
    for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = uniform(rng);
  }
}

WeightMap Mlp::weight(int l) {
  return WeightMap(parameters_.data() + weight_offsets_[l], spec_.sizes[l + 1], spec_.sizes[l]);
}
ConstWeightMap Mlp::weight(int l) const {
  return ConstWeightMap(parameters_.data() + weight_offsets_[l], spec_.sizes[l + 1], spec_.sizes[l]);
}
BiasMap Mlp::bias(int l) { return BiasMap(parameters_.data() + bias_offsets_[l], spec_.sizes[l + 1]); }
ConstBiasMap Mlp::bias(int l) const {
  return ConstBiasMap(parameters_.data() + bias_offsets_[l], spec_.sizes[l + 1]);
}
WeightMap Mlp::weight_gradient(int l) {
  return WeightMap(gradients_.data() + weight_offsets_[l], spec_.sizes[l + 1], spec_.sizes[l]);
}
BiasMap Mlp::bias_gradient(int l) { return BiasMap(gradients_.data() + bias_offsets_[l], spec_.sizes[l + 1]); }

void Mlp::forward(MlpWorkspace& ws) const {
  for (int l = 0; l < layer_count(); ++l) {
    if (!spec_.normalizes(l)) {
      dense_forward(weight(l), bias(l), spec_.activation(l), ws.outputs_[l], &ws.outputs_[l + 1]);
      continue;
    }
    Matrix& y = ws.outputs_[l + 1];
    dense_forward(weight(l), bias(l), Activation::kIdentity, ws.outputs_[l], &y);  // Z
    layer_norm_forward(&y, &ws.inverse_std_[l + 1]);                              // N
    ws.normalized_[l + 1] = y;
    apply_activation(spec_.activation(l), y);  // Y = f(N)
  }
}

void Mlp::backward(MlpWorkspace& ws, BackwardMode mode) {
  const bool parameters = mode != BackwardMode::kInput;
  const bool input = mode != BackwardMode::kParameters;
  for (int l = layer_count() - 1; l >= 0; --l) {
    WeightMap dw = weight_gradient(l);
    BiasMap db = bias_gradient(l);
    // The first layer's input gradient is only needed when asked for: it is
    // the (in x B) product that training the actor through the critic uses.
    Matrix* dx = (l > 0 || input) ? &ws.gradients_[l] : nullptr;
    Activation activation = spec_.activation(l);
    if (spec_.normalizes(l)) {
      // dL/dY -> dL/dN through f, then -> dL/dZ through the normalisation;
      // the affine map below then sees an identity activation.
      activation_backward(activation, ws.outputs_[l + 1], ws.gradients_[l + 1]);
      layer_norm_backward(ws.normalized_[l + 1], ws.inverse_std_[l + 1], &ws.gradients_[l + 1]);
      activation = Activation::kIdentity;
    }
    dense_backward(std::as_const(*this).weight(l), activation, ws.outputs_[l], ws.outputs_[l + 1], &ws.gradients_[l + 1],
                   parameters ? &dw : nullptr, parameters ? &db : nullptr, dx);
  }
}

void Mlp::polyak_update(const Mlp& source, float tau) {
  parameters_ = tau * source.parameters_ + (1.0f - tau) * parameters_;
}

namespace {

// The hidden layers' name in a saved network: the activation, and
// "+layer_norm" with the normalisation, so that files without it are as before.
std::string hidden_name(const MlpSpec& spec) {
  return to_string(spec.hidden) + (spec.layer_norm ? "+layer_norm" : "");
}

}  // namespace

void Mlp::save(BinaryWriter& out) const {
  out.write_u64(spec_.sizes.size());
  for (int size : spec_.sizes) out.write_u64(static_cast<std::uint64_t>(size));
  out.write_string(hidden_name(spec_));
  out.write_string(to_string(spec_.output));
  out.write_vector(parameters_);
}

void Mlp::load(BinaryReader& in, const std::string& name) {
  const std::uint64_t count = in.read_u64();
  std::vector<int> sizes;
  for (std::uint64_t i = 0; i < count && i < 64; ++i) sizes.push_back(static_cast<int>(in.read_u64()));
  const std::string hidden = in.read_string();
  const std::string output = in.read_string();
  auto shape = [](const std::vector<int>& s) {
    std::string text;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (i) text += 'x';
      text += std::to_string(s[i]);
    }
    return text;
  };
  if (sizes != spec_.sizes || hidden != hidden_name(spec_) || output != to_string(spec_.output)) {
    in.fail("mismatched network '" + name + "': the file holds " + shape(sizes) + " (" + hidden + "/" + output +
            "), this agent is configured as " + shape(spec_.sizes) + " (" + hidden_name(spec_) + "/" +
            to_string(spec_.output) + ")");
  }
  in.read_vector(&parameters_, name + " parameters");
}

}  // namespace uavbench::rl
