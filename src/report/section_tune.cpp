// The tune section: the campaign run (journal summary, campaign copy, best parameters,
// convergence), the assessment's tables (tables.json) and the evaluation of the tuned
// controllers (evaluation/), and the compare section.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "report/paper.hpp"
#include "report/section_simulate.hpp"
#include "results/campaign_checks.hpp"
#include "results/journal.hpp"
#include "results/names.hpp"
#include "results/tables.hpp"
#include "results/tuning_files.hpp"

namespace tras::report {
namespace {
namespace rf = results::file;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool isHistory(const fs::path& p) {
  const std::string n = p.filename().string();
  return n.rfind("history", 0) == 0 && p.extension() == ".csv";
}

/// The history*.csv files of a run and of its nested tune runs (manifests), the run's own first.
void historyFiles(const fs::path& dir, const results::Manifest& m, std::vector<fs::path>& out) {
  std::vector<std::string> own;
  for (const auto& f : m.files)
    if (isHistory(f)) own.push_back(f);
  std::stable_partition(own.begin(), own.end(),
                        [](const std::string& f) { return f.find('/') == std::string::npos; });
  for (const auto& f : own) out.push_back(dir / f);
  for (const auto& r : m.runs)
    if (results::hasManifest(dir / r)) {
      const results::Manifest sub = results::readManifest(dir / r);
      if (sub.kind == results::RunKind::Tune || sub.kind == results::RunKind::Compare)
        historyFiles(dir / r, sub, out);
    }
}

/// A legend for a history file (path relative to the run, no extension): "this campaign",
/// "ccpidc_pso (baseline)", "pso_seed3" — not the path.
std::string historyLabel(const std::string& name) {
  std::vector<std::string> parts;
  for (const auto& p : fs::path(name)) parts.push_back(p.string());
  const std::string last = parts.back();
  if (last.rfind("history_", 0) == 0) return last.substr(8);  // history_<tuner>_seed<k>
  if (parts.size() <= 1) return "this campaign";
  parts.pop_back();                                                 // history
  if (parts.size() > 1 && parts.back() == "run") parts.pop_back();  // baselines/<name>/run
  const bool baseline = parts.front() == rf::kBaselines;
  return parts.back() + (baseline ? " (baseline)" : "");
}

struct PhaseSeries {
  std::map<std::string, Series> per;
  std::vector<std::string> order;
};

PhaseSeries byPhase(const std::vector<results::HistoryRow>& h) {
  PhaseSeries s;
  for (const auto& r : h) {
    if (!s.per.count(r.phase)) s.order.push_back(r.phase);
    Series& x = s.per[r.phase];
    // Evaluations, not iterations: a hybrid tuner's batches differ in size (swarm, then 1).
    x.x.push_back(static_cast<double>(r.evaluations));
    x.y.push_back(r.best_cost);
  }
  return s;
}

void convergenceFigure(Ctx& c, std::map<std::string, Panel>& panels,
                       const std::vector<std::string>& order) {
  FigureSpec f;
  f.name = "convergence";
  f.title = "Convergence of the tuners: best cost against evaluations";
  f.rows = static_cast<int>(order.size());
  f.height = order.size() > 1 ? 380 * static_cast<int>(order.size()) : 560;
  const char* letters = "abcdefgh";
  for (std::size_t i = 0; i < order.size(); ++i) {
    Panel p = panels[order[i]];
    p.title = "(" + std::string(1, letters[i % 8]) + ") " + order[i] + " phase: best cost";
    p.xlabel = "evaluations";
    p.ylabel = "best cost so far";
    double lo = 1e300, hi = -1e300;
    for (const auto& s : p.series)
      for (double y : s.y)
        if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
    if (lo > 0 && hi / lo > 30) p.logy = true;
    f.panels.push_back(p);
  }
  // The panels as they are: (a) horizontal, (b) vertical only for a decoupled run.
  std::string panels_text;
  for (std::size_t i = 0; i < order.size(); ++i)
    panels_text += std::string(i ? ", " : "") + "(" + letters[i % 8] + ") " + order[i];
  const bool paper_like = order.size() == 2 && order[0] == "horizontal" && order[1] == "vertical";
  c.figure(f, "Best cost so far against evaluations of each tuner run, one panel per phase: " +
                  panels_text + (paper_like ? " (cf. the paper's Fig. 2)." : "."));
}

void convergenceSection(Ctx& c, int level) {
  std::vector<fs::path> files;
  historyFiles(c.dir, c.manifest, files);
  if (files.empty()) {
    c.note("no history*.csv in the run directory: no convergence figure");
    return;
  }
  c.doc.heading(level, "Convergence");
  std::map<std::string, Panel> panels;  // per phase
  std::vector<std::string> order;
  std::vector<std::vector<std::string>> rows;
  int colour = 0;
  for (const auto& file : files) {
    std::vector<results::HistoryRow> h;
    try {
      h = results::readHistory(file);
    } catch (const std::exception& e) {
      c.note(e.what());
      continue;
    }
    std::string name = rel(file, c.dir);
    name = name.substr(0, name.size() - 4);
    const std::string legend = historyLabel(name);
    const PhaseSeries ps = byPhase(h);
    for (const auto& ph : ps.order) {
      Series s = ps.per.at(ph);
      s.title = legend;
      s.style = lineStyle(colour, 1.8);
      if (!panels.count(ph)) order.push_back(ph);
      panels[ph].series.push_back(s);
      double evals = kNaN, iters = kNaN;
      for (const auto& r : h)
        if (r.phase == ph)
          evals = static_cast<double>(r.evaluations), iters = static_cast<double>(r.iteration);
      rows.push_back({name, ph, fmt(iters, "%.0f"), fmt(evals, "%.0f"),
                      fmt(s.y.empty() ? kNaN : s.y.back(), "%.6g")});
    }
    ++colour;
  }
  if (rows.empty()) return;
  c.doc.table({"history", "phase", "iterations", "evaluations", "final best cost"}, rows,
              "Tuner runs found (every history*.csv of the run and its nested tuning runs)");
  convergenceFigure(c, panels, order);
}

void bestSection(Ctx& c, int level) {
  const fs::path file = c.dir / rf::kBest;
  if (!fs::exists(file)) {
    c.note("best.json is missing (an interrupted run?)");
    return;
  }
  results::BestRecord b;
  try {
    b = results::readBest(file);
  } catch (const std::exception& e) {
    c.note(e.what());
    return;
  }
  c.doc.heading(level, "Best parameters");
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : b.phases)
    for (const auto& [k, v] : p.parameters)
      rows.push_back({p.phase, k, fmt(v, "%.6g"), fmt(p.cost, "%.6g")});
  if (!rows.empty()) c.doc.table({"phase", "parameter", "value", "phase best cost"}, rows);
  std::vector<std::vector<std::string>> sr;
  for (const auto& s : b.tuned_on_scenarios)
    sr.push_back({codeSpan(s.file), s.status, fmt(s.cost_both_planes, "%.6g"), fmt(s.horizontal.st),
                  fmt(s.vertical.st)});
  if (!sr.empty())
    c.doc.table(
        {"scenario", "status", "cost (both planes)", "ST horizontal [s]", "ST vertical [s]"}, sr,
        "The tuned controller on the campaign's scenarios");
}

/// Which requirements bind (requirements.json): the tuned controller's worst value against
/// each bound, and how often each failed over the campaign.
void requirementsSection(Ctx& c, int level) {
  std::optional<results::RequirementsRecord> r;
  try {
    r = results::readRequirementsRecord(c.dir);
  } catch (const std::exception& e) {
    c.note(e.what());
    return;
  }
  if (!r) return;
  c.doc.heading(level, "Requirements");
  c.doc.paragraph(
      std::string(r->feasible ? "The tuned controller meets every requirement"
                              : "The tuned controller does NOT meet every requirement") +
      "; " + std::to_string(r->feasible_evaluations) + " of " + std::to_string(r->evaluations) +
      " evaluations of the campaign were feasible. A requirement binds when it is met within " +
      fmt(100 * results::kBindingSlack, "%.0f") +
      " % of its bound. Margins: the sampled loop (the discrete loop the rig runs) on the design "
      "model, loop broken at the plant input.");
  std::vector<std::vector<std::string>> rows;
  for (const auto& x : r->rows) {
    const std::string status = !x.met ? "VIOLATED" : x.binding ? "met, binds" : "met";
    rows.push_back(
        {x.requirement, x.where, fmt(x.value, "%.4g"),
         std::string(x.lower_bound ? "≥ " : "≤ ") + fmt(x.bound, "%.4g"), status,
         std::to_string(x.violated_evaluations) + " of " + std::to_string(r->evaluations)});
  }
  c.doc.table(
      {"requirement", "worst at", "tuned value", "bound", "status", "evaluations violating it"},
      rows, "The tuned controller's requirements (requirements.json)");
}

/// The spread over the sampled models (robust.json): median and worst per metric, per
/// controller (base, nominal best, robust best).
void robustSection(Ctx& c, int level) {
  std::optional<results::RobustSpreadRecord> r;
  try {
    r = results::readRobustSpread(c.dir);
  } catch (const std::exception& e) {
    c.note(e.what());
    return;
  }
  if (!r) return;
  c.doc.heading(level, "Robustness over " + std::to_string(r->models) + " sampled models");
  std::vector<std::vector<std::string>> cost;
  for (const auto& [label, s] : r->cost)
    cost.push_back({label, fmt(s.median, "%.4g"), fmt(s.worst, "%.4g")});
  c.doc.table({"controller", "cost median", "cost worst"}, cost,
              "The campaign's cost (both planes) over the sampled models (robust.json)");
  std::vector<std::vector<std::string>> rows;
  auto mw = [](const results::SpreadCell& s, const char* f) {
    return fmt(s.median, f) + " / " + fmt(s.worst, f);
  };
  for (const auto& x : r->rows)
    rows.push_back({x.controller, x.scenario, x.plane, mw(x.st, "%.3g"), mw(x.ov, "%.3g"),
                    mw(x.iae, "%.3g"), mw(x.tv, "%.4g"), std::to_string(x.failed_runs)});
  c.doc.table({"controller", "scenario", "plane", "ST [s] median / worst", "OV [%] median / worst",
               "IAE median / worst", "TV median / worst", "failed runs"},
              rows,
              "Spread of each metric over the sampled models: the tuned (robust) controller vs "
              "the nominal one and the base");
}

void journalSummary(Ctx& c, std::vector<std::vector<std::string>>& rows) {
  const fs::path j = c.dir / rf::kJournal;
  if (!fs::exists(j)) {
    c.note("journal.jsonl is missing");
    return;
  }
  try {
    const results::JournalSummary s = results::summarizeJournal(j.string());
    rows.push_back({"campaign (journal)", s.header.campaign});
    rows.push_back({"tuner, seed, mode",
                    s.header.tuner + ", " + std::to_string(s.header.seed) + ", " + s.header.mode});
    rows.push_back({"evaluations in the journal", std::to_string(s.evaluations)});
    rows.push_back({"failed evaluations", std::to_string(s.failed)});
  } catch (const std::exception& e) {
    c.note(e.what());
  }
}

void tablesSection(Ctx& c, const results::AssessmentTables& t) {
  c.doc.heading(2, "Comparison with the paper");
  c.doc.heading(3, results::tablesHeading(t));
  c.doc.paragraph(results::tablesIntroduction());
  c.doc.bullets(t.notes);
  for (const auto& x : results::textTables(t)) {
    c.doc.heading(4, x.title);
    c.doc.table(x.header, x.rows);
    for (const auto& n : x.notes) c.doc.paragraph(n);
  }
  if (t.explanations.empty()) return;
  // Why ours differs: measured by the assessment (tables.json), rendered as it is.
  c.doc.heading(3, results::explanationsHeading());
  c.doc.bullets(t.explanations.findings);
  for (const auto& x : results::explanationTables(t)) {
    c.doc.heading(4, x.title);
    c.doc.table(x.header, x.rows);
  }
}

void groupSection(Ctx& c, const std::string& stem, const std::vector<ClosedRun>& runs, int level,
                  bool have_tables) {
  std::string labels;
  for (const auto& r : runs) labels += (labels.empty() ? "" : " vs ") + r.label;
  c.doc.heading(level, "Scenario " + stem + ": " + labels);
  metricsTable(c, runs, "Metrics per plane, " + stem);
  if (!have_tables) paperComparison(c, runs, stem);
  responseFigure(c, runs, stem, stem + " (" + labels + ")");
  controlFigure(c, runs, stem, stem + " (" + labels + ")");
}

void observerSection(Ctx& c, const fs::path& odir, int level) {
  std::vector<fs::path> dirs = subdirs(odir);
  // fast before slow, then by name
  std::stable_sort(dirs.begin(), dirs.end(), [](const fs::path& a, const fs::path& b) {
    return (a.filename() == "fast") > (b.filename() == "fast");
  });
  std::vector<ClosedRun> runs;
  for (const auto& d : dirs) runs.push_back(loadClosed(c, d, d.filename().string()));
  if (runs.empty()) return;
  c.doc.heading(level, "Observer poles under measurement noise");
  metricsTable(c, runs, "Metrics per plane with fast and slow observer poles");
  if (!anyTraces(runs)) return;
  FigureSpec f;
  f.name = "observer";
  f.title = "Effect of the observer poles on the vertical plane under measurement noise";
  f.rows = static_cast<int>(runs.size());
  f.height = 380 * static_cast<int>(runs.size());
  const char* letters = "abcdefgh";
  int i = 0;
  for (const auto& r : runs) {
    if (!r.traces) continue;
    const std::string why = notAResult(r, 1);
    Panel p = makePanel("(" + std::string(1, letters[i % 8]) + ") " + r.label + " observer poles" +
                            (why.empty() ? "" : " - NOT A RESULT (the loop failed, see the table)"),
                        kTime, angleLabel(1));
    const auto t = r.traces->numbers("t");
    if (r.traces->has("r_v"))
      p.series.push_back({"reference r_v", t, r.traces->numbers("r_v"), lineStyle(8, 1.4, 2)});
    if (r.traces->has("alpha_v_meas"))
      p.series.push_back({"measured α_v (with noise)", t, r.traces->numbers("alpha_v_meas"),
                          "lines lw 0.8 lc rgb \"#b0b0b0\""});
    p.series.push_back({"output α_v", t, r.traces->numbers("alpha_v"), lineStyle(i, 1.8)});
    f.panels.push_back(p);
    ++i;
  }
  c.figure(f,
           "Vertical plane output with each observer under measurement noise (cf. the paper's "
           "Fig. 3: (a) five times faster, (b) four times slower observer poles).");
}

}  // namespace

