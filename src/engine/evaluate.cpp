#include "engine/evaluate.hpp"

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

namespace {
metrics::PlaneMetrics planeMetrics(const sim::ClosedLoopTrace& tr, int j, const metrics::Options& o,
                                   std::array<std::vector<double>, 4>& buf) {
  const std::size_t n = tr.t.size();
  for (auto& b : buf) b.resize(n);
  auto &r = buf[0], &y = buf[1], &u = buf[2], &us = buf[3];
  for (std::size_t k = 0; k < n; ++k) {
    r[k] = tr.r[k][j], y[k] = tr.y_seen[k][j];
    u[k] = tr.u[k][j], us[k] = tr.u_sat[k][j];
  }
  return metrics::compute(metrics::Signals{tr.t, r, y, u, us}, o);
}
}  // namespace

PreparedScenario prepare(const config::Scenario& s, bool record_full) {
  if (s.open_loop) throw InputError(s.file, "reference", "expected a closed-loop scenario");
  PreparedScenario p;
  p.scenario = &s;
  p.inputs = config::closedLoopInputs(s);
  p.options = config::closedLoopOptions(s);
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
  ev.horizontal = planeMetrics(ev.trace, 0, p.metric_options, ev.scratch);
  ev.vertical = planeMetrics(ev.trace, 1, p.metric_options, ev.scratch);
  ev.failed = ev.trace.failed;
  ev.failure = ev.trace.failure;
  ev.penalty = ev.failed ? kFailurePenalty * (2.0 - ev.trace.fail_time / s.duration) : 0.0;
}

}  // namespace tras::engine
