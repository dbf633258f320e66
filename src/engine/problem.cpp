#include "engine/problem.hpp"

#include "engine/batch.hpp"

namespace tras::engine {

TuningProblem::TuningProblem(const config::CampaignFile& c,
                             std::shared_ptr<const CampaignContext> ctx, Phase phase,
                             const std::vector<std::size_t>& params, ControllerSpec base)
    : phase_(phase), box_(searchBox(c, params)), base_(std::move(base)), ctx_(std::move(ctx)) {
  for (std::size_t i : params) params_.push_back(c.search[i]);
}

std::vector<double> TuningProblem::physical(const tuners::Point& x) const {
  std::vector<double> v(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) v[k] = physicalValue(params_[k], x[k]);
  return v;
}

ControllerSpec TuningProblem::candidate(std::span<const double> values) const {
  return applyParameters(base_, params_, values);
}

std::vector<CandidateScore> TuningProblem::batchCost(const std::vector<tuners::Point>& xs,
                                                     int threads) const {
  std::vector<ControllerSpec> cands;
  cands.reserve(xs.size());
  for (const auto& x : xs) cands.push_back(candidate(physical(x)));
  return evaluateBatch(cands, *ctx_, phase_, threads);
}

}  // namespace tras::engine
