#include "engine/requirement_status.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tras::engine {
namespace {

/// Tracks the worst value of one requirement.
struct Worst {
  bool lower = false;  ///< lower bound: the smallest value is the worst
  double value = std::numeric_limits<double>::quiet_NaN();
  std::string where;
  void take(double v, const std::string& w) {
    if (!where.empty() && !std::isfinite(value)) return;  // a failure stays the worst
    if (where.empty() || !std::isfinite(v) || (lower ? v < value : v > value)) value = v, where = w;
  }
};

}  // namespace

results::RequirementsRecord requirementStatus(const RequirementSet& s,
                                              const std::vector<LoopAnalysis>& loops,
                                              const std::vector<TunedRun>& runs,
                                              const std::vector<std::string>& planes,
                                              const std::map<std::string, std::size_t>& violated,
                                              std::size_t evaluations, std::size_t feasible) {
  auto checked = [&planes](const std::string& name) {
    if (planes.empty() || (name != "horizontal" && name != "vertical")) return true;
    return std::find(planes.begin(), planes.end(), name) != planes.end();
  };
  results::RequirementsRecord rec;
  rec.evaluations = evaluations;
  rec.feasible_evaluations = feasible;
  auto add = [&](Requirement q, const Worst& w, double bound) {
    results::RequirementStatusRow r;
    r.requirement = requirementName(q);
    r.where = w.where;
    r.value = w.value, r.bound = bound, r.lower_bound = w.lower;
    // The sampled loop must be strictly inside the unit circle; other bounds include equality.
    r.met = std::isfinite(w.value) && (w.lower                       ? w.value >= bound
                                       : q == Requirement::Stability ? w.value < bound
                                                                     : w.value <= bound);
    const double slack = std::abs(w.value - bound) / std::max(std::abs(bound), 1e-12);
    r.binding = r.met && slack < results::kBindingSlack;
    const auto it = violated.find(r.requirement);
    r.violated_evaluations = it == violated.end() ? 0 : it->second;
    rec.feasible = rec.feasible && r.met;
    rec.rows.push_back(std::move(r));
  };
  if (s.stability) {
    Worst w;
    for (const auto& l : loops)
      if (checked(l.name)) w.take(l.spectral_radius, l.name);
    add(Requirement::Stability, w, s.safety.max_spectral_radius);
  }
  if (s.gain_margin || s.phase_margin) {
    Worst gm{true}, pm{true};
    for (const auto& l : loops)
      if (l.has_margins && checked(l.name))
        gm.take(l.gain_margin_db, l.name), pm.take(l.phase_margin_deg, l.name);
    if (s.gain_margin) add(Requirement::GainMargin, gm, s.safety.min_gain_margin_db);
    if (s.phase_margin) add(Requirement::PhaseMargin, pm, s.safety.min_phase_margin_deg);
  }
  struct Step {
    bool on;
    Requirement q;
    double bound;
    double metrics::PlaneMetrics::*field;
  };
  const Step steps[] = {
      {s.settling_time, Requirement::SettlingTime, s.max_settling_time,
       &metrics::PlaneMetrics::settling_time},
      {s.overshoot, Requirement::Overshoot, s.max_overshoot, &metrics::PlaneMetrics::overshoot},
      {s.rise_time, Requirement::RiseTime, s.max_rise_time, &metrics::PlaneMetrics::rise_time},
      {s.saturation, Requirement::Saturation, s.max_saturation,
       &metrics::PlaneMetrics::sat_fraction}};
  for (const Step& st : steps) {
    if (!st.on) continue;
    Worst w;
    for (const auto& r : runs) {
      if (r.failed) {
        w.take(std::numeric_limits<double>::infinity(), r.scenario + ": the run failed");
        continue;
      }
      for (int p = 0; p < 2; ++p) {
        if (!checked(p == 0 ? "horizontal" : "vertical")) continue;
        const metrics::PlaneMetrics& m = p == 0 ? r.horizontal : r.vertical;
        // Never settled / never risen: no finite value (the campaign counts it violated).
        const bool none = (st.q == Requirement::SettlingTime && !m.settled) ||
                          (st.q == Requirement::RiseTime && !m.risen);
        w.take(none ? std::numeric_limits<double>::infinity() : m.*st.field,
               r.scenario + (p == 0 ? ": horizontal" : ": vertical") +
                   (none ? (st.q == Requirement::SettlingTime ? " (not settled)" : " (not risen)")
                         : ""));
      }
    }
    add(st.q, w, st.bound);
  }
  return rec;
}

}  // namespace tras::engine
