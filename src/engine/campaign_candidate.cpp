#include "engine/campaign_candidate.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "engine/loop_analysis.hpp"
#include "engine/uncertainty.hpp"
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
  return {m.settling_time, m.overshoot, m.iae, m.tv, m.iac, m.valid, m.has_step, m.settled};
}

bool stepRequirements(const RequirementSet& r) {
  return r.settling_time || r.overshoot || r.rise_time || r.saturation;
}

RequirementSet stepOnly(const RequirementSet& r) {
  RequirementSet s = r;
  s.stability = s.gain_margin = s.phase_margin = false;
  return s;
}

/// The weighted sum/mean/max of entries [begin, end) (the nominal aggregation).
double aggregate(const std::vector<ScenarioScore>& sc, const std::vector<double>& weights,
                 std::size_t begin, std::size_t end, config::Objective::Aggregate a) {
  double sum = 0, wsum = 0, mx = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const double w = weights[i];
    sum += w * sc[i].cost, wsum += w;
    mx = i == begin ? w * sc[i].cost : std::max(mx, w * sc[i].cost);
  }
  switch (a) {
    case config::Objective::Aggregate::Sum:
      return sum;
    case config::Objective::Aggregate::Mean:
      return wsum > 0 ? sum / wsum : 0;
    default:
      return mx;
  }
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
  ctx.source = c.file;
  ctx.objective = c.objective;
  ctx.requirements = requirementSet(c.requirements);
  ctx.uncertainty = c.uncertainty;
  ctx.per_model = c.scenarios.size();
  for (const auto& s : c.scenarios) checkSampleTime(s.scenario, c.base.Ts, c.controller_file);
  if (c.base.kind == config::ControllerFile::Kind::Ccpidc && ctx.requirements.loops())
    ctx.ccpidc_model = c.scenarios.front().scenario.model.model;
  if (c.uncertainty.models == 0) {
    for (const auto& s : c.scenarios) {
      ctx.scenarios.push_back(prepare(s.scenario, /*record_full=*/false));
      ctx.weights.push_back(s.weight);
    }
    return ctx;
  }
  ctx.models = c.uncertainty.models;
  auto sampled = std::make_shared<std::vector<config::Scenario>>();
  sampled->reserve(ctx.models * ctx.per_model);
  for (std::size_t m = 0; m < ctx.models; ++m)
    for (config::Scenario& s : sampledScenarios(c, m)) sampled->push_back(std::move(s));
  for (std::size_t k = 0; k < sampled->size(); ++k) {
    ctx.scenarios.push_back(prepare((*sampled)[k], /*record_full=*/false));
    ctx.weights.push_back(c.scenarios[k % ctx.per_model].weight);
  }
  ctx.sampled = std::move(sampled);
  return ctx;
}

namespace {
/// Runs a design stage; any exception becomes nullopt with its reason in `failure`.
template <class F>
std::optional<AnyController> guardedDesign(std::string* failure, F&& design) {
  try {
    return design();
  } catch (const BuildError& e) {
    if (failure) *failure = e.key() + ": " + e.what();
  } catch (const std::exception& e) {
    if (failure) *failure = e.what();
  } catch (...) {
    if (failure) *failure = "unknown design failure";
  }
  return std::nullopt;
}
}  // namespace

std::optional<AnyController> designCandidate(const ControllerSpec& c, std::string* failure,
                                             const SharedDesigns* shared) {
  return guardedDesign(failure, [&]() -> std::optional<AnyController> {
    if (c.kind == ControllerSpec::Kind::Ccpidc && !c.ccpidc.valid()) {
      if (failure) *failure = "invalid CCPIDC gains (non-finite, tf < 0 or Ts*Kb >= 2)";
      return std::nullopt;
    }
    return buildController(c, false, shared, control::DesignParts::Gains).controller;
  });
}

std::optional<AnyController> designCandidate(const ControllerSpec& c, const CampaignContext& ctx,
                                             Phase phase, std::string* failure,
                                             RequirementScore* loops, const SharedDesigns* shared) {
  if (!ctx.requirements.loops()) return designCandidate(c, failure, shared);
  if (loops) *loops = uncheckable(ctx.requirements);
  return guardedDesign(failure, [&]() -> std::optional<AnyController> {
    if (c.kind == ControllerSpec::Kind::Ccpidc) {
      std::optional<AnyController> ctrl = designCandidate(c, failure);
      if (ctrl && ctx.ccpidc_model && loops) try {
          *loops = loopScore({analyzeCcpidc(c.ccpidc, *ctx.ccpidc_model)}, ctx.requirements, "");
        } catch (const std::exception&) {
          // no hover trim: the loop stays uncheckable (infeasible), the design is valid
        }
      return ctrl;
    }
    BuiltController b = buildController(c, false, shared);
    if (loops) {
      const std::string plane = phase == Phase::Joint ? "" : phaseName(phase);
      *loops = loopScore(analyzeSampledLoops(b, plane), ctx.requirements, plane);
    }
    return std::move(b.controller);
  });
}

