// The simulate sections: closed-loop and open-loop runs, and the closed-loop pieces the tune
// section reuses.
#include "report/section_simulate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report/axes.hpp"
#include "report/paper.hpp"
#include "results/names.hpp"
#include "results/open_loop_run.hpp"
#include "results/verdict.hpp"

namespace tras::report {
namespace {
namespace rf = results::file;

const metrics::PlaneMetrics* planeOf(const ClosedRun& r, int plane) {
  if (!r.record) return nullptr;
  return plane == 0 ? &r.record->horizontal : &r.record->vertical;
}

double metric(const ClosedRun& r, int plane, const char* name) {
  const metrics::PlaneMetrics* m = planeOf(r, plane);
  return m ? results::metricValue(*m, name) : std::nan("");
}

std::string metricLabel(const std::string& m) {
  if (m == "rise_time_s") return "RT [s]";
  if (m == "settling_time_s") return "ST [s]";
  if (m == "overshoot_pct") return "OV [%]";
  std::string u = m;
  std::transform(u.begin(), u.end(), u.begin(), ::toupper);
  return u;
}

std::string legend(const std::vector<ClosedRun>& runs) {
  std::string s =
      "RT rise time, ST settling time (* = not settled: ST is the window length), OV overshoot; "
      "IAE, ISE, ITAE error integrals of the angle [rad s, rad² s, rad s²], IAC integral of "
      "|u|, TV total variation of u; u normalised (±1 = ±24 V).";
  for (const auto& r : runs)
    if (r.record) {
      s += " Settling band " + fmt(100 * r.record->settling_band, "%g") + " % around the " +
           (r.record->settling_measured_final ? "measured final value" : "reference") + ".";
      break;
    }
  return s;
}

/// The angle panel of one plane: reference, measured (single run with noise) and outputs.
Panel responsePanel(const std::vector<ClosedRun>& runs, int p) {
  Panel pa;
  pa.title = std::string(p == 0 ? "(a) horizontal plane (azimuth)" : "(b) vertical plane (pitch)");
  pa.xlabel = kTime;
  pa.ylabel = angleLabel(p);
  pa.key = "bottom right";
  const std::string s = kPlaneSuffix[p];
  bool ref = false;
  int colour = 0;
  for (const auto& r : runs) {
    if (!r.traces) continue;
    const auto t = r.traces->numbers("t");
    if (!ref && r.traces->has("r_" + s)) {
      pa.series.push_back(
          {"reference r_" + s, t, r.traces->numbers("r_" + s), lineStyle(8, 1.4, 2)});
      ref = true;
    }
    if (runs.size() == 1 && r.traces->has("alpha_" + s + "_meas")) {
      const auto m = r.traces->numbers("alpha_" + s + "_meas");
      const auto a = r.traces->numbers("alpha_" + s);
      bool differs = false;
      for (std::size_t i = 0; i < m.size() && i < a.size() && !differs; ++i)
        differs = std::abs(m[i] - a[i]) > 1e-9;
      if (differs)
        pa.series.push_back(
            {"measured (noise, quantisation)", t, m, "lines lw 0.8 lc rgb \"#b0b0b0\""});
    }
    pa.series.push_back(
        {r.label + ": α_" + s, t, r.traces->numbers("alpha_" + s), lineStyle(colour++, 1.8)});
  }
  return pa;
}

std::vector<std::vector<std::string>> runRows(const Ctx& c, const ClosedRun& r) {
  std::vector<std::vector<std::string>> rows = {
      {"kind", "closed-loop simulation (`tras simulate`)"}};
  if (r.record) {
    const results::ClosedLoopRecord& m = *r.record;
    rows.push_back({"scenario", m.scenario});
    rows.push_back({"controller", m.controller});
    rows.push_back({"model", m.model});
    rows.push_back(
        {"settling_convention", m.settling_measured_final ? "measured_final" : "reference"});
    rows.push_back({"controller kind", controllerKind(r).empty() ? "unknown" : controllerKind(r)});
    rows.push_back({"failed", m.failed ? "yes: " + m.failure : "no"});
    rows.push_back({"wall time", fmt(1e3 * m.wall_time_s, "%.1f") + " ms"});
  }
  rows.push_back({"tool", c.manifest.tool_version + ", " + c.manifest.created_utc});
  if (r.traces && !r.traces->rows.empty()) {
    const auto t = r.traces->numbers("t");
    rows.push_back({"samples", std::to_string(t.size()) + " (t = " + fmt(t.front(), "%g") + " .. " +
                                   fmt(t.back(), "%g") + " s)"});
  }
  return rows;
}
}  // namespace

ClosedRun loadClosed(Ctx& c, const fs::path& dir, const std::string& label) {
  ClosedRun r;
  r.dir = dir;
  r.label = label;
  std::string err;
  if (fs::exists(dir / rf::kTraces)) {
    r.traces = readTable((dir / rf::kTraces).string(), &err);
    if (!r.traces) c.note(err);
  } else {
    c.note(codeSpan(rel(dir / rf::kTraces, c.dir)) + " is missing: no response figures for " +
           label);
  }
  try {
    r.record = results::readClosedLoopRecord(dir);
  } catch (const std::exception& e) {
    c.note(std::string("no metrics: ") + e.what());
  }
  return r;
}

std::string controllerKind(const ClosedRun& r) {
  return r.record ? r.record->controller_kind : "";
}

std::string notAResult(const ClosedRun& r, int p) {
  if (!r.record) return "";
  if (r.record->failed) return "the run failed (" + r.record->failure + ")";
  const metrics::PlaneMetrics* m = planeOf(r, p);
  return m ? results::verdictText(results::planeVerdict(*m, r.record->still_iae[p])) : "";
}

void metricsTable(Ctx& c, const std::vector<ClosedRun>& runs, const std::string& caption) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> marked;
  for (const auto& r : runs)
    for (int p = 0; p < 2; ++p) {
      const metrics::PlaneMetrics* m = planeOf(r, p);
      if (!m) continue;
      const std::string why = notAResult(r, p);
      // A row that is no result: marked, its numbers in parentheses, explained below.
      auto v = [&](const std::string& x) { return why.empty() ? x : "(" + x + ")"; };
      rows.push_back({r.label + (why.empty() ? "" : " (NOT A RESULT)"), planeName(p),
                      v(fmt(m->rise_time)), v(fmt(m->settling_time) + (m->settled ? "" : " *")),
                      v(fmt(m->overshoot)), v(fmt(m->iae)), v(fmt(m->ise, "%.3f")), v(fmt(m->itae)),
                      v(fmt(m->iac)), v(fmt(m->tv)), v(fmt(m->u_max, "%.3f")),
                      v(fmt(100 * m->sat_fraction, "%.1f"))});
      if (!why.empty() && !r.record->failed)
        marked.push_back(r.label + ", " + planeName(p) + ": " + why);
    }
  if (rows.empty()) return;
  c.doc.table({"run", "plane", "RT [s]", "ST [s]", "OV [%]", "IAE", "ISE", "ITAE", "IAC", "TV",
               "max abs u", "saturated [%]"},
              rows, caption);
  c.doc.paragraph(legend(runs));
  if (!marked.empty())
    c.doc.paragraph(
        "Rows marked NOT A RESULT (numbers in parentheses) describe a loop that did not work: "
        "the run failed, its control was saturated more than half of the run, or it tracked its "
        "reference no better than an output that never moved (IAE at least that of standing "
        "still).");
  for (const auto& w : marked) c.note("NOT A RESULT: " + w);
  for (const auto& r : runs)
    if (r.record && r.record->failed)
      c.note(r.label + ": the run FAILED (" + r.record->failure + ", penalty " +
             fmt(r.record->penalty, "%g") + ")");
}

