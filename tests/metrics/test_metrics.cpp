// Step, integral, window and validity metrics against hand-computed signals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "metrics/metrics.hpp"

namespace {

using tras::metrics::Control;
using tras::metrics::Options;
using tras::metrics::PlaneMetrics;
using tras::metrics::Settling;
using tras::metrics::Signals;
using tras::metrics::StepSpec;
using tras::metrics::Window;

constexpr double kTs = 0.01;

/// A record sampled at t_k = k·Ts.
struct Record {
  std::vector<double> t, r, y, u, us;
  Record(std::size_t n, const std::function<double(double)>& ref,
         const std::function<double(double)>& out) {
    for (std::size_t k = 0; k < n; ++k) {
      const double tk = static_cast<double>(k) * kTs;
      t.push_back(tk);
      r.push_back(ref(tk));
      y.push_back(out(tk));
    }
  }
  Signals sig() const { return {t, r, y, u, us}; }
};

double unitStep(double t, double t0) {
  return t >= t0 - 1e-9 ? 1.0 : 0.0;
}

TEST(Step, RampThenFlatHasExactCrossings) {
  // Reference steps 0 → 1 at t = 1; y ramps over T = 2 s and stays at 1.
  const double T = 2.0;
  Record rec(
      601, [](double t) { return unitStep(t, 1.0); },
      [&](double t) { return std::clamp((t - 1.0) / T, 0.0, 1.0); });
  const PlaneMetrics m = tras::metrics::compute(rec.sig());
  ASSERT_TRUE(m.valid) << m.failure;
  ASSERT_TRUE(m.has_step);
  EXPECT_NEAR(m.t0, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.y_init, 0.0);
  EXPECT_DOUBLE_EQ(m.y_ref, 1.0);
  EXPECT_TRUE(m.risen);
  EXPECT_NEAR(m.rise_time, 0.8 * T, 1e-9);  // 10 % at 0.2 T, 90 % at 1.8 T
  EXPECT_TRUE(m.settled);
  EXPECT_NEAR(m.settling_time, 0.95 * T, 1e-9);  // enters [0.95, 1.05] at 0.95 T
  EXPECT_DOUBLE_EQ(m.overshoot, 0.0);
  EXPECT_DOUBLE_EQ(m.undershoot, 0.0);
  EXPECT_NEAR(m.steady_state_error, 0.0, 1e-12);

  Options o;
  o.rise_low = 0.2;
  o.rise_high = 0.7;
  o.settling_band = 0.02;
  const PlaneMetrics m2 = tras::metrics::compute(rec.sig(), o);
  EXPECT_NEAR(m2.rise_time, 0.5 * T, 1e-9);
  EXPECT_NEAR(m2.settling_time, 0.98 * T, 1e-9);
}

TEST(Step, FirstOrderRiseAndSettlingTimes) {
  const double tau = 0.5;
  Record rec(
      1101, [](double t) { return unitStep(t, 1.0); },
      [&](double t) { return t < 1.0 ? 0.0 : 1.0 - std::exp(-(t - 1.0) / tau); });
  const PlaneMetrics m = tras::metrics::compute(rec.sig());
  ASSERT_TRUE(m.valid) << m.failure;
  EXPECT_NEAR(m.rise_time, tau * std::log(9.0), kTs);
  EXPECT_NEAR(m.settling_time, tau * std::log(20.0), kTs);
  EXPECT_TRUE(m.settled);
  EXPECT_DOUBLE_EQ(m.overshoot, 0.0);

  // MATLAB's 2 % on the measured final value (≈ 1 − e^{−20}).
  Options o;
  o.settling = Settling::MeasuredFinal;
  o.settling_band = 0.02;
  const PlaneMetrics m2 = tras::metrics::compute(rec.sig(), o);
  EXPECT_NEAR(m2.settling_time, tau * std::log(50.0), kTs);
  EXPECT_NEAR(m2.y_final, 1.0, 1e-8);
}

TEST(Step, UnderdampedSecondOrderOvershoot) {
  const double zeta = 0.3, wn = 2.0, wd = wn * std::sqrt(1.0 - zeta * zeta);
  Record rec(
      2001, [](double) { return 1.0; },
      [&](double t) {
        return 1.0 -
               std::exp(-zeta * wn * t) *
                   (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
      });
  // r = 1 from t = 0 while y(0) = 0: the window opens on a pending step.
  const PlaneMetrics m = tras::metrics::compute(rec.sig());
  ASSERT_TRUE(m.valid) << m.failure;
  ASSERT_TRUE(m.has_step);
  const double ov = 100.0 * std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta));
  EXPECT_NEAR(m.overshoot, ov, 0.1);
  EXPECT_NEAR(m.peak, 1.0 + ov / 100.0, 1e-3);
  EXPECT_NEAR(m.peak_time, std::numbers::pi / wd, kTs);
  EXPECT_TRUE(m.settled);
  // ST is where y last enters the 5 % band: inside it from there on, outside just before.
  EXPECT_GT(m.settling_time, m.peak_time);
  for (std::size_t k = 0; k < rec.t.size(); ++k) {
    if (rec.t[k] > m.settling_time + 1e-9) {
      ASSERT_LE(std::abs(rec.y[k] - 1.0), 0.05 + 1e-12);
    }
  }
  const auto kb = static_cast<std::size_t>(std::floor(m.settling_time / kTs));
  EXPECT_GT(std::abs(rec.y[kb] - 1.0), 0.05);
  EXPECT_NEAR(tras::metrics::cost(m), m.settling_time + m.overshoot, 1e-12);

