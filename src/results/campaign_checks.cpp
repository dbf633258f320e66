#include "results/campaign_checks.hpp"

#include <nlohmann/json.hpp>

#include "results/json_util.hpp"
#include "results/names.hpp"
#include "util/error.hpp"

namespace tras::results {
namespace fs = std::filesystem;
using nlohmann::json;

void writeRequirementsRecord(const fs::path& dir, const RequirementsRecord& r) {
  json rows = json::array();
  for (const auto& x : r.rows)
    rows.push_back({{"requirement", x.requirement},
                    {"where", x.where},
                    {"value", num(x.value)},
                    {"bound", num(x.bound)},
                    {"lower_bound", x.lower_bound},
                    {"met", x.met},
                    {"binding", x.binding},
                    {"violated_evaluations", x.violated_evaluations}});
  writeJsonFile(dir / file::kRequirements, {{"evaluations", r.evaluations},
                                            {"feasible_evaluations", r.feasible_evaluations},
                                            {"feasible", r.feasible},
                                            {"binding_slack", kBindingSlack},
                                            {"requirements", rows}});
}

std::optional<RequirementsRecord> readRequirementsRecord(const fs::path& dir) {
  const fs::path p = dir / file::kRequirements;
  if (!fs::is_regular_file(p)) return std::nullopt;
  const json j = readJsonFile(p);
  RequirementsRecord r;
  try {
    r.evaluations = j.at("evaluations").get<std::size_t>();
    r.feasible_evaluations = j.at("feasible_evaluations").get<std::size_t>();
    r.feasible = j.at("feasible").get<bool>();
    for (const json& x : j.at("requirements"))
      r.rows.push_back({x.at("requirement").get<std::string>(), x.at("where").get<std::string>(),
                        number(x, "value"), number(x, "bound"), x.at("lower_bound").get<bool>(),
                        x.at("met").get<bool>(), x.at("binding").get<bool>(),
                        x.at("violated_evaluations").get<std::size_t>()});
  } catch (const json::exception& e) {
    throw InputError(p.string(), "",
                     std::string("expected requirements.json's keys (") + e.what() + ")");
  }
  return r;
}

std::optional<RobustSpreadRecord> readRobustSpread(const fs::path& dir) {
  const fs::path p = dir / file::kRobustJson;
  if (!fs::is_regular_file(p)) return std::nullopt;
  const json j = readJsonFile(p);
  RobustSpreadRecord r;
  auto cell = [](const json& s) { return SpreadCell{number(s, "median"), number(s, "worst")}; };
  try {
    r.models = j.at("models").get<std::size_t>();
    for (const json& c : j.at("controllers")) {
      const std::string label = c.at("label").get<std::string>();
      r.cost.emplace_back(label, cell(c.at("cost_both_planes").at("per_model")));
      for (const json& s : c.at("scenarios"))
        for (const char* plane : kPlaneNames) {
          const json& x = s.at("planes").at(plane);
          r.rows.push_back({label, s.at("scenario").get<std::string>(), plane, cell(x.at("st")),
                            cell(x.at("ov")), cell(x.at("iae")), cell(x.at("tv")),
                            x.at("failed_runs").get<std::size_t>()});
        }
    }
  } catch (const json::exception& e) {
    throw InputError(p.string(), "", std::string("expected robust.json's keys (") + e.what() + ")");
  }
  return r;
}

}  // namespace tras::results
