// compute() against a straightforward reference kept here (one plain loop per definition of
// metrics.hpp, in the order the header states them), bit for bit, on random and edge-case
// signals: steps up and down, no step, pending steps, NaN and Inf samples, windows cutting the
// record, given steps, saturation, quantised outputs (ties at the peak), huge values.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "metrics/metrics.hpp"

namespace {

using namespace tras::metrics;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------------
// The reference.

bool finite(double x) {
  return std::isfinite(x);
}

PlaneMetrics fail(const std::string& why) {
  PlaneMetrics m;
  m.failure = why;
  return m;
}

double crossingAt(const std::vector<double>& t, const std::vector<double>& x, std::size_t k,
                  double L) {
  const double dx = x[k] - x[k - 1];
  if (dx == 0.0) return t[k];
  const double f = std::clamp((L - x[k - 1]) / dx, 0.0, 1.0);
  return t[k - 1] + f * (t[k] - t[k - 1]);
}

PlaneMetrics reference(const Signals& sg, const Options& o, const Window& w,
                       const std::optional<StepSpec>& step) {
  const std::vector<double> t(sg.t.begin(), sg.t.end()), r(sg.r.begin(), sg.r.end()),
      y(sg.y.begin(), sg.y.end());
  std::vector<double> u(sg.u.begin(), sg.u.end()), us(sg.u_sat.begin(), sg.u_sat.end());
  if (u.empty()) u = us;
  if (us.empty()) us = u;
  // Options.
  if (!(o.settling_band > 0.0 && o.settling_band < 1.0)) return fail("need 0 < settling_band < 1");
  if (!(o.rise_low >= 0.0 && o.rise_low < o.rise_high && o.rise_high <= 1.0)) {
    return fail("need 0 <= rise_low < rise_high <= 1");
  }
  if (!(o.tail_fraction > 0.0 && o.tail_fraction <= 1.0))
    return fail("need 0 < tail_fraction <= 1");
  if (!(o.settle_hold >= 0.0 && o.settle_hold < 1.0)) return fail("need 0 <= settle_hold < 1");
  if (!(o.edge_tol >= 0.0) || !(o.sat_tol >= 0.0)) return fail("need edge_tol, sat_tol >= 0");
  // Sizes and time.
  const std::size_t n = t.size();
  if (r.size() != n || y.size() != n) return fail("t, r and y differ in length");
  if (!u.empty() && (u.size() != n || us.size() != n)) {
    return fail("u or u_sat differs in length from t");
  }
  if (n < 2) return fail("fewer than two samples");
  const double ts = t[1] - t[0];
  for (double tk : t) {
    if (!finite(tk)) return fail("non-finite time sample");
  }
  if (!(ts > 0.0)) return fail("time is not increasing");
  for (std::size_t k = 1; k < n; ++k) {
    if (std::abs(t[k] - t[k - 1] - ts) > 1e-6 * ts) return fail("time is not uniformly sampled");
  }
  if (std::isnan(w.t_begin) || std::isnan(w.t_end)) return fail("window bound is NaN");
  // Window [ka, kb).
  const double eps = 1e-9 * ts;
  std::size_t ka = 0;
  while (ka < n && t[ka] < w.t_begin - eps) ++ka;
  std::size_t kb = ka;
  while (kb < n && t[kb] < w.t_end - eps) ++kb;
  if (kb - ka < 2) return fail("fewer than two samples in the window");
  for (std::size_t k = ka; k < kb; ++k) {
    bool ok = finite(r[k]) && finite(y[k]);
    if (!u.empty()) ok = ok && finite(u[k]) && finite(us[k]);
    if (!ok) return fail("non-finite sample (NaN or Inf) in the window");
  }
  if (step && !(finite(step->t0) && finite(step->y_init) && finite(step->amplitude))) {
    return fail("non-finite step specification");
  }
  PlaneMetrics m;
  m.valid = true;
  m.samples = kb - ka;
  // Integrals.
  double iae = 0.0, ise = 0.0, itae = 0.0, iac = 0.0, tv = 0.0;
  for (std::size_t k = ka; k < kb; ++k) iae += std::abs(r[k] - y[k]);
  for (std::size_t k = ka; k < kb; ++k) ise += (r[k] - y[k]) * (r[k] - y[k]);
  for (std::size_t k = ka; k < kb; ++k) itae += (t[k] - t[ka]) * std::abs(r[k] - y[k]);
  m.iae = iae * ts, m.ise = ise * ts, m.itae = itae * ts;
  if (!u.empty()) {
    const std::vector<double>& c = o.control == Control::Saturated ? us : u;
    for (std::size_t k = ka; k < kb; ++k) iac += std::abs(c[k]);
    for (std::size_t k = ka; k + 1 < kb; ++k) tv += std::abs(c[k + 1] - c[k]);
    double u_max = 0.0, u_sat_max = 0.0;
    std::size_t saturated = 0;
    for (std::size_t k = ka; k < kb; ++k) {
      u_max = std::max(u_max, std::abs(u[k]));
      u_sat_max = std::max(u_sat_max, std::abs(us[k]));
      if (std::abs(us[k] - u[k]) > o.sat_tol) ++saturated;
    }
    m.iac = iac * ts, m.tv = tv, m.u_max = u_max, m.u_sat_max = u_sat_max;
    m.sat_fraction = static_cast<double>(saturated) / static_cast<double>(m.samples);
  }
  // The step and its range [k0, k1).
  const auto jump = [&](std::size_t k) { return k >= 1 && std::abs(r[k] - r[k - 1]) > o.edge_tol; };
  std::size_t k0 = kb, k1 = kb;
  if (step) {
    k0 = ka;
    while (k0 < n && t[k0] < step->t0 - eps) ++k0;
    if (k0 >= kb) return fail("step time outside the window");
    m.has_step = true;
    m.t0 = step->t0, m.y_init = step->y_init, m.y_ref = step->y_init + step->amplitude;
  } else {
    for (std::size_t k = ka; k < kb; ++k) {
      if (jump(k) && finite(r[k - 1])) {
        k0 = k;
        break;
      }
    }
    if (k0 < kb) {
      for (k1 = k0 + 1; k1 < kb && !jump(k1);) ++k1;
      m.y_init = o.y_init_from_output ? y[k0] : r[k0 - 1];
    } else if (std::abs(r[ka] - y[ka]) > o.edge_tol) {
      k0 = ka;
      m.y_init = y[k0];
    }
    if (k0 < kb) {
      m.has_step = true;
      m.t0 = t[k0], m.y_ref = r[k0];
    }
  }
  if (!m.has_step) return m;
  // Step response.
  const std::size_t len = k1 - k0;
  const auto tail = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::lround(o.tail_fraction * static_cast<double>(len))), 1, len);
  double ess = 0.0, ytail = 0.0;
  for (std::size_t k = k1 - tail; k < k1; ++k) ess += r[k] - y[k];
  for (std::size_t k = k1 - tail; k < k1; ++k) ytail += y[k];
  m.steady_state_error = ess / static_cast<double>(tail);
  m.duration = t[k1 - 1] + ts - m.t0;
  m.y_final = o.settling == Settling::Reference         ? m.y_ref
              : o.final_value == FinalValue::LastSample ? y[k1 - 1]
                                                        : ytail / static_cast<double>(tail);
  const double delta = m.y_final - m.y_init;
  m.rise_time = m.settling_time = m.duration;
  if (!(std::abs(delta) > 1e-12 * std::max({1.0, std::abs(m.y_init), std::abs(m.y_final)}))) {
    m.peak = y[k0];
    return m;
  }
  const double s = delta > 0.0 ? 1.0 : -1.0;
  std::size_t kp = k0;
  double over = 0.0, under = 0.0;
  for (std::size_t k = k0; k < k1; ++k) {
    if (s * (y[k] - m.y_init) > s * (y[kp] - m.y_init)) kp = k;
    over = std::max(over, s * (y[k] - m.y_final));
    under = std::max(under, -s * (y[k] - m.y_init));
  }
  m.peak = y[kp], m.peak_time = t[kp] - m.t0;
  m.overshoot = 100.0 * over / std::abs(delta);
  m.undershoot = 100.0 * under / std::abs(delta);
  const double lo = m.y_init + o.rise_low * delta, hi = m.y_init + o.rise_high * delta;
  std::size_t klo = k0;
  while (klo < k1 && s * (y[klo] - lo) < 0.0) ++klo;
  std::size_t khi = klo;
  while (khi < k1 && s * (y[khi] - hi) < 0.0) ++khi;
  if (khi < k1) {
    const double t_lo = klo == k0 ? t[klo] : crossingAt(t, y, klo, lo);
    const double t_hi = khi == k0 ? t[khi] : crossingAt(t, y, khi, hi);
    m.risen = true;
    m.rise_time = t_hi - t_lo;
  }
  const double band = o.settling_band * std::abs(delta);
  std::size_t last_out = k1;  // last sample out of band, k1 if none
  for (std::size_t k = k0; k < k1; ++k) {
    if (!(std::abs(y[k] - m.y_final) <= band)) last_out = k;
  }
  if (last_out == k1) {
    m.settled = true;
    m.settling_time = 0.0;
  } else if (last_out + 1 < k1) {
    const double edge = m.y_final + (y[last_out] > m.y_final ? band : -band);
    const double entry = crossingAt(t, y, last_out + 1, edge);
    if ((m.t0 + m.duration) - entry >= o.settle_hold * m.duration) {
      m.settled = true;
      m.settling_time = std::max(0.0, entry - m.t0);
    }
  }
  return m;
}

