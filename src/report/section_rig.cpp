// The real-time rehearsal's sections (`tras rig`, kind "rig"; `tras plant`, kind "plant"):
// the run and its stop reason, the real-time settings, the timing statistics and a histogram
// of the period error, the trace of angles and commands.
#include <algorithm>
#include <cmath>

#include "report/context.hpp"
#include "report/table.hpp"
#include "results/names.hpp"
#include "results/rig_run.hpp"

namespace tras::report {
namespace {
namespace rf = results::file;

std::vector<std::vector<std::string>> runRows(const Ctx& c, const results::RigSummary& s) {
  const bool rig = s.role == "rig";
  std::vector<std::vector<std::string>> rows = {
      {"kind", rig ? "real-time controller (`tras rig`)" : "real-time plant (`tras plant`)"},
      {"scenario", s.scenario}};
  if (rig) rows.push_back({"gain file", codeSpan(s.gain_file) + " (" + s.controller_kind + ")"});
  rows.push_back({"sample time", fmt(1e3 * s.Ts, "%g") + " ms"});
  rows.push_back(
      {"samples", std::to_string(s.samples_run) + " of " + std::to_string(s.samples_planned)});
  rows.push_back(
      {"stop reason", s.stop_reason + (s.stop_detail.empty() ? "" : ": " + s.stop_detail)});
  rows.push_back(
      {"SCHED_FIFO", s.sched_fifo ? "yes, priority " + std::to_string(s.priority) : "no"});
  rows.push_back({"mlockall", s.mlockall ? "yes" : "no"});
  if (!s.realtime_note.empty()) rows.push_back({"real-time note", s.realtime_note});
  rows.push_back({"deadline misses",
                  std::to_string(s.misses) + " (" +
                      fmt(s.samples_planned ? 100.0 * s.misses / s.samples_planned : 0.0, "%.2f") +
                      " %)"});
  if (rig)
    rows.push_back(
        {"lost / late measurements", std::to_string(s.lost) + " / " + std::to_string(s.late)});
  else
    rows.push_back({"late commands", std::to_string(s.late)});
  rows.push_back({"bad datagrams", std::to_string(s.bad_datagrams)});
  rows.push_back({"final command", "(" + fmt(s.final_command[0], "%g") + ", " +
                                       fmt(s.final_command[1], "%g") + ")"});
  rows.push_back({"tool", c.manifest.tool_version + ", " + c.manifest.created_utc});
  return rows;
}

std::vector<std::string> statsRow(const std::string& what, const results::TimingStats& t) {
  return {what,
          fmt(t.p50_us, "%.1f"),
          fmt(t.p99_us, "%.1f"),
          fmt(t.max_us, "%.1f"),
          fmt(t.mean_us, "%.1f"),
          std::to_string(t.n)};
}

/// Histogram of the period error (|period - Ts|, us) from timing.csv: bins of 10 us up to
/// 100 us, then 100 us bins up to 1 ms, then one bin beyond.
void histogram(Ctx& c, const Table& timing, double Ts) {
  const std::vector<double> period = timing.numbers("period_us");
  std::vector<double> edges = {0,   10,  20,  30,  40,  50,  60,  70,  80,  90,
                               100, 200, 300, 400, 500, 600, 700, 800, 900, 1000};
  std::vector<int> count(edges.size(), 0);
  int n = 0;
  for (double p : period) {
    if (!std::isfinite(p)) continue;
    const double e = std::abs(p - Ts * 1e6);
    std::size_t b = edges.size() - 1;
    for (std::size_t i = 0; i + 1 < edges.size(); ++i)
      if (e < edges[i + 1]) {
        b = i;
        break;
      }
    ++count[b], ++n;
  }
  if (n == 0) return;
  std::vector<std::vector<std::string>> rows;
  Series s{"samples", {}, {}, "boxes fs solid 0.6 lc rgb \"#1f77b4\""};
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (count[i] == 0) continue;
    const std::string range = i + 1 < edges.size()
                                  ? fmt(edges[i], "%g") + " - " + fmt(edges[i + 1], "%g")
                                  : "≥ " + fmt(edges[i], "%g");
    rows.push_back({range, std::to_string(count[i]), fmt(100.0 * count[i] / n, "%.2f")});
    s.x.push_back(static_cast<double>(i));
    s.y.push_back(count[i]);
  }
  c.doc.table({"|period - Ts| [us]", "samples", "share [%]"}, rows,
              "Period jitter: how far each period between consecutive wake-ups was from Ts");
  if (!c.opt.figures) return;
  FigureSpec f;
  f.name = "rig_jitter";
  f.title = "Period jitter (bin index: 10 us bins to 100 us, then 100 us bins)";
  Panel p = makePanel("|period - Ts| histogram", "bin", "samples");
  p.logy = true;
  p.series.push_back(s);
  p.commands.push_back("set boxwidth 0.8");
  p.commands.push_back("set yrange [0.5:*]");
  p.commands.push_back("set xrange [-0.6:19.6]");
  f.panels.push_back(p);
  c.figure(f, "Histogram of the period error (bins as in the table above; log scale)");
}

void traceFigure(Ctx& c, const Table& tr, bool rig) {
  if (!c.opt.figures || tr.rows.empty()) return;
  const auto t = tr.numbers("t");
  FigureSpec f;
  f.name = rig ? "rig_trace" : "plant_trace";
  f.title = rig ? "Rig: what the controller measured and sent" : "Plant: angles and inputs";
  f.rows = 2;
  f.height = 760;
  Panel a = makePanel("angles", kTime, "angle [rad]");
  int colour = 0;
  for (int p = 0; p < 2; ++p) {
    const std::string sfx = kPlaneSuffix[p];
    const std::string y = rig ? "alpha_" + sfx + "_meas" : "alpha_" + sfx;
    if (tr.has("r_" + sfx))
      a.series.push_back({"r_" + sfx, t, tr.numbers("r_" + sfx), lineStyle(colour, 1.2, 2)});
    if (tr.has(y)) a.series.push_back({"α_" + sfx, t, tr.numbers(y), lineStyle(colour, 1.8)});
    ++colour;
  }
  Panel u = makePanel("commands", kTime, "u (normalised)");
  colour = 0;
  for (int p = 0; p < 2; ++p) {
    const std::string col =
        std::string(rig ? "u_" : "u_") + kPlaneSuffix[p] + (rig ? "_sat" : "_plant");
    if (tr.has(col)) u.series.push_back({col, t, tr.numbers(col), lineStyle(colour++, 1.6)});
  }
  f.panels = {a, u};
  c.figure(f, rig ? "Measured angles with their references, and the saturated commands sent"
                  : "Plant angles with the references, and the inputs applied to the plant");
}
}  // namespace

