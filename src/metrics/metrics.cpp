// Step, tracking and control-effort metrics; the definitions are documented in metrics.hpp.
#include "metrics/metrics.hpp"

#include "metrics/scan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

namespace tras::metrics {
namespace {

/// The checked signals and the window's sample range [ka, kb).
struct Prepared {
  std::string failure;  ///< Empty when the signals are usable.
  double ts = 0.0;
  double eps = 0.0;  ///< Time tolerance for window and step boundaries.
  std::size_t ka = 0, kb = 0;
  std::span<const double> u, us;  ///< Control signals (empty, or full length).
};

/// All of x[a, b) finite. A reduction without an early exit (the usual case is all finite, and
/// the compiler can vectorise it).
bool finiteRange(std::span<const double> x, std::size_t a, std::size_t b) {
  constexpr double kMax = std::numeric_limits<double>::max();
  bool ok = true;
  for (std::size_t k = a; k < b; ++k) ok &= std::abs(x[k]) <= kMax;  // false for NaN and +-inf
  return ok;
}

/// First index k ≥ from with t_k ≥ time − eps.
std::size_t indexAt(std::span<const double> t, double time, double eps, std::size_t from = 0) {
  std::size_t k = from;
  while (k < t.size() && t[k] < time - eps) ++k;
  return k;
}

/// The checks below, in this order (the first that fails is reported): sizes, two samples, a
/// finite time, an increasing time, a uniform time, a window bound that is not NaN, two samples
/// in the window, finite samples in the window (unless check_samples = false: compute() checks
/// them in its pass over the window). The time checks share one pass.
Prepared prepare(const Signals& s, const Window& w, bool check_samples = true) {
  Prepared p;
  const std::size_t n = s.t.size();
  if (s.r.size() != n || s.y.size() != n) {
    p.failure = "t, r and y differ in length";
    return p;
  }
  p.u = s.u.empty() ? s.u_sat : s.u;
  p.us = s.u_sat.empty() ? s.u : s.u_sat;
  if (!p.u.empty() && (p.u.size() != n || p.us.size() != n)) {
    p.failure = "u or u_sat differs in length from t";
    return p;
  }
  if (n < 2) {
    p.failure = "fewer than two samples";
    return p;
  }
  p.ts = s.t[1] - s.t[0];
  const double tol = 1e-6 * p.ts;
  // One reduction decides the usual case (scan::uniform also fails on a non-finite t); only a
  // record that fails it is checked again, check by check, for the message.
  if (!(p.ts > 0.0 && scan::uniform(s.t.data(), n, p.ts, tol))) {
    constexpr double kMax = std::numeric_limits<double>::max();
    bool finite = std::abs(s.t[0]) <= kMax, uniform = true;
    for (std::size_t k = 1; k < n; ++k) {
      finite &= std::abs(s.t[k]) <= kMax;
      uniform &= !(std::abs(s.t[k] - s.t[k - 1] - p.ts) > tol);
    }
    if (!finite) {
      p.failure = "non-finite time sample";
      return p;
    }
    if (!(p.ts > 0.0)) {
      p.failure = "time is not increasing";
      return p;
    }
    if (!uniform) {
      p.failure = "time is not uniformly sampled";
      return p;
    }
  }
  if (std::isnan(w.t_begin) || std::isnan(w.t_end)) {
    p.failure = "window bound is NaN";
    return p;
  }
  p.eps = 1e-9 * p.ts;
  // Unbounded ends (the default window) need no search: every t_k is finite here.
  p.ka = w.t_begin == -std::numeric_limits<double>::infinity() ? 0 : indexAt(s.t, w.t_begin, p.eps);
  p.kb =
      w.t_end == std::numeric_limits<double>::infinity() ? n : indexAt(s.t, w.t_end, p.eps, p.ka);
  if (p.kb - p.ka < 2) {
    p.failure = "fewer than two samples in the window";
    return p;
  }
  if (!check_samples) return p;
  bool window_finite = finiteRange(s.r, p.ka, p.kb) && finiteRange(s.y, p.ka, p.kb);
  if (window_finite && !p.u.empty())
    window_finite = finiteRange(p.u, p.ka, p.kb) && finiteRange(p.us, p.ka, p.kb);
  if (!window_finite) {
    p.failure = "non-finite sample (NaN or Inf) in the window";
    return p;
  }
  return p;
}

std::string checkOptions(const Options& o) {
  if (!(o.settling_band > 0.0 && o.settling_band < 1.0)) return "need 0 < settling_band < 1";
  if (!(o.rise_low >= 0.0 && o.rise_low < o.rise_high && o.rise_high <= 1.0)) {
    return "need 0 <= rise_low < rise_high <= 1";
  }
  if (!(o.tail_fraction > 0.0 && o.tail_fraction <= 1.0)) return "need 0 < tail_fraction <= 1";
  if (!(o.settle_hold >= 0.0 && o.settle_hold < 1.0)) return "need 0 <= settle_hold < 1";
  if (!(o.edge_tol >= 0.0) || !(o.sat_tol >= 0.0)) return "need edge_tol, sat_tol >= 0";
  return {};
}

bool isJump(std::span<const double> r, std::size_t k, double tol) {
  return k >= 1 && std::abs(r[k] - r[k - 1]) > tol;  // false for NaN
}

/// Time at which the line through samples k−1 and k reaches level L (x_{k−1} short of L).
double crossing(std::span<const double> t, std::span<const double> x, std::size_t k, double L) {
  const double dx = x[k] - x[k - 1];
  if (dx == 0.0) return t[k];
  const double f = std::clamp((L - x[k - 1]) / dx, 0.0, 1.0);
  return t[k - 1] + f * (t[k] - t[k - 1]);
}

/// Entry into the band |x − centre| ≤ band for good over [k0, k1): time of entry (−1 if never
/// out of band), or NaN if the last sample is out of band.
double entryTime(std::span<const double> t, std::span<const double> x, double centre, double band,
                 std::size_t k0, std::size_t k1) {
  const std::size_t k = scan::bandStart(x.data(), k0, k1, centre, band);
  if (k == k0) return -1.0;  // never out of band
  if (k == k1) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t last = k - 1;  // last sample out of band; k is in band
  const double edge = centre + (x[last] > centre ? band : -band);
  return crossing(t, x, k, edge);
}

/// The integrals over the window (the sums in the order of the definitions in the header) and
/// whether every sample of the window is finite.
void setIntegrals(const scan::Integrals& in, const Prepared& p, bool control, PlaneMetrics& m) {
  m.samples = p.kb - p.ka;
  m.iae = in.iae * p.ts, m.ise = in.ise * p.ts, m.itae = in.itae * p.ts;
  if (control) {
    m.iac = in.iac * p.ts, m.tv = in.tv, m.u_max = in.u_max, m.u_sat_max = in.u_sat_max;
    m.sat_fraction = static_cast<double>(in.saturated) / static_cast<double>(m.samples);
  }
}

bool integrals(const Signals& s, const Prepared& p, const Options& o, PlaneMetrics& m,
               double& jump_max) {
  const bool control = !p.u.empty();
  const std::span<const double> c = o.control == Control::Saturated ? p.us : p.u;
  const scan::Integrals in = scan::integrals(
      s.t.data(), s.r.data(), s.y.data(), control ? p.u.data() : nullptr,
      control ? p.us.data() : nullptr, control ? c.data() : nullptr, p.ka, p.kb, o.sat_tol);
  if (in.maybe_nonfinite) {
    bool finite = finiteRange(s.r, p.ka, p.kb) && finiteRange(s.y, p.ka, p.kb);
    if (finite && control) finite = finiteRange(p.u, p.ka, p.kb) && finiteRange(p.us, p.ka, p.kb);
    if (!finite) return false;
  }
  setIntegrals(in, p, control, m);
  jump_max = in.jump_max;
  return true;
}

/// The first jump k0 of r in [ka, kb) with a finite r before it and the next jump k1 after it
/// (kb: none).
void findJumps(std::span<const double> r, std::size_t ka, std::size_t kb, double tol,
               std::size_t& k0, std::size_t& k1) {
  std::size_t k = ka;
  while (k < kb && !(isJump(r, k, tol) && std::isfinite(r[k - 1]))) ++k;
  k0 = k;
  if (k < kb) ++k;
  while (k < kb && !isJump(r, k, tol)) ++k;
  k1 = k;
}

/// Step-response fields over the step range [k0, k1) (k1 − k0 ≥ 1).
void stepResponse(const Signals& s, const Prepared& p, const Options& o, std::size_t k0,
                  std::size_t k1, PlaneMetrics& m) {
  const std::span<const double> t = s.t, y = s.y;
  const std::size_t n = k1 - k0;
  const std::size_t tail = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::lround(o.tail_fraction * static_cast<double>(n))), 1, n);
  double ess = 0.0, ytail = 0.0;
  for (std::size_t k = k1 - tail; k < k1; ++k) {
    ess += s.r[k] - y[k];
    ytail += y[k];
  }
  m.steady_state_error = ess / static_cast<double>(tail);
  m.duration = t[k1 - 1] + p.ts - m.t0;
  if (o.settling == Settling::Reference) {
    m.y_final = m.y_ref;
  } else {
    m.y_final =
        o.final_value == FinalValue::LastSample ? y[k1 - 1] : ytail / static_cast<double>(tail);
  }
  const double delta = m.y_final - m.y_init;
  m.rise_time = m.settling_time = m.duration;  // penalties until shown otherwise
  const double scale = std::max({1.0, std::abs(m.y_init), std::abs(m.y_final)});
  if (!(std::abs(delta) > 1e-12 * scale)) {  // no motion to measure against
    m.peak = y[k0];
    return;
  }
  const double sg = delta > 0.0 ? 1.0 : -1.0;

