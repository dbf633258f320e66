#include "engine/assessment.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "config/paper_tables.hpp"
#include "engine/controller.hpp"
#include "engine/evaluate.hpp"
#include "engine/explain.hpp"
#include "engine/run_record.hpp"
#include "results/json_util.hpp"
#include "results/manifest.hpp"
#include "results/names.hpp"
#include "results/tables.hpp"
#include "results/verdict.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/names.hpp"

namespace tras::engine {
namespace {
namespace fs = std::filesystem;
using config::ControllerFile;
using nlohmann::json;

struct Entry {
  std::string label, paper;  ///< display label, controller key in the paper tables
  ControllerFile controller;
};

AssessedRun runOne(const config::Scenario& s, const std::string& stem, const Entry& e,
                   const fs::path& dir) {
  checkSampleTime(s, e.controller.Ts, e.controller.file);
  const BuiltController bc = buildController(e.controller);
  const auto t0 = std::chrono::steady_clock::now();
  const Evaluation ev = evaluate(s, bc.controller, /*record_full=*/true);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeClosedLoopRun(dir, s, e.controller, ev, wall);
  return {stem,
          e.label,
          ev.horizontal,
          ev.vertical,
          ev.failed,
          ev.failure,
          {results::standingStillIae(ev.trace, 0), results::standingStillIae(ev.trace, 1)}};
}

double metricOf(const metrics::PlaneMetrics& m, const std::string& k) {
  if (k == "rt") return m.rise_time;
  if (k == "st") return m.settling_time;
  if (k == "ov") return m.overshoot;
  if (k == "iae") return m.iae;
  if (k == "iac") return m.iac;
  return m.tv;
}
double paperOf(const config::PaperPlaneValues& p, const std::string& k) {
  if (k == "rt") return p.rt;
  if (k == "st") return p.st;
  if (k == "ov") return p.ov;
  if (k == "iae") return p.iae;
  if (k == "iac") return p.iac;
  return p.tv;
}
/// One results table: rows controller x plane, per metric ours and the paper's.
results::MetricTable table(const std::string& title, const std::string& stem,
                           const std::string& exp, const std::vector<std::string>& keys,
                           const std::vector<Entry>& entries, const std::vector<AssessedRun>& runs,
                           const config::PaperTables* paper) {
  results::MetricTable t{title, stem, exp, keys, {}};
  for (const Entry& e : entries) {
    const AssessedRun* r = nullptr;
    for (const auto& run : runs)
      if (run.scenario == stem && run.controller == e.label) r = &run;
    if (!r) continue;
    const std::array<config::PaperPlaneValues, 2>* pv = nullptr;
    if (paper && !exp.empty() && !e.paper.empty()) {
      const auto ei = paper->experiments.find(exp);
      if (ei != paper->experiments.end()) {
        const auto ci = ei->second.find(e.paper);
        if (ci != ei->second.end()) pv = &ci->second;
      }
    }
    for (int p = 0; p < 2; ++p) {
      const metrics::PlaneMetrics& m = p == 0 ? r->horizontal : r->vertical;
      results::MetricRow row;
      row.controller = e.label, row.plane = results::kPlaneNames[p];
      row.failed = r->failed, row.unsettled = !m.settled, row.failure = r->failure;
      const results::PlaneVerdict v = results::planeVerdict(m, r->still_iae[p]);
      row.sat_fraction = v.sat_fraction, row.tracking_ratio = v.tracking_ratio;
      for (const auto& k : keys) {
        row.ours.push_back(metricOf(m, k));
        row.paper.push_back(pv ? paperOf((*pv)[p], k) : std::nan(""));
      }
      t.rows.push_back(std::move(row));
    }
  }
  return t;
}

/// The baselines: fixed controller files, or campaigns tuned (or resumed) in the run
/// directory; nullopt if a baseline campaign was interrupted.
std::optional<std::vector<Entry>> baselineEntries(const config::Assessment& a,
                                                  const fs::path& run_dir, const AssessOptions& o,
                                                  std::vector<std::string>& notes) {
  std::vector<Entry> entries;
  for (const config::AssessBaseline& b : a.baselines) {
    Entry e{b.label, b.paper, {}};
    if (!b.controller_file.empty()) {
      e.controller = config::loadControllerFile(b.controller_file);
      notes.push_back(b.label + ": fixed controller " + e.controller.name);
    } else {
      const config::CampaignFile sub = loadCampaign(b.campaign_file);
      RunOptions ro;
      ro.results_root = (run_dir / results::file::kBaselines).string();
      ro.run_id = "run";
      ro.threads = o.threads;
      ro.resume = fs::exists(run_dir / results::file::kBaselines / sub.name / "run" /
                             results::file::kJournal);
      ro.after_batch = o.after_batch;
      const CampaignResult r = runCampaign(sub, ro);
      if (!r.completed) return std::nullopt;
      e.controller = r.tuned;
      e.controller.file = (fs::path(r.run_dir) / results::file::kBestController).string();
      if (e.controller.kind == ControllerFile::Kind::Dilqrc)
        e.controller.dilqrc.design_file =
            (fs::path(r.run_dir) / results::file::kBestDesign).string();
      char note[160];
      std::snprintf(note, sizeof note, "%s: tuned by campaign %s (%s, %zu evaluations, cost %.4g)",
                    b.label.c_str(), sub.name.c_str(), sub.tuner.name.c_str(),
                    r.evaluations + r.replayed, r.phases.empty() ? 0.0 : r.phases.back().cost);
      notes.push_back(note);
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

void writeText(const fs::path& p, const std::string& text) {
  util::writeFileAtomic(p, text);
}

/// Table 3 (the tuned weights) and section 7 (the design analysis, written to analysis/).
void designTables(const ControllerFile& cf, const fs::path& run_dir, const config::PaperTables* pp,
                  results::AssessmentTables& t) {
  const BuiltController bc = buildController(cf);
  const json an = analyzeDesign(cf.dilqrc.design, run_dir / results::file::kAnalysisDir, true);
  for (std::size_t p = 0; p < bc.designs.size() && p < 2; ++p) {
    const control::PlaneDesign& d = bc.designs[p];
    std::vector<double> k(d.K.data(), d.K.data() + d.K.size());
    t.table3.push_back({results::kPlaneNames[p], d.spec.Q(0, 0), d.spec.R, k, d.Ke,
                        pp ? pp->q11[p] : std::nan(""), pp ? pp->r[p] : std::nan("")});
  }
  for (const auto& [key, p] : an["planes"].items()) {
    using results::number;
    t.section7.push_back(
        {key, number(p, "bandwidth"), number(p["paper"], "bandwidth"),
         number(p["margins"], "gain_margin_db"), number(p["paper"], "gain_margin_db"),
         number(p["margins"], "phase_margin_deg"), number(p["paper"], "phase_margin_deg")});
  }
  if (pp) t.explanations.margins = marginRows(an);
}

/// Tables 4-7 by the paper key of a scenario; another scenario with every metric.
void scenarioTables(const config::AssessScenario& s, const std::vector<Entry>& entries,
                    const std::vector<AssessedRun>& runs, const config::PaperTables* pp,
                    results::AssessmentTables& t) {
  const std::string stem = fs::path(s.file).stem().string();
  auto add = [&](const std::string& title, const std::vector<std::string>& keys) {
    t.tables.push_back(table(title, stem, s.paper, keys, entries, runs, pp));
  };
  if (s.paper == "step") {
    add("Table 4 - step (" + stem + "): rise time, settling time, overshoot", {"rt", "st", "ov"});
    add("Table 5 - step (" + stem + "): error, control and total variation indices",
        {"iae", "iac", "tv"});
  } else if (s.paper == "square") {
    add("Table 6 - square wave (" + stem + "): IAE, IAC, TV", {"iae", "iac", "tv"});
  } else if (s.paper == "disturbance") {
    add("Table 7 - step with disturbance (" + stem + "): IAE, IAC, TV", {"iae", "iac", "tv"});
  } else {
    add(stem, {"rt", "st", "ov", "iae", "iac", "tv"});
  }
}

/// The paper's Fig. 3: the tuned DILQRC with fast and slow observer poles.
void observerStudy(const config::Assessment& a, const Entry& mine, const fs::path& run_dir,
                   std::vector<AssessedRun>& runs, results::AssessmentTables& t) {
  std::vector<Entry> obs;
  for (const auto& [label, f] :
       {std::pair<const char*, double>{"fast", a.observer_fast}, {"slow", a.observer_slow}}) {
    Entry e = mine;
    e.label = label;
    for (auto& pl : e.controller.dilqrc.design.planes) {
      const bool h = pl.plane == model::Plane::Horizontal;
      if (a.observer_plane != "both" && (a.observer_plane == "horizontal") != h) continue;
      pl.spec.observer.kind = control::ObserverSpec::Kind::Factor;
      pl.spec.observer.factor = f;
    }
    runs.push_back(runOne(a.observer_study, "observer", e,
                          run_dir / results::file::kEvaluation / results::file::kObserver / label));
    obs.push_back(e);
  }
  char title[160];
  std::snprintf(title, sizeof title,
                "Observer study (Fig. 3, %s): %s observer poles %g x (fast) vs %g x (slow) the "
                "controller poles",
                fs::path(a.observer_scenario).stem().c_str(), a.observer_plane.c_str(),
                a.observer_fast, a.observer_slow);
  t.tables.push_back(table(title, "observer", "", {"iae", "iac", "tv"}, obs, runs, nullptr));
}

}  // namespace

AssessmentResult assess(const config::CampaignFile& c, const CampaignResult& tuned,
                        const AssessOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const config::Assessment& a = c.assess;
  const fs::path run_dir = tuned.run_dir;
  AssessmentResult res;

  // The controllers: the baselines (tuning baseline campaigns first), then the tuned one.
  std::vector<std::string> baseline_notes;
  std::optional<std::vector<Entry>> baselines = baselineEntries(a, run_dir, o, baseline_notes);
  if (!baselines) {
    res.interrupted = true;
    return res;
  }
  std::vector<Entry> entries = std::move(*baselines);
  Entry mine{a.label, a.paper, tuned.tuned};
  mine.controller.file = (run_dir / results::file::kBestController).string();
  if (mine.controller.kind == ControllerFile::Kind::Dilqrc)
    mine.controller.dilqrc.design_file = (run_dir / results::file::kBestDesign).string();
  for (auto& e : entries)
    if (e.controller.kind == ControllerFile::Kind::Dilqrc &&
        e.controller.dilqrc.design_file.empty())
      e.controller.dilqrc.design_file = e.controller.file;
  entries.push_back(mine);

  for (const config::AssessScenario& s : a.scenarios) {
    const std::string stem = fs::path(s.file).stem().string();
    for (const Entry& e : entries)
      res.runs.push_back(
          runOne(s.scenario, stem, e,
                 run_dir / results::file::kEvaluation / stem / util::slug(e.label, "controller")));
  }

  std::optional<config::PaperTables> paper;
  if (!a.paper_file.empty()) paper = config::loadPaperTables(a.paper_file);
  const config::PaperTables* pp = paper ? &*paper : nullptr;
  results::AssessmentTables tables;
  tables.campaign = c.name;
  tables.label = a.label;
  tables.notes = baseline_notes;
  tables.notes.push_back(a.label + ": tuned by this campaign (" + c.tuner.name + ", " +
                         std::to_string(tuned.evaluations + tuned.replayed) + " evaluations)");
  if (mine.controller.kind == ControllerFile::Kind::Dilqrc)
    designTables(mine.controller, run_dir, pp, tables);
  for (const config::AssessScenario& s : a.scenarios)
    scenarioTables(s, entries, res.runs, pp, tables);
  if (!a.observer_scenario.empty() && mine.controller.kind == ControllerFile::Kind::Dilqrc)
    observerStudy(a, mine, run_dir, res.runs, tables);
  if (pp) {  // why ours differs from the paper, measured (engine/explain.hpp)
    results::Explanations& ex = tables.explanations;
    ex.ratios = ratioRows(tables);
    ex.ridge = ridgeRows(c, tuned.tuned_spec);
    ex.quantisation = quantisationRows(a.scenarios, mine.controller);
    ex.findings = findings(ex, a.label);
  }

  res.tables_markdown = results::tablesMarkdown(tables);
  results::writeTables(run_dir, tables);
  writeText(run_dir / results::file::kTablesMd, res.tables_markdown);
  // The latest run's tables next to the runs (results/paper/tables.md is the curated
  // reproduction kept in git).
  writeText(run_dir.parent_path() / results::file::kTablesMd, res.tables_markdown);
  std::vector<results::InputFile> inputs;
  if (!a.paper_file.empty()) inputs.push_back(results::hashInput("paper tables", a.paper_file));
  for (const config::AssessScenario& s : a.scenarios)
    inputs.push_back(results::hashInput("assessment scenario", s.file));
  results::extendManifest(run_dir, {"assessment"}, inputs);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace tras::engine