void paperComparison(Ctx& c, const std::vector<ClosedRun>& runs, const std::string& stem) {
  for (const auto& r : runs) {
    const std::string scenario = r.record ? r.record->scenario : "";
    const std::string exp = paperExperiment(scenario.empty() ? stem : scenario);
    if (exp.empty()) continue;
    const std::string kind = controllerKind(r);
    const auto t = paperTable(exp, kind);
    if (!t) {
      c.note(r.label + ": scenario " + scenario + " is a paper experiment but the controller " +
             "kind (DILQRC or CCPIDC) is unknown: no comparison with the paper");
      continue;
    }
    std::vector<std::vector<std::string>> rows;
    for (int p = 0; p < 2; ++p)
      for (const auto& row : t->rows) {
        const double ours = metric(r, p, row.metric.c_str());
        const double paper = p == 0 ? row.horizontal : row.vertical;
        const std::string d =
            std::isfinite(ours) && paper != 0 ? fmt(100 * (ours - paper) / paper, "%+.0f") : "";
        const bool no_result = !notAResult(r, p).empty();
        rows.push_back({planeName(p) + (no_result ? std::string(" (NOT A RESULT)") : ""),
                        metricLabel(row.metric), no_result ? "(" + fmt(ours) + ")" : fmt(ours),
                        fmt(paper), no_result ? "" : d});
      }
    c.doc.table({"plane", "metric", "this run", "paper", "difference [%]"}, rows,
                r.label + " vs the paper's " + (kind == "dilqrc" ? "DILQRC" : "CCPIDC") + " (" +
                    t->source + ", " + exp + " experiment)");
  }
}

