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
#include "engine/run_files.hpp"
#include "util/error.hpp"
#include "util/format.hpp"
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
  if (std::abs(e.controller.Ts - s.Ts) > 1e-12)
    throw InputError(
        e.controller.file, "Ts",
        "expected the scenario's sample time " + std::to_string(s.Ts) + " s (" + s.file + ")");
  const BuiltController bc = buildController(e.controller);
  const auto t0 = std::chrono::steady_clock::now();
  const Evaluation ev = evaluate(s, bc.controller, /*record_full=*/true);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeClosedLoopRun(dir, s, e.controller, ev, wall);
  return {stem, e.label, ev.horizontal, ev.vertical, ev.failed, ev.failure};
}

std::string fmt(double v, int prec = 2) {
  if (std::isnan(v)) return "–";
  return util::format("%.*f", prec, v);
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
const char* heading(const std::string& k) {
  if (k == "rt") return "RT [s]";
  if (k == "st") return "ST [s]";
  if (k == "ov") return "OV [%]";
  if (k == "iae") return "IAE";
  if (k == "iac") return "IAC";
  return "TV";
}

/// One results table: rows controller x plane, columns per metric "ours | paper".
std::string table(const std::string& title, const std::string& stem, const std::string& exp,
                  const std::vector<std::string>& keys, const std::vector<Entry>& entries,
                  const std::vector<AssessedRun>& runs, const config::PaperTables* paper,
                  json& out) {
  std::string t = "### " + title + "\n\n| controller | plane |";
  for (const auto& k : keys) t += std::string(" ") + heading(k) + " | paper |";
  t += "\n|---|---|";
  for (std::size_t i = 0; i < keys.size(); ++i) t += "---:|---:|";
  t += "\n";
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
      const char* plane = p == 0 ? "horizontal" : "vertical";
      t += "| " + e.label + (r->failed ? " (FAILED)" : "") + " | " + plane + " |";
      json row = {{"controller", e.label}, {"plane", plane}, {"scenario", stem}};
      for (const auto& k : keys) {
        const double ours = metricOf(m, k);
        const double theirs = pv ? paperOf((*pv)[p], k) : std::nan("");
        const bool unsettled = k == "st" && !m.settled;
        t += ' ';
        t += fmt(ours);
        if (unsettled) t += '*';
        t += " | ";
        t += fmt(theirs);
        t += " |";
        row[k] = num(ours);
        row["paper_" + k] = num(theirs);
      }
      out.push_back(row);
      t += "\n";
    }
  }
  return t + "\n";
}

}  // namespace