namespace {
/// A run that threw: the failure penalty on the phase's plane(s), the step requirements
/// uncheckable.
void thrownRun(ScenarioScore& r, const char* what, const config::Objective& o, Phase phase,
               const RequirementSet* req) {
  r.status = CandidateStatus::RunFailed;
  r.failure = what;
  r.cost = planesScored(phase) * 2.0 * o.failure_penalty;
  if (req && stepRequirements(*req)) r.requirements = uncheckable(stepOnly(*req));
}
void finiteCost(ScenarioScore& r, const config::Objective& o, Phase phase) {
  if (!std::isfinite(r.cost)) r.cost = planesScored(phase) * 2.0 * o.failure_penalty;
}
}  // namespace

ScenarioScore scoreEvaluation(const Evaluation& ev, const config::Objective& o, Phase phase,
                              const RequirementSet* req) {
  ScenarioScore r;
  try {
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
    if (req && stepRequirements(*req)) {
      if (ev.failed) {
        r.requirements = uncheckable(stepOnly(*req));
      } else {
        if (phase != Phase::Vertical) r.requirements.merge(stepScore(ev.horizontal, *req));
        if (phase != Phase::Horizontal) r.requirements.merge(stepScore(ev.vertical, *req));
      }
    }
  } catch (const std::exception& e) {
    thrownRun(r, e.what(), o, phase, req);
  }
  finiteCost(r, o, phase);
  return r;
}

ScenarioScore runFailureScore(const config::Objective& o, Phase phase, const RequirementSet* req,
                              const char* what) {
  ScenarioScore r;
  thrownRun(r, what, o, phase, req);
  finiteCost(r, o, phase);
  return r;
}

ScenarioScore scoreScenario(const PreparedScenario& s, const AnyController& controller,
                            const config::Objective& o, Phase phase, const RequirementSet* req) {
  // One reusable evaluation per thread: its trace buffers are allocated once per thread,
  // not per candidate (values do not depend on the reuse).
  thread_local Evaluation ev;
  try {
    evaluate(s, controller, ev);
  } catch (const std::exception& e) {
    return runFailureScore(o, phase, req, e.what());
  }
  return scoreEvaluation(ev, o, phase, req);
}

ScenarioScore designFailureScore(const config::Objective& o, Phase phase,
                                 const std::string& failure) {
  ScenarioScore r;
  r.status = CandidateStatus::DesignFailed;
  r.failure = failure;
  r.cost = planesScored(phase) * 2.0 * o.failure_penalty;
  return r;
}

CandidateScore combine(std::vector<ScenarioScore> scenarios, const CampaignContext& ctx,
                       const RequirementScore& loops) {
  CandidateScore c;
  for (const ScenarioScore& s : scenarios) {
    if (static_cast<int>(s.status) > static_cast<int>(c.status)) c.status = s.status;
    if (c.failure.empty() && !s.failure.empty()) c.failure = s.failure;
  }
  const config::Objective::Aggregate a = ctx.objective.aggregate;
  if (ctx.models == 0) {
    c.cost = aggregate(scenarios, ctx.weights, 0, scenarios.size(), a);
  } else {
    const std::size_t S = ctx.per_model;
    for (std::size_t m = 0; m * S < scenarios.size(); ++m)
      c.model_costs.push_back(aggregate(scenarios, ctx.weights, m * S, (m + 1) * S, a));
    c.cost = aggregateModels(c.model_costs, ctx.uncertainty.aggregate, ctx.uncertainty.level);
  }
  if (ctx.requirements.any()) {
    c.requirements = loops;
    if (c.status == CandidateStatus::DesignFailed) c.requirements = uncheckable(ctx.requirements);
    for (const ScenarioScore& s : scenarios) c.requirements.merge(s.requirements);
    c.violation = c.requirements.total();
  }
  c.scenarios = std::move(scenarios);
  return c;
}

CandidateScore scoreCandidate(const ControllerSpec& candidate, const CampaignContext& ctx,
                              Phase phase) {
  std::string failure;
  RequirementScore loops;
  const std::optional<AnyController> ctrl =
      designCandidate(candidate, ctx, phase, &failure, &loops);
  std::vector<ScenarioScore> s;
  for (const auto& p : ctx.scenarios)
    s.push_back(ctrl ? scoreScenario(p, *ctrl, ctx.objective, phase, &ctx.requirements)
                     : designFailureScore(ctx.objective, phase, failure));
  return combine(std::move(s), ctx, loops);
}

}  // namespace tras::engine
