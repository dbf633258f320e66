#include "results/tables.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "results/json_util.hpp"
#include "results/names.hpp"
#include "results/verdict.hpp"
#include "util/error.hpp"
#include "util/format.hpp"

namespace tras::results {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
std::string fmt(double v, int prec = 2) {
  if (std::isnan(v)) return "–";
  return util::format("%.*f", prec, v);
}

const char* heading(const std::string& k) {
  if (k == "rt") return "RT [s]";
  if (k == "st") return "ST [s]";
  if (k == "ov") return "OV [%]";
  if (k == "iae") return "IAE";
  if (k == "iac") return "IAC";
  return "TV";
}

TextTable table3Text(const AssessmentTables& t) {
  TextTable x{"Table 3 - tuned weights (q_i convention of the design; gains on the design model)",
              {"plane", "Q11", "R", "Q11/R", "K", "K_e", "paper Q11", "paper R", "paper Q11/R"},
              {false, true, true, true, false, true, true, true, true},
              {},
              {}};
  for (const auto& r : t.table3) {
    std::string k;
    for (std::size_t i = 0; i < r.K.size(); ++i) {
      if (i) k += ' ';
      k += fmt(r.K[i], 4);
    }
    x.rows.push_back({r.plane, fmt(r.Q11, 3), fmt(r.R, 4), fmt(r.Q11 / r.R, 1), "[" + k + "]",
                      fmt(r.Ke, 4), fmt(r.paper_Q11, 3), fmt(r.paper_R, 2),
                      fmt(r.paper_Q11 / r.paper_R, 1)});
  }
  return x;
}

TextTable section7Text(const AssessmentTables& t) {
  TextTable x{
      "Section 7 - linear closed loop of the tuned design (ours: loop broken at the plant "
      "input; paper: their MATLAB estimate)",
      {"plane", "bandwidth [rad/s]", "paper", "GM [dB]", "paper", "PM [deg]", "paper"},
      {false, true, true, true, true, true, true},
      {},
      {}};
  for (const auto& r : t.section7)
    x.rows.push_back({r.plane, fmt(r.bandwidth, 3), fmt(r.paper_bandwidth), fmt(r.gm_db),
                      fmt(r.paper_gm_db, 0), fmt(r.pm_deg, 1), fmt(r.paper_pm_deg, 0)});
  return x;
}

TextTable metricText(const MetricTable& m) {
  TextTable x{m.title, {"controller", "plane"}, {false, false}, {}, {}};
  for (const auto& k : m.keys) {
    x.header.push_back(heading(k)), x.header.push_back("paper");
    x.right.push_back(true), x.right.push_back(true);
  }
  for (const auto& r : m.rows) {
    const bool result = r.isResult();
    std::string label = r.controller;
    if (r.failed)
      label += " (FAILED)";
    else if (!result)
      label += " (NOT A RESULT)";
    std::vector<std::string> row = {label, r.plane};
    for (std::size_t i = 0; i < m.keys.size(); ++i) {
      // A marked row's numbers in parentheses: they describe a loop that did not work.
      const std::string v = fmt(r.ours[i]) + (m.keys[i] == "st" && r.unsettled ? "*" : "");
      row.push_back(result ? v : "(" + v + ")");
      row.push_back(fmt(r.paper[i]));
    }
    x.rows.push_back(std::move(row));
    if (!result) x.notes.push_back(r.controller + ", " + r.plane + ": " + r.why() + ".");
  }
  if (!x.notes.empty())
    x.notes.insert(x.notes.begin(),
                   "Rows marked FAILED or NOT A RESULT (numbers in parentheses) are not "
                   "results: the loop failed, its control was saturated most of the run, or it "
                   "tracked its reference no better than an output that never moved.");
  return x;
}

std::string markdown(const TextTable& t) {
  std::string s = "### " + t.title + "\n\n|";
  for (const auto& h : t.header) s += " " + h + " |";
  s += "\n|";
  for (bool r : t.right) s += r ? "---:|" : "---|";
  s += "\n";
  for (const auto& row : t.rows) {
    s += "|";
    for (const auto& c : row) s += " " + c + " |";
    s += "\n";
  }
  s += "\n";
  for (const auto& n : t.notes) s += "> " + n + "\n";
  return s + (t.notes.empty() ? "" : "\n");
}

std::vector<double> doubles(const json& a) {
  std::vector<double> v;
  for (const auto& e : a) v.push_back(e.is_number() ? e.get<double>() : std::nan(""));
  return v;
}
json nums(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(num(x));
  return a;
}
}  // namespace

bool MetricRow::isResult() const {
  return !failed && why().empty();
}

std::string MetricRow::why() const {
  if (failed) return "the run failed" + (failure.empty() ? std::string() : " (" + failure + ")");
  metrics::PlaneMetrics m;
  m.sat_fraction = sat_fraction;
  PlaneVerdict v = planeVerdict(m, std::nan(""));
  v.tracking_ratio = tracking_ratio;
  v.not_tracking = std::isfinite(tracking_ratio) && !(tracking_ratio < kNoTracking);
  return verdictText(v);
}

std::string tablesHeading(const AssessmentTables& t) {
  return t.campaign + ": tuned " + t.label + " against the paper";
}

std::string tablesIntroduction() {
  return "Ours: simulation of the scenario's plant model. Paper: **hardware results on a real "
         "TRAS** (Tables 4-7) and their PSO result (Table 3). ST with * = not settled within "
         "the run (ST = run length).";
}