// ---------------------------------------------------------------------------------------------
// Comparison, bit for bit.

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

void expectSame(const PlaneMetrics& a, const PlaneMetrics& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.failure, b.failure);
  EXPECT_EQ(a.has_step, b.has_step);
  EXPECT_EQ(a.risen, b.risen);
  EXPECT_EQ(a.settled, b.settled);
  EXPECT_EQ(a.samples, b.samples);
  const std::pair<const char*, double PlaneMetrics::*> fields[] = {
      {"t0", &PlaneMetrics::t0},
      {"y_init", &PlaneMetrics::y_init},
      {"y_ref", &PlaneMetrics::y_ref},
      {"y_final", &PlaneMetrics::y_final},
      {"duration", &PlaneMetrics::duration},
      {"rise_time", &PlaneMetrics::rise_time},
      {"settling_time", &PlaneMetrics::settling_time},
      {"overshoot", &PlaneMetrics::overshoot},
      {"undershoot", &PlaneMetrics::undershoot},
      {"peak", &PlaneMetrics::peak},
      {"peak_time", &PlaneMetrics::peak_time},
      {"steady_state_error", &PlaneMetrics::steady_state_error},
      {"iae", &PlaneMetrics::iae},
      {"ise", &PlaneMetrics::ise},
      {"itae", &PlaneMetrics::itae},
      {"iac", &PlaneMetrics::iac},
      {"tv", &PlaneMetrics::tv},
      {"u_max", &PlaneMetrics::u_max},
      {"u_sat_max", &PlaneMetrics::u_sat_max},
      {"sat_fraction", &PlaneMetrics::sat_fraction}};
  for (const auto& [name, f] : fields) {
    EXPECT_EQ(bits(a.*f), bits(b.*f)) << name << ": " << a.*f << " vs " << b.*f;
  }
}

