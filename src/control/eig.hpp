// Eigenvalues compiled once: thin wrappers over Eigen's EigenSolver and SelfAdjointEigenSolver
// (each costs ~10 s of compile in every translation unit that instantiates it); same results.
#pragma once

#include <Eigen/Core>

namespace tras::control {

/// Eigenvalues of a real square matrix (MATLAB eig(A)): Eigen::EigenSolver(A, false), its order;
/// *converged (if given) says whether the QR iteration converged.
Eigen::VectorXcd eig(const Eigen::MatrixXd& a, bool* converged = nullptr);

/// Eigenvalues of a symmetric matrix, ascending (the lower triangle is read; no eigenvectors).
Eigen::VectorXd eigSymmetric(const Eigen::MatrixXd& a);

/// Symmetric eigendecomposition a = V diag(values) Vᵀ: values ascending, V orthonormal (empty
/// when with_vectors is false).
struct SymmetricEigen {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  bool ok = false;  ///< the iteration converged (Eigen::Success)
};
SymmetricEigen eigSymmetricFull(const Eigen::MatrixXd& a, bool with_vectors = true);

}  // namespace tras::control
