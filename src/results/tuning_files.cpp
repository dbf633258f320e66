#include "results/tuning_files.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "results/json_util.hpp"
#include "results/names.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::results {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
json planeJson(const ScenarioOutcome::Plane& p) {
  return {{"st", p.st}, {"ov", p.ov}, {"iae", p.iae}};
}
ScenarioOutcome::Plane planeFrom(const json& j) {
  return {number(j, "st"), number(j, "ov"), number(j, "iae")};
}
}  // namespace

void writeBest(const fs::path& file, const BestRecord& b) {
  json best = {{"campaign", b.campaign},
               {"hash", b.hash},
               {"tuner", b.tuner},
               {"seed", b.seed},
               {"controller", b.controller}};
  json phases = json::array(), all = json::object();
  for (const auto& p : b.phases) {
    json params = json::object();
    for (const auto& [k, v] : p.parameters) params[k] = v, all[k] = v;
    json ph = {{"phase", p.phase}, {"parameters", params},         {"x", p.x},
               {"cost", p.cost},   {"evaluations", p.evaluations}, {"iterations", p.iterations}};
    if (p.requirements) {
      json counts = json::object();
      for (const auto& [k, v] : p.violated_counts) counts[k] = v;
      ph["requirements"] = {{"feasible", p.feasible},
                            {"violation", p.violation},
                            {"feasible_evaluations", p.feasible_evaluations},
                            {"violated_counts", counts},
                            {"most_violated", p.most_violated}};
    }
    phases.push_back(std::move(ph));
  }
  best["phases"] = phases;
  best["parameters"] = all;
  json sc = json::array();
  for (const auto& s : b.tuned_on_scenarios)
    sc.push_back({{"file", s.file},
                  {"status", s.status},
                  {"cost_both_planes", s.cost_both_planes},
                  {"horizontal", planeJson(s.horizontal)},
                  {"vertical", planeJson(s.vertical)}});
  best["tuned_on_scenarios"] = sc;
  writeJsonFile(file, best);
}

BestRecord readBest(const fs::path& file) {
  const json j = readJsonFile(file);
  BestRecord b;
  try {
    b.campaign = j.at("campaign").get<std::string>();
    b.hash = j.at("hash").get<std::string>();
    b.tuner = j.at("tuner").get<std::string>();
    b.seed = j.at("seed").get<std::uint64_t>();
    b.controller = j.at("controller").get<std::string>();
    for (const json& p : j.at("phases")) {
      BestPhase ph;
      ph.phase = p.at("phase").get<std::string>();
      ph.parameters = p.at("parameters").get<std::map<std::string, double>>();
      ph.x = p.at("x").get<std::vector<double>>();
      ph.cost = number(p, "cost");
      ph.evaluations = p.at("evaluations").get<std::size_t>();
      ph.iterations = p.at("iterations").get<std::size_t>();
      b.phases.push_back(std::move(ph));
      if (!p.contains("requirements")) continue;
      const json& r = p.at("requirements");
      BestPhase& bp = b.phases.back();
      bp.requirements = true;
      bp.feasible = r.at("feasible").get<bool>();
      bp.violation = number(r, "violation");
      bp.feasible_evaluations = r.at("feasible_evaluations").get<std::size_t>();
      bp.violated_counts = r.at("violated_counts").get<std::map<std::string, std::size_t>>();
      bp.most_violated = r.at("most_violated").get<std::string>();
    }
    for (const json& s : j.at("tuned_on_scenarios"))
      b.tuned_on_scenarios.push_back({s.at("file").get<std::string>(),
                                      s.at("status").get<std::string>(),
                                      number(s, "cost_both_planes"), planeFrom(s.at("horizontal")),
                                      planeFrom(s.at("vertical"))});
  } catch (const json::exception& e) {
    throw InputError(file.string(), "",
                     std::string("expected best.json's keys (") + e.what() + ")");
  }
  return b;
}

void writeHistory(const fs::path& file, const std::vector<HistoryRow>& rows) {
  std::ostringstream s;
  s.precision(17);
  s << csvHeader(kHistoryColumns);
  for (const auto& r : rows)
    s << r.phase << ',' << r.iteration << ',' << r.evaluations << ',' << r.batch_best << ','
      << r.best_cost << '\n';
  util::writeFileAtomic(file, s.view());
}

std::vector<HistoryRow> readHistory(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "", "cannot read the file");
  std::string line;
  std::getline(in, line);
  if (line + "\n" != csvHeader(kHistoryColumns))
    throw InputError(file.string(), "line 1", "expected the header " + csvHeader(kHistoryColumns));
  std::vector<HistoryRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    std::istringstream ls(line);
    HistoryRow r;
    std::string it, ev, bb, best;
    if (!std::getline(ls, r.phase, ',') || !std::getline(ls, it, ',') ||
        !std::getline(ls, ev, ',') || !std::getline(ls, bb, ',') || !std::getline(ls, best))
      throw InputError(file.string(), "line " + std::to_string(n), "expected 5 columns");
    try {
      r.iteration = std::stoul(it), r.evaluations = std::stoul(ev);
      r.batch_best = std::stod(bb), r.best_cost = std::stod(best);
    } catch (const std::exception&) {
      throw InputError(file.string(), "line " + std::to_string(n), "expected numbers");
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace tras::results

namespace tras::results {

void writeCompareTable(const std::filesystem::path& file, const std::vector<CompareRow>& rows) {
  std::ostringstream csv;
  csv << csvHeader(kCompareColumns);
  for (const auto& r : rows)
    csv << '"' << r.tuner << "\"," << r.phase << ',' << r.evaluations << ',' << r.median << ','
        << r.min << ',' << r.max << ',' << r.seeds << "\n";
  util::writeFileAtomic(file, csv.view());
}

std::vector<CompareRow> readCompareTable(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "", "cannot read the file");
  std::string line;
  std::getline(in, line);
  if (line + "\n" != csvHeader(kCompareColumns))
    throw InputError(file.string(), "line 1", "expected the header " + csvHeader(kCompareColumns));
  std::vector<CompareRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const auto q = line.find("\",");
    if (line[0] != '"' || q == std::string::npos)
      throw InputError(file.string(), "line " + std::to_string(n), "expected a quoted tuner");
    CompareRow r;
    r.tuner = line.substr(1, q - 1);
    std::istringstream ls(line.substr(q + 2));
    std::string ev, med, lo, hi, seeds;
    if (!std::getline(ls, r.phase, ',') || !std::getline(ls, ev, ',') ||
        !std::getline(ls, med, ',') || !std::getline(ls, lo, ',') || !std::getline(ls, hi, ',') ||
        !std::getline(ls, seeds))
      throw InputError(file.string(), "line " + std::to_string(n), "expected 7 columns");
    try {
      r.evaluations = std::stoul(ev), r.seeds = std::stoul(seeds);
      r.median = std::stod(med), r.min = std::stod(lo), r.max = std::stod(hi);
    } catch (const std::exception&) {
      throw InputError(file.string(), "line " + std::to_string(n), "expected numbers");
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace tras::results