struct Case {
  std::vector<double> t, r, y, u, us;
  Options o;
  Window w;
  std::optional<StepSpec> step;
  Signals sig() const { return {t, r, y, u, us}; }
};

void check(const Case& c, const std::string& what) {
  expectSame(compute(c.sig(), c.o, c.w, c.step), reference(c.sig(), c.o, c.w, c.step), what);
}

/// A first-order response of time constant tau (samples) to r from y0, quantised to q (0: not).
std::vector<double> respond(const std::vector<double>& r, double y0, double tau, double q,
                            double overshoot) {
  std::vector<double> y(r.size());
  double x = y0, v = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    y[k] = q > 0.0 ? q * std::round(x / q) : x;
    // A second-order pull (overshoot > 0) or a first-order lag.
    v = overshoot * v + (r[k] - x) / tau;
    x += v;
  }
  return y;
}

Case randomCase(std::mt19937_64& g) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const auto pick = [&](int n) { return static_cast<int>(g() % static_cast<unsigned>(n)); };
  Case c;
  const std::size_t n = 2 + static_cast<std::size_t>(pick(6) == 0 ? pick(6) : pick(400));
  const double ts = pick(3) == 0 ? 0.01 : 1e-3 * (1 + pick(50));
  const double t_start = pick(3) == 0 ? 0.0 : U(g) * 10.0;
  for (std::size_t k = 0; k < n; ++k) c.t.push_back(t_start + static_cast<double>(k) * ts);
  // Reference: piecewise constant, 0 to 3 jumps, up or down, sometimes at the first sample.
  const double scale = pick(8) == 0 ? 1e6 : 1.0;
  const double offset = pick(5) == 0 ? scale * (U(g) - 0.5) * 4.0 : 0.0;
  double level = offset + scale * (U(g) - 0.5);
  std::vector<std::size_t> at;
  for (int j = pick(4); j > 0; --j)
    at.push_back(static_cast<std::size_t>(pick(static_cast<int>(n))));
  std::sort(at.begin(), at.end());
  for (std::size_t k = 0, j = 0; k < n; ++k) {
    while (j < at.size() && at[j] == k) {
      level = pick(6) == 0 ? level : offset + scale * (U(g) - 0.5) * 2.0;
      ++j;
    }
    c.r.push_back(level);
  }
  const double q = pick(3) == 0 ? scale * 1e-3 * (1 + pick(10)) : 0.0;
  const double y0 = pick(3) == 0 ? c.r[0] : offset + scale * (U(g) - 0.5);
  c.y = respond(c.r, y0, 1.0 + U(g) * 30.0, q, pick(2) ? 0.0 : 0.5 + 0.45 * U(g));
  if (pick(4) == 0) {
    for (double& v : c.y) v += scale * 1e-3 * (U(g) - 0.5);
  }
  if (pick(10) == 0) c.y.assign(n, c.y[0]);  // no motion
  if (pick(10) == 0) c.y = c.r;              // perfect tracking
  // Control: none, both, only u, only u_sat; saturation at a random limit.
  const int ctl = pick(4);
  if (ctl != 0) {
    const double lim = 0.2 + U(g);
    std::vector<double> u(n), us(n);
    for (std::size_t k = 0; k < n; ++k) {
      u[k] = (c.r[k] - c.y[k]) / scale * 3.0 + 0.1 * (U(g) - 0.5);
      us[k] = std::clamp(u[k], -lim, lim);
    }
    if (ctl != 3) c.u = u;
    if (ctl != 2) c.us = us;
  }
  // Options.
  if (pick(2)) c.o.settling = Settling::MeasuredFinal;
  if (pick(2)) c.o.final_value = FinalValue::TailMean;
  if (pick(2)) c.o.settling_band = pick(2) ? 0.02 : 0.001 + 0.3 * U(g);
  if (pick(3) == 0) c.o.rise_low = 0.3 * U(g), c.o.rise_high = 0.5 + 0.5 * U(g);
  if (pick(3) == 0) c.o.tail_fraction = 0.01 + 0.99 * U(g);
  if (pick(3) == 0) c.o.settle_hold = 0.5 * U(g);
  if (pick(4) == 0) c.o.edge_tol = pick(2) ? 0.0 : scale * U(g);
  if (pick(4) == 0) c.o.sat_tol = pick(2) ? 0.0 : 0.1 * U(g);
  if (pick(3) == 0) c.o.y_init_from_output = true;
  if (pick(2)) c.o.control = Control::Unsaturated;
  if (pick(20) == 0) c.o.settling_band = 0.0;  // invalid options
  // Window: default, or cutting the record at either end.
  const double span = static_cast<double>(n) * ts;
  if (pick(2)) c.w.t_begin = t_start + span * (U(g) - 0.1);
  if (pick(2)) c.w.t_end = t_start + span * (U(g) * 1.2);
  // A given step, sometimes outside the window.
  if (pick(5) == 0) {
    c.step = StepSpec{t_start + span * (U(g) * 1.1 - 0.05), c.y[0], scale * (U(g) - 0.5) * 2.0};
  }
  // Non-finite or huge samples, anywhere.
  if (pick(6) == 0) {
    std::vector<double>* sigs[] = {&c.r, &c.y, &c.u, &c.us, &c.t};
    std::vector<double>& v = *sigs[pick(pick(8) == 0 ? 5 : 4)];
    if (!v.empty()) {
      const double bad[] = {kNaN, kInf, -kInf, 1e308, -1e308};
      v[static_cast<std::size_t>(pick(static_cast<int>(v.size())))] = bad[pick(5)];
    }
  }
  if (pick(40) == 0) c.t[static_cast<std::size_t>(pick(static_cast<int>(n)))] += ts * 0.01;
  if (pick(60) == 0) c.y.pop_back();
  return c;
}