void evaluationSection(Ctx& c, const fs::path& edir, int level) {
  c.doc.heading(level, "Evaluation of the tuned controllers");
  std::vector<fs::path> dirs = subdirs(edir);
  // the paper's order: step, square, disturbance, then the others by name
  auto rank = [](const fs::path& p) {
    const std::string e = paperExperiment(p.filename().string());
    return e == "step" ? 0 : e == "square" ? 1 : e == "disturbance" ? 2 : 3;
  };
  std::stable_sort(dirs.begin(), dirs.end(),
                   [&](const fs::path& a, const fs::path& b) { return rank(a) < rank(b); });
  const bool have_tables = fs::exists(c.dir / rf::kTablesJson);
  for (const auto& sd : dirs) {
    const std::string stem = sd.filename().string();
    if (stem == rf::kObserver) continue;
    std::vector<ClosedRun> runs;
    if (results::hasManifest(sd)) runs.push_back(loadClosed(c, sd, stem));
    for (const auto& ld : subdirs(sd))
      if (results::hasManifest(ld)) runs.push_back(loadClosed(c, ld, ld.filename().string()));
    // DILQRC first
    std::stable_sort(runs.begin(), runs.end(), [](const ClosedRun& a, const ClosedRun& b) {
      return (controllerKind(a) == "dilqrc") > (controllerKind(b) == "dilqrc");
    });
    if (!runs.empty()) groupSection(c, stem, runs, level + 1, have_tables);
  }
  if (fs::is_directory(edir / rf::kObserver)) observerSection(c, edir / rf::kObserver, level + 1);
}