  // Peak, overshoot, undershoot. Rounding is monotone, so max_k (y_k − c) = max_k y_k − c (as
  // rounded); the peak is the first sample whose s·(y_k − y_init) is that extreme.
  const double y_init = m.y_init, y_final = m.y_final;
  double y_lo = 0.0, y_hi = 0.0;
  scan::minMax(y.data(), k0, k1, y_lo, y_hi);
  const double y_top = sg > 0.0 ? y_hi : y_lo;  // the extreme in the step direction
  const double y_bottom = sg > 0.0 ? y_lo : y_hi;
  const double over = std::max(0.0, sg * (y_top - y_final));
  const double under = std::max(0.0, -sg * (y_bottom - y_init));
  const std::size_t kp = scan::firstDifference(y.data(), k0, k1, y_init, y_top - y_init);
  m.peak = y[kp];
  m.peak_time = t[kp] - m.t0;
  m.overshoot = 100.0 * over / std::abs(delta);
  m.undershoot = 100.0 * under / std::abs(delta);

  // Rise time: first crossings of the two levels.
  const double lo = m.y_init + o.rise_low * delta, hi = m.y_init + o.rise_high * delta;
  std::size_t k = k0;
  while (k < k1 && sg * (y[k] - lo) < 0.0) ++k;
  if (k < k1) {
    const double t_lo = k == k0 ? t[k] : crossing(t, y, k, lo);
    while (k < k1 && sg * (y[k] - hi) < 0.0) ++k;
    if (k < k1) {
      const double t_hi = k == k0 ? t[k] : crossing(t, y, k, hi);
      m.risen = true;
      m.rise_time = t_hi - t_lo;
    }
  }

