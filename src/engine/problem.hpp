#pragma once
// The tuning problem of one campaign phase as a value (pagmo's pattern: bounds + batch cost).
// Holds the box in tuner coordinates, the phase's search parameters, the base controller every
// candidate starts from and the prepared scenarios (shared between phases). A candidate is the
// base with the physical values applied (engine::applyParameters); a batch is scored by the TBB
// batch evaluator, bit-identical for any thread count. A multi-objective campaign
// (c.objectives) also gets each candidate's objective vector (CandidateScore::objectives).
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
  /// Scores of a batch of points (tuner coordinates); threads ≤ 0: all cores. With objectives,
  /// every score's objectives are filled (frontObjectives).
  std::vector<CandidateScore> batchCost(const std::vector<tuners::Point>& xs, int threads) const;
  const std::vector<config::FrontObjective>& objectives() const { return objectives_; }

 private:
  Phase phase_;
  std::vector<config::SearchParameter> params_;
  tuners::Box box_;
  ControllerSpec base_;
  std::shared_ptr<const CampaignContext> ctx_;
  std::vector<config::FrontObjective> objectives_;
};

/// The objective vector of a scored candidate: per scenario each metric summed over both
/// planes (a failed run or design: the scenario's failure cost; an invalid plane or a
/// non-finite metric: 2·failure_penalty), aggregated over the scenarios with their weights by
/// the objective's aggregate, and on sampled models over the models (the objective's :mean or
/// :worst, else the campaign's uncertainty aggregate).
std::vector<double> frontObjectives(const CandidateScore& s, const CampaignContext& ctx,
                                    const std::vector<config::FrontObjective>& objectives);

}  // namespace tras::engine
