#pragma once
// Closed-loop run: the nonlinear plant, sampled at Ts, under a runtime controller step, with
// references, input/output disturbances, measurement noise, encoder quantisation, actuator
// limits and a transport delay. Trace storage is reserved once; the loop does not allocate.
// A run whose state turns non-finite, that reaches an end stop (optional) or whose rotor
// overspeeds stops early and is flagged: failure is a result, never a crash.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "model/scalar.hpp"
#include "model/types.hpp"
#include "sim/controllers.hpp"
#include "sim/open_loop.hpp"

namespace tras::sim {

using Pair = std::array<double, 2>;

/// Sampled exogenous signals, each of length N + 1 (k = 0..N).
struct ClosedLoopInputs {
  std::vector<double> r_h, r_v;  ///< references (rad)
  std::vector<Pair> d_in;        ///< added to the actuator command (normalised units)
  std::vector<Pair> d_out;       ///< added to the angles the controller sees (rad)
  std::vector<Pair> noise;       ///< measurement noise on the angles (rad)
};

struct ClosedLoopOptions {
  double Ts = 0.01;
  int delay_samples = 0;     ///< transport delay on the actuator path (commands held at 0 before)
  double angle_quantum = 0;  ///< encoder resolution, rad (0 = none; the rig: 2 pi / 4096)
  double rpm_quantum = 0;    ///< tachometer resolution, rpm (0 = none)
  Pair u_min{-1, -1}, u_max{1, 1};  ///< actuator limits at the plant input
  bool fail_at_end_stop = true;     ///< reaching a mechanical stop ends the run as a failure
  double max_rotor_rpm = 12000;     ///< |w| beyond this is an overspeed failure
  /// true: record every trace; false: only t, r, y_seen, u, u_sat (what metrics need; for
  /// tuning campaigns).
  bool record_full = true;
};

/// Samples k = 0..K (K = N, or the failure sample). y_seen = plant angles + output disturbance
/// (what metrics use: noise-free); y_meas = what the controller got (with noise, quantised).
struct ClosedLoopTrace {
  std::vector<double> t;
  std::vector<Pair> r, y_seen;
  std::vector<model::Output<double>> y_meas;
  std::vector<model::State<double>> x;
  std::vector<model::Input<double>> u, u_sat, u_plant;
  std::vector<Estimates> est;
  std::vector<unsigned> flags;
  std::array<int, 4> samples_at_limit{0, 0, 0, 0};
  bool failed = false;
  std::string failure;
  double fail_time = 0;
};

/// How a run fails (runClosedLoop's checks after each sample, in this order of precedence).
enum class RunFailure { NonFinite, StopH, StopV, Overspeed };

/// The trace's failure message of each kind (before " at t = ... s"): one table for every loop
/// that fills a ClosedLoopTrace.
inline const char* failureMessage(RunFailure f) {
  switch (f) {
    case RunFailure::NonFinite:
      return "state became non-finite";
    case RunFailure::StopH:
      return "azimuth reached its end stop";
    case RunFailure::StopV:
      return "pitch reached its end stop";
    case RunFailure::Overspeed:
      break;
  }
  return "rotor overspeed";
}

namespace detail {
inline double quantise(double v, double q) {
  return q > 0 ? q * std::round(v / q) : v;
}
/// std::fmin(std::fmax(v, lo), hi), with the libm calls only when v is not strictly inside.
inline double limit(double v, double lo, double hi) {
  return v > lo && v < hi ? v : std::fmin(std::fmax(v, lo), hi);
}
/// Marks the run failed at time tk (kept out of the flattened loop).
[[gnu::noinline]] inline void fail(ClosedLoopTrace& tr, const char* why, double tk) {
  tr.failed = true;
  tr.fail_time = tk;
  tr.failure = std::string(why) + " at t = " + std::to_string(tk) + " s";
}
/// Every entry finite (as Eigen's allFinite(), inline).
inline bool allFinite(const model::State<double>& x) {
  bool ok = true;
  for (int i = 0; i < model::kStates; ++i) ok &= std::isfinite(x[i]);
  return ok;
}
/// allFinite(x) && !(|w_h| > w_max) && !(|w_v| > w_max): no failure of those kinds this sample
/// (SSE2: x * 0 is +-0 for a finite entry and NaN otherwise, so one compare of the sum of the
/// three packed products tests all six; one packed compare tests both speeds; one branch).
TRAS_ALWAYS_INLINE bool healthy(const model::State<double>& x, double w_h, double w_v,
                                double w_max) {
#if defined(__SSE2__)
  const double* p = x.data();
  const __m128d zero = _mm_setzero_pd();
  const __m128d s = _mm_add_pd(
      _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(p), zero), _mm_mul_pd(_mm_loadu_pd(p + 2), zero)),
      _mm_mul_pd(_mm_loadu_pd(p + 4), zero));
  const __m128d abs_w = _mm_andnot_pd(_mm_set1_pd(-0.0), _mm_set_pd(w_v, w_h));
  const __m128d ok = _mm_and_pd(_mm_cmpeq_pd(s, zero), _mm_cmpngt_pd(abs_w, _mm_set1_pd(w_max)));
  return _mm_movemask_pd(ok) == 3;
#else
  return allFinite(x) && !(std::abs(w_h) > w_max) && !(std::abs(w_v) > w_max);
#endif
}
}  // namespace detail