  // Settling time.
  const double entry = entryTime(t, y, m.y_final, o.settling_band * std::abs(delta), k0, k1);
  if (entry < 0.0) {
    m.settled = true;
    m.settling_time = 0.0;
  } else if (std::isfinite(entry) && (m.t0 + m.duration) - entry >= o.settle_hold * m.duration) {
    m.settled = true;
    m.settling_time = std::max(0.0, entry - m.t0);
  }
}

PlaneMetrics failed(std::string why) {
  PlaneMetrics m;
  m.failure = std::move(why);
  return m;
}

/// compute() after the integrals (m holds them; every sample of the window is finite): the step
/// and its response.
PlaneMetrics finish(const Signals& s, const Prepared& p, const Options& o,
                    const std::optional<StepSpec>& step, PlaneMetrics m, double jump_max) {
  if (step &&
      !(std::isfinite(step->t0) && std::isfinite(step->y_init) && std::isfinite(step->amplitude))) {
    return failed("non-finite step specification");
  }
  m.valid = true;

  std::size_t k0 = p.kb, k1 = p.kb;
  if (step) {
    k0 = indexAt(s.t, step->t0, p.eps, p.ka);
    if (k0 >= p.kb) {
      return failed("step time outside the window");
    }
    m.has_step = true;
    m.t0 = step->t0;
    m.y_init = step->y_init;
    m.y_ref = step->y_init + step->amplitude;
  } else {
    // The first jump with a finite r before it. Inside the window r is finite: the integrals'
    // largest |r_k − r_{k−1}| over ka < k < kb rules out a jump there, ka is tested here.
    k1 = p.kb;
    if (jump_max > o.edge_tol || isJump(s.r, p.ka, o.edge_tol)) {
      findJumps(s.r, p.ka, p.kb, o.edge_tol, k0, k1);
    }
    const bool found = k0 < p.kb;
    if (found) {
      m.y_init = o.y_init_from_output ? s.y[k0] : s.r[k0 - 1];
    } else if (std::abs(s.r[p.ka] - s.y[p.ka]) > o.edge_tol) {
      k0 = p.ka;  // the window opens on a pending step
      m.y_init = s.y[k0];
    }
    if (k0 < p.kb) {
      m.has_step = true;
      m.t0 = s.t[k0];
      m.y_ref = s.r[k0];
      // The step range ends at the next jump. A pending step has none: there is no jump in the
      // window (r is finite in it, so none was skipped).
      if (!found) k1 = p.kb;
    }
  }
  if (m.has_step) stepResponse(s, p, o, k0, k1, m);
  return m;
}

}  // namespace

