#include "control/eig.hpp"

#include <Eigen/Eigenvalues>

namespace tras::control {

Eigen::VectorXcd eig(const Eigen::MatrixXd& a, bool* converged) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  if (converged) *converged = es.info() == Eigen::Success;
  return es.eigenvalues();
}

Eigen::VectorXd eigSymmetric(const Eigen::MatrixXd& a) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a, Eigen::EigenvaluesOnly).eigenvalues();
}

SymmetricEigen eigSymmetricFull(const Eigen::MatrixXd& a, bool with_vectors) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(
      a, with_vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
  SymmetricEigen r;
  r.values = es.eigenvalues();
  if (with_vectors) r.vectors = es.eigenvectors();
  r.ok = es.info() == Eigen::Success;
  return r;
}

}  // namespace tras::control
