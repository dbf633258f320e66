// control::margin on loops with an integrator against Octave's `margin`, and the DILQRC
// bandwidth with a large observer gain against Octave on the same transfer
// (tests/oracle/gen_margin.m -> tests/oracle/margin_vectors.txt).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control/analysis.hpp"
#include "control/closed_loop.hpp"
#include "oracle.hpp"

namespace {

using namespace tras::control;
using Eigen::MatrixXd;

// Every case: the gain margin equals Octave's (Inf when the phase never crosses -180 deg: the
// integrator's pole at s = 0 / z = 1 is no phase crossover, whatever rounding makes of |L(0)|),
// and so does the phase margin where Octave locates the gain crossover.
TEST(MarginOracle, LoopsWithAnIntegratorMatchOctave) {
  const oracle::File& o = oracle::margins();
  const int cases = static_cast<int>(o.at("cases")(0, 0));
  ASSERT_GE(cases, 46);
  int infinite = 0;
  for (int k = 1; k <= cases; ++k) {
    const std::string pre = "case" + std::to_string(k) + "_";
    const MatrixXd& ref = o.at(pre + "margin");
    const double Ts = o.at(pre + "Ts")(0, 0);
    // Also the same loop with its states reversed and scaled by 1e-2..1e2 (the Hessenberg
    // reduction then rounds differently): margins belong to the transfer, not to the realization.
    const MatrixXd& A = o.at(pre + "A");
    const Eigen::Index n = A.rows();
    MatrixXd P = MatrixXd::Identity(n, n).rowwise().reverse();
    for (Eigen::Index i = 0; i < n; ++i) P.row(i) *= std::pow(10.0, double(i % 5) - 2.0);
    const MatrixXd Pi = P.inverse();
    for (const bool reversed : {false, true}) {
      const MatrixXd Ar = reversed ? MatrixXd(P * A * Pi) : A;
      const MatrixXd Br = reversed ? MatrixXd(P * o.at(pre + "B")) : o.at(pre + "B");
      const MatrixXd Cr = reversed ? MatrixXd(o.at(pre + "C") * Pi) : o.at(pre + "C");
      const MatrixXd D = MatrixXd::Zero(1, 1);
      const Margins m = margin(Ar, Br, Cr, D, Ts);
      SCOPED_TRACE(pre + " Ts " + std::to_string(Ts) + (reversed ? " reversed" : ""));
      if (Ts > 0.0) {
        // Octave 7.3 / control 3.4 misses crossings of these discrete loops (PM 180 at NaN
        // although |L| -> Inf at z = 1): only our invariants. The integrator at z = 1 is no
        // phase crossover, and the gain crossover exists.
        EXPECT_NE(m.gm_frequency, 0.0) << m.gain_margin_db << " dB";
        EXPECT_TRUE(std::isfinite(m.pm_frequency));
        if (std::isinf(ref(0, 0))) EXPECT_TRUE(std::isinf(m.gain_margin)) << m.gain_margin_db;
        continue;
      }
      if (std::isinf(ref(0, 0))) {
        ++infinite;
        EXPECT_TRUE(std::isinf(m.gain_margin)) << m.gain_margin_db << " dB at " << m.gm_frequency;
        EXPECT_TRUE(std::isnan(m.gm_frequency));
      } else {
        // Several phase crossovers: ours is the one closest to 0 dB, Octave's one of them.
        EXPECT_GT(m.gm_frequency, 0.0);
        EXPECT_LE(std::abs(std::log(m.gain_margin)), std::abs(std::log(ref(0, 0))) + 1e-9);
        const Eigen::VectorXd w = Eigen::VectorXd::Constant(1, ref(0, 2));
        const std::complex<double> l = freqresp(Ar, Br, Cr, D, w, Ts)[0](0, 0);
        EXPECT_NEAR(l.imag() / std::abs(l), 0.0, 1e-7);
        EXPECT_LT(l.real(), 0.0);
        EXPECT_NEAR(1.0 / std::abs(l), ref(0, 0), 1e-6 * ref(0, 0));
      }
      EXPECT_NEAR(m.phase_margin_deg, ref(0, 1), 1e-6);
      EXPECT_NEAR(m.pm_frequency, ref(0, 3), 1e-6 * ref(0, 3));
    }
  }
  EXPECT_GE(infinite, 2 * 13);  // cases 41-46: margin() once gave "GM -2xx dB at 0 rad/s"
}

// Observer gains ~7e6 (observer factor 60): the r -> y bandwidth is that of the n+1-state LQI
// loop (the observer error is uncontrollable from r), to Octave's within 1e-9 relative.
TEST(MarginOracle, BandwidthWithALargeObserverGainMatchesOctave) {
  const oracle::File& o = oracle::margins();
  PlaneDesignSpec s;
  s.plane = "horizontal";
  s.A = (MatrixXd(3, 3) << 0, 37.27, 0, 0, -0.22, 0.195, 0, 0, -5.68).finished();
  s.B = (MatrixXd(3, 1) << 0, 0, 1).finished();
  s.C = (MatrixXd(1, 3) << 1, 0, 0).finished();
  s.D = MatrixXd::Zero(1, 1);
  s.Q = MatrixXd::Zero(3, 3);
  s.Q(0, 0) = 538.933;
  s.R = 0.94;
  s.observer.factor = o.at("bandwidth_factor")(0, 0);
  const PlaneDesign d = designPlane(s);
  ASSERT_LT(oracle::relDiff(d.L, o.at("bandwidth_L")), 1e-6);
  ASSERT_GT(d.L.cwiseAbs().maxCoeff(), 1e6);
  const PlaneAnalysis a = analyzePlane(d);
  const double ref = o.at("bandwidth")(0, 0);
  EXPECT_NEAR(a.bandwidth, ref, 1e-9 * ref);
}

}  // namespace
