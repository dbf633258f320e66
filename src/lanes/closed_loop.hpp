#pragma once
// The lane closed loop (included by the kernel translation units only): sim::runClosedLoop's
// steps on W lanes in lockstep (quantisation, delay line, input disturbance, actuator limits,
// RK4/DP5 substeps with projection, the failure checks), the decoupled DILQRC step per lane in
// runtime::Dilqrc's order of operations. A failed lane stops being recorded; it keeps running
// harmlessly (state reset) until every lane has failed or the run ends.
#include <cmath>
#include <vector>

#include "lanes/kernel.hpp"
#include "lanes/lanes.hpp"

namespace tras::lanes::detail {

/// One plane's gains and state, lane l = controller l (lanes beyond n repeat lane 0).
template <int W>
struct PlaneLanes {
  using L = Lanes<W>;
  L K[3], Ke, F[3][3], Gu[3], Gy[3][2], u0, y0[2], u_min, u_max, Kb, g_free, g_sat;
  L xhat[3], xa;
  Mask<W> track1;  ///< lanes tracking output row 1
};

template <int W>
void loadPlane(const LaneController* c, int n, bool horizontal, PlaneLanes<W>& s) {
  alignas(64) double v[W];
  auto gather = [&](auto&& get) {
    for (int l = 0; l < W; ++l) {
      const LaneController& lc = c[l < n ? l : 0];
      v[l] = get(horizontal ? lc.h : lc.v);
    }
    return Lanes<W>::load(v);
  };
  for (int i = 0; i < 3; ++i) {
    s.K[i] = gather([&](const PlaneLane& p) { return p.K[i]; });
    s.Gu[i] = gather([&](const PlaneLane& p) { return p.Gu[i]; });
    s.xhat[i] = gather([&](const PlaneLane& p) { return p.xhat[i]; });
    for (int j = 0; j < 3; ++j) s.F[i][j] = gather([&](const PlaneLane& p) { return p.F[i][j]; });
    for (int j = 0; j < 2; ++j) s.Gy[i][j] = gather([&](const PlaneLane& p) { return p.Gy[i][j]; });
  }
  for (int j = 0; j < 2; ++j) s.y0[j] = gather([&](const PlaneLane& p) { return p.y0[j]; });
  s.Ke = gather([](const PlaneLane& p) { return p.Ke; });
  s.u0 = gather([](const PlaneLane& p) { return p.u0; });
  s.u_min = gather([](const PlaneLane& p) { return p.u_min; });
  s.u_max = gather([](const PlaneLane& p) { return p.u_max; });
  s.Kb = gather([](const PlaneLane& p) { return p.Kb; });
  s.g_free = gather([](const PlaneLane& p) { return p.gamma_free; });
  s.g_sat = gather([](const PlaneLane& p) { return p.gamma_sat; });
  s.xa = gather([](const PlaneLane& p) { return p.xa; });
  const Lanes<W> tr = gather([](const PlaneLane& p) { return p.tracked == 1 ? 1.0 : 0.0; });
  s.track1 = tr == Lanes<W>(1.0);
}

/// runtime::Dilqrc<3, 1, NY>::step on each lane (valid gains), the same operations in the same
/// order; y0v, y1v: the plane's measured outputs (y1v used when ny == 2).
template <int W>
TRAS_ALWAYS_INLINE void stepPlane(PlaneLanes<W>& s, int ny, const Lanes<W>& y0v,
                                  const Lanes<W>& y1v, double r, Lanes<W>& u, Lanes<W>& us) {
  using L = Lanes<W>;
  L v = s.u0;
  for (int j = 0; j < 3; ++j) v -= s.K[j] * s.xhat[j];
  v += s.Ke * s.xa;
  L vs = select(v > s.u_max, s.u_max, v);
  vs = select(v < s.u_min, s.u_min, vs);
  const Mask<W> sat = vs != v;
  const L yt = ny == 2 ? select(s.track1, y1v, y0v) : y0v;
  const L d = (L(r) - yt) + s.Kb * (vs - v);
  s.xa += select(sat, s.g_sat, s.g_free) * d;
  L next[3];
  for (int i = 0; i < 3; ++i) {
    L a(0.0);
    for (int j = 0; j < 3; ++j) a += s.F[i][j] * s.xhat[j];
    a += s.Gu[i] * (vs - s.u0);
    a += s.Gy[i][0] * (y0v - s.y0[0]);
    if (ny == 2) a += s.Gy[i][1] * (y1v - s.y0[1]);
    next[i] = a;
  }
  for (int i = 0; i < 3; ++i) s.xhat[i] = next[i];
  u = v, us = vs;
}

/// detail::limit of sim/closed_loop.hpp per lane (libm's fmin/fmax where a lane is not inside).
template <int W>
[[gnu::noinline]] Lanes<W> limitSlow(const Lanes<W>& v, double lo, double hi) {
  alignas(64) double a[W];
  v.store(a);
  for (double& x : a) x = sim::detail::limit(x, lo, hi);
  return Lanes<W>::load(a);
}
template <int W>
TRAS_ALWAYS_INLINE Lanes<W> limit(const Lanes<W>& v, double lo, double hi) {
  if (all((v > Lanes<W>(lo)) & (v < Lanes<W>(hi)))) [[likely]]
    return v;
  return limitSlow(v, lo, hi);
}

template <int W>
TRAS_ALWAYS_INLINE Lanes<W> quantise(const Lanes<W>& v, double q) {
  if (q > 0) return Lanes<W>(q) * round(v / Lanes<W>(q));
  return v;
}

/// One sample of the plant: `substeps` RK4/DP5 steps, each followed by the projection.
template <int W, class LaneModel>
TRAS_FLATTEN void advance(const LaneModel& m, sim::Method method, int substeps,
                          model::State<Lanes<W>>& x, const model::Input<Lanes<W>>& u, double Ts,
                          model::LimitMasks<Mask<W>>& flags) {
  const double h = Ts / substeps;
  for (int i = 0; i < substeps; ++i) {
    if (method == sim::Method::Rk4)
      sim::rk4Step(m, x, u, h);
    else
      sim::dp5Step(m, x, u, h);
    flags = m.project(x);
  }
}

template <int W, class LaneModel>
void runLoop(const LaneModel& m, const LaneJob& job) {
  using L = Lanes<W>;
  using M = Mask<W>;
  const sim::ClosedLoopInputs& in = *job.inputs;
  const sim::ClosedLoopOptions& o = *job.options;
  const int nl = job.n;
  LaneResult* res = job.results;
  PlaneLanes<W> ph, pv;
  loadPlane(job.controllers, nl, true, ph);
  loadPlane(job.controllers, nl, false, pv);
  const PlaneLanes<W> ph0 = ph, pv0 = pv;  // for resetting failed lanes

  const std::size_t d = o.delay_samples > 0 ? static_cast<std::size_t>(o.delay_samples) : 0;
  const std::size_t len = d + 1;
  std::vector<model::Input<L>> line(len, model::Input<L>(L(0.0), L(0.0)));

  model::State<L> x0;
  for (int i = 0; i < model::kStates; ++i) x0[i] = L(job.x0[i]);
  model::State<L> x = x0;
  model::LimitMasks<M> flags = m.project(x);
  L count[4] = {L(0.0), L(0.0), L(0.0), L(0.0)};
  unsigned alive = nl >= 32 ? ~0u : (1u << nl) - 1u;
  M active = M::fromBits(alive);
  for (int l = 0; l < nl; ++l) res[l].failure.reset(), res[l].fail_time = 0;

  const std::size_t n = in.r_h.size();
  std::size_t recorded = 0;
  alignas(64) double s0[W], s1[W], a0[W], a1[W], b0[W], b1[W];
  for (std::size_t k = 0; k < n; ++k) {
    const model::Output<L> y = m.output(x);
    const L seen0 = y[0] + L(in.d_out[k][0]), seen1 = y[1] + L(in.d_out[k][1]);
    const L ym0 = quantise(seen0 + L(in.noise[k][0]), o.angle_quantum);
    const L ym1 = quantise(seen1 + L(in.noise[k][1]), o.angle_quantum);
    const L ym2 = quantise(y[2], o.rpm_quantum);
    const L ym3 = quantise(y[3], o.rpm_quantum);
    L uh, ush, uv, usv;
    stepPlane(ph, job.ny_h, ym0, ym2, in.r_h[k], uh, ush);
    stepPlane(pv, job.ny_v, ym1, ym3, in.r_v[k], uv, usv);
    model::Input<L> up(ush, usv);
    if (d > 0) {
      line[k % len] = up;
      up = k >= d ? line[(k - d) % len] : model::Input<L>(L(0.0), L(0.0));
    }
    for (int j = 0; j < 2; ++j) up[j] = limit(up[j] + L(in.d_in[k][j]), o.u_min[j], o.u_max[j]);
    seen0.store(s0), seen1.store(s1), uh.store(a0), uv.store(a1), ush.store(b0), usv.store(b1);
    for (int l = 0; l < nl; ++l) {
      if (!((alive >> l) & 1u)) continue;
      const std::size_t i = 2 * k;
      res[l].y_seen[i] = s0[l], res[l].y_seen[i + 1] = s1[l];
      res[l].u[i] = a0[l], res[l].u[i + 1] = a1[l];
      res[l].u_sat[i] = b0[l], res[l].u_sat[i + 1] = b1[l];
    }
    recorded = k + 1;
    const M lim[4] = {flags.stop_h, flags.stop_v, flags.rotor_h, flags.rotor_v};
    for (int b = 0; b < 4; ++b) count[b] += select(lim[b] & active, L(1.0), L(0.0));
    if (k + 1 == n) break;
    advance<W>(m, job.method, job.substeps, x, up, o.Ts, flags);
    const double tk = static_cast<double>(k + 1) * o.Ts;
    M finite = isFinite(x[0]);
    for (int i = 1; i < model::kStates; ++i) finite &= isFinite(x[i]);
    const M none(false);
    const M stop_h = o.fail_at_end_stop ? flags.stop_h : none;
    const M stop_v = o.fail_at_end_stop ? flags.stop_v : none;
    const L wmax(o.max_rotor_rpm);
    const M over = (abs(m.rotorSpeedH(x)) > wmax) | (abs(m.rotorSpeedV(x)) > wmax);
    const M failed = ((!finite) | stop_h | stop_v | over) & active;
    if (any(failed)) [[unlikely]] {
      const unsigned fb = failed.toBits(), nf = (!finite).toBits();
      const unsigned sh = stop_h.toBits(), sv = stop_v.toBits();
      for (int l = 0; l < nl; ++l) {
        if (!((fb >> l) & 1u)) continue;
        sim::RunFailure why = sim::RunFailure::Overspeed;
        if ((nf >> l) & 1u)
          why = sim::RunFailure::NonFinite;
        else if ((sh >> l) & 1u)
          why = sim::RunFailure::StopH;
        else if ((sv >> l) & 1u)
          why = sim::RunFailure::StopV;
        res[l].failure = why;
        res[l].fail_time = tk;
        res[l].samples = static_cast<int>(k + 1);
        for (int b = 0; b < 4; ++b) res[l].samples_at_limit[b] = static_cast<int>(count[b].lane(l));
      }
      alive &= ~fb;
      active = M::fromBits(alive);
      if (!alive) return;
      // The failed lanes restart from x0 with their initial controller state: finite values,
      // never recorded, so the libm fallbacks stay off the hot path.
      for (int i = 0; i < model::kStates; ++i) x[i] = select(failed, x0[i], x[i]);
      for (auto* pp : {&ph, &pv}) {
        const PlaneLanes<W>& p0 = pp == &ph ? ph0 : pv0;
        for (int i = 0; i < 3; ++i) pp->xhat[i] = select(failed, p0.xhat[i], pp->xhat[i]);
        pp->xa = select(failed, p0.xa, pp->xa);
      }
      for (auto& e : line)
        for (int j = 0; j < 2; ++j) e[j] = select(failed, L(0.0), e[j]);
    }
  }
  for (int l = 0; l < nl; ++l) {
    if (!((alive >> l) & 1u)) continue;
    res[l].samples = static_cast<int>(recorded);
    for (int b = 0; b < 4; ++b) res[l].samples_at_limit[b] = static_cast<int>(count[b].lane(l));
  }
}

/// The kernel of width W: the job's model on lanes, then the loop.
template <int W>
void run(const LaneJob& job) {
  if (job.paper) {
    const auto m = job.paper->template cast<Lanes<W>>();
    runLoop<W>(m, job);
  } else {
    const auto m = job.inteco->template cast<Lanes<W>>();
    runLoop<W>(m, job);
  }
}

}  // namespace tras::lanes::detail