std::vector<TextTable> textTables(const AssessmentTables& t) {
  std::vector<TextTable> v;
  if (!t.table3.empty()) v.push_back(table3Text(t));
  if (!t.section7.empty()) v.push_back(section7Text(t));
  for (const auto& m : t.tables) v.push_back(metricText(m));
  return v;
}

std::string tablesMarkdown(const AssessmentTables& t) {
  std::string md = "## " + tablesHeading(t) + "\n\n" + tablesIntroduction() + "\n\n";
  for (const auto& n : t.notes) md += "- " + n + "\n";
  md += "\n";
  for (const auto& x : textTables(t)) md += markdown(x);
  return md;
}

void writeTables(const fs::path& dir, const AssessmentTables& t) {
  json j = {
      {"format", kTablesFormat}, {"campaign", t.campaign}, {"label", t.label}, {"notes", t.notes}};
  json t3 = json::array(), s7 = json::array(), tables = json::array(), runs = json::array();
  for (const auto& r : t.table3)
    t3.push_back({{"plane", r.plane},
                  {"Q11", r.Q11},
                  {"R", r.R},
                  {"K", json::array({r.K})},
                  {"Ke", r.Ke},
                  {"paper_Q11", num(r.paper_Q11)},
                  {"paper_R", num(r.paper_R)}});
  for (const auto& r : t.section7)
    s7.push_back({{"plane", r.plane},
                  {"bandwidth", num(r.bandwidth)},
                  {"paper_bandwidth", num(r.paper_bandwidth)},
                  {"gm_db", num(r.gm_db)},
                  {"paper_gm_db", num(r.paper_gm_db)},
                  {"pm_deg", num(r.pm_deg)},
                  {"paper_pm_deg", num(r.paper_pm_deg)}});
  for (const auto& m : t.tables) {
    json rows = json::array();
    for (const auto& r : m.rows) {
      rows.push_back({{"controller", r.controller},
                      {"plane", r.plane},
                      {"failed", r.failed},
                      {"unsettled", r.unsettled},
                      {"ours", nums(r.ours)},
                      {"paper", nums(r.paper)},
                      {"failure", r.failure},
                      {"sat_fraction", r.sat_fraction},
                      {"tracking_ratio", num(r.tracking_ratio)},
                      {"result", r.isResult()}});
      json flat = {{"controller", r.controller},
                   {"plane", r.plane},
                   {"scenario", m.scenario},
                   {"result", r.isResult()}};
      for (std::size_t i = 0; i < m.keys.size(); ++i)
        flat[m.keys[i]] = num(r.ours[i]), flat["paper_" + m.keys[i]] = num(r.paper[i]);
      runs.push_back(flat);
    }
    tables.push_back({{"title", m.title},
                      {"scenario", m.scenario},
                      {"experiment", m.experiment},
                      {"keys", m.keys},
                      {"rows", rows}});
  }
  j["table3"] = t3, j["section7"] = s7, j["tables"] = tables, j["runs"] = runs;
  writeJsonFile(dir / file::kTablesJson, j);
}

AssessmentTables readTables(const fs::path& dir) {
  const fs::path p = dir / file::kTablesJson;
  const json j = readJsonFile(p);
  AssessmentTables t;
  try {
    if (j.at("format").get<std::string>() != kTablesFormat)
      throw InputError(p.string(), "format", "expected " + std::string(kTablesFormat));
    t.campaign = j.at("campaign").get<std::string>();
    t.label = j.at("label").get<std::string>();
    t.notes = j.at("notes").get<std::vector<std::string>>();
    for (const json& r : j.at("table3"))
      t.table3.push_back({r.at("plane").get<std::string>(), number(r, "Q11"), number(r, "R"),
                          doubles(r.at("K").at(0)), number(r, "Ke"), number(r, "paper_Q11"),
                          number(r, "paper_R")});
    for (const json& r : j.at("section7"))
      t.section7.push_back({r.at("plane").get<std::string>(), number(r, "bandwidth"),
                            number(r, "paper_bandwidth"), number(r, "gm_db"),
                            number(r, "paper_gm_db"), number(r, "pm_deg"),
                            number(r, "paper_pm_deg")});
    for (const json& m : j.at("tables")) {
      MetricTable x{m.at("title").get<std::string>(),
                    m.at("scenario").get<std::string>(),
                    m.at("experiment").get<std::string>(),
                    m.at("keys").get<std::vector<std::string>>(),
                    {}};
      for (const json& r : m.at("rows")) {
        MetricRow row;
        row.controller = r.at("controller").get<std::string>();
        row.plane = r.at("plane").get<std::string>();
        row.failed = r.at("failed").get<bool>();
        row.unsettled = r.at("unsettled").get<bool>();
        row.ours = doubles(r.at("ours"));
        row.paper = doubles(r.at("paper"));
        row.failure = r.value("failure", "");
        row.sat_fraction = numberOr(r, "sat_fraction", 0.0);
        row.tracking_ratio = numberOr(r, "tracking_ratio", std::nan(""));
        x.rows.push_back(std::move(row));
      }
      t.tables.push_back(std::move(x));
    }
  } catch (const json::exception& e) {
    throw InputError(p.string(), "", std::string("expected tables.json's keys (") + e.what() + ")");
  }
  return t;
}

}  // namespace tras::results
