#include "engine/evaluate_lanes.hpp"

#include <cstdlib>
#include <type_traits>
#include <variant>
#include <vector>

#include "lanes/kernel.hpp"

namespace tras::engine {

namespace {

/// The widest width that runs here, in the order measured fastest (README "SIMD lanes").
int bestWidth() {
  for (int w : {8, 4, 2})
    if (lanes::widthRuns(w)) return w;
  return 1;
}

int chooseWidth() {
  if (const char* e = std::getenv("TRAS_LANES")) {
    const int w = std::atoi(e);
    if (w == 1) return 1;
    if ((w == 2 || w == 4 || w == 8) && lanes::widthRuns(w)) return w;
  }
  return bestWidth();
}

template <class C>
constexpr bool kDecoupled = false;
template <int NYH, int NYV>
constexpr bool kDecoupled<sim::DecoupledDilqrc<NYH, NYV>> = true;

/// Per-thread buffers of the lane path (reused: no allocation after the first group).
struct Scratch {
  std::vector<lanes::LaneController> controllers;
  std::vector<lanes::LaneResult> results;
  std::vector<std::size_t> group;
  std::vector<char> done;
};

/// The trace's record_full = false part sized for n samples (the kernel writes into it).
void prepareTrace(sim::ClosedLoopTrace& tr, std::size_t n, lanes::LaneResult& r) {
  tr.y_meas.clear(), tr.x.clear(), tr.u_plant.clear(), tr.est.clear(), tr.flags.clear();
  tr.y_seen.resize(n), tr.u.resize(n), tr.u_sat.resize(n);
  r.y_seen = tr.y_seen.data()->data();
  r.u = tr.u.data()->data();
  r.u_sat = tr.u_sat.data()->data();
}

/// The rest of the trace as sim::runClosedLoop leaves it, from the kernel's result.
void finishTrace(const PreparedScenario& p, const lanes::LaneResult& r, sim::ClosedLoopTrace& tr) {
  const auto k = static_cast<std::size_t>(r.samples);
  tr.y_seen.resize(k), tr.u.resize(k), tr.u_sat.resize(k);
  tr.t.resize(k), tr.r.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    tr.t[i] = static_cast<double>(i) * p.options.Ts;
    tr.r[i] = {p.inputs.r_h[i], p.inputs.r_v[i]};
  }
  tr.samples_at_limit = r.samples_at_limit;
  tr.failed = false;
  tr.failure.clear();
  tr.fail_time = 0;
  if (r.failure) sim::detail::fail(tr, sim::failureMessage(*r.failure), r.fail_time);
}

void runKernel(int width, const lanes::LaneJob& job) {
  if (width == 8)
    lanes::runLanes8(job);
  else if (width == 4)
    lanes::runLanes4(job);
  else
    lanes::runLanes2(job);
}

/// The lanes of one decoupled variant (candidates `group` of c), in chunks of `width`.
template <class Controller>
void runGroup(const PreparedScenario& p, std::span<const AnyController* const> c,
              std::span<Evaluation> ev, int width, lanes::LaneJob job, Scratch& sc) {
  const std::size_t n = p.inputs.r_h.size();
  for (std::size_t g0 = 0; g0 < sc.group.size(); g0 += static_cast<std::size_t>(width)) {
    const std::size_t m = std::min(sc.group.size() - g0, static_cast<std::size_t>(width));
    for (std::size_t l = 0; l < m; ++l) {
      const std::size_t i = sc.group[g0 + l];
      const auto& ctl = std::get<Controller>(*c[i]);
      lanes::toPlaneLane(ctl.horizontal(), sc.controllers[l].h);
      lanes::toPlaneLane(ctl.vertical(), sc.controllers[l].v);
      sc.results[l] = lanes::LaneResult{};
      prepareTrace(ev[i].trace, n, sc.results[l]);
    }
    job.n = static_cast<int>(m);
    job.controllers = sc.controllers.data();
    job.results = sc.results.data();
    runKernel(width, job);
    for (std::size_t l = 0; l < m; ++l) {
      const std::size_t i = sc.group[g0 + l];
      finishTrace(p, sc.results[l], ev[i].trace);
      measure(p, ev[i]);
    }
  }
}

}  // namespace

bool laneWidthRuns(int w) {
  return w == 1 || lanes::widthRuns(w);
}

int laneWidth() {
  static const int w = chooseWidth();
  return w;
}

void evaluateLanes(const PreparedScenario& p, std::span<const AnyController* const> c,
                   std::span<Evaluation> ev) {
  evaluateLanes(p, c, ev, laneWidth());
}

void evaluateLanes(const PreparedScenario& p, std::span<const AnyController* const> c,
                   std::span<Evaluation> ev, int width) {
  const config::Scenario& s = *p.scenario;
  const bool lanes_here = width > 1 && lanes::widthRuns(width) && !p.options.record_full &&
                          s.integrator.method != sim::Method::Cvode && s.integrator.substeps >= 1;
  if (!lanes_here || c.size() < 2) {
    for (std::size_t i = 0; i < c.size(); ++i) evaluate(p, *c[i], ev[i]);
    return;
  }
  thread_local Scratch sc;
  sc.controllers.resize(static_cast<std::size_t>(width));
  sc.results.resize(static_cast<std::size_t>(width));

  lanes::LaneJob job;
  job.method = s.integrator.method;
  job.substeps = s.integrator.substeps;
  job.inputs = &p.inputs;
  job.options = &p.options;
  std::visit(
      [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, model::PaperModel<double>>)
          job.paper = &m;
        else
          job.inteco = &m;
        const auto& i = s.initial;
        job.x0 = m.stateFrom(i.alpha_h, i.omega_h, i.w_h, i.alpha_v, i.omega_v, i.w_v);
      },
      s.model.model);

  // Candidates by decoupled variant (lanes share NYH, NYV); every other one by itself.
  std::vector<char>& done = sc.done;
  done.assign(c.size(), 0);
  auto lanesOf = [&]<class Controller>(std::type_identity<Controller>) {
    sc.group.clear();
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (done[i] || !std::holds_alternative<Controller>(*c[i])) continue;
      const auto& ctl = std::get<Controller>(*c[i]);
      if (!ctl.horizontal().valid() || !ctl.vertical().valid()) continue;
      sc.group.push_back(i);
      done[i] = 1;
    }
    if (sc.group.size() < 2) {  // one lane alone: the scalar engine is faster
      for (std::size_t i : sc.group) done[i] = 0;
      return;
    }
    lanes::LaneJob j = job;
    j.ny_h = Controller::kNyH, j.ny_v = Controller::kNyV;
    runGroup<Controller>(p, c, ev, width, j, sc);
  };
  lanesOf(std::type_identity<sim::DecoupledDilqrc<1, 1>>{});
  lanesOf(std::type_identity<sim::DecoupledDilqrc<1, 2>>{});
  lanesOf(std::type_identity<sim::DecoupledDilqrc<2, 1>>{});
  lanesOf(std::type_identity<sim::DecoupledDilqrc<2, 2>>{});
  for (std::size_t i = 0; i < c.size(); ++i)
    if (!done[i]) evaluate(p, *c[i], ev[i]);
}

}  // namespace tras::engine
