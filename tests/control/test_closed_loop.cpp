// Per-plane DILQRC design and its closed loops: the separation principle on Eq. 28, the
// sampled loop, and the paper's Table 3 designs against GNU Octave
// (tests/oracle/gen_closed_loop.m -> tests/oracle/closed_loop_vectors.txt).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "control/closed_loop.hpp"
#include "control/eig.hpp"
#include "oracle.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using namespace tras::control;

/// The paper's Table 3 design of one plane on the printed model.
PlaneDesignSpec paperSpec(bool horizontal, IntegralWeight w, double q_i = 0.0) {
  PlaneDesignSpec s;
  s.plane = horizontal ? "horizontal" : "vertical";
  s.A.resize(3, 3);
  if (horizontal)
    s.A << 0, 37.27, 0, 0, -0.22, 0.195, 0, 0, -5.68;
  else
    s.A << 0, 33.27, 0, -0.10, -0.42, 0.25, 0, 0, -1.42;
  s.B = Eigen::Vector3d(0, 0, 1);
  s.C = Eigen::RowVector3d(1, 0, 0);
  s.D = MatrixXd::Zero(1, 1);
  s.Q = Eigen::Vector3d(horizontal ? 538.933 : 6097.30, 0, 0).asDiagonal();
  s.R = horizontal ? 0.94 : 0.16;
  s.integral = w;
  s.q_i = q_i;
  s.observer.kind = ObserverSpec::Kind::Factor;
  s.observer.factor = horizontal ? 5.0 : 0.25;
  s.Ts = 0.01;
  return s;
}

/// max over a of min over unused b of |a − b| / max(1, |a|): a greedy multiset match.
double matchError(const VectorXcd& a, const VectorXcd& b) {
  if (a.size() != b.size()) return INFINITY;
  std::vector<bool> used(b.size(), false);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    Eigen::Index best = -1;
    double bd = INFINITY;
    for (Eigen::Index j = 0; j < b.size(); ++j)
      if (!used[j] && std::abs(a[i] - b[j]) < bd) bd = std::abs(a[i] - b[j]), best = j;
    used[best] = true;
    worst = std::max(worst, bd / std::max(1.0, std::abs(a[i])));
  }
  return worst;
}

VectorXcd eig(const MatrixXd& M) {
  return tras::control::eig(M);
}

void expectSeparation(const PlaneDesign& d) {
  VectorXcd u(d.lqi_poles.size() + d.observer_poles.size());
  u << d.lqi_poles, d.observer_poles;
  EXPECT_LT(matchError(eig(d.closed_loop.A), u), 1e-9) << d.spec.plane;
}

TEST(ClosedLoop, Eq28EigenvaluesAreControllerUnionObserver) {
  for (bool h : {true, false})
    for (auto w : {IntegralWeight::Paper, IntegralWeight::Explicit})
      expectSeparation(designPlane(paperSpec(h, w, 100.0)));
}

TEST(ClosedLoop, SeparationWithKalmanPolesAndSpeedOutput) {
  PlaneDesignSpec s = paperSpec(false, IntegralWeight::Paper);
  s.C = MatrixXd(2, 3);
  s.C << 1, 0, 0, 0, 0, 1;  // angle and rotor state
  s.D = MatrixXd::Zero(2, 1);
  s.observer.kind = ObserverSpec::Kind::Kalman;
  s.observer.Qn = Eigen::Vector3d(1e-3, 1e-2, 1.0).asDiagonal();
  s.observer.Rn = Eigen::Vector2d(1e-4, 1e-2).asDiagonal();
  const PlaneDesign k = designPlane(s);
  EXPECT_EQ(k.L.rows(), 3);
  EXPECT_EQ(k.L.cols(), 2);
  expectSeparation(k);
  s.observer.kind = ObserverSpec::Kind::Poles;
  s.observer.poles = VectorXcd(3);
  s.observer.poles << std::complex<double>(-4, 2), std::complex<double>(-4, -2), -6.0;
  const PlaneDesign p = designPlane(s);
  EXPECT_LT(matchError(p.observer_poles, s.observer.poles), 1e-9);
  expectSeparation(p);
}

