#pragma once
// Campaign files (YAML, format tras-campaign/1): what a tuning campaign searches and how it
// scores. Commented examples: scenarios/campaigns/*.yaml.
//
//   name, description
//   scenarios: [{file, weight}]          paths relative to the campaign file; weight > 0 (1)
//   controller: {base: <controller file>}  the settings every candidate starts from
//   mode: decoupled | joint              decoupled: per plane, horizontal first (vertical at its
//                                        base settings, cost = the horizontal plane's), then the
//                                        vertical (horizontal at its tuned value); joint: one
//                                        search, cost = sum of both planes' costs
//   search: [{name, lower, upper, scale: linear | log}]
//   objective: {metric: st_plus_ov | {weighted: {iae, st, ov, tv, iac}},
//               aggregate: sum | mean | max, failure_penalty, unsettled_penalty}
//   tuner: {name, options: {key: number}}
//   requirements (optional, constraints; every candidate ranked feasibility first):
//     {safety: export (stability + GM/PM at export's thresholds), stability: true,
//      gain_margin_db: min, phase_margin_deg: min (design model, sampled loop, the phase's
//      plane), settling_time: max s, overshoot: max %, rise_time: max s, saturation: max share
//      of samples (every scored plane, scenario and sampled model)}
//   uncertainty (optional, robust tuning): {models: N, seed (campaign's), aggregate: mean |
//     worst | cvar, level (cvar; 0.8: the mean of the worst 20 %), parameters: [{name,
//     range: [lo, hi]} | {name, relative: r} (nominal·U(1 − r, 1 + r))], normal: {names,
//     mean (nominal), covariance}, file: an uncertainty file (tras-uncertainty/1, e.g. identify's
//     uncertainty.yaml: its parameters become the normal block, mean = its nominal, its
//     covariance; exclusive with normal:),
//     nominal_campaign: a campaign file tuned on the nominal models for the comparison};
//     name delay_samples samples the transport delay (whole samples, uniform over the range)
//   objectives (optional, multi-objective: a Pareto front; mode joint; tuner nsga2 | moead):
//     2-3 of st_ov (Eq. 23 ST + OV with the objective's unsettled_penalty), st, ov, iae, tv,
//     iac: each summed over both planes, aggregated over the scenarios as `aggregate`, failed
//     runs at the failure cost; robust campaigns: over the models as uncertainty.aggregate, or
//     `name:mean` / `name:worst` (e.g. [st_ov:mean, st_ov:worst]: nominal-ish vs worst case)
//   pick (optional, with objectives): knee (default: nearest the utopia point in objectives
//     normalised over the front) | {weights: [w per objective]} (min Σ w·normalised); the
//     picked point becomes the best
//   budget (evaluations; per plane in decoupled mode), seed, threads (0 = all cores)
//   assess (optional): after tuning, the tuned controller (`label`) and baselines are run
//     on `scenarios` [{file, paper}] (paper: the experiment key in the paper tables file);
//     baselines [{label, controller | campaign, paper}] (a campaign baseline is tuned in the
//     same run); observer_study {scenario, fast, slow, plane} (observer factors on plane:
//     vertical (default, the paper's Fig. 3) | horizontal | both);
//     paper: a tras-paper-tables/1 file printed next to the results.
//
// Parameter names (parameterNames()): DILQRC per plane ("horizontal." / "vertical.") Q11, Q22,
// Q33, R, q_i (sets the integral convention to explicit), observer_factor (observer poles =
// factor × controller poles), Kb (back-calculation gain), and the non-redundant
// log10_Q11_over_R (Q11 = 10^v·R, R as set by the base or an R parameter) and qi_over_Q11
// (explicit q_i = v·Q11); observer tuning beyond the factor: observer_pole_factor1..3 (base
// observer: explicit poles; pole k and its conjugate partner scaled by the value, so pairs stay
// conjugate; both poles of a pair cannot be searched), kalman_Qn11..33 and kalman_Rn11..22
// (base observer: Kalman; the diagonal entries of Qn, Rn). A parameter that does not apply to
// the base's observer kind (or names a pole/entry it does not have) is refused at load. CCPIDC:
// h_to_uh|v_to_uv|h_to_uv|v_to_uh . kp|ki|kd|tf; a PID belongs to the plane of the input it drives
// (h_to_uh, v_to_uh: horizontal; v_to_uv, h_to_uv: vertical). The tuner name is validated by
// engine::loadCampaign (config does not link the tuners).
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config/controller_file.hpp"
#include "config/scenario.hpp"
#include "model/types.hpp"

