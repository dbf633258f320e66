#include "engine/run_record.hpp"

#include <algorithm>

#include "engine/design_plant.hpp"
#include "results/analysis_files.hpp"
#include "results/closed_loop_run.hpp"
#include "results/manifest.hpp"
#include "results/names.hpp"

namespace tras::engine {
namespace fs = std::filesystem;

std::vector<std::pair<std::string, std::string>> closedLoopInputs(
    const config::Scenario& s, const config::ControllerFile& cf) {
  std::vector<std::pair<std::string, std::string>> in = {
      {"scenario", s.file}, {"model", s.model_file}, {"controller", cf.file}};
  if (cf.kind == config::ControllerFile::Kind::Dilqrc && !cf.dilqrc.design_file.empty() &&
      cf.dilqrc.design_file != cf.file)
    in.emplace_back("design", cf.dilqrc.design_file);
  return in;
}

void writeClosedLoopRun(const fs::path& dir, const config::Scenario& s,
                        const config::ControllerFile& cf, const Evaluation& ev, double wall_s) {
  results::ClosedLoopRecord r;
  r.scenario = s.name;
  r.controller = cf.name;
  r.controller_kind = cf.kind == config::ControllerFile::Kind::Dilqrc ? "dilqrc" : "ccpidc";
  r.model = s.model.kind();
  r.failed = ev.failed;
  r.failure = ev.failure;
  r.penalty = ev.penalty;
  r.settling_band = s.closed.settling_band;
  r.settling_measured_final = s.closed.settling_measured_final;
  r.horizontal = ev.horizontal;
  r.vertical = ev.vertical;
  r.wall_time_s = wall_s;
  results::writeClosedLoopRun(dir, r, ev.trace, closedLoopInputs(s, cf));
}

nlohmann::json analyzeDesign(const config::DesignFile& df, const fs::path& dir, bool write_json) {
  const std::vector<control::PlaneDesign> designs = designPlanes(df);
  std::vector<results::DesignedPlane> planes;
  for (std::size_t i = 0; i < designs.size(); ++i)
    planes.push_back(
        {df.planes[i].key, df.planes[i].plant_source, df.planes[i].plane, &designs[i]});
  return results::writeAnalysis(dir, df.name, df.file, planes, write_json);
}

std::vector<std::pair<std::string, std::string>> campaignInputs(const config::CampaignFile& c) {
  std::vector<std::pair<std::string, std::string>> in = {{"campaign", c.file}};
  auto add = [&in](const char* role, const std::string& f) {
    if (f.empty()) return;
    if (std::none_of(in.begin(), in.end(), [&](const auto& e) { return e.second == f; }))
      in.emplace_back(role, f);
  };
  for (const auto& s : c.scenarios) add("scenario", s.file), add("model", s.scenario.model_file);
  add("controller", c.controller_file);
  if (c.base.kind == config::ControllerFile::Kind::Dilqrc) add("design", c.base.dilqrc.design_file);
  return in;
}

void writeTuneManifest(const fs::path& dir, const config::CampaignFile& c) {
  std::vector<results::InputFile> in;
  for (const auto& [role, path] : campaignInputs(c)) in.push_back(results::hashInput(role, path));
  results::Manifest m = results::newManifest(results::RunKind::Tune, c.name, std::move(in));
  m.campaign_copy = fs::path(c.file).filename().string();
  m.inputs.front().copy = m.campaign_copy;  // the campaign file, copied next to the journal
  if (results::hasManifest(dir)) {  // a resumed run keeps its parts
    const results::Manifest old = results::readManifest(dir);
    m.parts = old.parts;
  }
  writeManifest(dir, std::move(m));
}

void writeCompareManifest(const fs::path& dir, const config::CampaignFile& c) {
  std::vector<results::InputFile> in;
  for (const auto& [role, path] : campaignInputs(c)) in.push_back(results::hashInput(role, path));
  results::writeManifest(dir, results::newManifest(results::RunKind::Compare, c.name, in));
}

}  // namespace tras::engine
