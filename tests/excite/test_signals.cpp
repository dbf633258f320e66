// The designed signals: maximal-length PRBS, its spectrum within the band, multisine energy only
// on its grid lines and the Schroeder crest factor, the chirp's instantaneous frequency, the
// amplitude and rate limits held exactly, and determinism from the seed.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "excite/signals.hpp"
#include "excite/spec.hpp"

using namespace tras::excite;

namespace {
/// |DFT|^2 of x at bins 0 .. n/2 (direct sums; the test signals are short).
std::vector<double> powerSpectrum(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<double> p(n / 2 + 1);
  for (std::size_t k = 0; k <= n / 2; ++k) {
    std::complex<double> s = 0;
    for (std::size_t j = 0; j < n; ++j)
      s += x[j] * std::polar(1.0, -2 * std::numbers::pi * static_cast<double>((k * j) % n) /
                                      static_cast<double>(n));
    p[k] = std::norm(s);
  }
  return p;
}

ExcitationSpec spec(const std::string& signals, const std::string& extra = "") {
  return loadExcitationString(
      "format: tras-excitation/1\nname: t\nloop: open\nTs: 0.01\n" + extra + "signals:\n" + signals,
      "t.yaml");
}
}  // namespace

TEST(Prbs, EveryRegisterLengthIsMaximal) {
  // Every nonzero n-bit window appears exactly once per period: the register ran through all
  // 2^n - 1 nonzero states, so the sequence is maximal (and balanced: 2^(n-1) ones).
  for (int n = 2; n <= 20; ++n) {
    const auto b = mlsBits(n);
    const std::size_t P = (std::size_t{1} << n) - 1;
    ASSERT_EQ(b.size(), P);
    std::vector<char> seen(P + 1, 0);
    std::size_t ones = 0;
    for (std::size_t k = 0; k < P; ++k) {
      std::size_t w = 0;
      for (int i = 0; i < n; ++i) w = (w << 1) | b[(k + i) % P];
      ASSERT_NE(w, 0u) << "order " << n;
      ASSERT_FALSE(seen[w]) << "order " << n << ": window repeats at " << k;
      seen[w] = 1;
      ones += b[k];
    }
    EXPECT_EQ(ones, std::size_t{1} << (n - 1)) << n;
  }
  // The two-valued circular autocorrelation of an m-sequence (-1 off lag 0), order 9.
  const auto b = mlsBits(9);
  const int P = static_cast<int>(b.size());
  for (int lag = 1; lag < P; ++lag) {
    int s = 0;
    for (int k = 0; k < P; ++k) s += (2 * b[k] - 1) * (2 * b[(k + lag) % P] - 1);
    ASSERT_EQ(s, -1) << lag;
  }
}

TEST(Prbs, PowerSitsInTheBandAndTheLevelsAreExact) {
  // band [0, 0.2] of Nyquist: bits of 5 samples; order 8 -> period 1275 samples; 2 periods.
  const auto s = spec(
      "  u_h: {kind: prbs, offset: 0.1, amplitude: 0.2, band: [0, 0.2], order: 8}\n"
      "  u_v: {kind: constant, offset: 0.3}\n",
      "duration: 25.5\n");
  const Record r = design(s);
  ASSERT_EQ(r.t.size(), 2551u);
  std::vector<double> d;
  for (int k = 0; k < 2550; ++k) {
    const double v = r.x[0][k];
    ASSERT_TRUE(v == 0.1 + 0.2 || v == 0.1 - 0.2) << k << " " << v;
    d.push_back(v - 0.1);
  }
  for (double v : r.x[1]) ASSERT_EQ(v, 0.3);
  const auto p = powerSpectrum(d);
  // Bins up to B * Nyquist = 0.2 * 1275 = 255 (of 1275): the first half of the hold's sinc^2
  // main lobe. Measured: 78.0 % of the power (DC excluded) in the band, 3.54 times the rest.
  double in = 0, out = 0;
  for (std::size_t k = 1; k < p.size(); ++k) (k <= 255 ? in : out) += p[k];
  const double ratio = in / out;
  std::printf("PRBS band [0, 0.2]: %.4g %% of the power in the band, in/out %.4g\n",
              100 * in / (in + out), ratio);
  EXPECT_GT(ratio, 3.4) << "in/out " << ratio;
  EXPECT_LT(ratio, 3.8) << "in/out " << ratio;
  // A whole number of periods: power only on the PRBS period's lines (every 2nd bin here).
  double off = 0;
  for (std::size_t k = 1; k < p.size(); k += 2) off += p[k];
  EXPECT_LT(off, 1e-18 * (in + out));
}

