// One complete candidate evaluation (design of both planes + 30 s closed-loop simulation on
// `inteco` at 10 ms with DP5 + metrics), and the simulation part alone, to compare with the
// open-loop reference loop of tras_bench_sim (target: simulation part <= 2x that loop).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "config/controller_file.hpp"
#include "config/scenario.hpp"
#include "engine/batch.hpp"
#include "engine/campaign.hpp"
#include "engine/controller.hpp"
#include "engine/evaluate.hpp"
#include "engine/evaluate_lanes.hpp"
#include "engine/shared_designs.hpp"

#include "tests/util/counting_new.hpp"

namespace {
using namespace tras;
const std::string kSrc = TRAS_SOURCE_DIR;

struct Fixture {
  config::Scenario s = config::loadScenario(kSrc + "/scenarios/paper_step.yaml");
  config::ControllerFile c =
      config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_paper.yaml");
};
Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_FullEvaluation(benchmark::State& st) {
  Fixture& f = fixture();
  const engine::PreparedScenario p = engine::prepare(f.s, /*record_full=*/false);
  engine::Evaluation ev;  // reused, as each campaign thread does
  for (auto _ : st) {
    const engine::BuiltController bc = engine::buildController(f.c);
    engine::evaluate(p, bc.controller, ev);
    benchmark::DoNotOptimize(ev.horizontal.iae);
  }
  st.counters["ns_per_step"] =
      benchmark::Counter(3000.0 * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FullEvaluation)->Unit(benchmark::kMicrosecond);

void BM_DesignOnly(benchmark::State& st) {
  Fixture& f = fixture();
  for (auto _ : st) {
    const engine::BuiltController bc = engine::buildController(f.c);
    benchmark::DoNotOptimize(&bc);
  }
}
BENCHMARK(BM_DesignOnly)->Unit(benchmark::kMicrosecond);

// Both planes from a spec: Arg 0 everything (control::DesignParts::All), 1 the gains a tuning
// run needs (DesignParts::Gains: no loop models).
void BM_DesignParts(benchmark::State& st) {
  const engine::ControllerSpec spec = engine::controllerSpec(fixture().c);
  const auto parts = st.range(0) ? control::DesignParts::Gains : control::DesignParts::All;
  for (auto _ : st) {
    const engine::BuiltController bc = engine::buildController(spec, false, nullptr, parts);
    benchmark::DoNotOptimize(&bc);
  }
}
BENCHMARK(BM_DesignParts)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The closed-loop simulation alone: prebuilt inputs, controller and trace storage reserved by
// runClosedLoop; allocations counted per run (they do not grow with the run length).
void BM_ClosedLoopSimulation(benchmark::State& st) {
  Fixture& f = fixture();
  const engine::BuiltController bc = engine::buildController(f.c);
  const sim::ClosedLoopInputs in = engine::closedLoopInputs(f.s);
  sim::ClosedLoopOptions opt = engine::closedLoopOptions(f.s);
  opt.record_full = st.range(0) != 0;
  const auto& m = std::get<model::IntecoModel<double>>(f.s.model.model);
  const auto& ctrl0 = std::get<sim::DecoupledDilqrc<1, 1>>(bc.controller);
  long allocs = 0;
  for (auto _ : st) {
    auto ctrl = ctrl0;
    sim::FixedStepper<model::IntecoModel<double>> stepper(m, sim::Method::Dp5, 1);
    const long a0 = tras::test::allocations();
    sim::ClosedLoopTrace tr =
        sim::runClosedLoop(m, stepper, ctrl, in, opt, model::State<double>::Zero());
    allocs = tras::test::allocations() - a0;
    benchmark::DoNotOptimize(tr.x.back());
  }
  st.counters["ns_per_step"] =
      benchmark::Counter(3000.0 * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["allocs_per_run"] = static_cast<double>(allocs);
}
BENCHMARK(BM_ClosedLoopSimulation)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);  // full, lean
// The trace of the kernel benchmark's scenario (bench/reference/scenario.yaml: 30 s at 10 ms,
// steps from rest, saturating DILQRC) that the metrics benchmarks measure.
struct MetricsInput {
  config::Scenario s = config::loadScenario(kSrc + "/bench/reference/scenario.yaml");
  engine::BuiltController bc = engine::buildController(fixture().c);
  engine::PreparedScenario p = engine::prepare(s, /*record_full=*/false);
  engine::Evaluation ev;
  MetricsInput() { engine::evaluate(p, bc.controller, ev); }
};

// metrics::compute alone, both planes, on MetricsInput's trace, the columns copied out (as
// engine::measure did before computePair). samples_per_s counts both planes' samples.
void BM_Metrics(benchmark::State& st) {
  const MetricsInput in;
  const engine::PreparedScenario& p = in.p;
  const engine::Evaluation& ev = in.ev;
  const sim::ClosedLoopTrace& tr = ev.trace;
  const std::size_t n = tr.t.size();
  std::array<std::array<std::vector<double>, 4>, 2> col;
  for (int j = 0; j < 2; ++j) {
    for (auto& c : col[j]) c.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      col[j][0][k] = tr.r[k][j], col[j][1][k] = tr.y_seen[k][j];
      col[j][2][k] = tr.u[k][j], col[j][3][k] = tr.u_sat[k][j];
    }
  }
  for (auto _ : st) {
    for (int j = 0; j < 2; ++j) {
      const metrics::PlaneMetrics m = metrics::compute(
          metrics::Signals{tr.t, col[j][0], col[j][1], col[j][2], col[j][3]}, p.metric_options);
      benchmark::DoNotOptimize(m.settling_time);
    }
  }
  st.counters["samples_per_s"] =
      benchmark::Counter(2.0 * static_cast<double>(n) * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Metrics)->Unit(benchmark::kMicrosecond);

// metrics::computePair on the same trace, read in place (the planes interleaved per sample as
// the trace stores them), as engine::measure calls it.
void BM_MetricsPair(benchmark::State& st) {
  const MetricsInput in;
  const engine::PreparedScenario& p = in.p;
  const engine::Evaluation& ev = in.ev;
  const sim::ClosedLoopTrace& tr = ev.trace;
  const std::size_t n = tr.t.size();
  const auto pairs = [n](const double* first) { return std::span<const double>(first, 2 * n); };
  const metrics::PairSignals sig{tr.t, pairs(tr.r.front().data()), pairs(tr.y_seen.front().data()),
                                 pairs(tr.u.front().data()), pairs(tr.u_sat.front().data())};
  metrics::PairScratch scratch;
  for (auto _ : st) {
    const auto m = metrics::computePair(sig, p.metric_options, scratch);
    benchmark::DoNotOptimize(m[1].settling_time);
  }
  st.counters["samples_per_s"] =
      benchmark::Counter(2.0 * static_cast<double>(n) * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MetricsPair)->Unit(benchmark::kMicrosecond);

// The campaign's batch evaluator on the default campaign (paper.yaml: the 12 s tuning step),
// one PSO-sized batch of 50 horizontal-phase candidates spread over the search box.
struct PaperBatch {
  config::CampaignFile c = engine::loadCampaign(kSrc + "/scenarios/campaigns/paper.yaml");
  engine::CampaignContext ctx = engine::prepareContext(c);
  std::vector<engine::ControllerSpec> batch;
  PaperBatch() {
    const std::vector<config::SearchParameter> ps{c.search[0], c.search[1]};  // horizontal Q11, R
    const engine::ControllerSpec base = engine::controllerSpec(c.base);
    for (int i = 0; i < 50; ++i) {
      const double u = (i % 10) / 9.0, v = (i / 10) / 4.0;
      const double q = std::pow(10.0, std::log10(c.search[0].lower) +
                                          u * std::log10(c.search[0].upper / c.search[0].lower));
      const double r = std::pow(10.0, std::log10(c.search[1].lower) +
                                          v * std::log10(c.search[1].upper / c.search[1].lower));
      const std::vector<double> values{q, r};
      batch.push_back(engine::applyParameters(base, ps, values));
    }
  }
};
PaperBatch& paperBatch() {
  static PaperBatch b;
  return b;
}

// The batch through engine::evaluateBatch (designs, then the runs in groups of laneWidth()
// candidates on engine::evaluateLanes) on 1 and 2 threads: evaluations per second and, from
// the two rows, the parallel efficiency; lane_width = the width used (TRAS_LANES overrides).
void BM_BatchEvaluation(benchmark::State& st) {
  PaperBatch& b = paperBatch();
  for (auto _ : st) {
    auto scores = engine::evaluateBatch(b.batch, b.ctx, engine::Phase::Horizontal,
                                        static_cast<int>(st.range(0)));
    benchmark::DoNotOptimize(scores.data());
  }
  st.counters["evals_per_s"] =
      benchmark::Counter(50.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["lane_width"] = engine::laneWidth();
}
BENCHMARK(BM_BatchEvaluation)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same batch the way the engine did it before lanes, on one thread: design each candidate
// (the fixed plane shared), then one scoreScenario (one evaluate()) per run. Against
// BM_BatchEvaluation/1 in the same run: the lanes' gain per core, design included.
void BM_BatchOneByOne(benchmark::State& st) {
  PaperBatch& b = paperBatch();
  for (auto _ : st) {
    const engine::SharedDesigns shared(b.batch);
    double sum = 0;
    for (const auto& cand : b.batch) {
      std::string failure;
      engine::RequirementScore loops;
      const auto ctrl = engine::designCandidate(cand, b.ctx, engine::Phase::Horizontal, &failure,
                                                &loops, &shared);
      for (const auto& p : b.ctx.scenarios)
        sum += ctrl ? engine::scoreScenario(p, *ctrl, b.ctx.objective, engine::Phase::Horizontal,
                                            &b.ctx.requirements)
                          .cost
                    : 0;
    }
    benchmark::DoNotOptimize(sum);
  }
  st.counters["evals_per_s"] =
      benchmark::Counter(50.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BatchOneByOne)->Unit(benchmark::kMillisecond)->UseRealTime();

// The run stage alone (controllers designed once, outside the loop): the 50 runs through
// evaluateLanes in groups of W = range(0) (1: one evaluate() each; a width this CPU does not
// run: one by one); runs per second on one thread, the lanes' gain per core against W = 1.
void BM_BatchRuns(benchmark::State& st) {
  PaperBatch& b = paperBatch();
  const engine::SharedDesigns shared(b.batch);
  std::vector<engine::AnyController> ctrl;
  for (const auto& cand : b.batch) ctrl.push_back(*engine::designCandidate(cand, nullptr, &shared));
  std::vector<const engine::AnyController*> ptr;
  for (const auto& c : ctrl) ptr.push_back(&c);
  const int w = static_cast<int>(st.range(0));
  std::vector<engine::Evaluation> ev(static_cast<std::size_t>(w));
  const engine::PreparedScenario& p = b.ctx.scenarios[0];
  for (auto _ : st) {
    for (std::size_t i = 0; i < ptr.size(); i += ev.size()) {
      const std::size_t n = std::min(ev.size(), ptr.size() - i);
      engine::evaluateLanes(p, std::span(ptr).subspan(i, n), std::span(ev).first(n), w);
    }
    benchmark::DoNotOptimize(ev[0].horizontal.iae);
  }
  st.counters["runs_per_s"] =
      benchmark::Counter(50.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["lanes_run"] = engine::laneWidthRuns(w) ? 1 : 0;
}
BENCHMARK(BM_BatchRuns)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
