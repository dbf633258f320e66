// Coupled DILQRC design on the 6-state inteco hover linearisation: stability, the separation
// principle for the MIMO Eq. 28 loop, the sampled loop at 10 ms, scaling invariance, and K, K_e,
// the Kalman L against GNU Octave (tests/oracle/gen_coupled.m -> coupled_vectors.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <vector>

#include <Eigen/Eigenvalues>

#include "control/coupled.hpp"
#include "control/eig.hpp"
#include "oracle.hpp"

using namespace tras::control;
using Eigen::MatrixXd;

namespace {

const oracle::Vectors& vectors() {
  static const oracle::Vectors v =
      oracle::load(TRAS_SOURCE_DIR "/tests/oracle/coupled_vectors.txt");
  return v;
}
const MatrixXd& ov(const std::string& name) {
  return vectors().at(name);
}

/// The Table 3 case of the oracle: 4 measured outputs, observer 3 x eig(A − B K).
CoupledDesignSpec paperSpec(Eigen::Index outputs = 4) {
  CoupledDesignSpec s;
  s.A = ov("A");
  s.B = ov("B");
  s.C = ov("C").topRows(outputs);
  s.Q = ov("paper_Q");
  s.R = ov("paper_R");
  s.integral = IntegralWeight::Paper;
  s.observer.kind = ObserverSpec::Kind::Factor;
  s.observer.factor = 3;
  s.Ts = 0.01;
  return s;
}

/// Column-wise relative error max_j ‖a_j − b_j‖∞ / ‖b_j‖∞ (a gain's columns carry the units of
/// one state or output each, so each column is compared on its own scale).
double relErr(const MatrixXd& a, const MatrixXd& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  double worst = 0;
  for (Eigen::Index j = 0; j < b.cols(); ++j)
    worst = std::max(worst, (a.col(j) - b.col(j)).lpNorm<Eigen::Infinity>() /
                                b.col(j).lpNorm<Eigen::Infinity>());
  return worst;
}

std::vector<std::complex<double>> sorted(const Eigen::VectorXcd& e) {
  std::vector<std::complex<double>> v(e.data(), e.data() + e.size());
  std::sort(v.begin(), v.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return v;
}

}  // namespace

TEST(Coupled, MatchesOctavePaperCase) {
  const CoupledDesign d = designCoupled(paperSpec());
  EXPECT_LT(relErr(d.K, ov("paper_K")), 1e-8);
  EXPECT_LT(relErr(d.Ke, ov("paper_Ke")), 1e-8);
  const auto re = sorted(d.lqi_poles);
  const MatrixXd& ore = ov("paper_eig_re");
  ASSERT_EQ(static_cast<Eigen::Index>(re.size()), ore.cols());
  for (std::size_t i = 0; i < re.size(); ++i)
    EXPECT_NEAR(re[i].real(), ore(0, static_cast<Eigen::Index>(i)), 1e-8 * std::abs(re[i]));
}

TEST(Coupled, MatchesOctaveExplicitCaseWithKalman) {
  CoupledDesignSpec s = paperSpec();
  s.Q = ov("explicit_Q");
  s.R = ov("explicit_R");
  s.integral = IntegralWeight::Explicit;
  s.q_i = ov("explicit_qi").row(0).transpose();
  s.observer.kind = ObserverSpec::Kind::Kalman;
  s.observer.Qn = ov("explicit_Qn");
  s.observer.Rn = ov("explicit_Rn");
  const CoupledDesign d = designCoupled(s);
  EXPECT_LT(relErr(d.K, ov("explicit_K")), 1e-8);
  EXPECT_LT(relErr(d.Ke, ov("explicit_Ke")), 1e-8);
  EXPECT_LT(relErr(d.L, ov("explicit_L")), 1e-8);
  EXPECT_NEAR(d.spectral_radius, ov("explicit_sampled_rho")(0, 0), 1e-9);
}

TEST(Coupled, GainsDoNotDependOnTheRotorUnit) {
  // The rotor states are rpm (B ~ 37000, 6100): the design scales by powers of two and returns
  // gains in rpm. The same problem with the rotor speeds in krpm (x3, x6 divided by 1000) gives
  // the same loop: K's rotor columns 1000 x larger, everything else equal.
  const CoupledDesignSpec s = paperSpec();
  const CoupledDesign a = designCoupled(s);
  EXPECT_EQ(a.state_scale[0], 1.0);
  EXPECT_EQ(a.state_scale[2], 32768.0);
  EXPECT_EQ(a.state_scale[5], 8192.0);
  Eigen::VectorXd t = Eigen::VectorXd::Ones(6);  // x_rpm = diag(t) x_krpm
  t[2] = t[5] = 1000.0;
  CoupledDesignSpec k = s;
  k.A = t.cwiseInverse().asDiagonal() * s.A * t.asDiagonal();
  k.B = t.cwiseInverse().asDiagonal() * s.B;
  k.C = s.C * t.asDiagonal();
  k.C.bottomRows(2) /= 1000.0;  // measured speeds in krpm too
  k.Q = t.asDiagonal() * s.Q * t.asDiagonal();
  const CoupledDesign b = designCoupled(k);
  EXPECT_LT(relErr(b.K, a.K * t.asDiagonal()), 1e-9);
  EXPECT_LT(relErr(b.Ke, a.Ke), 1e-9);
}

TEST(Coupled, StableLoopAndSeparationPrinciple) {
  for (Eigen::Index p : {2, 4}) {
    const CoupledDesign d = designCoupled(paperSpec(p));
    ASSERT_EQ(d.K.rows(), 2);
    ASSERT_EQ(d.K.cols(), 6);
    ASSERT_EQ(d.Ke.rows(), 2);
    ASSERT_EQ(d.L.rows(), 6);
    ASSERT_EQ(d.L.cols(), p);
    for (Eigen::Index i = 0; i < d.lqi_poles.size(); ++i) EXPECT_LT(d.lqi_poles[i].real(), 0);
    // Observer poles are 3 x eig(A − B K).
    const auto want = sorted(3.0 * d.plant_poles), got = sorted(d.observer_poles);
    for (std::size_t i = 0; i < want.size(); ++i)
      EXPECT_LT(std::abs(got[i] - want[i]), 1e-6 * std::abs(want[i])) << p;
    // eig(Eq. 28 MIMO) = eig(A_aug − B_aug K_aug) ∪ eig(A − L C).
    Eigen::VectorXcd both(14);
    both << d.lqi_poles, d.observer_poles;
    // eig of the loop in scaled coordinates (similar matrix; the rpm states make the raw 14 x 14
    // matrix badly balanced for an unbalanced eigensolver).
    Eigen::VectorXd t(14);
    t << d.state_scale, 1, 1, d.state_scale;
    const MatrixXd Acl = t.cwiseInverse().asDiagonal() * d.closed_loop.A * t.asDiagonal();
    const auto cl = sorted(tras::control::eig(Acl));
    const auto sep = sorted(both);
    ASSERT_EQ(cl.size(), 14u);
    for (std::size_t i = 0; i < cl.size(); ++i)
      EXPECT_LT(std::abs(cl[i] - sep[i]), 1e-7 * (1 + std::abs(sep[i]))) << p << " " << i;
    // Unit DC gain r -> angles (integral action), continuous and sampled.
    const auto& c = d.closed_loop;
    const MatrixXd g0 = -c.C * c.A.fullPivLu().solve(c.B);
    EXPECT_LT((g0 - MatrixXd::Identity(2, 2)).norm(), 1e-9);
    const auto& z = d.sampled;
    const MatrixXd I14 = MatrixXd::Identity(14, 14);
    const MatrixXd g1 = z.C * (I14 - z.A).fullPivLu().solve(z.B);
    EXPECT_LT((g1 - MatrixXd::Identity(2, 2)).norm(), 1e-9);
    // The sampled loop at 10 ms (plant ZOH, observer ZOH, forward-Euler integrators) is stable.
    EXPECT_LT(d.spectral_radius, 1.0);
    EXPECT_GT(d.spectral_radius, 0.98);  // the slow integrator poles (~ -1 rad/s) at 10 ms
  }
}

TEST(Coupled, SampledLoopUnstableIsRefused) {
  // A rotor weight of 1e-4 per rpm^2 makes the tail-rotor loop ~ -390 rad/s: continuous-stable,
  // but the observer-based loop emulated at 10 ms diverges (Octave agrees: spectral radius 2.8).
  CoupledDesignSpec s = paperSpec();
  s.Q = ov("explicit_Q");
  s.Q(2, 2) = 1e-4;
  s.Q(5, 5) = 1e-5;
  s.R = ov("explicit_R");
  s.integral = IntegralWeight::Explicit;
  s.q_i = ov("explicit_qi").row(0).transpose();
  s.observer.kind = ObserverSpec::Kind::Kalman;
  s.observer.Qn = ov("explicit_Qn");
  s.observer.Rn = ov("explicit_Rn");
  try {
    designCoupled(s);
    FAIL() << "accepted";
  } catch (const DesignError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("coupled: the sampled closed loop at Ts = 0.01"), std::string::npos) << m;
    EXPECT_NE(m.find("spectral radius 2.807"), std::string::npos) << m;
  }
}

TEST(Coupled, BadSpecsAreDesignErrors) {
  auto refused = [](CoupledDesignSpec s, const char* frag) {
    try {
      designCoupled(s);
      ADD_FAILURE() << "accepted: " << frag;
    } catch (const DesignError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("coupled: ", 0), 0u) << m;
      EXPECT_NE(m.find(frag), std::string::npos) << m;
    }
  };
  CoupledDesignSpec s = paperSpec();
  s.B = s.B.leftCols(1).eval();  // .eval(): a block of itself would alias
  refused(s, "B must be");
  s = paperSpec();
  s.R(0, 0) = 0;
  refused(s, "R must be");
  s = paperSpec();
  s.integral = IntegralWeight::Explicit;
  refused(s, "q_i");
  s = paperSpec();
  s.C = s.C.topRows(1).eval();  // .eval(): as above
  refused(s, "C must be");
  s = paperSpec();
  s.B.col(1).setZero();  // the main rotor no longer acts: pitch not stabilisable
  refused(s, "");
  s = paperSpec();
  s.observer.kind = ObserverSpec::Kind::Poles;
  s.observer.poles = Eigen::VectorXcd::Constant(5, -3.0);
  refused(s, "expected 6 poles");
}
