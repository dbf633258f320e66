#include "engine/campaign_candidate.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "util/error.hpp"

namespace tras::engine {
namespace {

double planeCost(const metrics::PlaneMetrics& m, const config::Objective& o) {
  const double invalid = 2.0 * o.failure_penalty;
  if (!m.valid) return invalid;
  const double extra = m.settled ? 0.0 : o.unsettled_penalty;
  if (o.metric == config::Objective::Metric::StPlusOv) {
    const double c = metrics::cost(m, invalid);
    return c == invalid ? c : c + extra;
  }
  const double c = o.w_iae * m.iae + o.w_st * m.settling_time + o.w_ov * m.overshoot +
                   o.w_tv * m.tv + o.w_iac * m.iac + extra;
  return std::isfinite(c) ? c : invalid;
}

int planesScored(Phase p) {
  return p == Phase::Joint ? 2 : 1;
}

PlaneSummary summary(const metrics::PlaneMetrics& m) {
  return {m.settling_time, m.overshoot, m.iae};
}

}  // namespace

const char* phaseName(Phase p) {
  switch (p) {
    case Phase::Horizontal:
      return "horizontal";
    case Phase::Vertical:
      return "vertical";
    default:
      return "joint";
  }
}

const char* statusName(CandidateStatus s) {
  switch (s) {
    case CandidateStatus::Ok:
      return "ok";
    case CandidateStatus::RunFailed:
      return "run_failed";
    default:
      return "design_failed";
  }
}

double physicalValue(const config::SearchParameter& p, double x) {
  return p.scale == config::SearchScale::Log ? std::pow(10.0, x) : x;
}

double tunerCoordinate(const config::SearchParameter& p, double value) {
  return p.scale == config::SearchScale::Log ? std::log10(value) : value;
}

tuners::Box searchBox(const config::CampaignFile& c, const std::vector<std::size_t>& params) {
  std::vector<double> lo, hi;
  std::vector<std::string> names;
  for (std::size_t i : params) {
    const auto& p = c.search[i];
    lo.push_back(tunerCoordinate(p, p.lower));
    hi.push_back(tunerCoordinate(p, p.upper));
    names.push_back(p.name);
  }
  return tuners::Box(lo, hi, names);
}

CampaignContext prepareContext(const config::CampaignFile& c) {
  CampaignContext ctx;
  ctx.objective = c.objective;
  for (const auto& s : c.scenarios) {
    checkSampleTime(s.scenario, c.base.Ts, c.controller_file);
    ctx.scenarios.push_back(prepare(s.scenario, /*record_full=*/false));
    ctx.weights.push_back(s.weight);
  }
  return ctx;
}

std::optional<AnyController> designCandidate(const ControllerSpec& c, std::string* failure,
                                             const SharedDesigns* shared) {
  try {
    if (c.kind == ControllerSpec::Kind::Ccpidc && !c.ccpidc.valid()) {
      if (failure) *failure = "invalid CCPIDC gains (non-finite, tf < 0 or Ts*Kb >= 2)";
      return std::nullopt;
    }
    return buildController(c, false, shared).controller;
  } catch (const BuildError& e) {
    if (failure) *failure = e.key() + ": " + e.what();
  } catch (const std::exception& e) {
    if (failure) *failure = e.what();
  } catch (...) {
    if (failure) *failure = "unknown design failure";
  }
  return std::nullopt;
}

ScenarioScore scoreScenario(const PreparedScenario& s, const AnyController& controller,
                            const config::Objective& o, Phase phase) {
  ScenarioScore r;
  try {
    // One reusable evaluation per thread: its trace buffers are allocated once per thread,
    // not per candidate (values do not depend on the reuse).
    thread_local Evaluation ev;
    evaluate(s, controller, ev);
    r.horizontal = summary(ev.horizontal);
    r.vertical = summary(ev.vertical);
    if (ev.failed) {
      r.status = CandidateStatus::RunFailed;
      r.failure = ev.failure;
      r.cost = planesScored(phase) * ev.penalty * (o.failure_penalty / kFailurePenalty);
    } else {
      const double ch = planeCost(ev.horizontal, o), cv = planeCost(ev.vertical, o);
      r.cost = phase == Phase::Horizontal ? ch : phase == Phase::Vertical ? cv : ch + cv;
    }
  } catch (const std::exception& e) {
    r.status = CandidateStatus::RunFailed;
    r.failure = e.what();
    r.cost = planesScored(phase) * 2.0 * o.failure_penalty;
  }
  if (!std::isfinite(r.cost)) r.cost = planesScored(phase) * 2.0 * o.failure_penalty;
  return r;
}

ScenarioScore designFailureScore(const config::Objective& o, Phase phase,
                                 const std::string& failure) {
  ScenarioScore r;
  r.status = CandidateStatus::DesignFailed;
  r.failure = failure;
  r.cost = planesScored(phase) * 2.0 * o.failure_penalty;
  return r;
}

CandidateScore combine(std::vector<ScenarioScore> scenarios, const CampaignContext& ctx) {
  CandidateScore c;
  double sum = 0, wsum = 0, mx = 0;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const ScenarioScore& s = scenarios[i];
    if (static_cast<int>(s.status) > static_cast<int>(c.status)) c.status = s.status;
    if (c.failure.empty() && !s.failure.empty()) c.failure = s.failure;
    const double w = ctx.weights[i];
    sum += w * s.cost, wsum += w;
    mx = i == 0 ? w * s.cost : std::max(mx, w * s.cost);
  }
  switch (ctx.objective.aggregate) {
    case config::Objective::Aggregate::Sum:
      c.cost = sum;
      break;
    case config::Objective::Aggregate::Mean:
      c.cost = wsum > 0 ? sum / wsum : 0;
      break;
    case config::Objective::Aggregate::Max:
      c.cost = mx;
      break;
  }
  c.scenarios = std::move(scenarios);
  return c;
}

CandidateScore scoreCandidate(const ControllerSpec& candidate, const CampaignContext& ctx,
                              Phase phase) {
  std::string failure;
  const std::optional<AnyController> ctrl = designCandidate(candidate, &failure);
  std::vector<ScenarioScore> s;
  for (const auto& p : ctx.scenarios)
    s.push_back(ctrl ? scoreScenario(p, *ctrl, ctx.objective, phase)
                     : designFailureScore(ctx.objective, phase, failure));
  return combine(std::move(s), ctx);
}

}  // namespace tras::engine
