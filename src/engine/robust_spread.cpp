#include "engine/robust_spread.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/batch.hpp"
#include "engine/uncertainty.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::engine {
namespace fs = std::filesystem;
using nlohmann::json;

Spread spreadOf(std::vector<double> v) {
  Spread s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  s.worst = v.back(), s.min = v.front();
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(n);
  return s;
}

namespace {

json spreadJson(const Spread& s) {
  return {{"median", s.median}, {"worst", s.worst}, {"min", s.min}, {"mean", s.mean}};
}

}  // namespace

void writeRobustSpread(const fs::path& dir, const config::CampaignFile& c,
                       const CampaignContext& ctx,
                       const std::vector<std::pair<std::string, ControllerSpec>>& controllers,
                       int threads) {
  std::vector<ControllerSpec> specs;
  for (const auto& [label, spec] : controllers) specs.push_back(spec);
  const std::vector<CandidateScore> scores = evaluateBatch(specs, ctx, Phase::Joint, threads);
  const std::size_t S = ctx.per_model;
  std::ostringstream csv;
  csv.precision(17);
  csv << "controller,model,scenario,plane,status,st,ov,iae,tv\n";
  json out = json::object();
  json draws = json::array();
  for (const ModelDraw& d : drawModels(c)) {
    json v = json::object();
    for (const auto& [k, x] : d.values) v[k] = x;
    draws.push_back(std::move(v));
  }
  out["models"] = ctx.models;
  out["draws"] = draws;
  out["note"] =
      "relative parameters as their factor of the nominal value; st s, ov %, iae rad s, tv";
  json ctrls = json::array();
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    const CandidateScore& sc = scores[i];
    json per = json::array();
    for (std::size_t j = 0; j < S; ++j) {
      const std::string file = fs::path(c.scenarios[j].file).filename().string();
      json planes = json::object();
      for (int p = 0; p < 2; ++p) {
        std::vector<double> st, ov, iae, tv;
        std::size_t failed = 0;
        for (std::size_t m = 0; m < ctx.models; ++m) {
          const ScenarioScore& r = sc.scenarios[m * S + j];
          const PlaneSummary& ps = p == 0 ? r.horizontal : r.vertical;
          csv << controllers[i].first << ',' << m << ',' << file << ','
              << (p == 0 ? "horizontal" : "vertical") << ',' << statusName(r.status) << ',' << ps.st
              << ',' << ps.ov << ',' << ps.iae << ',' << ps.tv << '\n';
          if (r.status != CandidateStatus::Ok) ++failed;
          st.push_back(ps.st), ov.push_back(ps.ov), iae.push_back(ps.iae), tv.push_back(ps.tv);
        }
        planes[p == 0 ? "horizontal" : "vertical"] = {{"st", spreadJson(spreadOf(st))},
                                                      {"ov", spreadJson(spreadOf(ov))},
                                                      {"iae", spreadJson(spreadOf(iae))},
                                                      {"tv", spreadJson(spreadOf(tv))},
                                                      {"failed_runs", failed}};
      }
      per.push_back({{"scenario", file}, {"planes", planes}});
    }
    json cost = {{"aggregated", sc.cost}, {"per_model", spreadJson(spreadOf(sc.model_costs))}};
    ctrls.push_back(
        {{"label", controllers[i].first}, {"cost_both_planes", cost}, {"scenarios", per}});
  }
  out["controllers"] = ctrls;
  util::writeFileAtomic(dir / "robust.csv", csv.str());
  util::writeFileAtomic(dir / "robust.json", out.dump(2) + "\n");
}

}  // namespace tras::engine
