#pragma once
// The engine's side of the run directory: config values and evaluations handed to the
// results writers (results/), and the input files of a campaign for its manifest.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "config/campaign_file.hpp"
#include "config/controller_file.hpp"
#include "config/design_file.hpp"
#include "config/scenario.hpp"
#include "engine/evaluate.hpp"
#include "results/json_util.hpp"  // JSON values are the run files' vocabulary

namespace tras::engine {

/// The input files (role, path) of a closed-loop run of `cf` on `s`.
std::vector<std::pair<std::string, std::string>> closedLoopInputs(const config::Scenario& s,
                                                                  const config::ControllerFile& cf);

/// Writes dir/{traces.csv, metrics.json, metrics.csv, inputs/, manifest.json} of a closed-loop
/// evaluation (needs a record_full evaluation); wall_s is recorded in metrics.json.
void writeClosedLoopRun(const std::filesystem::path& dir, const config::Scenario& s,
                        const config::ControllerFile& cf, const Evaluation& ev, double wall_s);

/// Designs every plane of `df`, writes dir/<plane>_freqresp.csv and returns the analysis as
/// JSON (what `tras analyze --json` prints; dir/analysis.json when write_json).
nlohmann::json analyzeDesign(const config::DesignFile& df, const std::filesystem::path& dir,
                             bool write_json = false);

/// The campaign file and every file it reads (scenarios, their models, the base controller
/// and its design), hashed for the manifest.
std::vector<std::pair<std::string, std::string>> campaignInputs(const config::CampaignFile& c);

/// Writes the manifest of a tune run directory (kind tune; campaign copy from the journal).
void writeTuneManifest(const std::filesystem::path& dir, const config::CampaignFile& c);

/// Writes the manifest of a `tras compare` directory (kind compare).
void writeCompareManifest(const std::filesystem::path& dir, const config::CampaignFile& c);

}  // namespace tras::engine
