#include "uavbench/rl/nn/mlp.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "gradient_check.hpp"
#include "uavbench/core/error.hpp"

namespace uavbench::rl {
namespace {

using testing::expect_gradient_matches;

Matrix random_matrix(int rows, int cols, std::mt19937_64& rng) {
  std::normal_distribution<float> normal(0.0f, 1.0f);
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

// L = sum(C ∘ Y): a linear loss whose dL/dY is C, so backward() is checked
// on its own. Summed in double to keep finite differences clean.
// Largest |entry|, as a plain loop: GCC 12 warns falsely (-Wmaybe-uninitialized,
// bug 105593) on Eigen's AVX-512 reductions inlined here.
float max_abs(const Eigen::Ref<const Matrix>& m) {
  float largest = 0.0f;
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) largest = std::max(largest, std::abs(m(i, j)));
  }
  return largest;
}

double linear_loss(const Mlp& net, MlpWorkspace& ws, const Matrix& weights) {
  net.forward(ws);
  return (weights.cast<double>().array() * ws.output().cast<double>().array()).sum();
}

TEST(MlpTest, LayerIsAffineThenActivation) {
  // One 2 -> 2 ReLU layer, weights set by hand: y = relu(W x + b).
  Mlp net(MlpSpec{{2, 2}, Activation::kRelu, Activation::kRelu});
  net.weight(0) << 1.0f, 2.0f, -3.0f, 0.5f;
  net.bias(0) << 0.5f, -1.0f;
  MlpWorkspace ws(net.spec(), 1);
  ws.input() << 1.0f, 2.0f;
  net.forward(ws);
  EXPECT_FLOAT_EQ(ws.output()(0, 0), 1.0f + 4.0f + 0.5f);
  EXPECT_FLOAT_EQ(ws.output()(1, 0), 0.0f);  // -3 + 1 - 1 < 0, clipped by ReLU
}

class MlpGradientTest : public ::testing::TestWithParam<std::tuple<Activation, bool>> {};

TEST_P(MlpGradientTest, BackwardMatchesFiniteDifferences) {
  // A 3-layer network of odd widths, batch 5, tanh or ReLU hidden layers,
  // with and without layer normalisation.
  std::mt19937_64 rng(7);
  Mlp net(MlpSpec{{4, 7, 6, 3}, std::get<0>(GetParam()), Activation::kTanh, std::get<1>(GetParam())});
  net.initialize(rng);
  MlpWorkspace ws(net.spec(), 5);
  ws.input() = random_matrix(4, 5, rng);
  const Matrix input = ws.input();
  const Matrix weights = random_matrix(3, 5, rng);

  // Analytic gradients of parameters and input.
  linear_loss(net, ws, weights);
  ws.output_gradient() = weights;
  net.backward(ws, BackwardMode::kParametersAndInput);
  const Vector analytic = net.gradients();
  const Matrix analytic_input = ws.input_gradient();

  // ReLU: skip perturbations that switch a unit on or off (a kink).
  std::vector<Matrix> masks;
  auto record_masks = [&] {
    masks.clear();
    for (int l = 1; l < net.layer_count(); ++l) masks.push_back((ws.layer_output(l).array() > 0).cast<float>().matrix());
  };
  linear_loss(net, ws, weights);
  record_masks();
  const std::vector<Matrix> reference_masks = masks;
  auto same_masks = [&] {
    record_masks();
    for (std::size_t i = 0; i < masks.size(); ++i) {
      if (masks[i] != reference_masks[i]) return false;
    }
    return true;
  };
  auto loss = [&] { return linear_loss(net, ws, weights); };
  const int checked = expect_gradient_matches("parameters", net.parameters(), analytic, loss, same_masks);
  EXPECT_GT(checked, 0.9 * static_cast<double>(net.parameter_count()));

  Vector input_flat = Eigen::Map<const Vector>(input.data(), input.size());
  const Vector analytic_input_flat = Eigen::Map<const Vector>(analytic_input.data(), analytic_input.size());
  auto input_loss = [&] {
    ws.input() = Eigen::Map<const Matrix>(input_flat.data(), 4, 5);
    return linear_loss(net, ws, weights);
  };
  expect_gradient_matches("input", input_flat, analytic_input_flat, input_loss, same_masks);
}

INSTANTIATE_TEST_SUITE_P(Activations, MlpGradientTest,
                         ::testing::Combine(::testing::Values(Activation::kTanh, Activation::kRelu),
                                            ::testing::Bool()));

TEST(MlpTest, LayerNormGivesEachSampleZeroMeanAndUnitVarianceBeforeTheActivation) {
  // Identity hidden activation: the hidden outputs are the normalised units.
  std::mt19937_64 rng(17);
  Mlp net(MlpSpec{{3, 8, 8, 1}, Activation::kIdentity, Activation::kIdentity, true});
  net.initialize(rng);
  MlpWorkspace ws(net.spec(), 6);
  ws.input() = 5.0f * random_matrix(3, 6, rng);
  net.forward(ws);
  for (int layer = 1; layer <= 2; ++layer) {
    const Matrix& n = ws.layer_output(layer);
    for (Eigen::Index j = 0; j < n.cols(); ++j) {
      const double mean = n.col(j).cast<double>().mean();
      const double variance = (n.col(j).cast<double>().array() - mean).square().mean();
      EXPECT_NEAR(mean, 0.0, 1e-5) << "layer " << layer << " sample " << j;
      EXPECT_NEAR(variance, 1.0, 1e-3) << "layer " << layer << " sample " << j;
    }
  }
  // The output layer is not normalised: one unit would always be 0.
  EXPECT_GT(max_abs(ws.output()), 1e-3f);
  // Scaling a hidden layer's weights and biases changes nothing after it.
  const Matrix before = ws.output();
  net.weight(0) *= 3.0f;
  net.bias(0) *= 3.0f;
  net.forward(ws);
  EXPECT_LT(max_abs(ws.output() - before), 1e-4f);
}

TEST(MlpTest, InputOnlyBackwardLeavesParameterGradientsAlone) {
  std::mt19937_64 rng(3);
  Mlp net(MlpSpec{{3, 8, 1}, Activation::kRelu, Activation::kIdentity});
  net.initialize(rng);
  MlpWorkspace ws(net.spec(), 4);
  ws.input() = random_matrix(3, 4, rng);
  net.gradients().setConstant(42.0f);
  net.forward(ws);
  ws.output_gradient().setOnes();
  net.backward(ws, BackwardMode::kInput);
  EXPECT_TRUE((net.gradients().array() == 42.0f).all());
  EXPECT_GT(ws.input_gradient().norm(), 0.0f);
}

TEST(MlpTest, PolyakMovesTargetByTau) {
  // theta_target <- tau theta + (1 - tau) theta_target, entry by entry.
  std::mt19937_64 rng(5);
  Mlp source(MlpSpec{{2, 4, 1}});
  Mlp target(MlpSpec{{2, 4, 1}});
  source.initialize(rng);
  target.initialize(rng);
  const Vector before = target.parameters();
  target.polyak_update(source, 0.25f);
  const Vector expected = 0.25f * source.parameters() + 0.75f * before;
  EXPECT_LT(max_abs(target.parameters() - expected), 1e-7f);
}

TEST(MlpTest, InitializationFollowsPyTorchBounds) {
  // U(-1/sqrt(in), 1/sqrt(in)) per layer.
  std::mt19937_64 rng(11);
  Mlp net(MlpSpec{{16, 64, 1}});
  net.initialize(rng);
  EXPECT_LE(max_abs(net.weight(0)), 0.25f);
  EXPECT_GT(max_abs(net.weight(0)), 0.2f);
  EXPECT_LE(max_abs(net.weight(1)), 0.125f);
}

TEST(MlpTest, SaveLoadRoundTripsAndRefusesAnotherShape) {
  std::mt19937_64 rng(13);
  Mlp net(MlpSpec{{3, 5, 2}});
  net.initialize(rng);
  BinaryWriter out;
  net.save(out);
  Mlp copy(MlpSpec{{3, 5, 2}});
  BinaryReader in(out.bytes(), "test");
  copy.load(in, "net");
  EXPECT_EQ(copy.parameters(), net.parameters());

  Mlp other(MlpSpec{{3, 6, 2}});
  BinaryReader again(out.bytes(), "test");
  EXPECT_THROW(other.load(again, "net"), InputError);

  // The same shape with layer normalisation is another network.
  Mlp normalized(MlpSpec{{3, 5, 2}, Activation::kRelu, Activation::kIdentity, true});
  BinaryReader third(out.bytes(), "test");
  EXPECT_THROW(normalized.load(third, "net"), InputError);
  BinaryWriter with;
  normalized.save(with);
  BinaryReader fourth(with.bytes(), "test");
  EXPECT_THROW(copy.load(fourth, "net"), InputError);
}

}  // namespace
}  // namespace uavbench::rl