/// Runs N = in.r_h.size() - 1 samples from x0 into `tr`, which is reset first; its buffers'
/// capacity is kept, so a trace reused across runs (one per thread in a campaign) allocates
/// nothing after the first run. Flattened: controller step, stepper and trace writes are inlined.
template <class Model, class Stepper, class Controller>
TRAS_FLATTEN void runClosedLoop(const Model& m, Stepper& stepper, Controller& ctrl,
                                const ClosedLoopInputs& in, const ClosedLoopOptions& o,
                                const model::State<double>& x0, ClosedLoopTrace& tr) {
  tr.t.clear(), tr.r.clear(), tr.y_seen.clear(), tr.y_meas.clear(), tr.x.clear();
  tr.u.clear(), tr.u_sat.clear(), tr.u_plant.clear(), tr.est.clear(), tr.flags.clear();
  tr.samples_at_limit = {0, 0, 0, 0};
  tr.failed = false;
  tr.failure.clear();
  tr.fail_time = 0;
  const std::size_t n = in.r_h.size();
  tr.t.reserve(n);
  tr.r.reserve(n), tr.y_seen.reserve(n), tr.u.reserve(n), tr.u_sat.reserve(n);
  if (o.record_full) {
    tr.y_meas.reserve(n), tr.x.reserve(n), tr.u_plant.reserve(n), tr.est.reserve(n);
    tr.flags.reserve(n);
  }
  // Delay line of saturated commands, d + 1 long: on the stack up to kInlineDelay samples,
  // else allocated once before the loop; none without a delay.
  const std::size_t d = o.delay_samples > 0 ? static_cast<std::size_t>(o.delay_samples) : 0;
  const std::size_t len = d + 1;
  constexpr std::size_t kInlineDelay = 16;
  std::array<model::Input<double>, kInlineDelay> small;
  std::vector<model::Input<double>> big;
  model::Input<double>* line = small.data();
  if (len > kInlineDelay) {
    big.assign(len, model::Input<double>::Zero());
    line = big.data();
  } else {
    for (std::size_t i = 0; i < len; ++i) small[i].setZero();
  }
  model::State<double> x = x0;
  unsigned flags = m.project(x);
  model::Output<double> y = m.output(x);
  for (std::size_t k = 0; k < n; ++k) {
    const Pair seen{y[0] + in.d_out[k][0], y[1] + in.d_out[k][1]};
    model::Output<double> ym;
    ym[0] = detail::quantise(seen[0] + in.noise[k][0], o.angle_quantum);
    ym[1] = detail::quantise(seen[1] + in.noise[k][1], o.angle_quantum);
    ym[2] = detail::quantise(y[2], o.rpm_quantum);
    ym[3] = detail::quantise(y[3], o.rpm_quantum);
    const Command c = ctrl.step(ym, in.r_h[k], in.r_v[k]);
    // Ring buffer of d + 1 commands: the one written d samples ago is applied now.
    model::Input<double> up = c.u_sat;
    if (d > 0) {
      line[k % len] = c.u_sat;
      up = k >= d ? line[(k - d) % len] : model::Input<double>::Zero();
    }
    for (int j = 0; j < 2; ++j)
      up[j] = detail::limit(up[j] + in.d_in[k][j], o.u_min[j], o.u_max[j]);
    tr.t.push_back(static_cast<double>(k) * o.Ts);
    tr.r.push_back({in.r_h[k], in.r_v[k]});
    tr.y_seen.push_back(seen);
    tr.u.push_back(c.u);
    tr.u_sat.push_back(c.u_sat);
    if (o.record_full) {
      tr.y_meas.push_back(ym);
      tr.x.push_back(x);
      tr.u_plant.push_back(up);
      tr.est.push_back(ctrl.estimates());
      tr.flags.push_back(flags);
    }
    if (flags)
      for (int b = 0; b < 4; ++b)
        if (flags & (1u << b)) ++tr.samples_at_limit[b];
    if (k + 1 == n) break;
    flags = stepper.advance(x, up, o.Ts);
    // The next sample's outputs and the rotor speeds side by side, before any trace write (the
    // same divisions, computed once where a model's speeds are its outputs').
    y = m.output(x);
    const double w_h = m.rotorSpeedH(x), w_v = m.rotorSpeedV(x);
    const bool stop = o.fail_at_end_stop && (flags & (model::kStopH | model::kStopV));
    // One branch for the four checks.
    if (!detail::healthy(x, w_h, w_v, o.max_rotor_rpm) | stop) [[unlikely]] {
      const RunFailure why = !detail::allFinite(x)             ? RunFailure::NonFinite
                             : stop && (flags & model::kStopH) ? RunFailure::StopH
                             : stop                            ? RunFailure::StopV
                                                               : RunFailure::Overspeed;
      detail::fail(tr, failureMessage(why), static_cast<double>(k + 1) * o.Ts);
      break;
    }
  }
}

/// As above, into a new trace.
template <class Model, class Stepper, class Controller>
ClosedLoopTrace runClosedLoop(const Model& m, Stepper& stepper, Controller& ctrl,
                              const ClosedLoopInputs& in, const ClosedLoopOptions& o,
                              const model::State<double>& x0) {
  ClosedLoopTrace tr;
  runClosedLoop(m, stepper, ctrl, in, o, x0, tr);
  return tr;
}

}  // namespace tras::sim
