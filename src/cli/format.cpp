#include "cli/format.hpp"

#include <cmath>
#include <cstdio>

namespace tras::cli {

void printMatrix(const char* name, const Eigen::MatrixXd& M) {
  std::printf("%s =\n", name);
  for (int r = 0; r < M.rows(); ++r) {
    std::printf("  ");
    for (int c = 0; c < M.cols(); ++c) std::printf(" %12.6g", M(r, c));
    std::printf("\n");
  }
}

void printRow(const char* name, const Eigen::MatrixXd& M) {
  std::printf("  %-4s =", name);
  for (int i = 0; i < M.size(); ++i) std::printf(" %.6g", M(i));
  std::printf("\n");
}

}  // namespace tras::cli
