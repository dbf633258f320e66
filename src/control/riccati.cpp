// Riccati solvers: ordered Schur (CARE) and ordered QZ (DARE) with a-priori structural checks and
// a-posteriori verification of the returned solution.
#include "control/riccati.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "control/eig.hpp"

// LAPACK (Fortran) prototypes; LOGICAL is a 4-byte int with gfortran, trailing hidden string
// lengths are size_t.
extern "C" {
using TrasLapackSelect2 = int (*)(const double*, const double*);
using TrasLapackSelect3 = int (*)(const double*, const double*, const double*);

void dgees_(const char* jobvs, const char* sort, TrasLapackSelect2 select, const int* n, double* a,
            const int* lda, int* sdim, double* wr, double* wi, double* vs, const int* ldvs,
            double* work, const int* lwork, int* bwork, int* info, std::size_t jobvs_len,
            std::size_t sort_len);

void dggbal_(const char* job, const int* n, double* a, const int* lda, double* b, const int* ldb,
             int* ilo, int* ihi, double* lscale, double* rscale, double* work, int* info,
             std::size_t job_len);

void dggbak_(const char* job, const char* side, const int* n, const int* ilo, const int* ihi,
             const double* lscale, const double* rscale, const int* m, double* v, const int* ldv,
             int* info, std::size_t job_len, std::size_t side_len);

void dgebal_(const char* job, const int* n, double* a, const int* lda, int* ilo, int* ihi,
             double* scale, int* info, std::size_t job_len);

void dgebak_(const char* job, const char* side, const int* n, const int* ilo, const int* ihi,
             const double* scale, const int* m, double* v, const int* ldv, int* info,
             std::size_t job_len, std::size_t side_len);

void dgges_(const char* jobvsl, const char* jobvsr, const char* sort, TrasLapackSelect3 selctg,
            const int* n, double* a, const int* lda, double* b, const int* ldb, int* sdim,
            double* alphar, double* alphai, double* beta, double* vsl, const int* ldvsl,
            double* vsr, const int* ldvsr, double* work, const int* lwork, int* bwork, int* info,
            std::size_t jobvsl_len, std::size_t jobvsr_len, std::size_t sort_len);

// Eigenvalue selection callbacks: open left half plane / open unit disc.
static int tras_select_open_left(const double* wr, const double* /*wi*/) {
  return *wr < 0.0 ? 1 : 0;
}
static int tras_select_inside_unit(const double* ar, const double* ai, const double* beta) {
  return std::hypot(*ar, *ai) < std::fabs(*beta) ? 1 : 0;
}
}

