#pragma once
// The tuning problem of one campaign phase as a value (pagmo's pattern: bounds + batch cost).
// Holds the box in tuner coordinates, the phase's search parameters, the base controller every
// candidate starts from and the prepared scenarios (shared between phases). A candidate is the
// base with the physical values applied (engine::applyParameters); a batch is scored by the TBB
// batch evaluator, bit-identical for any thread count.
#include <memory>
#include <span>
#include <vector>

#include "config/campaign_file.hpp"
#include "engine/campaign_candidate.hpp"
#include "engine/controller_spec.hpp"
#include "tuners/tuner.hpp"

namespace tras::engine {

class TuningProblem {
 public:
  /// `params`: indices into c.search; `ctx` from prepareContext(c).
  TuningProblem(const config::CampaignFile& c, std::shared_ptr<const CampaignContext> ctx,
                Phase phase, const std::vector<std::size_t>& params, ControllerSpec base);

  Phase phase() const { return phase_; }
  const tuners::Box& box() const { return box_; }
  const std::vector<config::SearchParameter>& parameters() const { return params_; }
  const CampaignContext& context() const { return *ctx_; }

  /// Physical values of the parameters at tuner coordinates x.
  std::vector<double> physical(const tuners::Point& x) const;
  /// The base with the physical values applied.
  ControllerSpec candidate(std::span<const double> values) const;
  /// Scores of a batch of points (tuner coordinates); threads ≤ 0: all cores.
  std::vector<CandidateScore> batchCost(const std::vector<tuners::Point>& xs, int threads) const;

 private:
  Phase phase_;
  std::vector<config::SearchParameter> params_;
  tuners::Box box_;
  ControllerSpec base_;
  std::shared_ptr<const CampaignContext> ctx_;
};

}  // namespace tras::engine