  // Same response from an explicit step specification.
  const PlaneMetrics g = tras::metrics::compute(rec.sig(), {}, {}, StepSpec{0.0, 0.0, 1.0});
  EXPECT_NEAR(g.overshoot, m.overshoot, 1e-12);
  EXPECT_NEAR(g.settling_time, m.settling_time, 1e-12);
}

TEST(Step, ConventionsDifferOnSteadyStateOffset) {
  // Settles to 0.9 instead of 1: never within 5 % of the reference, at once on its final value.
  Record rec(
      1001, [](double) { return 1.0; }, [](double t) { return 0.9 * (1.0 - std::exp(-t)); });
  const PlaneMetrics ref = tras::metrics::compute(rec.sig());
  EXPECT_FALSE(ref.settled);
  EXPECT_NEAR(ref.settling_time, ref.duration, 1e-12);
  EXPECT_NEAR(ref.duration, 10.01, 1e-9);
  EXPECT_NEAR(ref.steady_state_error, 0.1, 1e-3);
  Options o;
  o.settling = Settling::MeasuredFinal;
  o.final_value = tras::metrics::FinalValue::TailMean;
  const PlaneMetrics fin = tras::metrics::compute(rec.sig(), o);
  EXPECT_TRUE(fin.settled);
  EXPECT_NEAR(fin.settling_time, std::log(20.0), 0.02);
  EXPECT_NEAR(fin.rise_time, std::log(9.0), kTs);
}

TEST(Integrals, KnownErrorSignal) {
  // e = 1 on the first 100 samples, −2 on the next 50.
  Record rec(
      150, [](double) { return 0.0; }, [](double t) { return t < 1.0 - 1e-9 ? -1.0 : 2.0; });
  const PlaneMetrics m = tras::metrics::compute(rec.sig());
  ASSERT_TRUE(m.valid) << m.failure;
  EXPECT_EQ(m.samples, 150u);
  EXPECT_NEAR(m.iae, 2.0, 1e-12);   // 0.01·(100·1 + 50·2)
  EXPECT_NEAR(m.ise, 3.0, 1e-12);   // 0.01·(100·1 + 50·4)
  EXPECT_NEAR(m.itae, 1.74, 1e-9);  // 1e-4·(Σ_{0}^{99} k + 2·Σ_{100}^{149} k)
  // Over [1, 1.5) only.
  const PlaneMetrics w = tras::metrics::compute(rec.sig(), {}, Window{1.0, 1.5});
  EXPECT_EQ(w.samples, 50u);
  EXPECT_NEAR(w.iae, 1.0, 1e-12);
}

TEST(Integrals, TotalVariationAndIac) {
  Record rec(
      5, [](double) { return 0.0; }, [](double) { return 0.0; });
  rec.us = {0.0, 1.0, -1.0, 2.0, 2.0};
  rec.u = {0.0, 1.0, -1.0, 3.0, 2.0};
  const PlaneMetrics m = tras::metrics::compute(rec.sig());
  ASSERT_TRUE(m.valid) << m.failure;
  EXPECT_NEAR(m.tv, 6.0, 1e-12);  // 1 + 2 + 3 + 0, on ū
  EXPECT_NEAR(m.iac, 0.06, 1e-12);
  Options o;
  o.control = Control::Unsaturated;
  const PlaneMetrics mu = tras::metrics::compute(rec.sig(), o);
  EXPECT_NEAR(mu.tv, 1.0 + 2.0 + 4.0 + 1.0, 1e-12);
  EXPECT_NEAR(mu.iac, 0.07, 1e-12);
}