TEST(ComputeReference, RandomSignalsBitForBit) {
  std::mt19937_64 g(20261215);
  int valid = 0, steps = 0;
  for (int i = 0; i < 4000; ++i) {
    const Case c = randomCase(g);
    check(c, "random case " + std::to_string(i));
    const PlaneMetrics m = compute(c.sig(), c.o, c.w, c.step);
    valid += m.valid ? 1 : 0;
    steps += m.has_step ? 1 : 0;
    if (HasFailure()) break;
  }
  // The generator covers both sides of the validity and step tests.
  EXPECT_GT(valid, 2500);
  EXPECT_GT(steps, 2000);
  EXPECT_LT(valid, 4000);
}

/// Plane b on plane a's time (b's signals cut or held at their last value), the control
/// signals present in both or neither; then computePair against compute() of each plane.
void checkPair(const Case& a, Case b, const std::string& what) {
  const std::size_t n = a.t.size();
  for (std::vector<double>* v : {&b.r, &b.y, &b.u, &b.us}) {
    if (!v->empty()) v->resize(n, v->back());
  }
  b.t = a.t;
  const auto same = [&](std::vector<double>& vb, const std::vector<double>& va) {
    if (va.empty()) vb.clear();
    if (!va.empty() && vb.empty()) vb.assign(n, 0.25);
  };
  same(b.u, a.u);
  same(b.us, a.us);
  if (b.u.size() != a.u.size() || b.us.size() != a.us.size()) return;  // a has a bad size
  const auto weave = [&](const std::vector<double>& x0, const std::vector<double>& x1) {
    std::vector<double> w;
    if (x0.size() != n || x1.size() != n) return w;
    for (std::size_t k = 0; k < n; ++k) w.push_back(x0[k]), w.push_back(x1[k]);
    return w;
  };
  const std::vector<double> r = weave(a.r, b.r), y = weave(a.y, b.y), u = weave(a.u, b.u),
                            us = weave(a.us, b.us);
  if (r.size() != 2 * n || y.size() != 2 * n) return;
  PairScratch scratch;
  const auto pm = computePair(PairSignals{a.t, r, y, u, us}, a.o, scratch);
  expectSame(pm[0], compute(a.sig(), a.o), what + ", plane 0");
  expectSame(pm[1], compute(b.sig(), a.o), what + ", plane 1");
}

