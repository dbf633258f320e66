// Per-plane DILQRC design and the closed loops of paper Eq. 28.
#include "control/closed_loop.hpp"

#include <cmath>
#include <complex>

#include <Eigen/Core>

#include "control/eig.hpp"
#include "control/lqe.hpp"
#include "control/place.hpp"

namespace tras::control {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

void check(bool ok, const std::string& plane, const std::string& what) {
  if (!ok) throw DesignError(plane + " plane: " + what);
}

void checkSpec(const PlaneDesignSpec& s) {
  const std::string& p = s.plane;
  check(s.A.size() > 0 && s.A.rows() == s.A.cols(), p, "A must be square and non-empty");
  const Index n = s.A.rows();
  check(s.B.rows() == n && s.B.cols() == 1, p, "B must be n x 1 (one input, n = rows of A)");
  check(s.C.cols() == n && (s.C.rows() == 1 || s.C.rows() == 2), p,
        "C must be 1 x n or 2 x n (angle first, optionally rotor speed)");
  check(s.D.size() == 0 || (s.D.rows() == s.C.rows() && s.D.cols() == 1), p,
        "D must be p x 1 (p = rows of C)");
  check(s.D.size() == 0 || s.D.isZero(0.0), p, "D must be zero (no feedthrough supported)");
  check(s.A.allFinite() && s.B.allFinite() && s.C.allFinite() && s.D.allFinite(), p,
        "plant matrices must be finite");
  check(s.Q.rows() == n && s.Q.cols() == n && s.Q.allFinite(), p, "Q must be finite n x n");
  check((s.Q - s.Q.transpose()).norm() <= 1e-12 * (1.0 + s.Q.norm()), p, "Q must be symmetric");
  const Eigen::VectorXd qe = eigSymmetric(s.Q);
  check(qe.minCoeff() >= -1e-12 * (1.0 + s.Q.norm()), p, "Q must be positive semidefinite");
  check(std::isfinite(s.R) && s.R > 0.0, p, "R must be positive definite (R > 0)");
  check(s.integral == IntegralWeight::Paper || (std::isfinite(s.q_i) && s.q_i > 0.0), p,
        "explicit integral weight q_i must be positive and finite");
  check(std::isfinite(s.Ts) && s.Ts > 0.0, p, "Ts must be positive and finite");
}

MatrixXd eyeN(Index n) {
  return MatrixXd::Identity(n, n);
}

bool allStable(const Eigen::VectorXcd& e) {
  for (Index i = 0; i < e.size(); ++i)
    if (!(e[i].real() < 0.0)) return false;
  return true;
}

}  // namespace

LinearModel closedLoop(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& K,
                       double Ke, const MatrixXd& L) {
  const Index n = A.rows(), N = 2 * n + 1;
  const MatrixXd C1 = C.topRows(1);
  LinearModel m{MatrixXd::Zero(N, N), MatrixXd::Zero(N, 1), MatrixXd::Zero(1, N),
                MatrixXd::Zero(1, 1), 0.0};
  m.A.topLeftCorner(n, n) = A;
  m.A.block(0, n, n, 1) = B * Ke;
  m.A.topRightCorner(n, n) = -B * K;
  m.A.block(n, 0, 1, n) = -C1;
  m.A.bottomLeftCorner(n, n) = L * C;
  m.A.block(n + 1, n, n, 1) = B * Ke;
  m.A.bottomRightCorner(n, n) = A - L * C - B * K;
  m.B(n, 0) = 1.0;
  m.C.leftCols(n) = C1;
  return m;
}

namespace {

/// Sampled pieces shared by the sampled closed loop and the sampled loop.
struct SampledParts {
  MatrixXd Ad, Bd, Phi, Gu, Gy;
};

SampledParts sampleParts(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& L,
                         double Ts) {
  const Index n = A.rows(), p = C.rows();
  SampledParts s;
  const DiscreteStateSpace plant = c2d(A, B, C, MatrixXd(), Ts);
  s.Ad = plant.A;
  s.Bd = plant.B;
  MatrixXd Bo(n, 1 + p);
  Bo << B, L;
  const DiscreteStateSpace obs = c2d(A - L * C, Bo, eyeN(n), MatrixXd(), Ts);
  s.Phi = obs.A;
  s.Gu = obs.B.leftCols(1);
  s.Gy = obs.B.rightCols(p);
  return s;
}

}  // namespace

