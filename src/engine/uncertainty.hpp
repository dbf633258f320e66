#pragma once
// Robust tuning's sampled plant models (campaign section `uncertainty:`). Model m (0..N-1) is
// drawn from its own generator, seeded by (uncertainty seed, m) alone, so the draws do not
// depend on thread count, batch order or resume; every candidate is scored on the same N models
// (common random numbers). A model is applied to every campaign scenario: uniform parameters
// (absolute range or nominal·[1 − r, 1 + r] of each scenario's own model), then the jointly
// normal ones (mean + L·z, L the Cholesky factor of the covariance — for an uncertainty file's
// semi-definite covariance V·sqrt(Λ) — z standard normal by Box–Muller; rotor speed maps applied
// by config::sampledModel), and delay_samples (uniform over the whole numbers of its range).
#include <map>
#include <string>
#include <vector>

#include "config/campaign_file.hpp"

namespace tras::engine {

/// One sampled model: the drawn values (delay_samples as a number), in file order per name.
struct ModelDraw {
  std::vector<std::pair<std::string, double>> values;
};

/// The N draws of a campaign's uncertainty section (relative parameters as their factor of the
/// nominal value, normal ones as their value for the first scenario's model). Non-positive
/// definite covariance: InputError at uncertainty.normal.covariance.
std::vector<ModelDraw> drawModels(const config::CampaignFile& c);

/// The campaign scenarios on model m: `scenarios` (c.scenarios) with the draw applied.
std::vector<config::Scenario> sampledScenarios(const config::CampaignFile& c, std::size_t m);

/// Aggregates per-model costs: mean, worst (max) or CVaR (the mean of the worst ⌈(1−level)·N⌉).
double aggregateModels(std::vector<double> costs, config::Uncertainty::Aggregate a, double level);

}  // namespace tras::engine