namespace tras::config {

struct CampaignScenario {
  std::string file;  ///< resolved path
  double weight = 1.0;
  Scenario scenario;
};

enum class CampaignMode { Decoupled, Joint };
enum class SearchScale { Linear, Log };

/// What a search parameter sets, typed at load time (applying a candidate is a switch on this,
/// never a string compare). DILQRC settings per plane; CCPIDC gains of one of the four PIDs.
enum class Setting {
  Q11,
  Q22,
  Q33,
  R,
  QI,
  ObserverFactor,
  Kb,
  Log10Q11OverR,
  QiOverQ11,
  ObserverPoleFactor,  // explicit observer poles: pole `index` (and its conjugate) × value
  KalmanQn,            // Kalman observer: Qn(index, index)
  KalmanRn,            // Kalman observer: Rn(index, index); DILQRC up to here
  Kp,
  Ki,
  Kd,
  Tf  // CCPIDC
};

struct SearchParameter {
  std::string name;  ///< as written, e.g. "horizontal.Q11", "h_to_uh.kp"
  model::Plane plane = model::Plane::Horizontal;  ///< the plane whose phase tunes it
  Setting setting = Setting::Q11;
  int pid = -1;                 ///< CCPIDC: 0 h_to_uh, 1 v_to_uv, 2 h_to_uv, 3 v_to_uh
  int index = -1;               ///< observer pole / Qn / Rn diagonal index (0-based)
  double lower = 0, upper = 1;  ///< physical bounds
  SearchScale scale = SearchScale::Linear;
};

struct Objective {
  enum class Metric { StPlusOv, Weighted } metric = Metric::StPlusOv;
  double w_iae = 0, w_st = 0, w_ov = 0, w_tv = 0, w_iac = 0;  ///< Weighted only
  enum class Aggregate { Sum, Mean, Max } aggregate = Aggregate::Sum;
  double failure_penalty = 1000.0;  ///< engine::kFailurePenalty unless given (> 0)
  /// Added to a plane's cost when it does not settle within the run (its ST is then the run
  /// length, which alone can make "never settle, never overshoot" look good under Eq. 23).
  double unsettled_penalty = 0.0;
};

/// Campaign requirements (constraints); thresholds as written (engine::requirementSet adds
/// export's for `safety: export`).
struct Requirements {
  bool enabled = false;
  bool safety_export = false, stability = false;
  std::optional<double> gain_margin_db, phase_margin_deg;                 ///< lower bounds
  std::optional<double> settling_time, overshoot, rise_time, saturation;  ///< upper bounds
};

/// One sampled model parameter: uniform over [lower, upper] (absolute) or over nominal·[1 − r,
/// 1 + r] (relative); `delay_samples` is the scenario's transport delay (whole samples).
struct UncertainParameter {
  std::string name;
  bool relative = false;
  double lower = 0, upper = 0;  ///< absolute bounds, or 1 − r, 1 + r
};
/// Jointly normal parameters (mean: nominal unless given; covariance positive definite, or
/// positive semi-definite when it comes from an uncertainty file).
struct NormalParameters {
  std::string file;  ///< the uncertainty file they came from (`uncertainty.file`; "" = inline)
  std::vector<std::string> names;  ///< model keys, or rotor speed maps (file only)
  std::vector<double> mean;        ///< empty: each scenario model's nominal values
  std::vector<std::vector<double>> covariance;
};
struct Uncertainty {
  std::size_t models = 0;  ///< 0: no robust tuning
  std::uint64_t seed = 1;
  enum class Aggregate { Mean, Worst, Cvar } aggregate = Aggregate::Mean;
  double level = 0.8;  ///< CVaR level in (0, 1)
  std::vector<UncertainParameter> parameters;
  NormalParameters normal;
  std::string nominal_campaign;  ///< resolved path ("" = none)
};

/// One objective of a multi-objective campaign (see the file comment).
struct FrontObjective {
  enum class Metric { StOv, St, Ov, Iae, Tv, Iac } metric = Metric::StOv;
  enum class Models { Campaign, Mean, Worst } models = Models::Campaign;  ///< robust only
  std::string name;  ///< as written, e.g. "st_ov", "iac:worst"
};
/// How the best is picked from the front: weights empty = the knee.
struct FrontPick {
  std::vector<double> weights;
};

struct TunerChoice {
  std::string name;
  std::map<std::string, double> options;
};

struct AssessScenario {
  std::string file;   ///< resolved path
  std::string paper;  ///< experiment key in the paper tables ("" = none)
  Scenario scenario;
};
struct AssessBaseline {
  std::string label;
  std::string controller_file;  ///< a fixed controller, or
  std::string campaign_file;    ///< a campaign tuned in the same run (its best is used)
  std::string paper;            ///< controller key in the paper tables ("" = none)
};
struct Assessment {
  bool enabled = false;
  std::string label = "DILQRC", paper = "DILQRC";  ///< the tuned controller's
  std::vector<AssessScenario> scenarios;
  std::vector<AssessBaseline> baselines;
  std::string observer_scenario;  ///< "" = no observer study
  Scenario observer_study;
  double observer_fast = 5, observer_slow = 0.25;
  std::string observer_plane = "vertical";  ///< horizontal | vertical | both
  std::string paper_file;                   ///< "" = no paper comparison
};

struct CampaignFile {
  std::string file, name, description;
  std::string text;  ///< the file's bytes (hashed by the journal)
  std::vector<CampaignScenario> scenarios;
  std::string controller_file;  ///< resolved path of the base controller file
  ControllerFile base;
  CampaignMode mode = CampaignMode::Decoupled;
  std::vector<SearchParameter> search;
  Objective objective;
  TunerChoice tuner;
  std::size_t budget = 0;
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0: all cores
  Requirements requirements;
  Uncertainty uncertainty;
  Assessment assess;
  std::vector<FrontObjective> objectives;  ///< empty: single-objective (the cost)
  FrontPick pick;
};

/// Reads and validates a campaign file (scenarios and base controller included); defects are
/// InputErrors naming file and key.
CampaignFile loadCampaignFile(const std::string& file);

/// The valid search parameter names for a controller kind.
std::vector<std::string> parameterNames(ControllerFile::Kind kind);

}  // namespace tras::config