PlaneMetrics compute(const Signals& s, const Options& o, const Window& w,
                     const std::optional<StepSpec>& step) {
  if (std::string why = checkOptions(o); !why.empty()) return failed(why);
  const Prepared p = prepare(s, w, /*check_samples=*/false);
  if (!p.failure.empty()) return failed(p.failure);
  PlaneMetrics m;
  double jump_max = 0.0;
  if (!integrals(s, p, o, m, jump_max)) {
    return failed("non-finite sample (NaN or Inf) in the window");
  }
  return finish(s, p, o, step, std::move(m), jump_max);
}

std::array<PlaneMetrics, 2> computePair(const PairSignals& s, const Options& o,
                                        PairScratch& scratch) {
  const auto both = [](const PlaneMetrics& m) { return std::array<PlaneMetrics, 2>{m, m}; };
  if (std::string why = checkOptions(o); !why.empty()) return both(failed(why));
  const std::size_t n = s.t.size();
  if (s.r.size() != 2 * n || s.y.size() != 2 * n) {
    return both(failed("t, r and y differ in length"));
  }
  const std::span<const double> u = s.u.empty() ? s.u_sat : s.u;
  const std::span<const double> us = s.u_sat.empty() ? s.u : s.u_sat;
  const bool control = !u.empty();
  if (control && (u.size() != 2 * n || us.size() != 2 * n)) {
    return both(failed("u or u_sat differs in length from t"));
  }
  // The time checks and the (whole-record) window, shared by the planes.
  const Prepared p = prepare(Signals{s.t, s.t, s.t, {}, {}}, Window{}, /*check_samples=*/false);
  if (!p.failure.empty()) return both(failed(p.failure));
  const double* c = control ? (o.control == Control::Saturated ? us : u).data() : nullptr;
  const std::array<scan::Integrals, 2> in =
      scan::integralsPair(s.t.data(), s.r.data(), s.y.data(), control ? u.data() : nullptr,
                          control ? us.data() : nullptr, c, n, o.sat_tol);
  scratch.r.resize(n);
  scratch.y.resize(n);
  std::array<PlaneMetrics, 2> out;
  for (std::size_t j = 0; j < 2; ++j) {
    const auto finite = [&](std::span<const double> x) {
      bool ok = true;
      for (std::size_t k = j; k < 2 * n; k += 2) ok &= std::isfinite(x[k]);
      return ok;
    };
    if (in[j].maybe_nonfinite &&
        !(finite(s.r) && finite(s.y) && (!control || (finite(u) && finite(us))))) {
      out[j] = failed("non-finite sample (NaN or Inf) in the window");
      continue;
    }
    PlaneMetrics m;
    setIntegrals(in[j], p, control, m);
    for (std::size_t k = 0; k < n; ++k)
      scratch.r[k] = s.r[2 * k + j], scratch.y[k] = s.y[2 * k + j];
    out[j] = finish(Signals{s.t, scratch.r, scratch.y, {}, {}}, p, o, std::nullopt, std::move(m),
                    in[j].jump_max);
  }
  return out;
}

std::vector<Edge> splitEdges(std::span<const double> t, std::span<const double> r, double tol) {
  std::vector<Edge> edges;
  const std::size_t n = std::min(t.size(), r.size());
  for (std::size_t k = 1; k < n; ++k) {
    if (isJump(r, k, tol)) edges.push_back({k, t[k], r[k - 1], r[k]});
  }
  return edges;
}

