// Coupled (6-state, 2-input) DILQRC design and its MIMO closed loops.
#include "control/coupled.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Core>

#include "control/c2d.hpp"
#include "control/eig.hpp"
#include "control/lqe.hpp"
#include "control/place.hpp"

namespace tras::control {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

void check(bool ok, const std::string& what) {
  if (!ok) throw DesignError("coupled: " + what);
}

bool symmetric(const MatrixXd& M) {
  return (M - M.transpose()).norm() <= 1e-12 * (1.0 + M.norm());
}

double minEig(const MatrixXd& M) {
  return eigSymmetric(M).minCoeff();
}

void checkSpec(const CoupledDesignSpec& s) {
  check(s.A.size() > 0 && s.A.rows() == s.A.cols(), "A must be square and non-empty");
  const Index n = s.A.rows();
  check(s.B.rows() == n && s.B.cols() == 2, "B must be n x 2 (n = rows of A, two inputs)");
  check(s.C.cols() == n && s.C.rows() >= 2,
        "C must be p x n with p >= 2 (the two angles first, optionally the rotor speeds)");
  check(s.A.allFinite() && s.B.allFinite() && s.C.allFinite(), "plant matrices must be finite");
  check(s.Q.rows() == n && s.Q.cols() == n && s.Q.allFinite(), "Q must be finite n x n");
  check(symmetric(s.Q), "Q must be symmetric");
  check(minEig(s.Q) >= -1e-12 * (1.0 + s.Q.norm()), "Q must be positive semidefinite");
  check(s.R.rows() == 2 && s.R.cols() == 2 && s.R.allFinite(), "R must be finite 2 x 2");
  check(symmetric(s.R) && minEig(s.R) > std::max(1e-16, 1e-12 * s.R.norm()),
        "R must be symmetric positive definite");
  if (s.integral == IntegralWeight::Paper)
    check(n >= 4, "the paper integral convention needs Q(0,0) and Q(3,3) (n >= 4)");
  else
    check(s.q_i.allFinite() && s.q_i.minCoeff() > 0.0,
          "explicit integral weights q_i must be positive and finite");
  check(std::isfinite(s.Ts) && s.Ts > 0.0, "Ts must be positive and finite");
}

bool allStable(const Eigen::VectorXcd& e) {
  for (Index i = 0; i < e.size(); ++i)
    if (!(e[i].real() < 0.0)) return false;
  return true;
}

/// Nearest power of two to max(1, v) (exact scaling: no rounding in T⁻¹ A T).
double pow2Scale(double v) {
  if (!(v > 1.0)) return 1.0;
  return std::ldexp(1.0, static_cast<int>(std::lround(std::log2(v))));
}

}  // namespace

LinearModel coupledClosedLoop(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C,
                              const MatrixXd& K, const MatrixXd& Ke, const MatrixXd& L) {
  const Index n = A.rows(), q = Ke.cols(), N = 2 * n + q;
  const MatrixXd Ca = C.topRows(q);
  LinearModel m{MatrixXd::Zero(N, N), MatrixXd::Zero(N, q), MatrixXd::Zero(q, N),
                MatrixXd::Zero(q, q), 0.0};
  m.A.topLeftCorner(n, n) = A;
  m.A.block(0, n, n, q) = B * Ke;
  m.A.topRightCorner(n, n) = -B * K;
  m.A.block(n, 0, q, n) = -Ca;
  m.A.bottomLeftCorner(n, n) = L * C;
  m.A.block(n + q, n, n, q) = B * Ke;
  m.A.bottomRightCorner(n, n) = A - L * C - B * K;
  m.B.middleRows(n, q).setIdentity();
  m.C.leftCols(n) = Ca;
  return m;
}

LinearModel coupledSampledClosedLoop(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C,
                                     const MatrixXd& K, const MatrixXd& Ke, const MatrixXd& L,
                                     double Ts) {
  const Index n = A.rows(), m_in = B.cols(), p = C.rows(), q = Ke.cols(), N = 2 * n + q;
  const MatrixXd Ca = C.topRows(q);
  const DiscreteStateSpace plant = c2d(A, B, C, MatrixXd(), Ts);
  MatrixXd Bo(n, m_in + p);
  Bo << B, L;
  const DiscreteStateSpace obs = c2d(A - L * C, Bo, MatrixXd::Identity(n, n), MatrixXd(), Ts);
  const MatrixXd Gu = obs.B.leftCols(m_in), Gy = obs.B.rightCols(p);
  LinearModel m{MatrixXd::Zero(N, N), MatrixXd::Zero(N, q), MatrixXd::Zero(q, N),
                MatrixXd::Zero(q, q), Ts};
  m.A.topLeftCorner(n, n) = plant.A;
  m.A.block(0, n, n, q) = plant.B * Ke;
  m.A.topRightCorner(n, n) = -plant.B * K;
  m.A.block(n, 0, q, n) = -Ts * Ca;
  m.A.block(n, n, q, q).setIdentity();
  m.A.bottomLeftCorner(n, n) = Gy * C;
  m.A.block(n + q, n, n, q) = Gu * Ke;
  m.A.bottomRightCorner(n, n) = obs.A - Gu * K;
  m.B.middleRows(n, q) = Ts * MatrixXd::Identity(q, q);
  m.C.leftCols(n) = Ca;
  return m;
}

