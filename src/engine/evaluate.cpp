#include "engine/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <vector>

#include "util/error.hpp"

namespace tras::engine {

metrics::Options metricOptions(const config::Scenario& s) {
  metrics::Options o;
  o.settling_band = s.closed.settling_band;
  o.settling = s.closed.settling_measured_final ? metrics::Settling::MeasuredFinal
                                                : metrics::Settling::Reference;
  return o;
}

sim::ClosedLoopInputs closedLoopInputs(const config::Scenario& s) {
  const int n = s.steps() + 1;
  sim::ClosedLoopInputs in;
  in.r_h = sim::sample(s.closed.r_h, s.Ts, n);
  in.r_v = sim::sample(s.closed.r_v, s.Ts, n);
  in.d_in.assign(n, {0, 0});
  in.d_out.assign(n, {0, 0});
  for (const config::Disturbance& d : s.closed.disturbances) {
    auto& target = d.kind == config::Disturbance::Kind::Input ? in.d_in : in.d_out;
    const int j = d.plane == model::Plane::Horizontal ? 0 : 1;
    for (int k = 0; k < n; ++k) {
      const double t = k * s.Ts;
      const bool on = t >= d.time - 1e-12 && (d.width <= 0 || t < d.time + d.width - 1e-12);
      if (on) target[k][j] += d.amplitude;
    }
  }
  const auto nh = sim::sampleNoise(s.closed.noise_h, s.Ts, n);
  const auto nv = sim::sampleNoise(s.closed.noise_v, s.Ts, n);
  in.noise.resize(n);
  for (int k = 0; k < n; ++k) in.noise[k] = {nh[k], nv[k]};
  return in;
}

sim::ClosedLoopOptions closedLoopOptions(const config::Scenario& s) {
  sim::ClosedLoopOptions o;
  o.Ts = s.Ts;
  o.delay_samples = s.closed.delay_samples;
  o.angle_quantum = s.closed.encoder_counts_per_turn > 0
                        ? 2.0 * 3.14159265358979323846 / s.closed.encoder_counts_per_turn
                        : 0.0;
  o.rpm_quantum = s.closed.rpm_step;
  o.u_min = s.closed.u_min;
  o.u_max = s.closed.u_max;
  o.fail_at_end_stop = s.closed.fail_at_end_stop;
  o.max_rotor_rpm = s.closed.max_rotor_rpm;
  return o;
}

void checkSampleTime(const config::Scenario& s, double controller_Ts,
                     const std::string& controller_file) {
  if (std::abs(controller_Ts - s.Ts) <= 1e-12 * std::max(1.0, std::abs(s.Ts))) return;
  char b[64];
  std::snprintf(b, sizeof b, "%.17g s, got %.17g s", s.Ts, controller_Ts);
  throw InputError(controller_file, "Ts",
                   "expected the sample time of scenario " + s.file + ", " + b +
                       " (the controller runs at its own Ts: a scenario and a controller must "
                       "agree)");
}

namespace {
// The trace's per-sample pairs, read in place as 2 n interleaved doubles (plane 0, plane 1).
static_assert(sizeof(sim::Pair) == 2 * sizeof(double));
static_assert(sizeof(model::Input<double>) == 2 * sizeof(double));
template <class P>
std::span<const double> interleaved(const std::vector<P>& v) {
  if (v.empty()) return {};
  return {reinterpret_cast<const double*>(v.data()), 2 * v.size()};
}
}  // namespace

PreparedScenario prepare(const config::Scenario& s, bool record_full) {
  if (s.open_loop) throw InputError(s.file, "reference", "expected a closed-loop scenario");
  PreparedScenario p;
  p.scenario = &s;
  p.inputs = closedLoopInputs(s);
  p.options = closedLoopOptions(s);
  p.options.record_full = record_full;
  p.metric_options = metricOptions(s);
  return p;
}

Evaluation evaluate(const config::Scenario& s, const AnyController& controller, bool record_full) {
  return evaluate(prepare(s, record_full), controller);
}

Evaluation evaluate(const PreparedScenario& p, const AnyController& controller) {
  Evaluation ev;
  evaluate(p, controller, ev);
  return ev;
}

void evaluate(const PreparedScenario& p, const AnyController& controller, Evaluation& ev) {
  const config::Scenario& s = *p.scenario;
  std::visit(
      [&](const auto& m) {
        const auto& i = s.initial;
        const model::State<double> x0 =
            m.stateFrom(i.alpha_h, i.omega_h, i.w_h, i.alpha_v, i.omega_v, i.w_v);
        std::visit(
            [&](const auto& c0) {
              auto c = c0;  // fresh controller state for every evaluation
              if (s.integrator.method == sim::Method::Cvode) {
                sim::CvodeStepper st(m, s.integrator.cvode);
                sim::runClosedLoop(m, st, c, p.inputs, p.options, x0, ev.trace);
              } else {
                sim::FixedStepper<std::decay_t<decltype(m)>> st(m, s.integrator.method,
                                                                s.integrator.substeps);
                sim::runClosedLoop(m, st, c, p.inputs, p.options, x0, ev.trace);
              }
            },
            controller);
      },
      s.model.model);
  measure(p, ev);
}

void measure(const PreparedScenario& p, Evaluation& ev) {
  const sim::ClosedLoopTrace& tr = ev.trace;
  auto m = metrics::computePair(
      {tr.t, interleaved(tr.r), interleaved(tr.y_seen), interleaved(tr.u), interleaved(tr.u_sat)},
      p.metric_options, ev.scratch);
  ev.horizontal = std::move(m[0]);
  ev.vertical = std::move(m[1]);
  ev.failed = ev.trace.failed;
  ev.failure = ev.trace.failure;
  ev.penalty =
      ev.failed ? kFailurePenalty * (2.0 - ev.trace.fail_time / p.scenario->duration) : 0.0;
}

}  // namespace tras::engine