TEST(Integrals, FractionSaturated) {
  Record rec(
      5, [](double) { return 0.0; }, [](double) { return 0.0; });
  rec.u = {0.0, 0.5, 1.5, -2.0, 0.9};
  for (double v : rec.u) rec.us.push_back(std::clamp(v, -1.0, 1.0));
  const PlaneMetrics m = tras::metrics::compute(rec.sig());
  EXPECT_NEAR(m.sat_fraction, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(m.u_max, 2.0);
  EXPECT_DOUBLE_EQ(m.u_sat_max, 1.0);
  // Only u given: it stands for ū, nothing saturates.
  rec.us.clear();
  EXPECT_DOUBLE_EQ(tras::metrics::compute(rec.sig()).sat_fraction, 0.0);
}

TEST(Windows, SquareWaveSplitIntoEdges) {
  // ±0.8 at 0.025 Hz (half period 20 s) from y = 0, exact first-order response, τ = 1 s.
  const double tau = 1.0, a = std::exp(-kTs / tau);
  Record rec(
      12000,
      [](double t) { return std::fmod(std::floor(t / 20.0 + 1e-9), 2.0) == 0.0 ? 0.8 : -0.8; },
      [](double) { return 0.0; });
  for (std::size_t k = 1; k < rec.y.size(); ++k) {
    rec.y[k] = rec.r[k - 1] + (rec.y[k - 1] - rec.r[k - 1]) * a;
  }
  const auto edges = tras::metrics::splitEdges(rec.t, rec.r);
  ASSERT_EQ(edges.size(), 5u);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    EXPECT_NEAR(edges[i].t, 20.0 * static_cast<double>(i + 1), 1e-9);
    EXPECT_DOUBLE_EQ(edges[i].r_after, -edges[i].r_before);
    EXPECT_DOUBLE_EQ(std::abs(edges[i].r_after), 0.8);
  }
  const auto em = tras::metrics::edgeMetrics(rec.sig());
  ASSERT_EQ(em.edges.size(), 6u);  // the pending step at t = 0 and five edges
  for (const PlaneMetrics& m : em.edges) {
    EXPECT_TRUE(m.settled);
    EXPECT_NEAR(m.settling_time, tau * std::log(20.0), kTs);
    EXPECT_NEAR(m.rise_time, tau * std::log(9.0), kTs);
    EXPECT_NEAR(m.overshoot, 0.0, 1e-9);
    EXPECT_NEAR(m.duration, 20.0, 1e-9);
  }
  EXPECT_NEAR(em.edges[1].y_init, 0.8, 1e-12);
  EXPECT_NEAR(em.edges[1].y_ref, -0.8, 1e-12);
  EXPECT_TRUE(em.mean.valid && em.mean.settled && em.worst.settled);
  EXPECT_NEAR(em.mean.settling_time, tau * std::log(20.0), kTs);
  EXPECT_GE(em.worst.settling_time, em.mean.settling_time - 1e-12);
  // Total IAE ≈ τ·Σ|Δ| = 0.8 + 5·1.6 (left rectangle sum: factor 1 + Ts/(2τ)).
  EXPECT_NEAR(em.total.iae, 8.8, 0.01 * 8.8);
  double sum = 0.0;
  for (const PlaneMetrics& m : em.edges) sum += m.iae;
  EXPECT_NEAR(sum, em.total.iae, 1e-9);
}

TEST(Windows, DisturbanceRecovery) {
  // On a constant reference, a 0.2 deviation appears at t_d = 25 s and decays with τ = 0.5 s.
  const double tau = 0.5, td = 25.0;
  Record rec(
      4000, [](double) { return 0.5; },
      [&](double t) { return t < td - 1e-9 ? 0.5 : 0.5 + 0.2 * std::exp(-(t - td) / tau); });
  const auto d = tras::metrics::disturbanceMetrics(rec.sig(), td, 0.2);
  ASSERT_TRUE(d.valid) << d.failure;
  EXPECT_NEAR(d.peak_deviation, 0.2, 1e-12);
  EXPECT_NEAR(d.peak_time, 0.0, 1e-9);
  EXPECT_NEAR(d.band, 0.01, 1e-15);
  EXPECT_TRUE(d.recovered);
  EXPECT_NEAR(d.recovery_time, tau * std::log(20.0), kTs);
  EXPECT_NEAR(d.integrals.iae, 0.2 * tau, 0.02 * 0.2 * tau);
  EXPECT_NEAR(d.duration, 15.0, 1e-9);
  // Cut the window before recovery: not recovered, penalty = window duration.
  const auto cut = tras::metrics::disturbanceMetrics(rec.sig(), td, 0.2, {}, Window{0.0, 26.0});
  EXPECT_FALSE(cut.recovered);
  EXPECT_NEAR(cut.recovery_time, 1.0, 1e-9);
}