void bestRunsSection(Ctx& c, const fs::path& bdir, int level) {
  std::vector<ClosedRun> runs;
  std::vector<std::string> stems;
  for (const auto& d : subdirs(bdir))
    if (results::hasManifest(d)) {
      runs.push_back(loadClosed(c, d, "tuned"));
      stems.push_back(d.filename().string());
    }
  if (runs.empty()) {
    if (fs::exists(bdir / "NOT_SIMULATED.txt")) c.note(slurp(bdir / "NOT_SIMULATED.txt"));
    return;
  }
  c.doc.heading(level, "The tuned controller on the campaign's scenarios");
  c.doc.paragraph(
      "The campaign has no `assess:` section: the tuned controller's runs on its own scenarios "
      "(`best/`), on their nominal models. No paper columns: the campaign does not name the "
      "paper's experiments.");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::vector<ClosedRun> one{runs[i]};
    c.doc.heading(level + 1, "Scenario " + stems[i]);
    metricsTable(c, one, "Metrics per plane, " + stems[i]);
    responseFigure(c, one, stems[i], stems[i] + " (tuned)");
    controlFigure(c, one, stems[i], stems[i] + " (tuned)");
  }
}

void campaignSection(Ctx& c) {
  c.doc.heading(2, "Run");
  std::vector<std::vector<std::string>> rows = {{"kind", "tuning campaign (`tras tune`)"},
                                                {"run id", c.dir.filename().string()}};
  const fs::path copy =
      c.manifest.campaign_copy.empty() ? fs::path() : c.dir / c.manifest.campaign_copy;
  if (!copy.empty() && fs::is_regular_file(copy)) {
    rows.push_back({"campaign file (copy)", codeSpan(rel(copy, c.dir))});
    c.appendix.push_back(copy);
  } else {
    c.note("no copy of the campaign file in the run directory (manifest campaign_copy)");
  }
  journalSummary(c, rows);
  rows.push_back({"tool", c.manifest.tool_version + ", " + c.manifest.created_utc});
  c.doc.table({"item", "value"}, rows);
  inputsSection(c, c.dir, 2);
  for (const char* f : {rf::kBestController, rf::kBestDesign})
    if (fs::is_regular_file(c.dir / f)) c.appendix.push_back(c.dir / f);
  if (fs::exists(c.dir / rf::kTablesJson)) {
    try {
      tablesSection(c, results::readTables(c.dir));
    } catch (const std::exception& e) {
      c.note(e.what());
    }
  }
  bestSection(c, 2);
  requirementsSection(c, 2);
  robustSection(c, 2);
  frontSection(c, 2);  // multi-objective runs only (front.json)
  convergenceSection(c, 2);
}

void compareSection(Ctx& c) {
  c.doc.heading(2, "Tuner comparison");
  inputsSection(c, c.dir, 3);
  try {
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : results::readCompareTable(c.dir / rf::kCompareCsv))
      rows.push_back({r.tuner, r.phase, std::to_string(r.evaluations), fmt(r.median, "%.4g"),
                      fmt(r.min, "%.4g"), fmt(r.max, "%.4g"), std::to_string(r.seeds)});
    c.doc.table({"tuner", "phase", "evaluations", "median", "min", "max", "seeds"}, rows,
                "Best cost over seeds after the given number of evaluations (table.csv)");
  } catch (const std::exception& e) {
    c.note(e.what());
  }
  convergenceSection(c, 2);
}

}  // namespace tras::report
