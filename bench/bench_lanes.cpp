// Evaluations per second of engine::evaluateLanes at each lane width against evaluate() one
// by one, in the same run, on the paper tuning scenario (inteco model, DP5, 12 s, quantised:
// scenarios/paper_step_tuning.yaml) and the kernel bench's scenario (paper model, RK4, 30 s:
// bench/reference/scenario.yaml), 16 candidates around scenarios/controllers/dilqrc_paper.yaml
// (gains scaled by 0.8..1.2, some saturating; none failing). Design is not timed.
// BM_LanesRatio times every width and the scalar path alternately on the thread CPU clock and
// reports speedup_wN = CPU time one by one / CPU time in lanes of width N (evaluations/s per
// core); BM_Lanes/<scenario>/<width> gives the rates (width 1: one by one).
#include <benchmark/benchmark.h>

#include <time.h>

#include <string>
#include <vector>

#include "config/controller_file.hpp"
#include "config/scenario.hpp"
#include "engine/controller.hpp"
#include "engine/evaluate_lanes.hpp"

namespace {
using namespace tras;
const std::string kSrc = TRAS_SOURCE_DIR;
using Ctl = sim::DecoupledDilqrc<1, 1>;
constexpr int kCandidates = 16;

struct Case {
  config::Scenario scenario;
  engine::PreparedScenario prepared;
  std::vector<engine::AnyController> controllers;
  std::vector<const engine::AnyController*> ptr;
  std::vector<engine::Evaluation> ev;
};

Case* makeCase(const std::string& file) {
  auto* c = new Case{config::loadScenario(kSrc + file), {}, {}, {}, {}};
  c->prepared = engine::prepare(c->scenario, /*record_full=*/false);
  const auto built = engine::buildController(
      config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_paper.yaml"));
  const auto& base = std::get<Ctl>(built.controller);
  for (int i = 0; i < kCandidates; ++i) {
    auto gh = base.horizontal().gains(), gv = base.vertical().gains();
    const double f = 0.8 + 0.4 * i / (kCandidates - 1);
    for (auto& k : gh.K[0]) k *= f;
    for (auto& k : gv.K[0]) k *= 2.0 - f;
    if (i % 4 == 1) gh.u_max[0] = 0.5;
    c->controllers.emplace_back(Ctl(gh, gv));
  }
  for (const auto& x : c->controllers) c->ptr.push_back(&x);
  c->ev.resize(kCandidates);
  return c;
}

Case& tuning() {
  static Case* c = makeCase("/scenarios/paper_step_tuning.yaml");
  return *c;
}
Case& kernel() {
  static Case* c = makeCase("/bench/reference/scenario.yaml");
  return *c;
}

void runOnce(Case& c, int width) {
  if (width == 1)
    for (int i = 0; i < kCandidates; ++i) engine::evaluate(c.prepared, c.controllers[i], c.ev[i]);
  else
    engine::evaluateLanes(c.prepared, c.ptr, c.ev, width);
  benchmark::DoNotOptimize(c.ev.back().horizontal.iae);
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// range(0): 0 = tuning (inteco DP5 12 s), 1 = kernel (paper RK4 30 s); range(1): width.
void BM_Lanes(benchmark::State& st) {
  Case& c = st.range(0) == 0 ? tuning() : kernel();
  const int w = static_cast<int>(st.range(1));
  if (!engine::laneWidthRuns(w)) {
    st.SkipWithError("width does not run on this CPU");
    return;
  }
  runOnce(c, w);
  for (auto _ : st) runOnce(c, w);
  st.counters["evals_per_s"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * kCandidates, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Lanes)
    ->ArgsProduct({{0, 1}, {1, 2, 4, 8}})
    ->ArgNames({"scenario", "width"})
    ->Unit(benchmark::kMillisecond);

/// One by one and every width that runs, alternately: speedup_wN = t(one by one) / t(wN).
void BM_LanesRatio(benchmark::State& st) {
  Case& c = st.range(0) == 0 ? tuning() : kernel();
  const int widths[] = {1, 2, 4, 8};
  double t[4] = {0, 0, 0, 0};
  for (int w : widths)
    if (engine::laneWidthRuns(w)) runOnce(c, w);
  for (auto _ : st)
    for (int i = 0; i < 4; ++i) {
      if (!engine::laneWidthRuns(widths[i])) continue;
      const double t0 = threadCpuSeconds();
      runOnce(c, widths[i]);
      t[i] += threadCpuSeconds() - t0;
    }
  const double n = static_cast<double>(st.iterations()) * kCandidates;
  st.counters["scalar_us_per_eval"] = 1e6 * t[0] / n;
  for (int i = 1; i < 4; ++i)
    if (t[i] > 0) {
      st.counters["w" + std::to_string(widths[i]) + "_us_per_eval"] = 1e6 * t[i] / n;
      st.counters["speedup_w" + std::to_string(widths[i])] = t[0] / t[i];
    }
  st.counters["default_width"] = engine::laneWidth();
}
BENCHMARK(BM_LanesRatio)->Arg(0)->Arg(1)->ArgName("scenario")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