bool anyTraces(const std::vector<ClosedRun>& runs) {
  for (const auto& r : runs)
    if (r.traces && !r.traces->rows.empty()) return true;
  return false;
}

/// Responses per plane with the reference, runs overlaid (Figs. 7, 9, 11).
void responseFigure(Ctx& c, const std::vector<ClosedRun>& runs, const std::string& stem,
                    const std::string& what) {
  if (!anyTraces(runs)) return;
  FigureSpec f;
  f.name = stem.empty() ? "response" : "response_" + slug(stem);
  f.title = "Angle responses: " + what;
  f.rows = 2, f.height = 780;
  for (int p = 0; p < 2; ++p) f.panels.push_back(responsePanel(runs, p));
  c.figure(f, "Angle responses per plane with the reference (cf. the paper's Figs. 7, 9, 11)" +
                  std::string(runs.size() > 1 ? ", controllers overlaid." : "."));
}

/// Control signals, unsaturated and saturated (Figs. 8, 10, 12).
void controlFigure(Ctx& c, const std::vector<ClosedRun>& runs, const std::string& stem,
                   const std::string& what) {
  if (!anyTraces(runs)) return;
  FigureSpec f;
  f.name = stem.empty() ? "control" : "control_" + slug(stem);
  f.title = "Control signals: " + what;
  f.rows = 2, f.height = 780;
  std::string clipped_note;
  for (int p = 0; p < 2; ++p) {
    Panel pa;
    pa.title = p == 0 ? "(a) horizontal: tail rotor u_h" : "(b) vertical: main rotor u_v";
    pa.xlabel = kTime;
    pa.ylabel =
        p == 0 ? "control u_h [normalised, ±1 = ±24 V]" : "control u_v [normalised, ±1 = ±24 V]";
    const std::string s = kPlaneSuffix[p];
    // The axis spans the saturation limits the signals reach (± a margin), not an unsaturated
    // spike; unsaturated samples beyond it are marked at the edge.
    std::vector<std::vector<double>> sat, unsat;
    for (const auto& r : runs) {
      if (!r.traces) continue;
      if (r.traces->has("u_" + s)) unsat.push_back(r.traces->numbers("u_" + s));
      if (r.traces->has("u_" + s + "_sat")) sat.push_back(r.traces->numbers("u_" + s + "_sat"));
    }
    const ControlAxis axis = controlAxis(sat, unsat);
    char range[96];
    std::snprintf(range, sizeof range, "set yrange [%.6g:%.6g]", axis.lo, axis.hi);
    pa.commands.push_back(range);
    int colour = 0;
    for (const auto& r : runs) {
      if (!r.traces) continue;
      const auto t = r.traces->numbers("t");
      if (r.traces->has("u_" + s)) {
        const auto u = r.traces->numbers("u_" + s);
        pa.series.push_back(
            {r.label + ": u_" + s + " (unsaturated)", t, u, lineStyle(colour, 1.0, 2)});
        const auto marks = clippedMarks(u, axis);
        if (std::any_of(marks.begin(), marks.end(), [](double v) { return !std::isnan(v); }))
          pa.series.push_back({r.label + ": u_" + s + " beyond the axis (clipped)", t, marks,
                               "points pt 9 ps 0.6 lc rgb \"#d62728\""});
      }
      if (r.traces->has("u_" + s + "_sat"))
        pa.series.push_back({r.label + ": u_" + s + " saturated", t,
                             r.traces->numbers("u_" + s + "_sat"), lineStyle(colour, 1.6)});
      ++colour;
    }
    if (axis.clipped)
      clipped_note += std::string(clipped_note.empty() ? "" : "; ") + (p == 0 ? "(a)" : "(b)") +
                      " up to |u| = " + fmt(axis.max_unsaturated, "%.3g");
    f.panels.push_back(pa);
  }
  c.figure(f,
           "Controller outputs per plane: unsaturated u (dashed) and the saturated u that "
           "drives the rotors (solid), cf. the paper's Figs. 8, 10, 12. The axis spans the "
           "saturated signals' range." +
               (clipped_note.empty()
                    ? std::string()
                    : " Unsaturated samples beyond it are clipped and marked at the edge "
                      "(red triangles): " +
                          clipped_note + "."));
}

