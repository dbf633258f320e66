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
// (explicit q_i = v·Q11). CCPIDC: h_to_uh|v_to_uv|h_to_uv|v_to_uh . kp|ki|kd|tf; a PID belongs
// to the plane of the input it drives (h_to_uh, v_to_uh: horizontal; v_to_uv, h_to_uv:
// vertical). The tuner name is validated by engine::loadCampaign (config does not link the
// tuners).
#include <cstddef>
#include <cstdint>
#include <map>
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
  QiOverQ11,  // DILQRC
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
  Assessment assess;
};

/// Reads and validates a campaign file (scenarios and base controller included); defects are
/// InputErrors naming file and key.
CampaignFile loadCampaignFile(const std::string& file);

/// The valid search parameter names for a controller kind.
std::vector<std::string> parameterNames(ControllerFile::Kind kind);

}  // namespace tras::config
