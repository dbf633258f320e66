// `tras plant SCENARIO`: the scenario's nonlinear model served in real time on loopback for
// `tras rig` (src/rig/plant.hpp); writes a run directory (kind "plant").
#include <arpa/inet.h>

#include <cstdio>
#include <filesystem>

#include "cli/commands.hpp"
#include "cli/format.hpp"
#include "config/scenario.hpp"
#include "engine/evaluate.hpp"
#include "results/manifest.hpp"
#include "results/names.hpp"
#include "results/rig_run.hpp"
#include "results/run_dir.hpp"
#include "rig/clock.hpp"
#include "rig/interrupt.hpp"
#include "rig/plant.hpp"
#include "rig/timing.hpp"
#include "util/error.hpp"

namespace tras::cli {
namespace {
namespace fs = std::filesystem;

struct Options {
  std::string scenario, out;
  std::string listen = "127.0.0.1:47800";
  double timeout = 0.1, connect_timeout = 30;
  unsigned max_late = 25;
  int priority = 80;
  bool quiet = false, force = false, no_report = false;
};

void writePlantTraces(const fs::path& file, const sim::ClosedLoopTrace& tr) {
  std::vector<std::string> names = {
      "t",       "r_h",     "r_v",     "alpha_h",   "alpha_v",   "alpha_h_meas", "alpha_v_meas",
      "w_h_rpm", "w_v_rpm", "x1",      "x2",        "x3",        "x4",           "x5",
      "x6",      "u_h_sat", "u_v_sat", "u_h_plant", "u_v_plant", "limits"};
  std::vector<std::vector<double>> c(names.size());
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    std::size_t i = 0;
    c[i++].push_back(tr.t[k]);
    c[i++].push_back(tr.r[k][0]), c[i++].push_back(tr.r[k][1]);
    c[i++].push_back(tr.y_seen[k][0]), c[i++].push_back(tr.y_seen[k][1]);
    for (int j = 0; j < 4; ++j) c[i++].push_back(tr.y_meas[k][j]);
    for (int j = 0; j < 6; ++j) c[i++].push_back(tr.x[k][j]);
    c[i++].push_back(tr.u_sat[k][0]), c[i++].push_back(tr.u_sat[k][1]);
    c[i++].push_back(tr.u_plant[k][0]), c[i++].push_back(tr.u_plant[k][1]);
    c[i++].push_back(tr.flags[k]);
  }
  results::writeColumnsCsv(file, names, c);
}

int plantRun(const Options& o) {
  const config::Scenario s = config::loadScenario(o.scenario);
  if (s.open_loop)
    throw InputError(o.scenario, "reference", "a closed-loop scenario (the rig closes the loop)");
  const sockaddr_in local = rig::parseLoopback(o.listen, "--listen");
  const fs::path dir = o.out.empty() ? fs::path("results") / "plant" / s.name : fs::path(o.out);
  const auto lock = results::prepareRunDir(dir, o.force);
  rig::UdpSocket sock(local);
  rig::PlantOptions po;
  po.timeout_s = o.timeout, po.connect_timeout_s = o.connect_timeout, po.max_late = o.max_late;
  const rig::RealtimeStatus rt = rig::enableRealtime(o.priority);
  if (!o.quiet) {
    std::printf("plant: %s (%s model) on 127.0.0.1:%u, Ts = %g s, waiting for the rig\n",
                s.name.c_str(), s.model.kind(), sock.port(), s.Ts);
    std::fflush(stdout);
  }
  sim::ClosedLoopTrace tr;
  std::vector<results::TimingRow> timing;
  rig::PlantResult res;
  {
    rig::InterruptFlag intr;
    res = rig::servePlant(s, engine::closedLoopInputs(s), engine::closedLoopOptions(s), sock, po,
                          tr, timing, intr.flag());
  }
  rig::disableRealtime();
  if (res.reason == rig::StopReason::Mismatch) throw InputError(o.scenario, "Ts", res.detail);

  const rig::RunTiming t = rig::summarise(timing, s.Ts);
  results::RigSummary sum;
  sum.role = "plant", sum.scenario = s.name, sum.Ts = s.Ts;
  sum.samples_planned = static_cast<std::uint32_t>(s.steps() + 1);
  sum.samples_run = res.samples_run;
  sum.stop_reason = rig::reasonName(res.reason), sum.stop_detail = res.detail;
  sum.sched_fifo = rt.sched_fifo, sum.mlockall = rt.mlockall, sum.priority = rt.priority;
  sum.realtime_note = rt.note;
  sum.period_error = t.period_error, sum.wake_late = t.wake_late, sum.latency = t.latency;
  sum.compute = t.compute, sum.misses = t.misses;
  sum.late = res.late, sum.bad_datagrams = res.bad;
  sum.final_command = res.final_command, sum.stop_datagrams_sent = res.stop_datagrams;
  fs::create_directories(dir / results::file::kInputs);
  results::writeRigSummary(dir, sum);
  results::writeTimingCsv(dir, timing);
  writePlantTraces(dir / results::file::kTraces, tr);
  auto inputs = results::recordInputs({{"scenario", s.file}, {"model", s.model_file}}, dir);
  results::writeManifest(dir,
                         results::newManifest(results::RunKind::Plant, s.name, std::move(inputs)));
  if (!o.quiet) {
    std::printf("plant: %u of %u samples, stop: %s%s%s\n", res.samples_run, sum.samples_planned,
                sum.stop_reason.c_str(), res.detail.empty() ? "" : " - ", res.detail.c_str());
    std::printf("  real time: SCHED_FIFO %s, mlockall %s%s%s\n", rt.sched_fifo ? "yes" : "no",
                rt.mlockall ? "yes" : "no", rt.note.empty() ? "" : "; ", rt.note.c_str());
    std::printf(
        "  period error p50/p99/max %.1f / %.1f / %.1f us; command latency (plant send "
        "-> command received) %.1f / %.1f / %.1f us; misses %u\n",
        t.period_error.p50_us, t.period_error.p99_us, t.period_error.max_us, t.latency.p50_us,
        t.latency.p99_us, t.latency.max_us, t.misses);
    std::printf("  wrote %s/{rig.json, timing.csv, traces.csv, inputs/}\n", dir.string().c_str());
  }
  if (!o.no_report) writeRunReport(dir.string(), o.quiet);
  if (res.reason == rig::StopReason::Interrupted) return 130;
  return res.reason == rig::StopReason::Finished ? 0 : kExitRunFailed;
}

}  // namespace

