#include "engine/campaign_candidate.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "util/error.hpp"

namespace tras::engine {
namespace {

using config::ControllerFile;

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

runtime::PidTerm& pidOf(runtime::CcpidcGains& g, const std::string& plane_head) {
  if (plane_head == "h_to_uh") return g.h_to_uh;
  if (plane_head == "v_to_uv") return g.v_to_uv;
  if (plane_head == "h_to_uv") return g.h_to_uv;
  return g.v_to_uh;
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

ControllerFile applyParameters(const config::CampaignFile& c, const ControllerFile& base,
                               const std::vector<std::size_t>& params,
                               std::span<const double> values) {
  ControllerFile out = base;
  // Pass 0: direct settings; pass 1: log10_Q11_over_R; pass 2: qi_over_Q11.
  for (int pass = 0; pass < 3; ++pass) {
    for (std::size_t k = 0; k < params.size(); ++k) {
      const config::SearchParameter& p = c.search[params[k]];
      const double v = values[k];
      const int want = p.field == "log10_Q11_over_R" ? 1 : p.field == "qi_over_Q11" ? 2 : 0;
      if (want != pass) continue;
      if (out.kind == ControllerFile::Kind::Ccpidc) {
        runtime::PidTerm& t = pidOf(out.ccpidc, p.name.substr(0, p.name.find('.')));
        if (p.field == "kp")
          t.kp = v;
        else if (p.field == "ki")
          t.ki = v;
        else if (p.field == "kd")
          t.kd = v;
        else
          t.tf = v;
        continue;
      }
      const bool h = p.plane == "horizontal";
      control::PlaneDesignSpec& s = out.dilqrc.design.planes[h ? 0 : 1].spec;
      if (p.field == "Q11")
        s.Q(0, 0) = v;
      else if (p.field == "Q22")
        s.Q(1, 1) = v;
      else if (p.field == "Q33")
        s.Q(2, 2) = v;
      else if (p.field == "R")
        s.R = v;
      else if (p.field == "q_i")
        s.integral = control::IntegralWeight::Explicit, s.q_i = v;
      else if (p.field == "observer_factor")
        s.observer.kind = control::ObserverSpec::Kind::Factor, s.observer.factor = v;
      else if (p.field == "Kb")
        (h ? out.dilqrc.Kb_h : out.dilqrc.Kb_v) = v;
      else if (p.field == "log10_Q11_over_R")
        s.Q(0, 0) = std::pow(10.0, v) * s.R;
      else if (p.field == "qi_over_Q11")
        s.integral = control::IntegralWeight::Explicit, s.q_i = v * s.Q(0, 0);
    }
  }
  return out;
}

CampaignContext prepareContext(const config::CampaignFile& c) {
  CampaignContext ctx;
  ctx.objective = c.objective;
  for (const auto& s : c.scenarios) {
    ctx.scenarios.push_back(prepare(s.scenario, /*record_full=*/false));
    ctx.weights.push_back(s.weight);
  }
  return ctx;
}

std::optional<AnyController> designCandidate(const ControllerFile& c, std::string* failure) {
  try {
    if (c.kind == ControllerFile::Kind::Ccpidc && !c.ccpidc.valid()) {
      if (failure) *failure = "invalid CCPIDC gains (non-finite, tf < 0 or Ts*Kb >= 2)";
      return std::nullopt;
    }
    return buildController(c).controller;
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

CandidateScore scoreCandidate(const ControllerFile& candidate, const CampaignContext& ctx,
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
