#include "control/place.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "control/eig.hpp"

namespace tras::control {
namespace {

using cd = std::complex<double>;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kRealTol = 1e-12;   // |Im p| <= kRealTol * max(1, |p|): p is real
constexpr double kPairTol = 1e-10;   // |q - conj(p)| <= kPairTol * max(1, |p|): q pairs p
constexpr int kMaxSweeps = 100;      // KNV sweeps (several inputs only)
constexpr double kSweepRtol = 1e-6;  // stop when |det X| changes less than this (relative)

[[noreturn]] void fail(const std::string& who, const std::string& why) {
  throw DesignError(who + ": " + why);
}

std::string str(cd p) {
  std::ostringstream os;
  os.precision(6);
  os << p.real();
  if (p.imag() != 0.0) os << (p.imag() < 0 ? " - " : " + ") << std::abs(p.imag()) << "i";
  return os.str();
}

/// Poles normalised for placement: conjugate pairs exact, partner[j] = index of conj(p_j) or -1.
struct Poles {
  VectorXcd p;
  std::vector<int> partner;
};

/// Snaps near-real poles to real and pairs complex poles with their conjugates. Throws (when
/// strict) if a complex pole has no conjugate partner.
Poles normalizePoles(const VectorXcd& in, const std::string& who, bool strict) {
  const int n = static_cast<int>(in.size());
  Poles out{in, std::vector<int>(n, -1)};
  for (int j = 0; j < n; ++j) {
    if (!std::isfinite(in[j].real()) || !std::isfinite(in[j].imag())) {
      fail(who, "pole " + std::to_string(j) + " is not finite");
    }
    if (std::abs(in[j].imag()) <= kRealTol * std::max(1.0, std::abs(in[j]))) {
      out.p[j] = cd(in[j].real(), 0.0);
    }
  }
  for (int j = 0; j < n; ++j) {
    if (out.p[j].imag() <= 0.0 || out.partner[j] >= 0) continue;
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k) {
      if (k == j || out.partner[k] >= 0 || out.p[k].imag() >= 0.0) continue;
      const double d = std::abs(out.p[k] - std::conj(out.p[j]));
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    if (best >= 0 && best_d <= kPairTol * std::max(1.0, std::abs(out.p[j]))) {
      const double re = 0.5 * (out.p[j].real() + out.p[best].real());
      const double im = 0.5 * (out.p[j].imag() - out.p[best].imag());
      out.p[j] = cd(re, im);
      out.p[best] = cd(re, -im);
      out.partner[j] = best;
      out.partner[best] = j;
    }
  }
  if (strict) {
    for (int j = 0; j < n; ++j) {
      if (out.p[j].imag() != 0.0 && out.partner[j] < 0) {
        fail(who, "poles are not in complex-conjugate pairs (" + str(out.p[j]) +
                      " has no conjugate partner)");
      }
    }
  }
  return out;
}

/// Controllability of (A, B) by the orthogonal staircase (controllability Hessenberg) reduction.
bool isControllable(const MatrixXd& A, const MatrixXd& B) {
  const int n = static_cast<int>(A.rows());
  const double scale =
      std::max(A.cwiseAbs().colwise().sum().maxCoeff(), B.cwiseAbs().colwise().sum().maxCoeff());
  const double tol = 10.0 * n * kEps * std::max(scale, std::numeric_limits<double>::min());
  MatrixXd a = A;
  MatrixXd b = B;
  while (true) {
    const int k = static_cast<int>(a.rows());
    Eigen::JacobiSVD<MatrixXd> svd(b, Eigen::ComputeFullU);
    const VectorXd& s = svd.singularValues();
    int r = 0;
    while (r < s.size() && s[r] > tol) ++r;
    if (r >= k) return true;
    if (r == 0) return false;
    const MatrixXd& U = svd.matrixU();
    const MatrixXd t = U.transpose() * a * U;
    b = t.bottomLeftCorner(k - r, r);
    a = t.bottomRightCorner(k - r, k - r);
  }
}

/// Orthonormal basis (n x m) of the null space of U1ᴴ (A − λ I): the directions allowed for a
/// closed-loop eigenvector of λ.
MatrixXcd allowedSpace(const MatrixXd& A, const MatrixXd& U1, cd lambda) {
  const int n = static_cast<int>(A.rows());
  const int m = n - static_cast<int>(U1.cols());
  if (U1.cols() == 0) return MatrixXcd::Identity(n, n);
  if (lambda.imag() == 0.0) {
    MatrixXd M = U1.transpose() * A;
    M -= lambda.real() * U1.transpose();
    Eigen::JacobiSVD<MatrixXd> svd(M, Eigen::ComputeFullV);
    return svd.matrixV().rightCols(m).cast<cd>();
  }
  MatrixXcd M = (U1.transpose() * A).cast<cd>();
  M -= lambda * U1.transpose().cast<cd>();
  Eigen::JacobiSVD<MatrixXcd> svd(M, Eigen::ComputeFullV);
  return svd.matrixV().rightCols(m);
}

/// Deterministic uniform numbers in [-0.5, 0.5) (std::mt19937 is portable; distributions
/// are not).
double uniform(std::mt19937& g) {
  return static_cast<double>(g()) / 4294967296.0 - 0.5;
}

double absDetUnitColumns(const MatrixXcd& X) {
  return std::abs(X.partialPivLu().determinant());
}

/// Greedy matching of achieved to requested poles (globally closest pair first).
VectorXcd matchPoles(const VectorXcd& requested, const VectorXcd& achieved) {
  const int n = static_cast<int>(requested.size());
  std::vector<std::tuple<double, int, int>> d;
  d.reserve(static_cast<size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) d.emplace_back(std::abs(requested[i] - achieved[k]), i, k);
  std::sort(d.begin(), d.end());
  VectorXcd out(n);
  std::vector<bool> used_r(n, false), used_a(n, false);
  for (const auto& [dist, i, k] : d) {
    if (used_r[i] || used_a[k]) continue;
    used_r[i] = used_a[k] = true;
    out[i] = achieved[k];
  }
  return out;
}

double maxRelError(const VectorXcd& requested, const VectorXcd& achieved) {
  double e = 0.0;
  for (int i = 0; i < requested.size(); ++i) {
    const double d = std::abs(achieved[i] - requested[i]);
    const double r = std::abs(requested[i]);
    e = std::max(e, r > 0.0 ? d / r : d);
  }
  return e;
}

PlaceResult placeImpl(const MatrixXd& A, const MatrixXd& B, const VectorXcd& poles,
                      const std::string& who, bool dual) {
  const char* Bname = dual ? "C" : "B";
  const std::string pair = dual ? "(A, C)" : "(A, B)";
  if (A.size() == 0) fail(who, "A is empty");
  if (A.rows() != A.cols()) {
    fail(who, "A must be square (got " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()) +
                  ")");
  }
  const int n = static_cast<int>(A.rows());
  if (B.rows() != n) {
    fail(who, std::string(Bname) + " does not conform with A (A is " + std::to_string(n) + "x" +
                  std::to_string(n) + ")");
  }
  const int m = static_cast<int>(B.cols());
  if (m == 0) fail(who, std::string(Bname) + " is empty");
  if (!A.allFinite()) fail(who, "A has non-finite entries");
  if (!B.allFinite()) fail(who, std::string(Bname) + " has non-finite entries");
  if (poles.size() != n) {
    fail(who, "need " + std::to_string(n) + " poles, got " + std::to_string(poles.size()));
  }
  const Poles P = normalizePoles(poles, who, true);

