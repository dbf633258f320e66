// The closed-loop kernel against its hand-written floor, in one run. A straight-line loop of
// the work of ../shared/bench/reference_loop.cpp (paper model without rotor damping, cos term
// and polynomial offsets; both planes; discrete DILQRC with an observer fed [u_sat; y] and a
// back-calculation integrator; RK4 at Ts = 10 ms; 30 s; steps 0.8 / 0.3 rad) runs next to the
// engine's evaluation of the same scenario (bench/reference/scenario.yaml, model.yaml, with
// scenarios/controllers/dilqrc_paper.yaml): closed loop + every metric, buffers reused as in a
// campaign. BM_KernelRatio times both alternately with the thread CPU clock and reports the
// ratio engine / reference. Before any timing, the reference is checked against the shared
// file's printed numbers (Euler integrator on saturation, as that file) and against the engine
// (the runtime's exact integrator on saturation, which is the work timed).
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <variant>

#include "config/controller_file.hpp"
#include "config/scenario.hpp"
#include "engine/controller.hpp"
#include "engine/evaluate.hpp"
#include "runtime/dilqrc.hpp"
#include "sim/integrators.hpp"

#include "tests/util/counting_new.hpp"

namespace {
using namespace tras;
const std::string kSrc = TRAS_SOURCE_DIR;

// ---------------------------------------------------------------------------------------------
// The straight-line reference: plain doubles, fixed arrays, one function.

/// One plane's discrete DILQRC: u = -K e + Ke x_a; x_a += g (r - y + u_sat - u) with g = Ts
/// unsaturated and g = gamma_sat saturated; e <- F e + Gu u_sat + Gy y.
struct RefPlane {
  double K[3], Ke, F[9], Gu[3], Gy[3], gamma_sat;
};

/// Plant constants (Table 1) and polynomials without their constant terms, highest power
/// first: thrust and control of the tail (h) and main (v) rotor.
constexpr double kJh = 0.02683, kJv = 0.0300571, kKh = 0.00589, kKv = 0.01271;
constexpr double kIh = 2.7027e-5, kIv = 1.64e-4, kLt = 0.216, kLm = 0.202;
constexpr double kGC1 = 9.81 * 9.54136e-3;
constexpr double kThrustH[6] = {-4.869e-20, -5.035e-17, 4.64e-12, 7.562e-9, 2.435e-5, 0};
constexpr double kControlH[6] = {-1.08e-20, 5.25e-18, 1.43e-12, -8.13e-10, 0.0001534, 0};
constexpr double kThrustV[6] = {-1.345e-18, -5.221e-16, 3.513e-11, 2.17e-18, 0.0002012, 0};
constexpr double kControlV[6] = {-1.1e-18, 1.522e-16, -8.796e-12, -1.46e-9, 0.00021664, 0};

inline double horner(const double (&c)[6], double w) {
  double a = c[0];
  for (int i = 1; i < 6; ++i) a = a * w + c[i];
  return a;
}

/// kCos: also the cos gravity term with its coefficient A1 - B1 = 0 of this model, as a general
/// paper-model loop computes it (sin and cos of the pitch: one sincos instead of a sin); a
/// second floor, timed to show what the engine's generality costs there.
template <bool kCos = false>
inline void plant(const double* x, double uh, double uv, double* dx) {
  const double wh = x[2] / kIh, wv = x[5] / kIv;
  dx[0] = x[1] / kJh;
  dx[1] = kLt * horner(kThrustH, wh) - (kKh / kJh) * x[1];
  dx[2] = uh - horner(kControlH, wh);
  dx[3] = x[4] / kJv;
  if constexpr (kCos) {
    volatile double a1_b1 = 0.0;  // not folded: the term is computed, as with a general A1 - B1
    dx[4] = kLm * horner(kThrustV, wv) - (kKv / kJv) * x[4] - a1_b1 * std::cos(x[3]) -
            kGC1 * std::sin(x[3]);
  } else {
    dx[4] = kLm * horner(kThrustV, wv) - (kKv / kJv) * x[4] - kGC1 * std::sin(x[3]);
  }
  dx[5] = uv - horner(kControlV, wv);
}

struct RefResult {
  double alpha_h = 0, alpha_v = 0, iae_h = 0, iae_v = 0;
};

template <bool kCos = false>
RefResult referenceRun(const RefPlane (&c)[2], double r_h, double r_v, double Ts, int N) {
  double x[6] = {}, e[2][3] = {}, xa[2] = {}, u[2], iae[2] = {};
  const double r[2] = {r_h, r_v};
  for (int k = 0; k < N; ++k) {
    const double y[2] = {x[0], x[3]};
    for (int j = 0; j < 2; ++j) {
      const RefPlane& p = c[j];
      double* s = e[j];
      const double v = p.Ke * xa[j] - (p.K[0] * s[0] + p.K[1] * s[1] + p.K[2] * s[2]);
      const double us = v > 1.0 ? 1.0 : (v < -1.0 ? -1.0 : v);
      const double err = r[j] - y[j];
      xa[j] += (us != v ? p.gamma_sat : Ts) * (err + (us - v));
      double next[3];
      for (int i = 0; i < 3; ++i)
        next[i] = p.F[3 * i] * s[0] + p.F[3 * i + 1] * s[1] + p.F[3 * i + 2] * s[2] + p.Gu[i] * us +
                  p.Gy[i] * y[j];
      s[0] = next[0], s[1] = next[1], s[2] = next[2];
      iae[j] += std::fabs(err);
      u[j] = us;
    }
    double k1[6], k2[6], k3[6], k4[6], xs[6];
    plant<kCos>(x, u[0], u[1], k1);
    for (int i = 0; i < 6; ++i) xs[i] = x[i] + 0.5 * Ts * k1[i];
    plant<kCos>(xs, u[0], u[1], k2);
    for (int i = 0; i < 6; ++i) xs[i] = x[i] + 0.5 * Ts * k2[i];
    plant<kCos>(xs, u[0], u[1], k3);
    for (int i = 0; i < 6; ++i) xs[i] = x[i] + Ts * k3[i];
    plant<kCos>(xs, u[0], u[1], k4);
    for (int i = 0; i < 6; ++i) x[i] += (Ts / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return {x[0], x[3], Ts * iae[0], Ts * iae[1]};
}

// ---------------------------------------------------------------------------------------------
// Shared set-up: the scenario, the controller, and the reference planes from the same gains.

struct Setup {
  config::Scenario scenario = config::loadScenario(kSrc + "/bench/reference/scenario.yaml");
  engine::BuiltController built = engine::buildController(
      config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_paper.yaml"), true);
  engine::PreparedScenario prepared = engine::prepare(scenario, /*record_full=*/false);
  RefPlane exact[2], euler[2];
  int N = 0;
};

void fillPlane(const runtime::DilqrcBlock& b, RefPlane& p, bool exact) {
  for (int i = 0; i < 3; ++i) {
    p.K[i] = b.K[i], p.Gu[i] = b.Gu[i], p.Gy[i] = b.Gy[i];
    for (int j = 0; j < 3; ++j) p.F[3 * i + j] = b.F[3 * i + j];
  }
  p.Ke = b.Ke[0];
  runtime::DilqrcGains<3, 1, 1> g;  // the runtime's tabulated Gamma of the saturated pattern
  g.Ke[0][0] = b.Ke[0], g.Kb = b.Kb, g.Ts = b.Ts;
  p.gamma_sat = exact ? runtime::Dilqrc<3, 1, 1>(g).gamma(1)[0][0] : b.Ts;
}

Setup& setup() {
  static Setup* s = [] {
    auto* p = new Setup;
    for (int j = 0; j < 2; ++j) {
      fillPlane(p->built.blocks[static_cast<std::size_t>(j)], p->exact[j], true);
      fillPlane(p->built.blocks[static_cast<std::size_t>(j)], p->euler[j], false);
    }
    p->N = p->scenario.steps();
    return p;
  }();
  return *s;
}

template <bool kCos = false>
RefResult reference(const RefPlane (&c)[2]) {
  const Setup& s = setup();
  return referenceRun<kCos>(c, 0.8, 0.3, s.scenario.Ts, s.N);
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// The reference against the shared file's printout, and the engine against the reference.
bool check() {
  Setup& s = setup();
  const RefResult eu = reference(s.euler), ex = reference(s.exact), ec = reference<true>(s.exact);
  engine::Evaluation ev;
  engine::evaluate(s.prepared, s.built.controller, ev);
  const double eh = ev.trace.y_seen.back()[0], evv = ev.trace.y_seen.back()[1];
  std::printf(
      "reference (Euler on saturation, as ../shared/bench/reference_loop.cpp): final y sum "
      "%.6f, IAE h %.4f v %.4f (that file prints 1.100000, 1.1274, 0.3408)\n",
      eu.alpha_h + eu.alpha_v, eu.iae_h, eu.iae_v);
  std::printf(
      "reference (exact integrator on saturation, as the runtime): final %.12f %.12f, IAE %.12f "
      "%.12f\nengine:                                                  final %.12f %.12f, IAE "
      "%.12f %.12f\n",
      ex.alpha_h, ex.alpha_v, ex.iae_h, ex.iae_v, eh, evv, ev.horizontal.iae, ev.vertical.iae);
  const auto near = [](double a, double b, double tol) { return std::abs(a - b) <= tol; };
  const bool ok =
      near(eu.alpha_h + eu.alpha_v, 1.1, 5e-7) && near(eu.iae_h, 1.1274, 5e-5) &&
      near(eu.iae_v, 0.3408, 5e-5) && near(ex.alpha_h, eh, 1e-9) && near(ex.alpha_v, evv, 1e-9) &&
      // the engine's IAE also counts the last sample (k = N), whose error is ~0
      near(ex.iae_h, ev.horizontal.iae, 1e-8) && near(ex.iae_v, ev.vertical.iae, 1e-8) &&
      ec.alpha_h == ex.alpha_h && ec.alpha_v == ex.alpha_v && ec.iae_v == ex.iae_v;
  std::printf("check: %s\n", ok ? "same work, same answer" : "MISMATCH");
  return ok;
}

void BM_ReferenceLoop(benchmark::State& st) {
  Setup& s = setup();
  for (auto _ : st) benchmark::DoNotOptimize(reference(s.exact));
}
BENCHMARK(BM_ReferenceLoop)->Unit(benchmark::kMicrosecond);

void BM_EngineEvaluation(benchmark::State& st) {
  Setup& s = setup();
  engine::Evaluation ev;  // reused, as each campaign thread does
  engine::evaluate(s.prepared, s.built.controller, ev);
  long allocs = 0;
  for (auto _ : st) {
    const long a0 = tras::test::allocations();
    engine::evaluate(s.prepared, s.built.controller, ev);
    allocs = tras::test::allocations() - a0;
    benchmark::DoNotOptimize(ev.horizontal.iae);
  }
  st.counters["allocs_per_eval"] = static_cast<double>(allocs);
}
BENCHMARK(BM_EngineEvaluation)->Unit(benchmark::kMicrosecond);

/// All three, alternately, on the thread CPU clock: ratio = engine CPU time / reference CPU
/// time; ratio_sincos = the same against the reference that also computes the zero cos term.
void BM_KernelRatio(benchmark::State& st) {
  Setup& s = setup();
  engine::Evaluation ev;
  engine::evaluate(s.prepared, s.built.controller, ev);
  double t_ref = 0, t_eng = 0, t_cos = 0;
  for (auto _ : st) {
    const double t0 = threadCpuSeconds();
    benchmark::DoNotOptimize(reference(s.exact));
    const double t1 = threadCpuSeconds();
    engine::evaluate(s.prepared, s.built.controller, ev);
    benchmark::DoNotOptimize(ev.horizontal.iae);
    const double t2 = threadCpuSeconds();
    benchmark::DoNotOptimize(reference<true>(s.exact));
    const double t3 = threadCpuSeconds();
    t_ref += t1 - t0, t_eng += t2 - t1, t_cos += t3 - t2;
  }
  const double n = static_cast<double>(st.iterations());
  st.counters["reference_us"] = 1e6 * t_ref / n;
  st.counters["reference_sincos_us"] = 1e6 * t_cos / n;
  st.counters["engine_us"] = 1e6 * t_eng / n;
  st.counters["ratio"] = t_eng / t_ref;
  st.counters["ratio_sincos"] = t_eng / t_cos;
}
BENCHMARK(BM_KernelRatio)->Unit(benchmark::kMicrosecond);

/// The closed loop alone (sim::runClosedLoop, no metrics) against the reference, alternately on
/// the thread CPU clock: loop_ratio = loop / reference; the rest of BM_KernelRatio's ratio is
/// the metrics (engine::measure).
void BM_LoopRatio(benchmark::State& st) {
  Setup& s = setup();
  const auto& m = std::get<model::PaperModel<double>>(s.scenario.model.model);
  const auto& c0 = std::get<sim::DecoupledDilqrc<1, 1>>(s.built.controller);
  sim::ClosedLoopTrace tr;
  const model::State<double> x0 = model::State<double>::Zero();
  double t_ref = 0, t_loop = 0;
  for (auto _ : st) {
    const double t0 = threadCpuSeconds();
    benchmark::DoNotOptimize(reference(s.exact));
    const double t1 = threadCpuSeconds();
    auto c = c0;
    sim::FixedStepper<model::PaperModel<double>> stp(m, sim::Method::Rk4, 1);
    sim::runClosedLoop(m, stp, c, s.prepared.inputs, s.prepared.options, x0, tr);
    benchmark::DoNotOptimize(tr.y_seen.back());
    const double t2 = threadCpuSeconds();
    t_ref += t1 - t0, t_loop += t2 - t1;
  }
  st.counters["loop_ratio"] = t_loop / t_ref;
  st.counters["loop_us"] = 1e6 * t_loop / static_cast<double>(st.iterations());
}
BENCHMARK(BM_LoopRatio)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  if (!check()) return 1;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