namespace {

LinearModel sampledClosedLoop(const SampledParts& s, const MatrixXd& C, const MatrixXd& K,
                              double Ke, double Ts) {
  const Index n = C.cols(), N = 2 * n + 1;
  const MatrixXd C1 = C.topRows(1);
  LinearModel m{MatrixXd::Zero(N, N), MatrixXd::Zero(N, 1), MatrixXd::Zero(1, N),
                MatrixXd::Zero(1, 1), Ts};
  // u = −K x̂ + Ke x_a
  m.A.topLeftCorner(n, n) = s.Ad;
  m.A.block(0, n, n, 1) = s.Bd * Ke;
  m.A.topRightCorner(n, n) = -s.Bd * K;
  m.A.block(n, 0, 1, n) = -Ts * C1;
  m.A(n, n) = 1.0;
  m.A.bottomLeftCorner(n, n) = s.Gy * C;
  m.A.block(n + 1, n, n, 1) = s.Gu * Ke;
  m.A.bottomRightCorner(n, n) = s.Phi - s.Gu * K;
  m.B(n, 0) = Ts;
  m.C.leftCols(n) = C1;
  return m;
}

LinearModel sampledLoop(const SampledParts& s, const MatrixXd& C, const MatrixXd& K, double Ke,
                        double Ts) {
  const Index n = C.cols(), N = 2 * n + 1;
  const MatrixXd C1 = C.topRows(1);
  LinearModel m{MatrixXd::Zero(N, N), MatrixXd::Zero(N, 1), MatrixXd::Zero(1, N),
                MatrixXd::Zero(1, 1), Ts};
  m.C(0, n) = -Ke;
  m.C.rightCols(n) = K;
  m.A.topLeftCorner(n, n) = s.Ad;
  m.A.block(n, 0, 1, n) = -Ts * C1;
  m.A(n, n) = 1.0;
  m.A.bottomLeftCorner(n, n) = s.Gy * C;
  m.A.block(n + 1, n, n, 1) = s.Gu * Ke;
  m.A.bottomRightCorner(n, n) = s.Phi - s.Gu * K;
  m.B.topRows(n) = s.Bd;
  return m;
}

}  // namespace

LinearModel sampledClosedLoop(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C,
                              const MatrixXd& K, double Ke, const MatrixXd& L, double Ts) {
  return sampledClosedLoop(sampleParts(A, B, C, L, Ts), C, K, Ke, Ts);
}

LinearModel loopAtPlantInput(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C,
                             const MatrixXd& K, double Ke, const MatrixXd& L, double Ts) {
  const Index n = A.rows(), N = 2 * n + 1;
  const MatrixXd C1 = C.topRows(1);
  LinearModel m{MatrixXd::Zero(N, N), MatrixXd::Zero(N, 1), MatrixXd::Zero(1, N),
                MatrixXd::Zero(1, 1), Ts};
  m.C(0, n) = -Ke;
  m.C.rightCols(n) = K;
  if (Ts == 0.0) {
    m.A.topLeftCorner(n, n) = A;
    m.A.block(n, 0, 1, n) = -C1;
    m.A.bottomLeftCorner(n, n) = L * C;
    m.A.block(n + 1, n, n, 1) = B * Ke;
    m.A.bottomRightCorner(n, n) = A - L * C - B * K;
    m.B.topRows(n) = B;
    return m;
  }
  return sampledLoop(sampleParts(A, B, C, L, Ts), C, K, Ke, Ts);
}