  // rank(B) must be m (full column rank); QR B = [U0 U1] [Z; 0].
  {
    Eigen::JacobiSVD<MatrixXd> svd(B);
    const VectorXd& s = svd.singularValues();
    const double tol = std::max(n, m) * kEps * s[0];
    int r = 0;
    while (r < s.size() && s[r] > tol) ++r;
    if (r < m) {
      fail(who, std::string(Bname) +
                    (dual ? " must have full row rank" : " must have full column rank") +
                    " (rank " + std::to_string(r) + " < " + std::to_string(m) + ")");
    }
  }

  // Multiplicity of each pole must not exceed rank(B) = m.
  const double scale = std::max(A.norm(), P.p.cwiseAbs().maxCoeff());
  for (int i = 0; i < n; ++i) {
    int mult = 0;
    for (int k = 0; k < n; ++k) {
      const double tol =
          std::sqrt(kEps) * std::max({std::abs(P.p[i]), std::abs(P.p[k]), kEps * scale});
      if (std::abs(P.p[i] - P.p[k]) <= tol) ++mult;
    }
    if (mult > m) {
      fail(who, "pole " + str(P.p[i]) + " has multiplicity " + std::to_string(mult) + " > rank(" +
                    Bname + ") = " + std::to_string(m));
    }
  }

  if (!isControllable(A, B))
    fail(who, pair + (dual ? " is not observable" : " is not controllable"));

  Eigen::HouseholderQR<MatrixXd> qr(B);
  const MatrixXd Q = qr.householderQ() * MatrixXd::Identity(n, n);
  const MatrixXd U0 = Q.leftCols(m);
  const MatrixXd U1 = Q.rightCols(n - m);
  const MatrixXd Z = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();

  // Independent slots: real poles and the Im > 0 member of each pair.
  std::vector<int> slots;
  for (int j = 0; j < n; ++j)
    if (P.p[j].imag() >= 0.0) slots.push_back(j);

  std::vector<MatrixXcd> S(n);
  for (int j : slots) S[j] = allowedSpace(A, U1, P.p[j]);

