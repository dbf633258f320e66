#include "engine/problem.hpp"

#include <algorithm>
#include <cmath>

#include "engine/batch.hpp"
#include "engine/uncertainty.hpp"

namespace tras::engine {

TuningProblem::TuningProblem(const config::CampaignFile& c,
                             std::shared_ptr<const CampaignContext> ctx, Phase phase,
                             const std::vector<std::size_t>& params, ControllerSpec base)
    : phase_(phase),
      box_(searchBox(c, params)),
      base_(std::move(base)),
      ctx_(std::move(ctx)),
      objectives_(c.objectives) {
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
  std::vector<CandidateScore> scores = evaluateBatch(cands, *ctx_, phase_, threads);
  if (!objectives_.empty())
    for (CandidateScore& s : scores) s.objectives = frontObjectives(s, *ctx_, objectives_);
  return scores;
}

namespace {

double planeValue(const PlaneSummary& p, config::FrontObjective::Metric m,
                  const config::Objective& o) {
  using M = config::FrontObjective::Metric;
  const double invalid = 2.0 * o.failure_penalty;
  if (!p.valid || (m == M::StOv && !p.has_step)) return invalid;
  double v = 0;
  switch (m) {
    case M::StOv:
      v = p.st + p.ov + (p.settled ? 0.0 : o.unsettled_penalty);
      break;
    case M::St:
      v = p.st;
      break;
    case M::Ov:
      v = p.ov;
      break;
    case M::Iae:
      v = p.iae;
      break;
    case M::Tv:
      v = p.tv;
      break;
    case M::Iac:
      v = p.iac;
      break;
  }
  return std::isfinite(v) ? v : invalid;
}

/// Σw·v, Σw·v/Σw or max w·v over entries [begin, end) (the cost's aggregation).
double aggregateEntries(const std::vector<double>& v, const std::vector<double>& w,
                        std::size_t begin, std::size_t end, config::Objective::Aggregate a) {
  double sum = 0, wsum = 0, mx = 0;
  for (std::size_t i = begin; i < end; ++i) {
    sum += w[i] * v[i], wsum += w[i];
    mx = i == begin ? w[i] * v[i] : std::max(mx, w[i] * v[i]);
  }
  if (a == config::Objective::Aggregate::Sum) return sum;
  if (a == config::Objective::Aggregate::Mean) return wsum > 0 ? sum / wsum : 0;
  return mx;
}

}  // namespace

std::vector<double> frontObjectives(const CandidateScore& s, const CampaignContext& ctx,
                                    const std::vector<config::FrontObjective>& objectives) {
  std::vector<double> out;
  const std::size_t n = s.scenarios.size();
  for (const config::FrontObjective& f : objectives) {
    std::vector<double> v(n);
    for (std::size_t j = 0; j < n; ++j) {
      const ScenarioScore& r = s.scenarios[j];
      v[j] = r.status != CandidateStatus::Ok ? r.cost
                                             : planeValue(r.horizontal, f.metric, ctx.objective) +
                                                   planeValue(r.vertical, f.metric, ctx.objective);
    }
    if (ctx.models == 0) {
      out.push_back(aggregateEntries(v, ctx.weights, 0, n, ctx.objective.aggregate));
      continue;
    }
    const std::size_t S = ctx.per_model;
    std::vector<double> per_model;
    for (std::size_t m = 0; m * S < n; ++m)
      per_model.push_back(
          aggregateEntries(v, ctx.weights, m * S, (m + 1) * S, ctx.objective.aggregate));
    using MA = config::FrontObjective::Models;
    const auto a = f.models == MA::Mean    ? config::Uncertainty::Aggregate::Mean
                   : f.models == MA::Worst ? config::Uncertainty::Aggregate::Worst
                                           : ctx.uncertainty.aggregate;
    out.push_back(aggregateModels(per_model, a, ctx.uncertainty.level));
  }
  return out;
}

}  // namespace tras::engine