CoupledDesign designCoupled(const CoupledDesignSpec& spec) {
  checkSpec(spec);
  const MatrixXd& A = spec.A;
  const MatrixXd& B = spec.B;
  const MatrixXd& C = spec.C;
  const Index n = A.rows(), p = C.rows();
  CoupledDesign d;
  d.spec = spec;
  // Scaling x = T z (states), y = Sy y_z (measured outputs; the angle rows stay unscaled so the
  // integrator states and their weights are unchanged).
  VectorXd s = VectorXd::Ones(n), sy = VectorXd::Ones(p);
  if (spec.scale) {
    for (Index i = 0; i < n; ++i) s[i] = pow2Scale(B.row(i).lpNorm<Eigen::Infinity>());
    for (Index j = 2; j < p; ++j)
      sy[j] = pow2Scale((C.row(j) * s.asDiagonal()).lpNorm<Eigen::Infinity>());
  }
  d.state_scale = s;
  const VectorXd si = s.cwiseInverse(), syi = sy.cwiseInverse();
  const MatrixXd Az = si.asDiagonal() * A * s.asDiagonal();
  const MatrixXd Bz = si.asDiagonal() * B;
  const MatrixXd Cz = syi.asDiagonal() * C * s.asDiagonal();
  const MatrixXd Qz = s.asDiagonal() * spec.Q * s.asDiagonal();
  const Eigen::Vector2d qi = spec.integral == IntegralWeight::Paper
                                 ? Eigen::Vector2d(spec.Q(0, 0), spec.Q(3, 3))
                                 : spec.q_i;
  d.Q_aug = augmentedQ(spec.Q, MatrixXd(qi.asDiagonal()));
  try {
    const LqiResult r =
        lqi(Az, Bz, Cz.topRows(2), augmentedQ(Qz, MatrixXd(qi.asDiagonal())), spec.R);
    d.K = r.Kx * si.asDiagonal();
    d.Ke = r.Ke;
    d.K_aug.resize(2, n + 2);
    d.K_aug << d.K, -d.Ke;
    d.lqi_poles = r.poles;
    d.plant_poles = eig(A - B * d.K);
    MatrixXd Lz;
    switch (spec.observer.kind) {
      case ObserverSpec::Kind::Factor:
      case ObserverSpec::Kind::Poles: {
        const Eigen::VectorXcd poles = spec.observer.kind == ObserverSpec::Kind::Factor
                                           ? scaledEigenvalues(Az - Bz * r.Kx, spec.observer.factor)
                                           : spec.observer.poles;
        if (poles.size() != n)
          throw DesignError("observer: expected " + std::to_string(n) + " poles, got " +
                            std::to_string(poles.size()));
        Lz = observerGain(Az, Cz, poles).L;
        break;
      }
      case ObserverSpec::Kind::Kalman: {
        const ObserverSpec& o = spec.observer;
        if (o.Qn.rows() != n || o.Qn.cols() != n || o.Rn.rows() != p || o.Rn.cols() != p)
          throw DesignError("observer: Kalman Qn must be n x n and Rn p x p");
        const MatrixXd Rnz = syi.asDiagonal() * o.Rn * syi.asDiagonal();
        Lz = lqe(Az, MatrixXd(si.asDiagonal()), Cz, o.Qn, Rnz).L;
        break;
      }
    }
    d.L = s.asDiagonal() * Lz * syi.asDiagonal();
    d.observer_poles = eig(A - d.L * C);
    d.closed_loop = coupledClosedLoop(A, B, C, d.K, d.Ke, d.L);
    d.sampled = coupledSampledClosedLoop(A, B, C, d.K, d.Ke, d.L, spec.Ts);
  } catch (const DesignError& e) {
    throw DesignError(std::string("coupled: ") + e.what());
  }
  check(allStable(d.observer_poles), "observer A - L C is not stable");
  d.spectral_radius = eig(d.sampled.A).cwiseAbs().maxCoeff();
  check(d.spectral_radius < 1.0, "the sampled closed loop at Ts = " + std::to_string(spec.Ts) +
                                     " s is unstable (spectral radius " +
                                     std::to_string(d.spectral_radius) + ")");
  return d;
}

}  // namespace tras::control