TEST(Penalties, NeverSettlingIsFinite) {
  Record rec(
      2001, [](double t) { return unitStep(t, 0.0); },
      [](double t) { return 1.0 - std::cos(2.0 * t) + 0.1 * std::sin(2.0 * t); });
  for (Settling conv : {Settling::Reference, Settling::MeasuredFinal}) {
    Options o;
    o.settling = conv;
    const PlaneMetrics m = tras::metrics::compute(rec.sig(), o);
    ASSERT_TRUE(m.valid) << m.failure;
    EXPECT_FALSE(m.settled);
    EXPECT_NEAR(m.settling_time, m.duration, 1e-12);
    const double f = tras::metrics::cost(m);
    EXPECT_TRUE(std::isfinite(f));
    EXPECT_NEAR(f, m.duration + m.overshoot, 1e-9);
  }
  // Never moving: not risen, RT = ST = D, OV = 0.
  Record flat(
      500, [](double) { return 1.0; }, [](double) { return 0.0; });
  const PlaneMetrics m = tras::metrics::compute(flat.sig());
  EXPECT_FALSE(m.risen);
  EXPECT_FALSE(m.settled);
  EXPECT_NEAR(m.rise_time, 5.0, 1e-9);
  EXPECT_NEAR(tras::metrics::cost(m), 5.0, 1e-9);
}

void expectAllZero(const PlaneMetrics& m) {
  for (double v : {m.rise_time, m.settling_time, m.overshoot, m.undershoot, m.peak, m.peak_time,
                   m.steady_state_error, m.iae, m.ise, m.itae, m.iac, m.tv, m.u_max, m.u_sat_max,
                   m.sat_fraction, m.duration}) {
    EXPECT_EQ(v, 0.0);
  }
}

TEST(Validity, NanRejectedWithFlag) {
  Record rec(
      300, [](double) { return 1.0; }, [](double t) { return 1.0 - std::exp(-t); });
  rec.y[100] = std::numeric_limits<double>::quiet_NaN();
  const PlaneMetrics m = tras::metrics::compute(rec.sig());
  EXPECT_FALSE(m.valid);
  EXPECT_FALSE(m.failure.empty());
  expectAllZero(m);
  EXPECT_EQ(tras::metrics::cost(m), 1e6);
  EXPECT_EQ(tras::metrics::cost(m, 123.0), 123.0);
  // NaN outside the window does not matter.
  EXPECT_TRUE(tras::metrics::compute(rec.sig(), {}, Window{1.5, 3.0}).valid);
  // Inf in the control signal, mismatched sizes, non-uniform time, bad options.
  rec.y[100] = 0.5;
  rec.u.assign(rec.t.size(), 0.0);
  rec.u[5] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(tras::metrics::compute(rec.sig()).valid);
  rec.u.resize(10);
  EXPECT_FALSE(tras::metrics::compute(rec.sig()).valid);
  rec.u.clear();
  rec.t[7] += 0.003;
  EXPECT_FALSE(tras::metrics::compute(rec.sig()).valid);
  rec.t[7] -= 0.003;
  Options o;
  o.settling_band = 0.0;
  EXPECT_FALSE(tras::metrics::compute(rec.sig(), o).valid);
  const auto d = tras::metrics::disturbanceMetrics(rec.sig(), std::nan(""), 0.2);
  EXPECT_FALSE(d.valid);
  const auto em = tras::metrics::edgeMetrics(rec.sig());  // no edges: pending step only
  EXPECT_EQ(em.edges.size(), 1u);
}

TEST(Validity, NonFiniteSampleNamedAndStepRangeEndsAtTheNextJump) {
  // The one pass over the window: a NaN anywhere in it is reported; outside it, it is not. The
  // first jump (t = 1) opens the step, the second (t = 3) ends its range.
  Record rec(
      501, [](double t) { return t < 1.0 - 1e-9 ? 0.0 : (t < 3.0 - 1e-9 ? 1.0 : 0.5); },
      [](double t) { return std::clamp(t - 1.0, 0.0, 1.0); });
  const PlaneMetrics m = tras::metrics::compute(rec.sig());
  ASSERT_TRUE(m.valid) << m.failure;
  EXPECT_NEAR(m.t0, 1.0, 1e-12);
  EXPECT_NEAR(m.duration, 2.0, 1e-9);  // [1, 3)
  rec.y[450] = std::numeric_limits<double>::quiet_NaN();
  const PlaneMetrics bad = tras::metrics::compute(rec.sig());
  EXPECT_FALSE(bad.valid);
  EXPECT_EQ(bad.failure, "non-finite sample (NaN or Inf) in the window");
  EXPECT_EQ(bad.iae, 0.0);
  EXPECT_TRUE(tras::metrics::compute(rec.sig(), {}, Window{0.0, 4.0}).valid);
}

}  // namespace
