#pragma once

#include <random>
#include <string>
#include <vector>

#include "uavbench/rl/nn/activation.hpp"
#include "uavbench/rl/nn/binary_io.hpp"
#include "uavbench/rl/nn/dense_layer.hpp"
#include "uavbench/rl/nn/tensor.hpp"

namespace uavbench::rl {

// Layer widths from input to output, e.g. {8, 256, 256, 1}: any depth, any
// width. Hidden layers use `hidden`, the last one `output`. With
// `layer_norm`, each hidden layer normalises its units per sample before
// its activation (layer_norm.hpp); the output layer never does.
struct MlpSpec {
  std::vector<int> sizes;
  Activation hidden = Activation::kRelu;
  Activation output = Activation::kIdentity;
  bool layer_norm = false;

  int input_size() const { return sizes.front(); }
  int output_size() const { return sizes.back(); }
  int layer_count() const { return static_cast<int>(sizes.size()) - 1; }
  Activation activation(int layer) const { return layer + 1 == layer_count() ? output : hidden; }
  bool normalizes(int layer) const { return layer_norm && layer + 1 < layer_count(); }

  // input -> hidden_layers x hidden_units -> output.
  static MlpSpec uniform(int input, int hidden_layers, int hidden_units, int output, Activation hidden,
                         Activation output_activation);
};

// What backward() computes: parameter gradients (training this network),
// the gradient with respect to the input (training what feeds it, e.g. the
// actor through the critic), or both.
enum class BackwardMode { kParameters, kInput, kParametersAndInput };

// The per-batch storage of one network: layer outputs (all a backward pass
// needs) and their gradients, sized once for a fixed batch. Kept apart from
// the network (RLtools' buffers) so one network can run at several batch
// sizes (a 256 update and a 1-sample action) without reallocating.
class MlpWorkspace {
 public:
  MlpWorkspace() = default;
  MlpWorkspace(const MlpSpec& spec, int batch_size);

  int batch_size() const { return batch_size_; }
  // The caller writes the input here (e.g. [obs; action] straight into the
  // critic's input, rows by rows) and reads the output after forward().
  Matrix& input() { return outputs_.front(); }
  const Matrix& output() const { return outputs_.back(); }
  // The caller writes dL/d(output) here before backward(); backward() leaves
  // dL/d(input) in input_gradient() when asked to.
  Matrix& output_gradient() { return gradients_.back(); }
  const Matrix& input_gradient() const { return gradients_.front(); }
  // Output of layer l (1-based; 0 is the input), e.g. to see ReLU masks.
  const Matrix& layer_output(int layer) const { return outputs_[layer]; }

 private:
  friend class Mlp;
  int batch_size_ = 0;
  std::vector<Matrix> outputs_;    // [0] is the input, [l] the output of layer l
  std::vector<Matrix> gradients_;  // dL/d outputs_[l]
  // With layer_norm: layer l's normalised units and their 1 / std per
  // sample (empty for layers that do not normalise).
  std::vector<Matrix> normalized_;
  std::vector<RowVector> inverse_std_;
};

// A multilayer perceptron whose parameters live in one flat vector, so Adam,
// Polyak averaging and save/load are single vector operations. Layer l's
// W (out x in, column-major) and b sit at fixed offsets of that vector.
class Mlp {
 public:
  Mlp() = default;
  explicit Mlp(MlpSpec spec);

  const MlpSpec& spec() const { return spec_; }
  int layer_count() const { return spec_.layer_count(); }
  Eigen::Index parameter_count() const { return parameters_.size(); }

  // PyTorch's default nn.Linear initialisation, U(-1/sqrt(in), 1/sqrt(in))
  // for weights and biases, so results compare with SB3 and CleanRL.
  void initialize(std::mt19937_64& rng);

  Vector& parameters() { return parameters_; }
  const Vector& parameters() const { return parameters_; }
  // Written (not accumulated) by backward().
  Vector& gradients() { return gradients_; }
  const Vector& gradients() const { return gradients_; }

  WeightMap weight(int layer);
  ConstWeightMap weight(int layer) const;
  BiasMap bias(int layer);
  ConstBiasMap bias(int layer) const;
  WeightMap weight_gradient(int layer);
  BiasMap bias_gradient(int layer);

  void forward(MlpWorkspace& workspace) const;
  // Reads workspace.output_gradient() (and consumes it).
  void backward(MlpWorkspace& workspace, BackwardMode mode);

  // Target networks: theta_target <- tau theta + (1 - tau) theta_target.
  void polyak_update(const Mlp& source, float tau);

  void save(BinaryWriter& out) const;
  // The stored shape must equal this network's; throws InputError otherwise.
  void load(BinaryReader& in, const std::string& name);

 private:
  MlpSpec spec_;
  std::vector<Eigen::Index> weight_offsets_;
  std::vector<Eigen::Index> bias_offsets_;
  Vector parameters_;
  Vector gradients_;
};

}  // namespace uavbench::rl
