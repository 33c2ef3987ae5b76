#pragma once

#include <Eigen/Core>

namespace uavbench::rl {

// The learners compute in float32: the matrix products decide the speed and
// float doubles the SIMD width (docs/learners.md, "Math backend").
//
// Convention used throughout rl/: one sample per COLUMN. A batch of B
// observations is an (observation_size x B) matrix, so a dense layer is
// Y = W X + b with W of shape (out x in), and a whole batch is one product.
using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
using Vector = Eigen::Matrix<float, Eigen::Dynamic, 1>;
using RowVector = Eigen::Matrix<float, 1, Eigen::Dynamic>;

}  // namespace uavbench::rl
