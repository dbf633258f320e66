// `tras simulate SCENARIO`: an open-loop run of a scenario's input signals through its plant;
// writes results/<name>/ (traces.csv, summary.json, inputs/) and prints a summary.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/format.hpp"
#include "config/controller_file.hpp"
#include "config/scenario.hpp"
#include "engine/evaluate.hpp"
#include "engine/run_record.hpp"
#include "results/open_loop_run.hpp"
#include "results/run_dir.hpp"
#include "results/verdict.hpp"
#include "sim/open_loop.hpp"
#include "util/error.hpp"

namespace tras::cli {
namespace {
namespace fs = std::filesystem;

struct Options {
  std::string scenario;
  std::string controller;
  std::string out;
  bool quiet = false;
  bool no_report = false;
  bool force = false;
};

int simulateClosedLoop(const Options& o, const config::Scenario& s) {
  if (o.controller.empty())
    throw InputError(o.scenario, "reference",
                     "a closed-loop scenario needs --controller FILE (a tras-controller/1 file)");
  const config::ControllerFile cf = config::loadControllerFile(o.controller);
  engine::checkSampleTime(s, cf.Ts, o.controller);
  const engine::BuiltController bc = engine::buildController(cf);
  const auto t0 = std::chrono::steady_clock::now();
  const engine::Evaluation ev = engine::evaluate(s, bc.controller);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const fs::path dir =
      o.out.empty() ? fs::path("results") / (s.name + "__" + cf.name) : fs::path(o.out);
  const auto lock = results::prepareRunDir(dir, o.force);
  engine::writeClosedLoopRun(dir, s, cf, ev, wall);
  if (!o.quiet) {
    std::printf("scenario %s, controller %s (%s), %s model, %s, Ts = %g s, %g s, %.1f ms wall\n",
                s.name.c_str(), cf.name.c_str(),
                cf.kind == config::ControllerFile::Kind::Dilqrc ? "DILQRC" : "CCPIDC",
                s.model.kind(), sim::methodName(s.integrator.method), s.Ts, s.duration, wall * 1e3);
    std::printf("  %-10s %7s %7s %8s %8s %8s %9s %7s %6s\n", "plane", "RT [s]", "ST [s]", "OV [%]",
                "IAE", "IAC", "TV", "max|u|", "sat%");
    for (int p = 0; p < 2; ++p) {
      const auto& m = p == 0 ? ev.horizontal : ev.vertical;
      std::printf("  %-10s %7.2f %7.2f%s %8.2f %8.2f %8.2f %9.2f %7.3f %6.1f\n",
                  p == 0 ? "horizontal" : "vertical", m.rise_time, m.settling_time,
                  m.settled ? " " : "*", m.overshoot, m.iae, m.iac, m.tv, m.u_max,
                  100 * m.sat_fraction);
    }
    std::printf("  (ST: %g %% band around the %s; * = not settled, ST = window length)\n",
                100 * s.closed.settling_band,
                s.closed.settling_measured_final ? "measured final value" : "reference");
    if (ev.failed) std::printf("  RUN FAILED: %s (penalty %.1f)\n", ev.failure.c_str(), ev.penalty);
    for (int p = 0; p < 2; ++p) {
      const results::PlaneVerdict v = results::planeVerdict(p == 0 ? ev.horizontal : ev.vertical,
                                                            results::standingStillIae(ev.trace, p));
      if (!ev.failed && !v.ok())
        std::printf("  NOT A RESULT (%s): %s\n", p == 0 ? "horizontal" : "vertical",
                    results::verdictText(v).c_str());
    }
    std::printf("  wrote %s/{traces.csv, metrics.json, metrics.csv, inputs/}\n",
                dir.string().c_str());
  }
  if (!o.no_report) writeRunReport(dir.string(), o.quiet);
  return ev.failed ? kExitRunFailed : 0;
}

int simulate(const Options& o) {
  const config::Scenario s = config::loadScenario(o.scenario);
  if (!s.open_loop) return simulateClosedLoop(o, s);
  if (!o.controller.empty())
    throw InputError(o.scenario, "input", "an open-loop scenario takes no --controller");
  const int N = s.steps();
  const std::vector<double> uh = sim::sample(s.u_h, s.Ts, N + 1);
  const std::vector<double> uv = sim::sample(s.u_v, s.Ts, N + 1);
  std::vector<model::Input<double>> u(N + 1);
  for (int k = 0; k <= N; ++k) u[k] = model::Input<double>(uh[k], uv[k]);

  const auto t0 = std::chrono::steady_clock::now();
  const sim::Trace tr = std::visit(
      [&](const auto& m) {
        const auto& i = s.initial;
        const model::State<double> x0 =
            m.stateFrom(i.alpha_h, i.omega_h, i.w_h, i.alpha_v, i.omega_v, i.w_v);
        return sim::runOpenLoop(m, s.integrator, u, x0, s.Ts);
      },
      s.model.model);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const fs::path dir = o.out.empty() ? fs::path("results") / s.name : fs::path(o.out);
  const auto lock = results::prepareRunDir(dir, o.force);
  results::OpenLoopSummary sum;
  sum.scenario = s.name, sum.model = s.model.kind(), sum.model_file = s.model_file;
  sum.integrator = sim::methodName(s.integrator.method), sum.substeps = s.integrator.substeps;
  sum.Ts = s.Ts, sum.duration = s.duration, sum.wall_time_s = wall;
  sum = results::writeOpenLoopRun(dir, sum, tr, {{"scenario", s.file}, {"model", s.model_file}});
  const results::Range &ah = sum.alpha_h, &av = sum.alpha_v, &wh = sum.w_h, &wv = sum.w_v;
  const auto& limit_names = results::kLimitNames;

  if (!o.quiet) {
    std::printf("scenario %s: %s model, %s x%d, Ts = %g s, %g s (%zu samples), %.1f ms wall\n",
                s.name.c_str(), s.model.kind(), sim::methodName(s.integrator.method),
                s.integrator.substeps, s.Ts, s.duration, tr.t.size(), wall * 1e3);
    std::printf("  %-18s %12s %12s %12s\n", "signal", "min", "max", "final");
    auto row = [](const char* n, const results::Range& r) {
      std::printf("  %-18s %12.5g %12.5g %12.5g\n", n, r.min, r.max, r.final_value);
    };
    row("alpha_h [rad]", ah), row("alpha_v [rad]", av), row("w_h [rpm]", wh), row("w_v [rpm]", wv);
    for (int b = 0; b < 4; ++b)
      if (tr.samples_at_limit[b] > 0)
        std::printf("  note: %s active for %d samples\n", limit_names[b], tr.samples_at_limit[b]);
    if (tr.failed) std::printf("  RUN FAILED: %s\n", tr.failure.c_str());
    std::printf("  wrote %s/{traces.csv, summary.json, inputs/}\n", dir.string().c_str());
  }
  if (!o.no_report) writeRunReport(dir.string(), o.quiet);
  return tr.failed ? kExitRunFailed : 0;
}

}  // namespace

void addSimulateCommand(CLI::App& app, std::function<int()>& run) {
  static Options o;
  auto* c = app.add_subcommand(
      "simulate",
      "Simulate a scenario. Open-loop scenarios (an `input:` section) run their input signals\n"
      "through the plant and write results/<name>/traces.csv (time, inputs, outputs, states,\n"
      "active limits), summary.json and a copy of the inputs. Closed-loop scenarios (a\n"
      "`reference:` section) need --controller FILE: the runtime controller step runs in the\n"
      "loop; writes results/<scenario>__<controller>/traces.csv (references, outputs, states,\n"
      "u, saturated u, observer estimates, integrator states), metrics.json, metrics.csv and\n"
      "the inputs, and prints the metrics per plane. A failed run (non-finite state, end stop,\n"
      "rotor overspeed) is reported with its penalty, its files are written and it exits 4;\n"
      "bad input exits 2; an output that cannot be written (disk full) exits 3. An --out\n"
      "folder holding another run is refused unless --force (which replaces that run): runs\n"
      "are never mixed in one folder.");
  c->add_option("SCENARIO", o.scenario, "scenario file (e.g. scenarios/openloop_default.yaml)")
      ->required();
  c->add_option("--controller,-c", o.controller,
                "controller file (tras-controller/1) for closed-loop scenarios");
  c->add_option("--out", o.out, "output directory (default results/<scenario name>)");
  c->add_flag("--quiet,-q", o.quiet, "print nothing but errors");
  c->add_flag("--force", o.force,
              "replace an earlier run in the output directory (else an existing run is refused: "
              "runs are never mixed)");
  c->add_flag("--no-report", o.no_report, "skip report.md/report.html and the figures");
  c->callback([&run] { run = [] { return simulate(o); }; });
}

}  // namespace tras::cli