void rigSection(Ctx& c) {
  results::RigSummary s;
  try {
    s = results::readRigSummary(c.dir);
  } catch (const std::exception& e) {
    c.note(std::string("no rig summary: ") + e.what());
    return;
  }
  const bool rig = s.role == "rig";
  c.doc.heading(2, "Run");
  c.doc.table({"item", "value"}, runRows(c, s));
  if (s.stop_reason != "finished")
    c.note("the run stopped early (" + s.stop_reason + "): " + s.stop_detail);
  inputsSection(c, c.dir, 2);
  c.doc.heading(2, "Timing");
  c.doc.table({"quantity", "p50 [us]", "p99 [us]", "max [us]", "mean [us]", "samples"},
              {statsRow("period error |period - Ts|", s.period_error),
               statsRow("wake-up lateness", s.wake_late),
               statsRow(rig ? "latency: plant sent -> command sent"
                            : "latency: measurement sent -> command received",
                        s.latency),
               statsRow(rig ? "controller step + send" : "integration", s.compute)},
              "Per-sample timing on CLOCK_MONOTONIC (timing.csv)");
  c.doc.paragraph(
      "A deadline miss is a sample whose datagram did not arrive within its period: the rig "
      "then sends nothing for it, the plant holds the previous command. The latency uses one "
      "clock for both processes (one host).");
  if (fs::exists(c.dir / rf::kTiming)) {
    std::string err;
    if (auto tm = readTable((c.dir / rf::kTiming).string(), &err))
      histogram(c, *tm, s.Ts);
    else
      c.note(err);
  }
  c.doc.heading(2, "Trace");
  std::string err;
  if (auto tr = readTable((c.dir / rf::kTraces).string(), &err))
    traceFigure(c, *tr, rig);
  else
    c.note(err);
}

}  // namespace tras::report
