#pragma once

#include <string>

namespace uavbench::rl {

// How many threads the matrix products use: Eigen's own (OpenMP) or
// OpenBLAS's, whichever backend this build has (docs/learners.md, "Math
// backend").
// The run chooses; results are reproducible for a given thread count.
void set_math_threads(int threads);
int math_threads();

// "eigen" or "openblas": the product backend compiled in.
std::string math_backend();
// e.g. "Eigen 3.4.0", for run.json.
std::string eigen_version();

}  // namespace uavbench::rl
