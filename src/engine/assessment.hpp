#pragma once
// After a campaign: the tuned controller and the campaign's baselines (fixed controller files,
// or campaigns tuned in the same run) are run on the assessment scenarios, and the results are
// laid out next to the paper's published tables (config::Assessment). Writes into the run dir:
//   evaluation/<scenario stem>/<label>/   traces.csv, metrics.csv, metrics.json, inputs/
//   evaluation/observer/{fast,slow}/      the tuned DILQRC with fast / slow observer poles
//   analysis/                             the tuned design: <plane>_freqresp.csv, analysis.json
//   baselines/<campaign>/run/             the baseline campaigns' own run directories
//   tables.json                           Tables 3-7 as data (results/tables.hpp: ours,
//                                         simulated | paper, hardware)
//   tables.md                             rendered from that data (also one level up: the
//                                         latest run's); the manifest gains part "assessment"
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "config/campaign_file.hpp"
#include "engine/campaign.hpp"

namespace tras::engine {

struct AssessOptions {
  int threads = -1;     ///< for baseline campaigns (< 0: theirs)
  bool resume = false;  ///< resume baseline campaigns found in the run dir
  std::function<bool(const BatchReport&)> after_batch;  ///< baseline campaigns' progress
};

struct AssessedRun {
  std::string scenario, controller;  ///< scenario stem, controller label
  metrics::PlaneMetrics horizontal, vertical;
  bool failed = false;
  std::string failure;
  std::array<double, 2> still_iae{0, 0};  ///< IAE of an output that never moved (results/verdict)
};

struct AssessmentResult {
  std::vector<AssessedRun> runs;
  std::string tables_markdown;  ///< also written as tables.md
  double seconds = 0;
  bool interrupted = false;  ///< a baseline campaign was stopped by after_batch (resumable)
};

/// Runs the campaign's assess section for its finished run `tuned` (c.assess.enabled).
AssessmentResult assess(const config::CampaignFile& c, const CampaignResult& tuned,
                        const AssessOptions& o = {});

}  // namespace tras::engine
