// dashboardData: the dashboard's JSON blob (tras-dashboard/1) from a tune run directory, read
// through src/results. Evaluations are stored column-wise (one array per field) and numbers
// rounded to 6 significant digits to keep the HTML small; a non-finite number is null.
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include "report/context.hpp"
#include "report/dashboard.hpp"
#include "report/table.hpp"
#include "results/closed_loop_run.hpp"
#include "results/journal.hpp"
#include "results/names.hpp"
#include "results/tables.hpp"
#include "results/tuning_files.hpp"
#include "results/verdict.hpp"
#include "util/error.hpp"

namespace tras::report {
namespace {
namespace rf = results::file;
using nlohmann::json;

constexpr const char* kFront = "front.json";  // written by the pagmo tuners (tras-front/1)
constexpr std::size_t kMaxRuns = 16;          // response runs embedded at most

/// 6 significant digits; null for a non-finite value.
json num(double v) {
  if (!std::isfinite(v)) return nullptr;
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return std::strtod(b, nullptr);
}

double numberOr(const json& j, const char* key, double dflt) {
  if (!j.is_object() || !j.contains(key)) return dflt;
  const json& v = j[key];
  if (v.is_number()) return v.get<double>();
  if (v.is_null()) return std::nan("");
  return dflt;
}

/// The index of `name` in `list`, appended when new.
std::size_t indexOf(json& list, const std::string& name) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i].get_ref<const std::string&>() == name) return i;
  list.push_back(name);
  return list.size() - 1;
}

/// A column padded with nulls to `rows` entries.
void padTo(json& col, std::size_t rows) {
  while (col.size() < rows) col.push_back(nullptr);
}

void journalPart(const fs::path& dir, json& d) {
  const fs::path file = dir / rf::kJournal;
  if (!fs::exists(file)) {
    d["notes"].push_back("journal.jsonl is missing: no evaluations to show");
    return;
  }
  const results::JournalContents jc = results::readJournal(file.string());
  const results::JournalHeader h = results::parseHeader(jc.header, file.string());
  d["campaign"] = h.campaign;
  d["tuner"] = h.tuner;
  d["mode"] = h.mode;
  d["seed"] = h.seed;
  d["budget"] = h.budget;
  json ev = {{"index", json::array()},   {"phase", json::array()},  {"iteration", json::array()},
             {"cost", json::array()},    {"status", json::array()}, {"params", json::array()},
             {"failure", json::object()}};
  json& params = d["parameters"];
  json& scen = d["scenarios"];
  json phases = json::array(), statuses = json::array(), reqs = json::array();
  bool has_violation = false, has_scen = false;
  json violation = json::array(), violated = json::array(), sc = json::array();
  std::size_t n = 0;
  for (const json& e : jc.evals) {
    if (e.value("type", "") != "eval") continue;
    ev["index"].push_back(e.value("index", n));
    ev["phase"].push_back(indexOf(phases, e.value("phase", "")));
    ev["iteration"].push_back(e.value("iteration", std::size_t{0}));
    ev["cost"].push_back(num(numberOr(e, "cost", std::nan(""))));
    ev["status"].push_back(indexOf(statuses, e.value("status", "ok")));
    if (e.contains("failure") && e["failure"].is_string())
      ev["failure"][std::to_string(n)] = e["failure"];
    if (e.contains("parameters") && e["parameters"].is_object())
      for (const auto& [name, v] : e["parameters"].items()) {
        const std::size_t k = indexOf(params, name);
        while (ev["params"].size() <= k) ev["params"].push_back(json::array());
        padTo(ev["params"][k], n);
        ev["params"][k].push_back(v.is_number() ? num(v.get<double>()) : json(nullptr));
      }
    if (e.contains("violation")) {
      has_violation = true;
      padTo(violation, n);
      violation.push_back(num(numberOr(e, "violation", std::nan(""))));
      json names = json::array();
      if (e.contains("violated") && e["violated"].is_array())
        for (const json& r : e["violated"])
          if (r.is_string()) names.push_back(indexOf(reqs, r.get<std::string>()));
      padTo(violated, n);
      violated.push_back(std::move(names));
    }
    if (e.contains("scenarios") && e["scenarios"].is_array())
      for (const json& s : e["scenarios"]) {
        if (!s.is_object()) continue;
        std::string key = s.value("file", "?");
        if (s.contains("model") && s["model"].is_number())
          key += " (model " + std::to_string(s["model"].get<long long>()) + ")";
        const std::size_t k = indexOf(scen, key);
        has_scen = true;
        while (sc.size() <= k) sc.push_back(json::array());
        padTo(sc[k], n);
        sc[k].push_back(num(numberOr(s, "cost", std::nan(""))));
      }
    ++n;
  }
  for (auto& col : ev["params"]) padTo(col, n);
  if (has_violation) {
    padTo(violation, n);
    padTo(violated, n);
    ev["violation"] = std::move(violation);
    ev["violated"] = std::move(violated);
  }
  if (has_scen) {
    for (auto& col : sc) padTo(col, n);
    ev["scenario_cost"] = std::move(sc);
  } else if (n > 0) {
    d["notes"].push_back("the journal holds no per-scenario costs");
  }
  ev["n"] = n;
  d["phases"] = std::move(phases);
  d["statuses"] = std::move(statuses);
  d["requirement_names"] = std::move(reqs);
  d["evals"] = std::move(ev);
}