AssessmentResult assess(const config::CampaignFile& c, const CampaignResult& tuned,
                        const AssessOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const config::Assessment& a = c.assess;
  const fs::path run_dir = tuned.run_dir;
  AssessmentResult res;

  // The controllers: the baselines (tuning baseline campaigns first), then the tuned one.
  std::vector<Entry> entries;
  std::vector<std::string> baseline_notes;
  for (const config::AssessBaseline& b : a.baselines) {
    Entry e{b.label, b.paper, {}};
    if (!b.controller_file.empty()) {
      e.controller = config::loadControllerFile(b.controller_file);
      baseline_notes.push_back(b.label + ": fixed controller " + e.controller.name);
    } else {
      const config::CampaignFile sub = loadCampaign(b.campaign_file);
      RunOptions ro;
      ro.results_root = (run_dir / "baselines").string();
      ro.run_id = "run";
      ro.threads = o.threads;
      ro.resume = fs::exists(run_dir / "baselines" / sub.name / "run" / "journal.jsonl");
      ro.after_batch = o.after_batch;
      const CampaignResult r = runCampaign(sub, ro);
      if (!r.completed) {
        res.interrupted = true;
        return res;
      }
      e.controller = r.tuned;
      e.controller.file = (fs::path(r.run_dir) / "best_controller.yaml").string();
      if (e.controller.kind == ControllerFile::Kind::Dilqrc)
        e.controller.dilqrc.design_file = (fs::path(r.run_dir) / "best_design.yaml").string();
      char note[160];
      std::snprintf(note, sizeof note, "%s: tuned by campaign %s (%s, %zu evaluations, cost %.4g)",
                    b.label.c_str(), sub.name.c_str(), sub.tuner.name.c_str(),
                    r.evaluations + r.replayed, r.phases.empty() ? 0.0 : r.phases.back().cost);
      baseline_notes.push_back(note);
    }
    entries.push_back(std::move(e));
  }
  Entry mine{a.label, a.paper, tuned.tuned};
  mine.controller.file = (run_dir / "best_controller.yaml").string();
  if (mine.controller.kind == ControllerFile::Kind::Dilqrc)
    mine.controller.dilqrc.design_file = (run_dir / "best_design.yaml").string();
  for (auto& e : entries)
    if (e.controller.kind == ControllerFile::Kind::Dilqrc &&
        e.controller.dilqrc.design_file.empty())
      e.controller.dilqrc.design_file = e.controller.file;
  entries.push_back(mine);

  for (const config::AssessScenario& s : a.scenarios) {
    const std::string stem = fs::path(s.file).stem().string();
    for (const Entry& e : entries)
      res.runs.push_back(runOne(s.scenario, stem, e,
                                run_dir / "evaluation" / stem / util::slug(e.label, "controller")));
  }

  std::optional<config::PaperTables> paper;
  if (!a.paper_file.empty()) paper = config::loadPaperTables(a.paper_file);
  const config::PaperTables* pp = paper ? &*paper : nullptr;
  json tables = json::object();
  std::string md = "## " + c.name + ": tuned " + a.label + " against the paper\n\n";
  md +=
      "Ours: simulation of the scenario's plant model. Paper: **hardware results on a real "
      "TRAS** (Tables 4-7) and their PSO result (Table 3). ST with * = not settled within "
      "the run (ST = run length).\n\n";
  for (const auto& n : baseline_notes) md += "- " + n + "\n";
  md += "- " + a.label + ": tuned by this campaign (" + c.tuner.name + ", " +
        std::to_string(tuned.evaluations + tuned.replayed) + " evaluations)\n\n";

  // Table 3 and the design analysis of the tuned DILQRC.
  if (mine.controller.kind == ControllerFile::Kind::Dilqrc) {
    const BuiltController bc = buildController(mine.controller);
    const json an = analyzeDesign(mine.controller.dilqrc.design, run_dir / "analysis", true);
    md +=
        "### Table 3 - tuned weights (q_i convention of the design; gains on the design "
        "model)\n\n| plane | Q11 | R | Q11/R | K | K_e | paper Q11 | paper R | paper Q11/R |\n"
        "|---|---:|---:|---:|---|---:|---:|---:|---:|\n";
    json t3 = json::array();
    for (std::size_t p = 0; p < bc.designs.size() && p < 2; ++p) {
      const control::PlaneDesign& d = bc.designs[p];
      const double q = d.spec.Q(0, 0), r = d.spec.R;
      std::string k;
      for (int i = 0; i < d.K.size(); ++i) k += (i ? " " : "") + fmt(d.K(i), 4);
      const double pq = pp ? pp->q11[p] : std::nan(""), pr = pp ? pp->r[p] : std::nan("");
      md += std::string("| ") + (p == 0 ? "horizontal" : "vertical") + " | " + fmt(q, 3) + " | " +
            fmt(r, 4) + " | " + fmt(q / r, 1) + " | [" + k + "] | " + fmt(d.Ke, 4) + " | " +
            fmt(pq, 3) + " | " + fmt(pr, 2) + " | " + fmt(pq / pr, 1) + " |\n";
      t3.push_back({{"plane", p == 0 ? "horizontal" : "vertical"},
                    {"Q11", q},
                    {"R", r},
                    {"K", matrixJson(d.K)},
                    {"Ke", d.Ke},
                    {"paper_Q11", num(pq)},
                    {"paper_R", num(pr)}});
    }
    tables["table3"] = t3;
    md +=
        "\n### Section 7 - linear closed loop of the tuned design (ours: loop broken at the "
        "plant input; paper: their MATLAB estimate)\n\n| plane | bandwidth [rad/s] | paper | "
        "GM [dB] | paper | PM [deg] | paper |\n|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& [key, p] : an["planes"].items()) {
      const auto val = [](const json& v) { return v.is_number() ? v.get<double>() : std::nan(""); };
      md += "| " + key + " | " + fmt(val(p["bandwidth"]), 3) + " | " +
            fmt(val(p["paper"]["bandwidth"])) + " | " + fmt(val(p["margins"]["gain_margin_db"])) +
            " | " + fmt(val(p["paper"]["gain_margin_db"]), 0) + " | " +
            fmt(val(p["margins"]["phase_margin_deg"]), 1) + " | " +
            fmt(val(p["paper"]["phase_margin_deg"]), 0) + " |\n";
    }
    md += "\n";
  }

  // Tables 4-7 (by the paper key of each scenario), other scenarios with every metric.
  json rows = json::array();
  for (const config::AssessScenario& s : a.scenarios) {
    const std::string stem = fs::path(s.file).stem().string();
    if (s.paper == "step") {
      md += table("Table 4 - step (" + stem + "): rise time, settling time, overshoot", stem,
                  s.paper, {"rt", "st", "ov"}, entries, res.runs, pp, rows);
      md += table("Table 5 - step (" + stem + "): error, control and total variation indices", stem,
                  s.paper, {"iae", "iac", "tv"}, entries, res.runs, pp, rows);
    } else if (s.paper == "square") {
      md += table("Table 6 - square wave (" + stem + "): IAE, IAC, TV", stem, s.paper,
                  {"iae", "iac", "tv"}, entries, res.runs, pp, rows);
    } else if (s.paper == "disturbance") {
      md += table("Table 7 - step with disturbance (" + stem + "): IAE, IAC, TV", stem, s.paper,
                  {"iae", "iac", "tv"}, entries, res.runs, pp, rows);
    } else {
      md += table(stem, stem, s.paper, {"rt", "st", "ov", "iae", "iac", "tv"}, entries, res.runs,
                  pp, rows);
    }
  }
  tables["runs"] = rows;

  // Observer study (the paper's Fig. 3): the tuned DILQRC with fast and slow observer poles.
  if (!a.observer_scenario.empty() && mine.controller.kind == ControllerFile::Kind::Dilqrc) {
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
      res.runs.push_back(
          runOne(a.observer_study, "observer", e, run_dir / "evaluation" / "observer" / label));
      obs.push_back(e);
    }
    char title[160];
    std::snprintf(title, sizeof title,
                  "Observer study (Fig. 3, %s): %s observer poles %g x (fast) vs %g x (slow) the "
                  "controller poles",
                  fs::path(a.observer_scenario).stem().c_str(), a.observer_plane.c_str(),
                  a.observer_fast, a.observer_slow);
    md += table(title, "observer", "", {"iae", "iac", "tv"}, obs, res.runs, nullptr, rows);
    tables["runs"] = rows;
  }

  res.tables_markdown = md;
  std::ofstream(run_dir / "tables.md") << md;
  // The latest run's tables next to the runs (results/paper/tables.md is the curated
  // reproduction kept in git).
  std::ofstream(run_dir.parent_path() / "tables.md") << md;
  std::ofstream(run_dir / "tables.json") << tables.dump(2) << "\n";
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace tras::engine