void addPlantCommand(CLI::App& app, std::function<int()>& run) {
  static Options o;
  auto* c = app.add_subcommand(
      "plant",
      "Serve a closed-loop scenario's nonlinear model in real time for `tras rig` (UDP on\n"
      "loopback, docs/rig-protocol.md): waits for the rig's Hello, then every Ts sends the\n"
      "measurement (with the scenario's noise, quantisation, disturbances), waits for the\n"
      "command, and integrates the sample with the scenario's integrator. A command missing\n"
      "its period is held (a miss); no command for --timeout, too many misses, the rig's Stop\n"
      "or the plant's failure (end stop, overspeed) stops it with zero input. Writes\n"
      "results/plant/<scenario>/ (rig.json with the command latency, timing.csv, traces.csv).\n"
      "Exit 0 finished, 4 stopped early, 2 bad input, 3 not written, 130 interrupted.");
  c->add_option("SCENARIO", o.scenario, "closed-loop scenario (model, integrator, signals)")
      ->required();
  c->add_option("--listen", o.listen, "address to serve on (loopback HOST:PORT)")
      ->default_str("127.0.0.1:47800");
  c->add_option("--out", o.out, "output directory (default results/plant/<scenario name>)");
  c->add_option("--timeout", o.timeout,
                "stop when no command came in --timeout/Ts of its own periods in a row [s]")
      ->default_str("0.1");
  c->add_option("--connect-timeout", o.connect_timeout, "wait this long for the rig [s]")
      ->default_str("30");
  c->add_option("--max-late", o.max_late, "stop beyond this many commands missing their period")
      ->default_str("25");
  c->add_option("--priority", o.priority, "SCHED_FIFO priority (0: do not ask)")->default_str("80");
  c->add_flag("--quiet,-q", o.quiet, "print nothing but errors");
  c->add_flag("--force", o.force, "replace an earlier run in the output directory");
  c->add_flag("--no-report", o.no_report, "skip report.md/report.html and the figures");
  c->callback([&run] { run = [] { return plantRun(o); }; });
}

}  // namespace tras::cli
