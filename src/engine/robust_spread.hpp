#pragma once
// The spread over the sampled models of a robust campaign (uncertainty: N models): each given
// controller (e.g. the base, the nominal campaign's best, the robust best) run on every model
// and scenario, both planes. Written into the run directory as
//   robust.csv   controller, model, scenario, plane, status, st, ov, iae, tv (one row per run)
//   robust.json  the draws (per model the sampled values), and per controller, scenario and
//                plane the median, worst (max), min and mean of st, ov, iae, tv over the models
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "config/campaign_file.hpp"
#include "engine/campaign_candidate.hpp"

namespace tras::engine {

/// Spread of one metric over the models.
struct Spread {
  double median = 0, worst = 0, min = 0, mean = 0;
};
Spread spreadOf(std::vector<double> v);

/// Scores every controller on ctx's models (threads as evaluateBatch) and writes the files.
void writeRobustSpread(const std::filesystem::path& dir, const config::CampaignFile& c,
                       const CampaignContext& ctx,
                       const std::vector<std::pair<std::string, ControllerSpec>>& controllers,
                       int threads);

}  // namespace tras::engine
