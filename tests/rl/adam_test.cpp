#include "uavbench/rl/nn/adam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace uavbench::rl {
namespace {

TEST(AdamTest, FirstStepMovesEachParameterByTheLearningRate) {
  // After one step the bias-corrected moments are g and g², so the update is
  // lr g / (|g| + eps) = lr sign(g), whatever the gradient's scale.
  AdamConfig config;
  config.learning_rate = 0.01;
  Adam adam(3, config);
  Vector parameters = Vector::Zero(3);
  Vector gradients(3);
  gradients << 5.0f, -1e-3f, 0.0f;
  adam.step(parameters, gradients);
  EXPECT_NEAR(parameters[0], -0.01f, 1e-6f);
  EXPECT_NEAR(parameters[1], 0.01f, 1e-5f);
  EXPECT_EQ(parameters[2], 0.0f);
  EXPECT_EQ(adam.steps(), 1u);
}

TEST(AdamTest, MinimisesAQuadratic) {
  // f(x) = sum (x - c)², from 0 with lr 0.05: x reaches c within 1e-2.
  AdamConfig config;
  config.learning_rate = 0.05;
  Adam adam(2, config);
  Vector x = Vector::Zero(2);
  Vector c(2);
  c << 1.0f, -2.0f;
  for (int i = 0; i < 2000; ++i) {
    const Vector g = 2.0f * (x - c);
    adam.step(x, g);
  }
  EXPECT_LT((x - c).cwiseAbs().maxCoeff(), 1e-2f);
}

TEST(AdamTest, SaveLoadContinuesIdentically) {
  Adam a(2, AdamConfig{});
  Vector x = Vector::Ones(2);
  Vector g(2);
  g << 0.3f, -0.7f;
  a.step(x, g);
  BinaryWriter out;
  a.save(out);
  Adam b(2, AdamConfig{});
  BinaryReader in(out.bytes(), "test");
  b.load(in, "x");
  Vector xa = x, xb = x;
  a.step(xa, g);
  b.step(xb, g);
  EXPECT_EQ(xa, xb);
}

TEST(AdamTest, HalfLifeHalvesTheStepSizeEachHalfLife) {
  // The first step moves by lr sign(g) (above); with a constant gradient the
  // moments stay g and g², so step t moves by lr_t = lr 2^(-(t-1)/H) exactly.
  AdamConfig config;
  config.learning_rate = 0.01;
  config.half_life = 4.0;
  Adam adam(1, config);
  Vector x = Vector::Zero(1);
  const Vector g = Vector::Constant(1, 2.0f);
  std::vector<float> moves;
  for (int t = 0; t < 9; ++t) {
    const float before = x[0];
    adam.step(x, g);
    moves.push_back(before - x[0]);
  }
  EXPECT_NEAR(moves[0], 0.01f, 1e-7f);
  EXPECT_NEAR(moves[4], 0.005f, 1e-7f);
  EXPECT_NEAR(moves[8], 0.0025f, 1e-7f);
  EXPECT_NEAR(adam.next_learning_rate(), 0.01 * std::pow(2.0, -9.0 / 4.0), 1e-12);
}

TEST(AdamTest, WithoutHalfLifeTheStepSizeStaysConstant) {
  Adam adam(1, AdamConfig{});
  Vector x = Vector::Zero(1);
  for (int t = 0; t < 1000; ++t) adam.step(x, Vector::Constant(1, 1.0f));
  EXPECT_EQ(adam.next_learning_rate(), AdamConfig{}.learning_rate);
}

TEST(AdamTest, ResumedDecayContinuesWhereItStopped) {
  AdamConfig config;
  config.half_life = 10.0;
  Adam a(2, config);
  Vector x = Vector::Ones(2);
  Vector g(2);
  g << 0.3f, -0.7f;
  for (int t = 0; t < 15; ++t) a.step(x, g);
  BinaryWriter out;
  a.save(out);
  Adam b(2, config);
  BinaryReader in(out.bytes(), "test");
  b.load(in, "x");
  EXPECT_EQ(a.next_learning_rate(), b.next_learning_rate());
  Vector xa = x, xb = x;
  a.step(xa, g);
  b.step(xb, g);
  EXPECT_EQ(xa, xb);
}

}  // namespace
}  // namespace uavbench::rl