TEST(ClosedLoop, LoopAtPlantInputClosesToEq28) {
  const PlaneDesign d = designPlane(paperSpec(true, IntegralWeight::Paper));
  // Closing v = −y_loop on the loop model must give Eq. 28's state matrix.
  const MatrixXd closed = d.loop.A - d.loop.B * d.loop.C;
  EXPECT_LT((closed - d.closed_loop.A).norm(), 1e-12 * d.closed_loop.A.norm());
  const MatrixXd sclosed = d.sampled_loop.A - d.sampled_loop.B * d.sampled_loop.C;
  EXPECT_LT((sclosed - d.sampled.A).norm(), 1e-12 * d.sampled.A.norm());
}

TEST(ClosedLoop, SampledLoopStableWhenContinuousIsForPaperDesigns) {
  for (bool h : {true, false})
    for (auto w : {IntegralWeight::Paper, IntegralWeight::Explicit}) {
      const PlaneDesign d = designPlane(paperSpec(h, w, 100.0));
      const PlaneAnalysis a = analyzePlane(d);
      EXPECT_TRUE(a.stable);
      EXPECT_TRUE(a.sampled_stable) << d.spec.plane << " rho = " << a.spectral_radius;
      EXPECT_LT(a.spectral_radius, 1.0);
      // The sampled loop tends to the continuous one: z = e^{s Ts} to first order.
      EXPECT_NEAR(a.step.final_value, 1.0, 1e-9);  // integral action: unit DC gain
    }
}

TEST(ClosedLoop, Table3AgainstOctave) {
  const oracle::File& o = oracle::closedLoop();
  const double qi = o.scalar("explicit_q_i");
  for (bool h : {true, false})
    for (auto w : {IntegralWeight::Paper, IntegralWeight::Explicit}) {
      const std::string pre = std::string(h ? "horizontal" : "vertical") +
                              (w == IntegralWeight::Paper ? "_paper_" : "_explicit_");
      SCOPED_TRACE(pre);
      const PlaneDesign d = designPlane(paperSpec(h, w, qi));
      const PlaneAnalysis a = analyzePlane(d);
      const MatrixXd& K = o.at(pre + "K");
      const MatrixXd& L = o.at(pre + "L");
      EXPECT_LT((d.K - K).norm(), 1e-8 * K.norm());
      EXPECT_NEAR(d.Ke, o.scalar(pre + "Ke"), 1e-8 * std::abs(o.scalar(pre + "Ke")));
      EXPECT_LT((d.L - L).norm(), 1e-8 * L.norm());
      const MatrixXd& m = o.at(pre + "margin");
      EXPECT_NEAR(a.margins.gain_margin_db, m(0, 0), 0.1);
      EXPECT_NEAR(a.margins.phase_margin_deg, m(0, 1), 0.1);
      EXPECT_NEAR(a.margins.gm_frequency, m(0, 2), 1e-3 * m(0, 2));
      EXPECT_NEAR(a.margins.pm_frequency, m(0, 3), 1e-3 * m(0, 3));
      const double bw = o.scalar(pre + "bandwidth");
      EXPECT_NEAR(a.bandwidth, bw, 1e-6 * bw);
    }
}

TEST(ClosedLoop, FailuresNameThePlane) {
  PlaneDesignSpec s = paperSpec(true, IntegralWeight::Paper);
  s.R = 0.0;
  try {
    designPlane(s);
    FAIL() << "expected DesignError";
  } catch (const DesignError& e) {
    EXPECT_NE(std::string(e.what()).find("horizontal plane"), std::string::npos) << e.what();
  }
  s = paperSpec(false, IntegralWeight::Paper);
  s.A.row(1).setZero();  // momentum decoupled from the rotor: angle unreachable
  s.A(1, 1) = 0.5;
  EXPECT_THROW(designPlane(s), DesignError);
}

}  // namespace
