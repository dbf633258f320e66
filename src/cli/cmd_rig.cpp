// `tras rig GAINS.json SCENARIO`: the exported controller in a real-time loop at the file's Ts
// against `tras plant` on loopback (src/rig); writes a run directory (kind "rig").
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
#include "rig/controller.hpp"
#include "rig/interrupt.hpp"
#include "rig/loop.hpp"
#include "rig/timing.hpp"
#include "rig/udp_io.hpp"
#include "util/error.hpp"

namespace tras::cli {
namespace {
namespace fs = std::filesystem;

struct Options {
  std::string gains, scenario, plant = "127.0.0.1:47800", out;
  double timeout = 0.1, connect_timeout = 5;
  unsigned max_lost = 25, max_late = 25;
  int priority = 80;
  bool quiet = false, force = false, no_report = false;
};

void writeRigTraces(const fs::path& file, const std::vector<rig::RigRow>& rows, double Ts) {
  std::vector<std::string> names = {"t",       "r_h",     "r_v",   "alpha_h_meas", "alpha_v_meas",
                                    "w_h_rpm", "w_v_rpm", "u_h",   "u_v",          "u_h_sat",
                                    "u_v_sat", "xhat1",   "xhat2", "xhat3",        "xhat4",
                                    "xhat5",   "xhat6",   "xa_h",  "xa_v",         "limits"};
  std::vector<std::vector<double>> c(names.size());
  for (const rig::RigRow& r : rows) {
    std::size_t i = 0;
    c[i++].push_back(r.seq * Ts);
    c[i++].push_back(r.r_h), c[i++].push_back(r.r_v);
    for (double v : r.y) c[i++].push_back(v);
    c[i++].push_back(r.u[0]), c[i++].push_back(r.u[1]);
    c[i++].push_back(r.u_sat[0]), c[i++].push_back(r.u_sat[1]);
    for (double v : r.est.x_hat) c[i++].push_back(v);
    c[i++].push_back(r.est.x_a[0]), c[i++].push_back(r.est.x_a[1]);
    c[i++].push_back(r.limits);
  }
  results::writeColumnsCsv(file, names, c);
}

int rigRun(const Options& o) {
  const config::Scenario s = config::loadScenario(o.scenario);
  if (s.open_loop)
    throw InputError(o.scenario, "reference",
                     "a closed-loop scenario (its references drive the rig's controller)");
  rig::GainController ctrl(o.gains, s.Ts);
  const sockaddr_in plant = rig::parseLoopback(o.plant, "--plant");
  const sim::ClosedLoopInputs in = engine::closedLoopInputs(s);
  rig::LoopOptions lo;
  lo.Ts = s.Ts;
  lo.samples = static_cast<std::uint32_t>(in.r_h.size());
  lo.timeout_s = o.timeout, lo.connect_timeout_s = o.connect_timeout;
  lo.max_lost = o.max_lost, lo.max_late = o.max_late;
  lo.lead_s = std::min(0.001, s.Ts / 10);
  std::visit([&](const auto& m) { lo.angle_limits = m.params().limits; }, s.model.model);

  const fs::path dir = o.out.empty() ? fs::path("results") / "rig" / s.name : fs::path(o.out);
  const auto lock = results::prepareRunDir(dir, o.force);
  rig::UdpRigIo io(plant);
  const rig::RealtimeStatus rt = rig::enableRealtime(o.priority);
  std::vector<rig::RigRow> rows;
  std::vector<results::TimingRow> timing;
  rig::LoopResult res;
  {
    rig::InterruptFlag intr;
    res = rig::runRigLoop(io, ctrl, in.r_h, in.r_v, lo, rows, timing, intr.flag());
  }
  rig::disableRealtime();
  if (io.refused() == rig::StopReason::Mismatch)
    throw InputError(o.scenario, "Ts",
                     "the plant serves another scenario (its sample time or sample count differs)");

  const rig::RunTiming t = rig::summarise(timing, s.Ts);
  results::RigSummary sum;
  sum.role = "rig", sum.scenario = s.name, sum.gain_file = o.gains;
  sum.controller_kind = ctrl.kind(), sum.Ts = s.Ts;
  sum.samples_planned = lo.samples, sum.samples_run = res.samples_run;
  sum.stop_reason = rig::reasonName(res.reason), sum.stop_detail = res.detail;
  sum.sched_fifo = rt.sched_fifo, sum.mlockall = rt.mlockall, sum.priority = rt.priority;
  sum.realtime_note = rt.note;
  sum.period_error = t.period_error, sum.wake_late = t.wake_late, sum.latency = t.latency;
  sum.compute = t.compute, sum.misses = t.misses;
  sum.lost = res.lost, sum.late = res.late, sum.bad_datagrams = res.bad;
  sum.final_command = res.final_command, sum.stop_datagrams_sent = res.stop_datagrams;
  fs::create_directories(dir / results::file::kInputs);
  results::writeRigSummary(dir, sum);
  results::writeTimingCsv(dir, timing);
  writeRigTraces(dir / results::file::kTraces, rows, s.Ts);
  auto inputs = results::recordInputs(
      {{"gains", o.gains}, {"scenario", s.file}, {"model", s.model_file}}, dir);
  results::Manifest man = results::newManifest(results::RunKind::Rig, s.name, std::move(inputs));
  man.controller_kind = ctrl.kind();
  results::writeManifest(dir, man);
  if (!o.quiet) {
    std::printf("rig: %s on %s, Ts = %g s, %u of %u samples, stop: %s%s%s\n", o.gains.c_str(),
                s.name.c_str(), s.Ts, res.samples_run, lo.samples, sum.stop_reason.c_str(),
                res.detail.empty() ? "" : " - ", res.detail.c_str());
    std::printf("  real time: SCHED_FIFO %s, mlockall %s%s%s\n", rt.sched_fifo ? "yes" : "no",
                rt.mlockall ? "yes" : "no", rt.note.empty() ? "" : "; ", rt.note.c_str());
    std::printf(
        "  period error p50/p99/max %.1f / %.1f / %.1f us; latency (plant send -> "
        "command sent) %.1f / %.1f / %.1f us\n",
        t.period_error.p50_us, t.period_error.p99_us, t.period_error.max_us, t.latency.p50_us,
        t.latency.p99_us, t.latency.max_us);
    std::printf("  misses %u, lost %u, late %u, final command (%g, %g)\n", t.misses, res.lost,
                res.late, res.final_command[0], res.final_command[1]);
    std::printf("  wrote %s/{rig.json, timing.csv, traces.csv, inputs/}\n", dir.string().c_str());
  }
  if (!o.no_report) writeRunReport(dir.string(), o.quiet);
  if (res.reason == rig::StopReason::Interrupted) return 130;
  return res.reason == rig::StopReason::Finished ? 0 : kExitRunFailed;
}

}  // namespace

void addRigCommand(CLI::App& app, std::function<int()>& run) {
  static Options o;
  auto* c = app.add_subcommand(
      "rig",
      "Run an exported gain file's controller in a real-time loop at the file's Ts against\n"
      "`tras plant` on loopback (the rehearsal of a rig run; docs/rig-protocol.md). Each\n"
      "period: sleep to its start (clock_nanosleep, CLOCK_MONOTONIC), read the plant's\n"
      "measurement, step the runtime controller (the gain file is validated by the runtime's\n"
      "loader), send the saturated command. SCHED_FIFO and mlockall are used where permitted\n"
      "(reported when not). Stops safely - zero commands, the plant told - at the end of the\n"
      "scenario, on timeout, too many lost or late measurements, a non-finite value, an end\n"
      "stop, a command outside the file's limits, or Ctrl-C. Writes results/rig/<scenario>/\n"
      "(rig.json: jitter, latency, misses, stop reason; timing.csv; traces.csv) and a report.\n"
      "Exit 0 finished, 4 stopped early, 2 bad input, 3 not written, 130 interrupted.");
  c->add_option("GAINS", o.gains, "gain file (tras-gains JSON, from tras export)")->required();
  c->add_option("SCENARIO", o.scenario, "closed-loop scenario (its references)")->required();
  c->add_option("--plant", o.plant, "the plant's address (loopback HOST:PORT)")
      ->default_str("127.0.0.1:47800");
  c->add_option("--out", o.out, "output directory (default results/rig/<scenario name>)");
  c->add_option("--timeout", o.timeout,
                "stop when no measurement came in --timeout/Ts of its own periods in a row [s]")
      ->default_str("0.1");
  c->add_option("--connect-timeout", o.connect_timeout,
                "wait this long for the plant's first measurement [s]")
      ->default_str("5");
  c->add_option("--max-lost", o.max_lost, "stop beyond this many samples without measurement")
      ->default_str("25");
  c->add_option("--max-late", o.max_late, "stop beyond this many late/out-of-order measurements")
      ->default_str("25");
  c->add_option("--priority", o.priority, "SCHED_FIFO priority (0: do not ask)")->default_str("80");
  c->add_flag("--quiet,-q", o.quiet, "print nothing but errors");
  c->add_flag("--force", o.force, "replace an earlier run in the output directory");
  c->add_flag("--no-report", o.no_report, "skip report.md/report.html and the figures");
  c->callback([&run] { run = [] { return rigRun(o); }; });
}

}  // namespace tras::cli
