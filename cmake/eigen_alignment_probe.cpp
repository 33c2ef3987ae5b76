// Prints the alignment Eigen chooses under the flags it is compiled with
// (cmake/UavbenchEigenAlignment.cmake reads it at configure time).
#include <Eigen/Core>

#include <cstdio>

int main() {
  std::printf("%d;%d", EIGEN_MAX_ALIGN_BYTES, EIGEN_MAX_STATIC_ALIGN_BYTES);
  return 0;
}
