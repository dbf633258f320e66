#pragma once
// Which requirements bind on a campaign's tuned controller (results::RequirementsRecord,
// requirements.json): per stated requirement the worst value over its loops (design model)
// and its full runs on the campaign's scenarios (both planes) against the bound, and how many
// evaluations of the campaign violated it.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/loop_analysis.hpp"
#include "engine/requirements.hpp"
#include "metrics/metrics.hpp"
#include "results/campaign_checks.hpp"

namespace tras::engine {

/// One full run of the tuned controller: "<scenario stem>" and its planes' metrics.
struct TunedRun {
  std::string scenario;
  metrics::PlaneMetrics horizontal, vertical;
  bool failed = false;
};

/// `violated`: per requirement name the evaluations violating it (summed over the phases).
/// `planes`: the planes the campaign tuned and checked ("horizontal", "vertical"; empty: both);
/// a loop named otherwise (coupled, ccpidc) is always checked.
results::RequirementsRecord requirementStatus(const RequirementSet& s,
                                              const std::vector<LoopAnalysis>& loops,
                                              const std::vector<TunedRun>& runs,
                                              const std::vector<std::string>& planes,
                                              const std::map<std::string, std::size_t>& violated,
                                              std::size_t evaluations, std::size_t feasible);

}  // namespace tras::engine