json planeOutcome(const results::ScenarioOutcome::Plane& p) {
  return {{"st", num(p.st)}, {"ov", num(p.ov)}, {"iae", num(p.iae)}};
}

void bestPart(const fs::path& dir, json& d) {
  const fs::path file = dir / rf::kBest;
  if (!fs::exists(file)) {
    d["notes"].push_back("best.json is missing (an unfinished run?)");
    return;
  }
  const results::BestRecord b = results::readBest(file);
  json phases = json::array();
  for (const auto& p : b.phases) {
    json params = json::object();
    for (const auto& [k, v] : p.parameters) params[k] = num(v);
    json counts = json::object();
    for (const auto& [k, v] : p.violated_counts) counts[k] = v;
    phases.push_back({{"phase", p.phase},
                      {"parameters", params},
                      {"cost", num(p.cost)},
                      {"evaluations", p.evaluations},
                      {"requirements", p.requirements},
                      {"feasible", p.feasible},
                      {"violation", num(p.violation)},
                      {"feasible_evaluations", p.feasible_evaluations},
                      {"violated_counts", counts},
                      {"most_violated", p.most_violated}});
  }
  json tuned = json::array();
  for (const auto& s : b.tuned_on_scenarios)
    tuned.push_back({{"file", s.file},
                     {"status", s.status},
                     {"cost", num(s.cost_both_planes)},
                     {"horizontal", planeOutcome(s.horizontal)},
                     {"vertical", planeOutcome(s.vertical)}});
  d["best"] = {{"controller", b.controller}, {"phases", phases}, {"tuned", tuned}};
}

void tablesPart(const fs::path& dir, json& d) {
  if (!fs::exists(dir / rf::kTablesJson)) return;
  const results::AssessmentTables t = results::readTables(dir);
  json tables = json::array();
  for (const auto& mt : t.tables) {
    json rows = json::array();
    for (const auto& r : mt.rows) {
      json ours = json::array();
      for (double v : r.ours) ours.push_back(num(v));
      rows.push_back({{"controller", r.controller},
                      {"plane", r.plane},
                      {"ours", ours},
                      {"result", r.isResult()},
                      {"why", r.why()}});
    }
    tables.push_back(
        {{"title", mt.title}, {"scenario", mt.scenario}, {"keys", mt.keys}, {"rows", rows}});
  }
  d["tables"] = std::move(tables);
}

/// Every `step`-th sample of a column (and the last), rounded.
json sampled(const std::vector<double>& v, std::size_t step) {
  json a = json::array();
  for (std::size_t i = 0; i < v.size(); i += step) a.push_back(num(v[i]));
  if (!v.empty() && (v.size() - 1) % step != 0) a.push_back(num(v.back()));
  return a;
}

/// One closed-loop run's traces and verdicts; null without traces.csv.
json runPart(const fs::path& run, const std::string& label, json& notes) {
  std::string err;
  const auto tr = readTable((run / rf::kTraces).string(), &err);
  if (!tr) {
    notes.push_back(label + ": " + err);
    return nullptr;
  }
  const std::size_t rows = tr->rows.size();
  const std::size_t step = rows > kDashboardTracePoints
                               ? (rows + kDashboardTracePoints - 2) / (kDashboardTracePoints - 1)
                               : 1;
  json r = {{"label", label}, {"samples", rows}};
  for (const char* col : {"t", "r_h", "r_v", "alpha_h", "alpha_v"})
    if (tr->has(col)) r[col] = sampled(tr->numbers(col), step);
  for (const char* p : {"h", "v"}) {
    const std::string plant = std::string("u_") + p + "_plant",
                      sat = std::string("u_") + p + "_sat";
    const std::string col = tr->has(plant) ? plant : sat;
    if (tr->has(col)) r[std::string("u_") + p] = sampled(tr->numbers(col), step);
  }
  try {
    const results::ClosedLoopRecord rec = results::readClosedLoopRecord(run);
    r["failed"] = rec.failed;
    if (rec.failed) r["failure"] = rec.failure;
    const metrics::PlaneMetrics* m[2] = {&rec.horizontal, &rec.vertical};
    for (int p = 0; p < 2; ++p) {
      const results::PlaneVerdict v = results::planeVerdict(*m[p], rec.still_iae[p]);
      r[results::kPlaneNames[p]] = {{"st", num(m[p]->settling_time)},
                                    {"ov", num(m[p]->overshoot)},
                                    {"iae", num(m[p]->iae)},
                                    {"sat_fraction", num(v.sat_fraction)},
                                    {"verdict", results::verdictText(v)}};
    }
  } catch (const std::exception& e) {
    notes.push_back(label + ": metrics not read (" + std::string(e.what()) + ")");
  }
  return r;
}

