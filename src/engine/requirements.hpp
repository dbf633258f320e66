#pragma once
// Requirements on a controller, checked by one code path for export and for tuning:
//  - safety on the design model (what `tras export` refuses): the sampled closed loop stable
//    (spectral radius below max_spectral_radius), gain and phase margins at or above the
//    thresholds (per plane, loop broken at the plant input; loops without margins skipped);
//  - step bounds and actuator saturation on the scenario runs (campaign requirements).
// Each unmet requirement has a violation amount ≥ 0, relative to its bound (|value − bound| /
// |bound|, 1 for a non-finite value); a candidate's total violation is the sum over its
// requirements of the largest amount over its loops, scenarios and models. 0 = feasible.
#include <array>
#include <string>
#include <vector>

#include "config/campaign_file.hpp"
#include "engine/loop_analysis.hpp"
#include "metrics/metrics.hpp"

namespace tras::engine {

/// Safety thresholds on the sampled loop (what the runtime executes) on the design model.
/// These are export's (`tras export`) and a campaign's `requirements: {safety: export}`.
struct SafetyThresholds {
  double min_gain_margin_db = 6.0;     ///< per plane, loop broken at the plant input
  double min_phase_margin_deg = 30.0;  ///< per plane
  double max_spectral_radius = 1.0;    ///< sampled closed loop: max |z| must be below this
};

/// The requirements a campaign can state, in a fixed order (names: requirementName).
enum class Requirement {
  Stability,
  GainMargin,
  PhaseMargin,
  SettlingTime,
  Overshoot,
  RiseTime,
  Saturation
};
inline constexpr std::size_t kRequirements = 7;
/// "stability", "gain_margin", "phase_margin", "settling_time", "overshoot", "rise_time",
/// "saturation".
const char* requirementName(Requirement r);

/// One unmet requirement: what, where, the value against its bound, the message export prints.
struct Violation {
  Requirement requirement = Requirement::Stability;
  std::string where;  ///< loop name, or "<scenario>: <plane>"
  double value = 0, bound = 0, amount = 0;
  std::string message;
};

/// Export's safety check of the analysed loops (messages as `tras export` prints them).
std::vector<Violation> checkLoops(const std::vector<LoopAnalysis>& loops,
                                  const SafetyThresholds& t);

/// A campaign's requirements as thresholds (engine's SafetyThresholds where `safety: export`).
struct RequirementSet {
  bool stability = false, gain_margin = false, phase_margin = false;
  SafetyThresholds safety;
  bool settling_time = false, overshoot = false, rise_time = false, saturation = false;
  double max_settling_time = 0, max_overshoot = 0, max_rise_time = 0, max_saturation = 0;
  bool any() const;
  bool loops() const { return stability || gain_margin || phase_margin; }
};
RequirementSet requirementSet(const config::Requirements& r);

/// Per-requirement violation amounts of one candidate (0 = met).
struct RequirementScore {
  std::array<double, kRequirements> amount{};
  double total() const;
  bool feasible() const { return total() == 0; }
  /// Adds o: the larger amount per requirement.
  void merge(const RequirementScore& o);
};
/// The amount charged to every requirement of a candidate that cannot be checked (its design
/// or analysis failed).
inline constexpr double kUncheckable = 1e3;
RequirementScore uncheckable(const RequirementSet& s);

/// Loop requirements of `loops` restricted to the named loop ("" = every loop).
RequirementScore loopScore(const std::vector<LoopAnalysis>& loops, const RequirementSet& s,
                           const std::string& only_loop);
/// Step and saturation requirements of one plane's metrics on one run.
RequirementScore stepScore(const metrics::PlaneMetrics& m, const RequirementSet& s);

}  // namespace tras::engine
