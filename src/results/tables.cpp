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

TextTable ratioText(const Explanations& e) {
  TextTable x{"Ours / paper per cell (the tuned controller; 1 = the paper's value)",
              {"table", "plane", "RT", "ST", "OV", "IAE", "IAC", "TV"},
              {false, false, true, true, true, true, true, true},
              {},
              {}};
  const std::vector<std::string> all = {"rt", "st", "ov", "iae", "iac", "tv"};
  for (const auto& r : e.ratios) {
    std::vector<std::string> row = {r.table, r.plane};
    for (const auto& k : all) {
      std::string cell = "";
      for (std::size_t i = 0; i < r.keys.size(); ++i)
        if (r.keys[i] == k) cell = fmt(r.ratio[i]);
      row.push_back(cell.empty() ? "" : cell);
    }
    x.rows.push_back(std::move(row));
  }
  return x;
}

TextTable ridgeText(const Explanations& e) {
  TextTable x{"The campaign's cost of the tuned design with its weights varied (the Q11/R ridge)",
              {"plane", "variation", "Q11", "R", "Q11/R", "cost", "Δ cost"},
              {false, false, true, true, true, true, true},
              {},
              {}};
  for (const auto& r : e.ridge)
    x.rows.push_back({r.plane, r.variation, fmt(r.Q11, 3), fmt(r.R, 4), fmt(r.Q11 / r.R, 1),
                      fmt(r.cost, 4), util::format("%+.3g", r.delta)});
  return x;
}

TextTable quantisationText(const Explanations& e) {
  TextTable x{"Total variation (TV) with the scenario's encoder quantisation and without it",
              {"scenario", "plane", "counts/turn", "TV", "TV unquantised", "quantisation's share"},
              {false, false, true, true, true, true},
              {},
              {}};
  for (const auto& r : e.quantisation)
    x.rows.push_back({r.scenario, r.plane, fmt(r.counts_per_turn, 0), fmt(r.tv),
                      fmt(r.tv_unquantised), fmt(100 * r.share, 1) + " %"});
  return x;
}

TextTable marginText(const Explanations& e) {
  TextTable x{
      "Section 7 margins: ours (continuous = the design model's loop broken at the plant "
      "input; sampled = the discrete loop the rig runs) vs the paper's",
      {"plane", "GM continuous [dB]", "GM sampled [dB]", "paper GM [dB]", "GM gap [dB]",
       "PM continuous [deg]", "PM sampled [deg]", "paper PM [deg]", "PM gap [deg]"},
      {false, true, true, true, true, true, true, true, true},
      {},
      {}};
  for (const auto& r : e.margins)
    x.rows.push_back({r.plane, fmt(r.gm_continuous), fmt(r.gm_sampled), fmt(r.paper_gm, 0),
                      util::format("%+.2f", r.gm_gap), fmt(r.pm_continuous, 1),
                      fmt(r.pm_sampled, 1), fmt(r.paper_pm, 0), util::format("%+.1f", r.pm_gap)});
  return x;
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

std::vector<TextTable> explanationTables(const AssessmentTables& t) {
  const Explanations& e = t.explanations;
  std::vector<TextTable> v;
  if (!e.ratios.empty()) v.push_back(ratioText(e));
  if (!e.ridge.empty()) v.push_back(ridgeText(e));
  if (!e.quantisation.empty()) v.push_back(quantisationText(e));
  if (!e.margins.empty()) v.push_back(marginText(e));
  return v;
}

std::string explanationsHeading() {
  return "Why ours differs from the paper (measured by the assessment)";
}

std::string tablesMarkdown(const AssessmentTables& t) {
  std::string md = "## " + tablesHeading(t) + "\n\n" + tablesIntroduction() + "\n\n";
  for (const auto& n : t.notes) md += "- " + n + "\n";
  md += "\n";
  for (const auto& x : textTables(t)) md += markdown(x);
  if (t.explanations.empty()) return md;
  md += "## " + explanationsHeading() + "\n\n";
  for (const auto& f : t.explanations.findings) md += "- " + f + "\n";
  md += "\n";
  for (const auto& x : explanationTables(t)) md += markdown(x);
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
  const Explanations& e = t.explanations;
  json ex = {{"findings", e.findings}};
  json ratios = json::array(), ridge = json::array(), quant = json::array(), gaps = json::array();
  for (const auto& r : e.ratios)
    ratios.push_back(
        {{"table", r.table}, {"plane", r.plane}, {"keys", r.keys}, {"ratio", nums(r.ratio)}});
  for (const auto& r : e.ridge)
    ridge.push_back({{"plane", r.plane},
                     {"variation", r.variation},
                     {"Q11", num(r.Q11)},
                     {"R", num(r.R)},
                     {"cost", num(r.cost)},
                     {"delta", num(r.delta)}});
  for (const auto& r : e.quantisation)
    quant.push_back({{"scenario", r.scenario},
                     {"plane", r.plane},
                     {"counts_per_turn", num(r.counts_per_turn)},
                     {"tv", num(r.tv)},
                     {"tv_unquantised", num(r.tv_unquantised)},
                     {"share", num(r.share)}});
  for (const auto& r : e.margins)
    gaps.push_back({{"plane", r.plane},
                    {"gm_continuous", num(r.gm_continuous)},
                    {"gm_sampled", num(r.gm_sampled)},
                    {"paper_gm", num(r.paper_gm)},
                    {"gm_gap", num(r.gm_gap)},
                    {"pm_continuous", num(r.pm_continuous)},
                    {"pm_sampled", num(r.pm_sampled)},
                    {"paper_pm", num(r.paper_pm)},
                    {"pm_gap", num(r.pm_gap)}});
  ex["ratios"] = ratios, ex["ridge"] = ridge, ex["quantisation"] = quant, ex["margins"] = gaps;
  j["explanations"] = ex;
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
    if (j.contains("explanations")) {  // absent in files written before it existed
      const json& ex = j.at("explanations");
      Explanations& e = t.explanations;
      e.findings = ex.at("findings").get<std::vector<std::string>>();
      for (const json& r : ex.at("ratios"))
        e.ratios.push_back({r.at("table").get<std::string>(), r.at("plane").get<std::string>(),
                            r.at("keys").get<std::vector<std::string>>(), doubles(r.at("ratio"))});
      for (const json& r : ex.at("ridge"))
        e.ridge.push_back({r.at("plane").get<std::string>(), r.at("variation").get<std::string>(),
                           number(r, "Q11"), number(r, "R"), number(r, "cost"),
                           number(r, "delta")});
      for (const json& r : ex.at("quantisation"))
        e.quantisation.push_back({r.at("scenario").get<std::string>(),
                                  r.at("plane").get<std::string>(), number(r, "counts_per_turn"),
                                  number(r, "tv"), number(r, "tv_unquantised"),
                                  number(r, "share")});
      for (const json& r : ex.at("margins"))
        e.margins.push_back({r.at("plane").get<std::string>(), number(r, "gm_continuous"),
                             number(r, "gm_sampled"), number(r, "paper_gm"), number(r, "gm_gap"),
                             number(r, "pm_continuous"), number(r, "pm_sampled"),
                             number(r, "paper_pm"), number(r, "pm_gap")});
    }
  } catch (const json::exception& e) {
    throw InputError(p.string(), "", std::string("expected tables.json's keys (") + e.what() + ")");
  }
  return t;
}

}  // namespace tras::results