  MatrixXcd X(n, n);
  auto setColumn = [&](int j, const Eigen::VectorXcd& x) {
    X.col(j) = x;
    if (P.partner[j] >= 0) X.col(P.partner[j]) = x.conjugate();
  };
  if (m == 1) {
    for (int j : slots) setColumn(j, S[j].col(0));
  } else {
    std::mt19937 gen(20240601u);
    for (int j : slots) {
      Eigen::VectorXcd c(S[j].cols());
      for (int k = 0; k < c.size(); ++k) {
        const double re = uniform(gen);
        const double im = P.p[j].imag() != 0.0 ? uniform(gen) : 0.0;
        c[k] = cd(re, im);
      }
      Eigen::VectorXcd x = S[j] * c;
      setColumn(j, x / x.norm());
    }
    // KNV method 0: make each eigenvector as orthogonal as possible to the others.
    double det_old = absDetUnitColumns(X);
    for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
      for (int j : slots) {
        MatrixXcd others(n, n - 1);
        for (int k = 0, c = 0; k < n; ++k)
          if (k != j) others.col(c++) = X.col(k);
        Eigen::HouseholderQR<MatrixXcd> oqr(others);
        Eigen::VectorXcd y = oqr.householderQ() * Eigen::VectorXcd::Unit(n, n - 1);
        Eigen::VectorXcd x;
        if (P.p[j].imag() == 0.0) {
          Eigen::Index k;
          y.cwiseAbs().maxCoeff(&k);
          y *= std::conj(y[k]) / std::abs(y[k]);
          x = S[j] * (S[j].adjoint() * y.real().cast<cd>());
          x = x.real().cast<cd>();
        } else {
          x = S[j] * (S[j].adjoint() * y);
        }
        const double nx = x.norm();
        if (nx > 1e-12) setColumn(j, x / nx);
      }
      const double det_new = absDetUnitColumns(X);
      const bool done = std::abs(det_new - det_old) <= kSweepRtol * det_new;
      det_old = det_new;
      if (done) break;
    }
  }

  // Real form: X_r Λ_r = A X_r on the allowed spaces; closed loop M = X_r Λ_r X_r⁻¹.
  MatrixXd Xr(n, n);
  MatrixXd Lr = MatrixXd::Zero(n, n);
  {
    int c = 0;
    for (int j : slots) {
      const double a = P.p[j].real();
      const double b = P.p[j].imag();
      if (b == 0.0) {
        Xr.col(c) = X.col(j).real();
        Lr(c, c) = a;
        c += 1;
      } else {
        Xr.col(c) = X.col(j).real();
        Xr.col(c + 1) = X.col(j).imag();
        Lr(c, c) = a;
        Lr(c, c + 1) = b;
        Lr(c + 1, c) = -b;
        Lr(c + 1, c + 1) = a;
        c += 2;
      }
    }
  }
  Eigen::PartialPivLU<MatrixXd> lu(Xr.transpose());
  if (!(lu.rcond() > n * kEps)) {
    fail(who, "closed-loop eigenvector matrix is singular (poles too close to each other?)");
  }
  const MatrixXd M = lu.solve((Xr * Lr).transpose()).transpose();
  PlaceResult res;
  res.K = Z.triangularView<Eigen::Upper>().solve(U0.transpose() * (A - M));
  if (!res.K.allFinite()) fail(who, "gain is not finite");
  res.poles = matchPoles(P.p, eig(A - B * res.K));
  res.max_rel_pole_error = maxRelError(P.p, res.poles);
  return res;
}

}  // namespace

PlaceResult place(const MatrixXd& A, const MatrixXd& B, const VectorXcd& poles) {
  return placeImpl(A, B, poles, "place", false);
}

ObserverResult observerGain(const MatrixXd& A, const MatrixXd& C, const VectorXcd& poles) {
  if (A.rows() != A.cols()) {
    fail("observerGain", "A must be square (got " + std::to_string(A.rows()) + "x" +
                             std::to_string(A.cols()) + ")");
  }
  if (C.cols() != A.rows()) fail("observerGain", "C does not conform with A");
  // Dual problem: the checks inside see A and C in their original orientation for messages.
  PlaceResult r = placeImpl(A.transpose(), C.transpose(), poles, "observerGain", true);
  ObserverResult o;
  o.L = r.K.transpose();
  o.poles = r.poles;
  o.max_rel_pole_error = r.max_rel_pole_error;
  return o;
}

VectorXcd scaledPoles(const VectorXcd& eigs, double factor) {
  if (!std::isfinite(factor) || factor == 0.0) {
    fail("scaledPoles", "factor must be finite and non-zero");
  }
  const Poles P = normalizePoles(eigs, "scaledPoles", false);
  return P.p * factor;
}

VectorXcd scaledEigenvalues(const MatrixXd& M, double factor) {
  if (M.rows() != M.cols() || M.size() == 0) fail("scaledEigenvalues", "matrix must be square");
  if (!M.allFinite()) fail("scaledEigenvalues", "matrix has non-finite entries");
  bool converged = false;
  const Eigen::VectorXcd ev = eig(M, &converged);
  if (!converged) fail("scaledEigenvalues", "eigenvalue computation failed");
  return scaledPoles(ev, factor);
}

}  // namespace tras::control