namespace tras::control {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kSymTol = 1e-10;  // relative asymmetry accepted in Q and R
constexpr double kSolutionSymTol =
    1e-5;                               // relative asymmetry accepted in the raw X (refined later)
constexpr double kResidualTol = 1e-8;   // relative residual accepted for the computed X
constexpr double kMarginTol = 1e-10;    // stability margin, relative to max(1, ||A||_F)
constexpr int kRefineSteps = 3;         // max Newton refinement steps
constexpr double kRefineAbove = 1e-13;  // relative residual above which a Newton step is tried
constexpr bool kBalance = true;         // diagonal balancing of the Hamiltonian / pencil

[[noreturn]] void fail(const char* who, const std::string& msg) {
  throw DesignError(std::string(who) + ": " + msg);
}

std::string dims(const MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

std::string str(std::complex<double> z) {
  std::ostringstream os;
  os.precision(6);
  os << z.real() << (z.imag() < 0 ? "-" : "+") << std::fabs(z.imag()) << "i";
  return os.str();
}

std::string str(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

MatrixXd sym(const MatrixXd& M) {
  return 0.5 * (M + M.transpose());
}

double relAsym(const MatrixXd& M) {
  const double nrm = M.norm();
  return nrm > 0.0 ? (M - M.transpose()).norm() / nrm : 0.0;
}

/// Validated, symmetrised problem data plus the cross-term-free reduction
/// At = A - B R⁻¹Nᵀ, Qt = Q - N R⁻¹Nᵀ, G = B R⁻¹Bᵀ.
struct Problem {
  MatrixXd A, B, Q, R, N;  // N is n x m (zero when not given)
  MatrixXd At, Qt, G;
  Index n = 0, m = 0;
};

Problem validate(const char* who, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                 const MatrixXd& R, const MatrixXd& N) {
  const char* names[] = {"A", "B", "Q", "R", "N"};
  const MatrixXd* mats[] = {&A, &B, &Q, &R, &N};
  for (int i = 0; i < 5; ++i) {
    if (!mats[i]->allFinite()) fail(who, std::string("non-finite entry in ") + names[i]);
  }
  if (A.rows() == 0 || A.rows() != A.cols())
    fail(who, "A must be square and non-empty, got " + dims(A));
  const Index n = A.rows();
  if (B.rows() != n || B.cols() == 0)
    fail(who, "B must have " + std::to_string(n) + " rows and >= 1 column, got " + dims(B));
  const Index m = B.cols();
  if (Q.rows() != n || Q.cols() != n)
    fail(who, "Q must be " + std::to_string(n) + "x" + std::to_string(n) + ", got " + dims(Q));
  if (R.rows() != m || R.cols() != m)
    fail(who, "R must be " + std::to_string(m) + "x" + std::to_string(m) + ", got " + dims(R));
  if (N.size() != 0 && (N.rows() != n || N.cols() != m))
    fail(who,
         "N must be empty or " + std::to_string(n) + "x" + std::to_string(m) + ", got " + dims(N));
  if (relAsym(Q) > kSymTol) fail(who, "Q is not symmetric");
  if (relAsym(R) > kSymTol) fail(who, "R is not symmetric");

  Problem p;
  p.n = n;
  p.m = m;
  p.A = A;
  p.B = B;
  p.Q = sym(Q);
  p.R = sym(R);
  p.N = N.size() != 0 ? N : MatrixXd::Zero(n, m);

  const VectorXd er = eigSymmetric(p.R);
  const double rmax = er.cwiseAbs().maxCoeff();
  if (!(er.minCoeff() > 100.0 * static_cast<double>(m) * kEps * rmax))
    fail(who, "R is not positive definite (min eigenvalue " + str(er.minCoeff()) + ")");
  const VectorXd eq = eigSymmetric(p.Q);
  const double psd_tol = 100.0 * static_cast<double>(n) * kEps;
  if (eq.minCoeff() < -psd_tol * eq.cwiseAbs().maxCoeff())
    fail(who, "Q is not positive semi-definite (min eigenvalue " + str(eq.minCoeff()) + ")");

  Eigen::LLT<MatrixXd> rchol(p.R);
  const MatrixXd rinv_nt = rchol.solve(p.N.transpose());
  const MatrixXd nrn = sym(p.N * rinv_nt);
  p.At = p.A - p.B * rinv_nt;
  p.Qt = sym(p.Q - nrn);
  p.G = sym(p.B * rchol.solve(p.B.transpose()));
  if (N.size() != 0) {
    const VectorXd eqt = eigSymmetric(p.Qt);
    if (eqt.minCoeff() < -psd_tol * (p.Q.norm() + nrn.norm()))
      fail(who, "the cost [Q N; N' R] is not positive semi-definite");
  }
  return p;
}

/// Eigenvalues of the part of A not reachable from range(B) (orthogonal staircase reduction).
VectorXcd uncontrollableEigenvalues(const MatrixXd& A, const MatrixXd& B) {
  const Index n = A.rows();
  const double tol_b = 100.0 * static_cast<double>(n) * kEps * B.norm();
  const double tol_a = 100.0 * static_cast<double>(n) * kEps * std::max(A.norm(), B.norm());
  MatrixXd V(n, 0);
  MatrixXd W = B;
  double tol = tol_b;
  while (V.cols() < n) {
    MatrixXd P = W - V * (V.transpose() * W);
    P -= V * (V.transpose() * P);  // re-orthogonalise
    Eigen::JacobiSVD<MatrixXd> svd(P, Eigen::ComputeThinU);
    Index r = 0;
    for (Index i = 0; i < svd.singularValues().size(); ++i)
      if (svd.singularValues()(i) > tol) ++r;
    r = std::min(r, n - V.cols());
    if (r == 0) break;
    const MatrixXd U = svd.matrixU().leftCols(r);
    V.conservativeResize(n, V.cols() + r);
    V.rightCols(r) = U;
    W = A * U;
    tol = tol_a;
  }
  if (V.cols() == n) return VectorXcd();
  Eigen::HouseholderQR<MatrixXd> qr(V);
  const MatrixXd full = qr.householderQ() * MatrixXd::Identity(n, n);
  const MatrixXd Wc = full.rightCols(n - V.cols());
  return eig(Wc.transpose() * A * Wc);
}

double margin(const MatrixXd& A) {
  return kMarginTol * std::max(1.0, A.norm());
}

bool isStable(std::complex<double> z, bool discrete, double marg) {
  return discrete ? std::abs(z) < 1.0 - kMarginTol : z.real() < -marg;
}

/// Rejects unstabilisable (A, B) and undetectable (Q - N R⁻¹Nᵀ, A - B R⁻¹Nᵀ).
void checkStructure(const char* who, const Problem& p, bool discrete) {
  const double marg = margin(p.A);
  for (const auto& z : uncontrollableEigenvalues(p.A, p.B)) {
    if (!isStable(z, discrete, marg))
      fail(who,
           "(A, B) is not stabilisable: uncontrollable mode " + str(z) +
               (discrete ? " outside the open unit disc" : " not in the open left half plane"));
  }
  const SymmetricEigen es = eigSymmetricFull(p.Qt);
  const VectorXd d = es.values.cwiseMax(0.0).cwiseSqrt();
  const MatrixXd sqrt_q = es.vectors * d.asDiagonal() * es.vectors.transpose();
  for (const auto& z : uncontrollableEigenvalues(p.At.transpose(), sqrt_q)) {
    if (!isStable(z, discrete, margin(p.At)))
      fail(who, "(Q, A) is not detectable: mode " + str(z) +
                    " is not weighted by Q (e.g. an unweighted integrator); no stabilising "
                    "solution");
  }
}

/// Solves Fᵀ Y + Y F = C (continuous) or Fᵀ Y F − Y = C (discrete) for a stable F
/// (complex Schur form, column-by-column triangular solves).
MatrixXd solveLyapunov(const MatrixXd& F, const MatrixXd& C, bool discrete) {
  using Eigen::MatrixXcd;
  using Eigen::VectorXcd;
  const Index n = F.rows();
  Eigen::ComplexSchur<MatrixXd> cs(F);
  const MatrixXcd& U = cs.matrixU();
  const MatrixXcd& T = cs.matrixT();
  const MatrixXcd TH = T.adjoint();  // Fᵀ = U Tᴴ Uᴴ since F is real
  const MatrixXcd Ct = U.adjoint() * C * U;
  MatrixXcd Y = MatrixXcd::Zero(n, n);
  for (Index j = 0; j < n; ++j) {
    VectorXcd rhs = Ct.col(j);
    MatrixXcd M;
    if (!discrete) {
      if (j > 0) rhs -= Y.leftCols(j) * T.col(j).head(j);
      M = TH;
      M.diagonal().array() += T(j, j);
    } else {
      if (j > 0) rhs -= TH * (Y.leftCols(j) * T.col(j).head(j));
      M = T(j, j) * TH;
      M.diagonal().array() -= 1.0;
    }
    Y.col(j) = M.triangularView<Eigen::Lower>().solve(rhs);
  }
  return (U * Y * U.adjoint()).real();
}

/// Gain, closed loop and residual of a candidate solution X.
struct Evaluation {
  MatrixXd K, Acl, res;
  double residual = 0.0, rel_residual = 0.0;
};

Evaluation evaluate(const Problem& p, const MatrixXd& X, bool discrete) {
  const MatrixXd& A = p.A;
  const MatrixXd& B = p.B;
  const MatrixXd XB = X * B;
  Evaluation e;
  double terms = 0.0;
  if (!discrete) {
    const MatrixXd XBN = XB + p.N;
    e.K = p.R.llt().solve(XBN.transpose());
    const MatrixXd quad = XBN * e.K;
    const MatrixXd AtX = A.transpose() * X;
    e.res = AtX + AtX.transpose() - quad + p.Q;
    terms = 2.0 * AtX.norm() + quad.norm() + p.Q.norm();
  } else {
    const MatrixXd AtXB = A.transpose() * XB + p.N;
    const MatrixXd W = sym(p.R + B.transpose() * XB);
    e.K = W.partialPivLu().solve(AtXB.transpose());
    const MatrixXd quad = AtXB * e.K;
    const MatrixXd AtXA = A.transpose() * X * A;
    e.res = AtXA - X - quad + p.Q;
    terms = AtXA.norm() + X.norm() + quad.norm() + p.Q.norm();
  }
  e.res = sym(e.res);
  e.Acl = A - B * e.K;
  e.residual = e.res.norm();
  e.rel_residual = terms > 0.0 ? e.residual / terms : e.residual;
  return e;
}

bool allStable(const VectorXcd& z, bool discrete, double marg) {
  for (const auto& v : z)
    if (!isStable(v, discrete, marg)) return false;
  return true;
}

/// A-posteriori checks, symmetrisation and Newton refinement (Kleinman / Hewer steps, each kept
/// only if it lowers the residual) of the Schur/QZ solution.
RiccatiSolution finalize(const char* who, const Problem& p, const MatrixXd& X_raw, bool discrete) {
  if (!X_raw.allFinite()) fail(who, "computed solution is not finite");
  const double asym = relAsym(X_raw);
  if (asym > kSolutionSymTol)
    fail(who, "computed solution is not symmetric (relative asymmetry " + str(asym) +
                  "); problem too ill-conditioned");
  const double marg = margin(p.A);
  MatrixXd X = sym(X_raw);
  Evaluation e = evaluate(p, X, discrete);
  VectorXcd poles = eig(e.Acl);
  // Refine only when the Schur/QZ solution is not already accurate to ~1e-13 (each step costs a
  // Lyapunov solve, which dominates the design time inside tuning campaigns).
  for (int it = 0; it < kRefineSteps && e.rel_residual > kRefineAbove; ++it) {
    if (!allStable(poles, discrete, marg)) break;
    const MatrixXd X1 = X + sym(solveLyapunov(e.Acl, -e.res, discrete));
    if (!X1.allFinite()) break;
    Evaluation e1 = evaluate(p, X1, discrete);
    if (!(e1.rel_residual < 0.5 * e.rel_residual)) break;
    X = X1;
    e = std::move(e1);
    poles = eig(e.Acl);
  }
  for (const auto& z : poles) {
    if (!isStable(z, discrete, marg))
      fail(who, "computed solution is not stabilising (closed-loop eigenvalue " + str(z) + ")");
  }
  if (!(e.rel_residual <= kResidualTol))
    fail(who, "computed solution is inaccurate (relative residual " + str(e.rel_residual) + ")");
  RiccatiSolution s;
  s.X = std::move(X);
  s.K = std::move(e.K);
  s.poles = std::move(poles);
  s.residual = e.residual;
  s.rel_residual = e.rel_residual;
  return s;
}

/// X = alpha * U2 U1⁻¹ from a basis [U1; U2] (2n x n) of the stable subspace; rejects singular U1.
MatrixXd graphSolution(const char* who, const MatrixXd& V, Index n, double alpha) {
  const MatrixXd Z =
      Eigen::HouseholderQR<MatrixXd>(V).householderQ() * MatrixXd::Identity(2 * n, n);
  const MatrixXd U1 = Z.topRows(n);
  const MatrixXd U2 = Z.bottomRows(n);
  Eigen::PartialPivLU<MatrixXd> lu(U1.transpose());
  if (!(lu.rcond() > 10.0 * static_cast<double>(n) * kEps))
    fail(who, "stable subspace has a singular first block (rcond " + str(lu.rcond()) +
                  "); no stabilising solution");
  return alpha * lu.solve(U2.transpose()).transpose();
}

/// sqrt(||Qt|| / ||G||): the substitution X = alpha Y balances the quadratic and constant terms.
double scaling(const Problem& p) {
  const double nq = p.Qt.norm();
  const double ng = p.G.norm();
  return (nq > 0.0 && ng > 0.0) ? std::sqrt(nq / ng) : 1.0;
}

}  // namespace

RiccatiSolution care(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                     const MatrixXd& N) {
  const char* who = "care";
  const Problem p = validate(who, A, B, Q, R, N);
  checkStructure(who, p, false);
  const Index n = p.n;
  const double alpha = scaling(p);

  // Hamiltonian of the scaled equation in Y = X / alpha.
  MatrixXd H(2 * n, 2 * n);
  H << p.At, -alpha * p.G, -p.Qt / alpha, -p.At.transpose();
  const double hnorm = H.norm();

  const int nn = static_cast<int>(2 * n);
  int ilo = 0, ihi = 0, info = 0;
  std::vector<double> bscale(nn);
  if (kBalance) dgebal_("B", &nn, H.data(), &nn, &ilo, &ihi, bscale.data(), &info, 1);

  int sdim = 0, lwork = -1;
  std::vector<double> wr(nn), wi(nn);
  std::vector<int> bwork(nn);
  MatrixXd Z(2 * n, 2 * n);
  double wq = 0.0;
  dgees_("V", "S", tras_select_open_left, &nn, H.data(), &nn, &sdim, wr.data(), wi.data(), Z.data(),
         &nn, &wq, &lwork, bwork.data(), &info, 1, 1);
  lwork = std::max(static_cast<int>(wq), 3 * nn);
  std::vector<double> work(lwork);
  dgees_("V", "S", tras_select_open_left, &nn, H.data(), &nn, &sdim, wr.data(), wi.data(), Z.data(),
         &nn, work.data(), &lwork, bwork.data(), &info, 1, 1);
  if (info != 0 && info <= nn) fail(who, "Schur decomposition of the Hamiltonian failed");
  const double axis_tol = 1e3 * kEps * hnorm;
  for (int i = 0; i < nn; ++i) {
    if (std::fabs(wr[i]) <= axis_tol)
      fail(who, "Hamiltonian has an eigenvalue on the imaginary axis (" +
                    str(std::complex<double>(wr[i], wi[i])) + "); no stabilising solution");
  }
  if (info != 0) fail(who, "reordering of the Hamiltonian Schur form failed (ill-conditioned)");
  if (sdim != n)
    fail(who, "Hamiltonian has " + std::to_string(sdim) + " stable eigenvalues instead of " +
                  std::to_string(n) + "; no stabilising solution");
  if (kBalance)
    dgebak_("B", "R", &nn, &ilo, &ihi, bscale.data(), &sdim, Z.data(), &nn, &info, 1, 1);
  return finalize(who, p, graphSolution(who, Z.leftCols(n), n, alpha), false);
}

RiccatiSolution dare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                     const MatrixXd& N) {
  const char* who = "dare";
  const Problem p = validate(who, A, B, Q, R, N);
  checkStructure(who, p, true);
  const Index n = p.n, m = p.m;
  const double alpha = scaling(p);

  // Extended pencil  F - λE  on [x; costate / alpha; u]  (x_{k+1} = λ x_k on the stable subspace).
  const Index ne = 2 * n + m;
  MatrixXd F = MatrixXd::Zero(ne, ne), E = MatrixXd::Zero(ne, ne);
  F.block(0, 0, n, n) = p.A;
  F.block(0, 2 * n, n, m) = p.B;
  F.block(n, 0, n, n) = -p.Q / alpha;
  F.block(n, n, n, n).setIdentity();
  F.block(n, 2 * n, n, m) = -p.N / alpha;
  F.block(2 * n, 0, m, n) = p.N.transpose() / alpha;
  F.block(2 * n, 2 * n, m, m) = p.R / alpha;
  E.block(0, 0, n, n).setIdentity();
  E.block(n, n, n, n) = p.A.transpose();
  E.block(2 * n, n, m, n) = -p.B.transpose();
  // Compress away the input columns: Q2ᵀ [B; -N; R] = 0 (no inverse of R needed).
  Eigen::HouseholderQR<MatrixXd> qr(F.rightCols(m));
  const MatrixXd Qh = qr.householderQ() * MatrixXd::Identity(ne, ne);
  const MatrixXd Q2 = Qh.rightCols(2 * n);
  MatrixXd Fr = Q2.transpose() * F.leftCols(2 * n);
  MatrixXd Er = Q2.transpose() * E.leftCols(2 * n);

  const int nn = static_cast<int>(2 * n);
  int ilo = 0, ihi = 0, info = 0;
  std::vector<double> lscale(nn), rscale(nn), bwork_bal(6 * nn);
  if (kBalance)
    dggbal_("B", &nn, Fr.data(), &nn, Er.data(), &nn, &ilo, &ihi, lscale.data(), rscale.data(),
            bwork_bal.data(), &info, 1);

  int sdim = 0, lwork = -1;
  std::vector<double> ar(nn), ai(nn), be(nn);
  std::vector<int> bwork(nn);
  MatrixXd VL(2 * n, 2 * n), VR(2 * n, 2 * n);
  double wq = 0.0;
  dgges_("N", "V", "S", tras_select_inside_unit, &nn, Fr.data(), &nn, Er.data(), &nn, &sdim,
         ar.data(), ai.data(), be.data(), VL.data(), &nn, VR.data(), &nn, &wq, &lwork, bwork.data(),
         &info, 1, 1, 1);
  lwork = std::max({static_cast<int>(wq), 8 * nn, 6 * nn + 16});
  std::vector<double> work(lwork);
  dgges_("N", "V", "S", tras_select_inside_unit, &nn, Fr.data(), &nn, Er.data(), &nn, &sdim,
         ar.data(), ai.data(), be.data(), VL.data(), &nn, VR.data(), &nn, work.data(), &lwork,
         bwork.data(), &info, 1, 1, 1);
  if (info != 0 && info <= nn + 1) fail(who, "QZ decomposition of the symplectic pencil failed");
  const double circle_tol = 1e3 * kEps;
  for (int i = 0; i < nn; ++i) {
    const double a = std::hypot(ar[i], ai[i]), b = std::fabs(be[i]);
    if (std::fabs(a - b) <= circle_tol * std::max(a, b))
      fail(who, "symplectic pencil has an eigenvalue on the unit circle (" +
                    str(std::complex<double>(ar[i], ai[i]) / be[i]) + "); no stabilising solution");
  }
  if (info != 0) fail(who, "reordering of the generalized Schur form failed (ill-conditioned)");
  if (sdim != n)
    fail(who, "symplectic pencil has " + std::to_string(sdim) + " stable eigenvalues instead of " +
                  std::to_string(n) + "; no stabilising solution");
  if (kBalance)
    dggbak_("B", "R", &nn, &ilo, &ihi, lscale.data(), rscale.data(), &sdim, VR.data(), &nn, &info,
            1, 1);
  return finalize(who, p, graphSolution(who, VR.leftCols(n), n, alpha), true);
}

}  // namespace tras::control
