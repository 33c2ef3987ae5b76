#include "uavbench/rl/nn/layer_norm.hpp"

#include <cmath>

namespace uavbench::rl {

void layer_norm_forward(Matrix* values, RowVector* inverse_std) {
  Matrix& z = *values;
  const float units = static_cast<float>(z.rows());
  for (Eigen::Index j = 0; j < z.cols(); ++j) {
    auto column = z.col(j);
    const float mean = column.sum() / units;
    column.array() -= mean;
    const float variance = column.squaredNorm() / units;
    const float s = 1.0f / std::sqrt(variance + kLayerNormEpsilon);
    (*inverse_std)(j) = s;
    column *= s;
  }
}

void layer_norm_backward(const Matrix& normalized, const RowVector& inverse_std, Matrix* gradient) {
  Matrix& g = *gradient;
  const float units = static_cast<float>(g.rows());
  for (Eigen::Index j = 0; j < g.cols(); ++j) {
    auto column = g.col(j);
    const float mean = column.sum() / units;                        // <dL/dn>
    const float along = column.dot(normalized.col(j)) / units;      // <dL/dn ∘ n>
    column.array() = inverse_std(j) * (column.array() - mean - along * normalized.col(j).array());
  }
}

}  // namespace uavbench::rl
