#pragma once
// One campaign candidate: a parameter vector applied to a copy of the base controller spec
// (engine::applyParameters), designed, run on every prepared scenario and scored by the campaign's
// objective.
//
// COORDINATES. Tuners search a box in "tuner coordinates": a linear parameter as is, a log
// parameter as log10 of its value (box [log10 lower, log10 upper]; value = 10^x). Journals
// record both (x and the physical values).
//
// SCORING (never NaN, never a throw for a bad candidate). Per scenario the cost of the plane(s)
// of the phase: st_plus_ov = metrics::cost (Eq. 23), or the weighted sum of IAE, ST, OV, TV,
// IAC; joint = horizontal + vertical. A failed run costs P·(2 − t_fail/duration) per scored
// plane (P = objective.failure_penalty; the engine's formula, scaled), a candidate whose design
// throws (no Riccati solution, invalid gains, ...) costs 2P per plane on every scenario. The
// scenario costs are aggregated with their weights: sum Σw·c, mean Σw·c/Σw, max max(w·c).
// ROBUST (uncertainty: N models): the scenarios are run on every sampled model (model-major:
// entry m·S + j), aggregated per model as above, then over the models (mean, worst, CVaR).
// REQUIREMENTS: the design's loops (the phase's plane; joint: both) and every run's scored
// plane(s) are checked (engine/requirements.hpp); the candidate's violation is the total
// (0 = feasible), told to the tuner beside the cost.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "config/campaign_file.hpp"
#include "engine/controller.hpp"
#include "engine/evaluate.hpp"
#include "engine/requirements.hpp"
#include "tuners/tuner.hpp"

namespace tras::engine {

static_assert(kFailurePenalty == config::Objective{}.failure_penalty);

enum class Phase { Horizontal, Vertical, Joint };
const char* phaseName(Phase p);  ///< "horizontal", "vertical", "joint"

enum class CandidateStatus { Ok, RunFailed, DesignFailed };
const char* statusName(CandidateStatus s);  ///< "ok", "run_failed", "design_failed"

/// Physical value at tuner coordinate x, and back.
double physicalValue(const config::SearchParameter& p, double x);
double tunerCoordinate(const config::SearchParameter& p, double value);

/// The tuner's box over the given parameters (indices into c.search), in tuner coordinates.
tuners::Box searchBox(const config::CampaignFile& c, const std::vector<std::size_t>& params);

/// What the campaign evaluates against, prepared once.
struct CampaignContext {
  std::vector<PreparedScenario> scenarios;  ///< S, or N·S on sampled models (model-major)
  std::vector<double> weights;
  config::Objective objective;
  std::size_t per_model = 0;  ///< S (scenarios per model)
  std::size_t models = 0;     ///< 0: the nominal models only
  config::Uncertainty uncertainty;
  std::shared_ptr<const std::vector<config::Scenario>> sampled;  ///< owns the sampled scenarios
  RequirementSet requirements;
  std::optional<config::AnyModel> ccpidc_model;  ///< the loop check's plant for a CCPIDC
  std::string source;  ///< the campaign file prepared (a cluster's workers prepare it again)
};
/// Prepares the campaign's scenarios; a scenario whose sample time differs from the base
/// controller's is an InputError (checkSampleTime).
CampaignContext prepareContext(const config::CampaignFile& c);

struct PlaneSummary {
  double st = 0, ov = 0, iae = 0, tv = 0;
  double iac = 0;                                      ///< for the front objectives (problem.hpp)
  bool valid = true, has_step = true, settled = true;  ///< metrics::PlaneMetrics' flags
};
struct ScenarioScore {
  CandidateStatus status = CandidateStatus::Ok;
  std::string failure;
  PlaneSummary horizontal, vertical;
  double cost = 0;                ///< unweighted, the phase's plane(s)
  RequirementScore requirements;  ///< step and saturation requirements of this run
};
struct CandidateScore {
  CandidateStatus status = CandidateStatus::Ok;  ///< worst over the scenarios
  std::string failure;                           ///< the first failure message
  std::vector<ScenarioScore> scenarios;
  double cost = 0;                  ///< aggregated, finite
  RequirementScore requirements;    ///< loops and runs merged (largest amount per requirement)
  double violation = 0;             ///< requirements.total(); 0 = feasible
  std::vector<double> model_costs;  ///< robust: the cost on each sampled model
  std::vector<double> objectives;   ///< multi-objective campaigns (TuningProblem::batchCost)
};

/// Design stage: the controller, or nullopt with the reason in `failure`; planes in `shared`
/// are taken from there (the same controller).
std::optional<AnyController> designCandidate(const ControllerSpec& c, std::string* failure,
                                             const SharedDesigns* shared = nullptr);
/// Design stage with the loop requirements of ctx (checked on the phase's loops) in `loops`.
std::optional<AnyController> designCandidate(const ControllerSpec& c, const CampaignContext& ctx,
                                             Phase phase, std::string* failure,
                                             RequirementScore* loops,
                                             const SharedDesigns* shared = nullptr);
/// Run stage on one scenario (`req`: step requirements to check, or null).
ScenarioScore scoreScenario(const PreparedScenario& s, const AnyController& controller,
                            const config::Objective& o, Phase phase,
                            const RequirementSet* req = nullptr);
/// The scoring half of scoreScenario: the cost and step requirements of a finished evaluation
/// (engine::evaluate or evaluateLanes), with scoreScenario's failure rules.
ScenarioScore scoreEvaluation(const Evaluation& ev, const config::Objective& o, Phase phase,
                              const RequirementSet* req = nullptr);
/// A run that threw `what` (scoreScenario's catch): the failure penalty, requirements
/// uncheckable.
ScenarioScore runFailureScore(const config::Objective& o, Phase phase, const RequirementSet* req,
                              const char* what);
/// A design failure scored on every scenario.
ScenarioScore designFailureScore(const config::Objective& o, Phase phase,
                                 const std::string& failure);
/// Aggregates scenario scores (and the design's loop requirements) into the candidate's score.
CandidateScore combine(std::vector<ScenarioScore> scenarios, const CampaignContext& ctx,
                       const RequirementScore& loops = {});

/// Serial design + runs + combine.
CandidateScore scoreCandidate(const ControllerSpec& candidate, const CampaignContext& ctx,
                              Phase phase);

}  // namespace tras::engine