namespace {

using Field = double PlaneMetrics::*;
constexpr std::array<Field, 15> kMetricFields = {&PlaneMetrics::rise_time,
                                                 &PlaneMetrics::settling_time,
                                                 &PlaneMetrics::overshoot,
                                                 &PlaneMetrics::undershoot,
                                                 &PlaneMetrics::peak,
                                                 &PlaneMetrics::peak_time,
                                                 &PlaneMetrics::steady_state_error,
                                                 &PlaneMetrics::iae,
                                                 &PlaneMetrics::ise,
                                                 &PlaneMetrics::itae,
                                                 &PlaneMetrics::iac,
                                                 &PlaneMetrics::tv,
                                                 &PlaneMetrics::u_max,
                                                 &PlaneMetrics::u_sat_max,
                                                 &PlaneMetrics::sat_fraction};

}  // namespace

EdgeMetrics edgeMetrics(const Signals& s, const Options& o, const Window& w) {
  EdgeMetrics out;
  out.total = compute(s, o, w);
  out.mean = out.worst = failed("no edges in the window");
  if (!out.total.valid) {
    out.mean.failure = out.worst.failure = out.total.failure;
    return out;
  }
  const Prepared p = prepare(s, w);
  // Segment boundaries: the window's start if it opens on a pending step, then every edge.
  std::vector<double> starts;
  if (!isJump(s.r, p.ka, o.edge_tol) && std::abs(s.r[p.ka] - s.y[p.ka]) > o.edge_tol) {
    starts.push_back(s.t[p.ka]);
  }
  for (const Edge& e : splitEdges(s.t, s.r, o.edge_tol)) {
    if (e.index >= p.ka && e.index < p.kb) starts.push_back(e.t);
  }
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const double end = i + 1 < starts.size() ? starts[i + 1] : w.t_end;
    PlaneMetrics m = compute(s, o, {starts[i], end});
    if (m.valid && m.has_step) out.edges.push_back(std::move(m));
  }
  if (out.edges.empty()) return out;

  PlaneMetrics mean, worst;
  mean.valid = worst.valid = mean.has_step = worst.has_step = true;
  mean.risen = worst.risen = mean.settled = worst.settled = true;
  for (const PlaneMetrics& m : out.edges) {
    mean.risen = worst.risen = mean.risen && m.risen;
    mean.settled = worst.settled = mean.settled && m.settled;
    mean.samples += m.samples;
  }
  worst.samples = mean.samples;
  const double count = static_cast<double>(out.edges.size());
  for (Field f : kMetricFields) {
    double sum = 0.0, big = out.edges.front().*f;
    for (const PlaneMetrics& m : out.edges) {
      sum += m.*f;
      if (std::abs(m.*f) > std::abs(big)) big = m.*f;
    }
    mean.*f = sum / count;
    worst.*f = big;  // all fields but the steady-state error are ≥ 0
  }
  out.mean = std::move(mean);
  out.worst = std::move(worst);
  return out;
}

DisturbanceMetrics disturbanceMetrics(const Signals& s, double t_d, double band_reference,
                                      const Options& o, const Window& w) {
  DisturbanceMetrics d;
  if (!std::isfinite(t_d) || std::isnan(band_reference)) {
    d.failure = "non-finite disturbance time or band reference";
    return d;
  }
  const Window win{std::max(t_d, w.t_begin), w.t_end};
  d.integrals = compute(s, o, win);
  if (!d.integrals.valid) {
    d.failure = d.integrals.failure;
    return d;
  }
  const Prepared p = prepare(s, win);
  std::vector<double> e(s.t.size(), 0.0);
  std::size_t kp = p.ka;
  for (std::size_t k = p.ka; k < p.kb; ++k) {
    e[k] = s.r[k] - s.y[k];
    if (std::abs(e[k]) > std::abs(e[kp])) kp = k;
  }
  d.valid = true;
  d.peak_deviation = std::abs(e[kp]);
  d.peak_time = s.t[kp] - t_d;
  d.band = o.settling_band * (band_reference > 0.0 ? band_reference : d.peak_deviation);
  d.duration = s.t[p.kb - 1] + p.ts - t_d;
  d.recovery_time = d.duration;
  const double entry = entryTime(s.t, e, 0.0, d.band, p.ka, p.kb);
  if (entry < 0.0) {
    d.recovered = true;
    d.recovery_time = 0.0;
  } else if (std::isfinite(entry) && (t_d + d.duration) - entry >= o.settle_hold * d.duration) {
    d.recovered = true;
    d.recovery_time = std::max(0.0, entry - t_d);
  }
  return d;
}

double cost(const PlaneMetrics& m, double invalid_cost) {
  if (!m.valid || !m.has_step) return invalid_cost;
  const double f = m.settling_time + m.overshoot;
  return std::isfinite(f) ? f : invalid_cost;
}

}  // namespace tras::metrics
