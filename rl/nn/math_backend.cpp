#include "uavbench/rl/nn/math_backend.hpp"

#include <algorithm>

#include <Eigen/Core>

#ifdef UAVBENCH_USE_OPENBLAS
extern "C" void openblas_set_num_threads(int threads);
extern "C" int openblas_get_num_threads(void);
#endif

namespace uavbench::rl {

void set_math_threads(int threads) {
  threads = std::max(1, threads);
  Eigen::setNbThreads(threads);
#ifdef UAVBENCH_USE_OPENBLAS
  openblas_set_num_threads(threads);
#endif
}

int math_threads() {
#ifdef UAVBENCH_USE_OPENBLAS
  return openblas_get_num_threads();
#else
  return Eigen::nbThreads();
#endif
}

std::string math_backend() {
#ifdef UAVBENCH_USE_OPENBLAS
  return "openblas";
#else
  return "eigen";
#endif
}

std::string eigen_version() {
  return "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION);
}

}  // namespace uavbench::rl