void runsPart(const fs::path& dir, json& d) {
  std::vector<std::pair<fs::path, std::string>> runs;
  for (const auto& r : subdirs(dir / rf::kBestRuns))
    runs.emplace_back(r, std::string(rf::kBestRuns) + "/" + r.filename().string());
  for (const auto& s : subdirs(dir / rf::kEvaluation))
    for (const auto& r : subdirs(s)) runs.emplace_back(r, rel(r, dir));
  json out = json::array();
  for (const auto& [path, label] : runs) {
    if (!fs::exists(path / rf::kTraces)) continue;
    if (out.size() == kMaxRuns) {
      d["notes"].push_back("only the first " + std::to_string(kMaxRuns) +
                           " response runs are shown");
      break;
    }
    json r = runPart(path, label, d["notes"]);
    if (!r.is_null()) out.push_back(std::move(r));
  }
  if (out.empty()) d["notes"].push_back("no response runs (best/, evaluation/) with traces.csv");
  d["runs"] = std::move(out);
}

/// front.json (tras-front/1), checked; an InputError naming the key on a defect.
void frontPart(const fs::path& dir, json& d) {
  const fs::path file = dir / kFront;
  if (!fs::exists(file)) return;
  const std::string where = file.string();
  json f = json::parse(slurp(file), nullptr, false);
  if (f.is_discarded() || !f.is_object())
    throw InputError(where, "", "expected a JSON object (tras-front/1)");
  if (f.value("format", "") != "tras-front/1")
    throw InputError(where, "format", "expected \"tras-front/1\"");
  auto strings = [&](const char* key) {
    if (!f.contains(key) || !f[key].is_array()) throw InputError(where, key, "expected an array");
    for (const auto& s : f[key])
      if (!s.is_string()) throw InputError(where, key, "expected an array of names");
    return f[key];
  };
  const json objectives = strings("objectives"), parameters = strings("parameters");
  if (objectives.size() < 2) throw InputError(where, "objectives", "expected two or more names");
  if (!f.contains("points") || !f["points"].is_array())
    throw InputError(where, "points", "expected an array of {x, f, violation}");
  json points = json::array();
  std::size_t k = 0;
  for (const json& p : f["points"]) {
    const std::string key = "points[" + std::to_string(k++) + "]";
    if (!p.is_object() || !p.contains("f") || !p["f"].is_array() ||
        p["f"].size() != objectives.size())
      throw InputError(where, key + ".f",
                       "expected " + std::to_string(objectives.size()) + " objective values");
    json fv = json::array(), xv = json::array();
    for (const json& v : p["f"]) fv.push_back(v.is_number() ? num(v.get<double>()) : json());
    if (p.contains("x") && p["x"].is_array())
      for (const json& v : p["x"]) xv.push_back(v.is_number() ? num(v.get<double>()) : json());
    points.push_back({{"x", xv}, {"f", fv}, {"violation", num(numberOr(p, "violation", 0.0))}});
  }
  long long picked = -1;
  if (f.contains("picked") && f["picked"].is_number_integer())
    picked = f["picked"].get<long long>();
  if (picked >= static_cast<long long>(points.size()))
    throw InputError(where, "picked", "expected an index into points");
  d["front"] = {{"objectives", objectives},
                {"parameters", parameters},
                {"points", points},
                {"picked", picked},
                {"pick_rule", f.value("pick_rule", "")}};
}

/// Runs a part; a defect in its file becomes a note (the dashboard shows the rest).
template <class F>
void part(const char* what, F&& f, json& d) {
  try {
    f();
  } catch (const std::exception& e) {
    d["notes"].push_back(std::string(what) + " not shown: " + e.what());
  }
}

}  // namespace

std::string dashboardData(const std::string& run_dir) {
  const fs::path dir(run_dir);
  json d = {{"format", "tras-dashboard/1"},
            {"run", dir.filename().string()},
            {"campaign", dir.parent_path().filename().string()},
            {"parameters", json::array()},
            {"scenarios", json::array()},
            {"notes", json::array()},
            {"front", nullptr},
            {"tables", json::array()}};
  part(
      "the journal", [&] { journalPart(dir, d); }, d);
  part(
      "best.json", [&] { bestPart(dir, d); }, d);
  part(
      "tables.json", [&] { tablesPart(dir, d); }, d);
  part(
      "the responses", [&] { runsPart(dir, d); }, d);
  part(
      "front.json", [&] { frontPart(dir, d); }, d);
  return d.dump();
}

}  // namespace tras::report