PlaneDesign designPlane(const PlaneDesignSpec& spec, DesignParts parts) {
  checkSpec(spec);
  const std::string& p = spec.plane;
  const MatrixXd& A = spec.A;
  const MatrixXd& B = spec.B;
  const MatrixXd& C = spec.C;
  const Index n = A.rows();
  PlaneDesign d;
  d.spec = spec;
  if (d.spec.D.size() == 0) d.spec.D = MatrixXd::Zero(C.rows(), 1);
  try {
    d.Q_aug = augmentedQ(spec.Q, spec.integral, spec.q_i, 1);
    const LqiResult r = lqi(A, B, C.topRows(1), d.Q_aug, MatrixXd::Constant(1, 1, spec.R));
    d.K_aug = r.K;
    d.K = r.Kx;
    d.Ke = r.Ke(0, 0);
    d.lqi_poles = r.poles;
    d.plant_poles = eig(A - B * d.K);
    switch (spec.observer.kind) {
      case ObserverSpec::Kind::Factor:
      case ObserverSpec::Kind::Poles: {
        const Eigen::VectorXcd poles = spec.observer.kind == ObserverSpec::Kind::Factor
                                           ? scaledPoles(d.plant_poles, spec.observer.factor)
                                           : spec.observer.poles;
        if (poles.size() != n)
          throw DesignError("observer: expected " + std::to_string(n) + " poles, got " +
                            std::to_string(poles.size()));
        d.L = observerGain(A, C, poles).L;
        break;
      }
      case ObserverSpec::Kind::Kalman:
        d.L = lqe(A, MatrixXd(), C, spec.observer.Qn, spec.observer.Rn).L;
        break;
    }
    d.observer_poles = eig(A - d.L * C);
    // The loops cannot throw but in sampleParts' c2d, on a non-finite (scaled) matrix: only
    // then does the gains-only design compute them (for the same error).
    const bool gains_only = parts == DesignParts::Gains && ((A - d.L * C) * spec.Ts).allFinite() &&
                            (A * spec.Ts).allFinite() && (B * spec.Ts).allFinite() &&
                            (d.L * spec.Ts).allFinite();
    if (!gains_only) {
      d.closed_loop = closedLoop(A, B, C, d.K, d.Ke, d.L);
      const SampledParts sp = sampleParts(A, B, C, d.L, spec.Ts);
      d.sampled = sampledClosedLoop(sp, C, d.K, d.Ke, spec.Ts);
      d.loop = loopAtPlantInput(A, B, C, d.K, d.Ke, d.L);
      d.sampled_loop = sampledLoop(sp, C, d.K, d.Ke, spec.Ts);
    }
  } catch (const DesignError& e) {
    throw DesignError(p + " plane: " + e.what());
  }
  if (!allStable(d.observer_poles)) throw DesignError(p + " plane: observer A - L C is not stable");
  return d;
}

PlaneAnalysis analyzePlane(const PlaneDesign& d) {
  PlaneAnalysis a;
  const LinearModel& cl = d.closed_loop;
  const Eigen::VectorXcd e = eig(cl.A);
  a.damp = damp(e);
  a.stable = allStable(e);
  const Eigen::VectorXcd z = eig(d.sampled.A);
  a.damp_sampled = damp(z, d.sampled.Ts);
  a.spectral_radius = z.cwiseAbs().maxCoeff();
  a.sampled_stable = a.spectral_radius < 1.0;
  a.margins = margin(d.loop.A, d.loop.B, d.loop.C, d.loop.D);
  a.margins_sampled = margin(d.sampled_loop.A, d.sampled_loop.B, d.sampled_loop.C, d.sampled_loop.D,
                             d.sampled_loop.Ts);
  const AugmentedPlant ap = augmentIntegrator(d.spec.A, d.spec.B, d.spec.C.topRows(1));
  a.margins_state_feedback = margin(ap.A, ap.B, d.K_aug, MatrixXd::Zero(1, 1));
  if (a.stable) {
    // r -> y1 of Eq. 28 equals that of the n+1-state LQI loop (the observer error is not
    // driven by r), which stays well conditioned when the observer gain L is large.
    const Eigen::Index n = d.spec.A.rows();
    const MatrixXd A_lqi = ap.A - ap.B * d.K_aug;
    MatrixXd B_r = MatrixXd::Zero(n + 1, 1), C_y = MatrixXd::Zero(1, n + 1);
    B_r(n, 0) = 1.0;
    C_y.leftCols(n) = d.spec.C.topRows(1);
    a.bandwidth = bandwidth(A_lqi, B_r, C_y, MatrixXd::Zero(1, 1));
    a.step = stepinfo(cl.A, cl.B, cl.C, cl.D);
  } else {
    a.bandwidth = std::numeric_limits<double>::quiet_NaN();
  }
  return a;
}

}  // namespace tras::control