TEST(ComputeReference, PairEqualsTwoComputes) {
  std::mt19937_64 g(15);
  int valid = 0;
  for (int i = 0; i < 3000; ++i) {
    Case a = randomCase(g);
    a.w = {}, a.step.reset();
    const Case b = randomCase(g);
    checkPair(a, b, "pair " + std::to_string(i));
    valid += compute(a.sig(), a.o).valid ? 1 : 0;
    if (HasFailure()) break;
  }
  EXPECT_GT(valid, 2000);
}

/// n samples at Ts = 0.01 of a step r from r0 to r1 at sample ks (0: pending), y lagging.
Case stepCase(std::size_t n, std::size_t ks, double r0, double r1, double y0, double tau) {
  Case c;
  for (std::size_t k = 0; k < n; ++k) {
    c.t.push_back(0.01 * static_cast<double>(k));
    c.r.push_back(k < ks ? r0 : r1);
  }
  c.y = respond(c.r, y0, tau, 0.0, 0.6);
  for (std::size_t k = 0; k < n; ++k) {
    c.u.push_back(2.0 * (c.r[k] - c.y[k]));
    c.us.push_back(std::clamp(c.u.back(), -0.5, 0.5));
  }
  return c;
}

TEST(ComputeReference, EdgeCasesBitForBit) {
  // The campaign's shape: 3001 samples, a pending step from rest, saturating control.
  check(stepCase(3001, 0, 0.8, 0.8, 0.0, 40.0), "pending step up");
  check(stepCase(3001, 0, -0.3, -0.3, 0.0, 20.0), "pending step down");
  check(stepCase(3001, 100, 0.0, 0.8, 0.0, 40.0), "step up at 1 s");
  check(stepCase(3001, 100, 0.8, -0.4, 0.8, 10.0), "step down at 1 s");
  check(stepCase(3001, 0, 0.0, 0.0, 0.0, 10.0), "no step, at rest");
  checkPair(stepCase(3001, 0, 0.8, 0.8, 0.0, 40.0), stepCase(3001, 0, 0.3, 0.3, 0.0, 20.0),
            "campaign pair");
  checkPair(stepCase(3001, 100, 0.0, 0.8, 0.0, 40.0), stepCase(3001, 0, -0.3, -0.3, 0.0, 9.0),
            "pair, one step at 1 s");
  Case two = stepCase(1000, 200, 0.0, 1.0, 0.0, 15.0);
  for (std::size_t k = 600; k < two.r.size(); ++k) two.r[k] = 0.25;
  check(two, "two jumps: the range ends at the second");
  // Windows cutting the record: the first jump exactly at ka, between samples, after kb.
  for (double tb : {0.0, 0.995, 1.0, 1.005, 2.0, 29.0}) {
    for (double te : {1.0, 1.02, 5.0, 30.0, 40.0}) {
      Case c = stepCase(3001, 100, 0.0, 0.8, 0.0, 40.0);
      c.w = {tb, te};
      check(c, "window [" + std::to_string(tb) + ", " + std::to_string(te) + ")");
    }
  }
  // A NaN or Inf sample in each signal, inside and outside the window; a NaN just before it.
  for (int which = 0; which < 4; ++which) {
    for (std::size_t at : {0u, 1u, 99u, 100u, 1500u, 3000u}) {
      for (double bad : {kNaN, kInf, -kInf}) {
        Case c = stepCase(3001, 100, 0.0, 0.8, 0.0, 40.0);
        std::vector<double>* v[] = {&c.r, &c.y, &c.u, &c.us};
        (*v[which])[at] = bad;
        check(c, "bad sample " + std::to_string(which) + " at " + std::to_string(at));
        c.w = {1.0, 20.0};
        check(c, "bad sample, windowed, " + std::to_string(which) + " at " + std::to_string(at));
      }
    }
  }
  // Overflowing sums with finite samples: valid, with infinite integrals.
  Case huge = stepCase(300, 10, 0.0, 1e308, 0.0, 5.0);
  huge.y.assign(huge.y.size(), -1e308);
  huge.u.assign(huge.u.size(), 1e308);
  huge.us.assign(huge.us.size(), -1e308);
  check(huge, "overflow");
  // Quantised output: the peak is held for several samples (first one counts); a large offset
  // makes several outputs round to the same distance from y_init.
  Case quant = stepCase(3001, 0, 0.8, 0.8, 0.0, 40.0);
  for (double& v : quant.y) v = std::round(v * 4096.0) / 4096.0;
  check(quant, "quantised output");
  Case offset = stepCase(3001, 100, -0.4, 0.4, -0.4, 30.0);
  for (double& v : offset.y) v = 0.4 + (v - 0.4) * 1e-13;
  check(offset, "output within ulps of the reference");
  Case given = stepCase(3001, 0, 0.8, 0.8, 0.0, 40.0);
  given.step = StepSpec{0.5, 0.1, 0.7};
  check(given, "given step");
  // Saturation only, unsaturated control signal chosen, the two shortest records.
  Case unsat = stepCase(3001, 0, 0.8, 0.8, 0.0, 40.0);
  unsat.o.control = Control::Unsaturated;
  check(unsat, "unsaturated control");
  for (std::size_t n : {2u, 3u, 4u, 5u}) {
    check(stepCase(n, 1, 0.0, 1.0, 0.0, 2.0), "short record " + std::to_string(n));
    check(stepCase(n, 0, 1.0, 1.0, 0.0, 2.0), "short pending record " + std::to_string(n));
  }
}

}  // namespace