void closedRunSection(Ctx& c) {
  ClosedRun r = loadClosed(c, c.dir, "");
  const std::string controller = r.record ? r.record->controller : "";
  const std::string scenario = r.record ? r.record->scenario : "";
  r.label = controller.empty() ? c.dir.filename().string() : controller;
  const std::string what = (scenario.empty() ? c.dir.filename().string() : scenario) +
                           (controller.empty() ? "" : " with " + controller);
  c.doc.heading(2, "Run");
  c.doc.table({"item", "value"}, runRows(c, r));
  inputsSection(c, c.dir, 2);
  c.doc.heading(2, "Metrics");
  const std::vector<ClosedRun> runs{r};
  metricsTable(c, runs, "Metrics per plane");
  if (!paperExperiment(scenario).empty()) {
    c.doc.heading(2, "Comparison with the paper");
    c.doc.paragraph(
        "The paper's values were measured on the real rig; this run is a simulation on the "
        "model named above, so differences of tens of per cent are expected (see README, "
        "\"Corrections to the paper\").");
    paperComparison(c, runs, scenario);
  }
  c.doc.heading(2, "Figures");
  responseFigure(c, runs, "", what);
  controlFigure(c, runs, "", what);
}

// ---------------------------------------------------------------- open-loop runs

namespace {
void openSummaryTables(Ctx& c, const results::OpenLoopSummary& s) {
  std::vector<std::vector<std::string>> rows = {{"kind", "open-loop simulation (`tras simulate`)"},
                                                {"scenario", s.scenario},
                                                {"model", s.model},
                                                {"model_file", s.model_file},
                                                {"integrator", s.integrator},
                                                {"substeps", std::to_string(s.substeps)},
                                                {"Ts", fmt(s.Ts, "%g")},
                                                {"duration", fmt(s.duration, "%g")},
                                                {"samples", std::to_string(s.samples)},
                                                {"failed", s.failed ? "true" : "false"}};
  if (s.failed) rows.push_back({"failure", s.failure});
  c.doc.table({"item", "value"}, rows);
  std::vector<std::vector<std::string>> sr;
  for (const auto& [r, label] :
       std::vector<std::pair<const results::Range*, std::string>>{{&s.alpha_h, "α_h [rad]"},
                                                                  {&s.alpha_v, "α_v [rad]"},
                                                                  {&s.w_h, "ω_h [rpm]"},
                                                                  {&s.w_v, "ω_v [rpm]"}})
    sr.push_back({label, fmt(r->min, "%.5g"), fmt(r->max, "%.5g"), fmt(r->final_value, "%.5g")});
  c.doc.table({"signal", "min", "max", "final"}, sr, "Output ranges");
  std::vector<std::vector<std::string>> lr;
  for (int b = 0; b < 4; ++b)
    lr.push_back({results::kLimitNames[b], std::to_string(s.samples_at_limit[b])});
  c.doc.table({"limit", "samples active"}, lr);
}
}  // namespace

void openRunSection(Ctx& c) {
  c.doc.heading(2, "Run");
  std::optional<results::OpenLoopSummary> s;
  try {
    s = results::readOpenLoopSummary(c.dir);
    openSummaryTables(c, *s);
  } catch (const std::exception& e) {
    c.note(e.what());
  }
  inputsSection(c, c.dir, 2);
  std::string err;
  const auto t = readTable((c.dir / rf::kTraces).string(), &err);
  if (!t) {
    c.note(err);
    return;
  }
  c.doc.heading(2, "Figures");
  FigureSpec f;
  f.name = "openloop";
  f.title = "Open-loop run: " + (s ? s->scenario : c.dir.filename().string());
  f.rows = 3, f.height = 1000;
  const auto tt = t->numbers("t");
  Panel pu = makePanel("(a) inputs", kTime, "input u [normalised, ±1 = ±24 V]");
  pu.series = {{"u_h (tail rotor)", tt, t->numbers("u_h"), lineStyle(0)},
               {"u_v (main rotor)", tt, t->numbers("u_v"), lineStyle(1)}};
  Panel pa = makePanel("(b) angles", kTime, "angle [rad]");
  pa.series = {{"α_h (azimuth)", tt, t->numbers("alpha_h"), lineStyle(0)},
               {"α_v (pitch)", tt, t->numbers("alpha_v"), lineStyle(1)}};
  Panel pw = makePanel("(c) rotor speeds", kTime, "rotor speed [rpm]");
  pw.series = {{"ω_h (tail rotor)", tt, t->numbers("w_h_rpm"), lineStyle(0)},
               {"ω_v (main rotor)", tt, t->numbers("w_v_rpm"), lineStyle(1)}};
  f.panels = {pu, pa, pw};
  c.figure(f, "Inputs, angles and rotor speeds of the open-loop run.");
}

}  // namespace tras::report