TEST(Multisine, EnergyOnlyOnTheGridAndSchroederCrestFactor) {
  // 10 s window, 2 periods of 5 s: grid 0.2 Hz; band 0.2..5 Hz -> lines 1..25 of the period.
  const auto s = spec(
      "  u_h: {kind: multisine, offset: -0.1, amplitude: 0.25, band_hz: [0.2, 5], periods: 2}\n"
      "  u_v: {kind: multisine, offset: 0.3, amplitude: 0.1, band_hz: [0.2, 5], periods: 2, "
      "phases: random}\n",
      "duration: 10\nseed: 3\n");
  ASSERT_EQ(s.signals[0].lines.size(), 25u);
  const Record r = design(s);
  for (int i = 0; i < 2; ++i) {
    std::vector<double> d(r.x[i].begin(), r.x[i].begin() + 1000);
    const double off = i == 0 ? -0.1 : 0.3;
    double peak = 0;
    for (double& v : d) v -= off, peak = std::max(peak, std::abs(v));
    EXPECT_NEAR(peak, i == 0 ? 0.25 : 0.1, 1e-12);
    const auto p = powerSpectrum(d);
    double on = 0, elsewhere = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
      ((k % 2 == 0 && k >= 2 && k <= 50) ? on : elsewhere) += p[k];
    EXPECT_LT(elsewhere, 1e-20 * on) << i;
    // Equal amplitudes on the lines (flat to 1e-9).
    for (std::size_t k = 4; k <= 50; k += 2) EXPECT_NEAR(p[k] / p[2], 1.0, 1e-9) << k;
  }
  // Schroeder phases: crest factor 1.732 for 25 lines; random phases are worse (seed 3: 2.946).
  std::printf("crest factor: Schroeder %.4g, random %.4g\n", r.reports[0].crest_designed,
              r.reports[1].crest_designed);
  EXPECT_LT(r.reports[0].crest_designed, 1.8);
  EXPECT_GT(r.reports[0].crest_designed, std::sqrt(2.0));
  EXPECT_GT(r.reports[1].crest_designed, r.reports[0].crest_designed);
}

TEST(Chirp, InstantaneousFrequencyFollowsTheSweep) {
  for (Sweep sw : {Sweep::Linear, Sweep::Log}) {
    const double Ts = 0.001, T = 40, f0 = 0.1, f1 = 4;
    const auto x = chirp(f0, f1, sw, 0.1, 40000, Ts);
    std::vector<double> up;  // upward zero crossings, interpolated
    for (int k = 1; k < 40000; ++k)
      if (x[k - 1] < 0 && x[k] >= 0) up.push_back((k - 1 + x[k - 1] / (x[k - 1] - x[k])) * Ts);
    ASSERT_GT(up.size(), 20u);
    double worst = 0;
    for (std::size_t i = 1; i < up.size(); ++i) {
      // One cycle between crossings: 1 / (t2 - t1) is the mean of the instantaneous frequency
      // over [t1, t2] (Simpson, 200 panels); exact for any sweep law the phase integrates.
      const double a = up[i - 1], b = up[i], h = (b - a) / 200;
      double sum = chirpFrequency(f0, f1, sw, T, a) + chirpFrequency(f0, f1, sw, T, b);
      for (int j = 1; j < 200; ++j)
        sum += (j % 2 ? 4 : 2) * chirpFrequency(f0, f1, sw, T, a + j * h);
      const double mean = sum * h / 3 / (b - a);
      worst = std::max(worst, std::abs((1 / (b - a)) / mean - 1));
    }
    EXPECT_LT(worst, 2e-3) << (sw == Sweep::Log ? "log" : "linear");
  }
}

TEST(Limits, AmplitudeAndRateLimitsHoldExactlyAndLeadInOutSitAtTheOffset) {
  const auto s = spec(
      "  u_h: {kind: prbs, offset: 0.0, amplitude: 0.3, band: [0, 0.25], limits: [-0.2, 0.25], "
      "rate_limit: 4}\n"
      "  u_v: {kind: multisine, offset: 0.3, amplitude: 0.2, band_hz: [0.1, 10], limits: [0.2, "
      "0.45], rate_limit: 3}\n",
      "duration: 20\nlead_in_s: 1\nlead_out_s: 1\n");
  const Record r = design(s);
  ASSERT_EQ(r.t.size(), 2201u);
  for (int i = 0; i < 2; ++i) {
    const auto& sp = s.signals[i];
    const auto& x = r.x[i];
    for (std::size_t k = 0; k < x.size(); ++k) {
      ASSERT_GE(x[k], sp.min) << i << " " << k;
      ASSERT_LE(x[k], sp.max) << i << " " << k;
      if (k > 0) ASSERT_LE(std::abs(x[k] - x[k - 1]), sp.rate_limit * 0.01 * (1 + 1e-12)) << k;
    }
    for (int k = 0; k < 100; ++k) ASSERT_EQ(x[k], sp.offset);
    EXPECT_EQ(x.back(), sp.offset);
    EXPECT_GT(r.reports[i].limited.clipped, 0);
    EXPECT_GT(r.reports[i].limited.rate_limited, 0);
    EXPECT_LE(r.reports[i].max_rate, sp.rate_limit * (1 + 1e-12));
  }
}

TEST(Design, DeterministicFromTheSeed) {
  const std::string sig =
      "  u_h: {kind: multisine, amplitude: 0.2, band_hz: [0.1, 3], phases: random}\n"
      "  u_v: {kind: prbs, offset: 0.3, amplitude: 0.1}\n";
  const Record a = design(spec(sig, "duration: 30\nseed: 11\n"));
  const Record b = design(spec(sig, "duration: 30\nseed: 11\n"));
  const Record c = design(spec(sig, "duration: 30\nseed: 12\n"));
  EXPECT_EQ(a.x, b.x);
  EXPECT_NE(a.x[0], c.x[0]);
  EXPECT_EQ(a.x[1], c.x[1]);  // the PRBS has no seed
  // The default register covers the window: 3000 samples -> order 12 (4095 >= 3000).
  EXPECT_EQ(spec(sig, "duration: 30\n").signals[1].order, 12);
}
