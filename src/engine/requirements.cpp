#include "engine/requirements.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tras::engine {
namespace {

/// How far `value` is beyond `bound` (upper: value must be ≤ bound; lower: ≥), relative.
double beyond(double value, double bound, bool upper) {
  if (!std::isfinite(value)) return 1.0;
  const double d = upper ? value - bound : bound - value;
  if (!(d > 0)) return 0.0;
  return d / std::max(std::abs(bound), 1e-12);
}

void raise(RequirementScore& s, Requirement r, double amount) {
  double& a = s.amount[static_cast<std::size_t>(r)];
  a = std::max(a, amount);
}

}  // namespace

const char* requirementName(Requirement r) {
  static const char* const names[kRequirements] = {"stability",     "gain_margin", "phase_margin",
                                                   "settling_time", "overshoot",   "rise_time",
                                                   "saturation"};
  return names[static_cast<std::size_t>(r)];
}

std::vector<Violation> checkLoops(const std::vector<LoopAnalysis>& loops,
                                  const SafetyThresholds& t) {
  std::vector<Violation> out;
  char buf[256];
  for (const LoopAnalysis& a : loops) {
    if (!(a.spectral_radius < t.max_spectral_radius)) {
      std::snprintf(buf, sizeof buf,
                    "%s: sampled closed loop on the design model has spectral radius %.6g "
                    "(must be < %.6g)",
                    a.name.c_str(), a.spectral_radius, t.max_spectral_radius);
      // At the bound itself (not strictly below) the amount is the smallest positive one.
      const double amt = std::max(beyond(a.spectral_radius, t.max_spectral_radius, true), 1e-12);
      out.push_back(
          {Requirement::Stability, a.name, a.spectral_radius, t.max_spectral_radius, amt, buf});
    }
    if (!a.has_margins) continue;
    if (!(a.gain_margin_db >= t.min_gain_margin_db)) {
      std::snprintf(buf, sizeof buf, "%s: gain margin %.4g dB below the threshold %.4g dB",
                    a.name.c_str(), a.gain_margin_db, t.min_gain_margin_db);
      out.push_back({Requirement::GainMargin, a.name, a.gain_margin_db, t.min_gain_margin_db,
                     std::max(beyond(a.gain_margin_db, t.min_gain_margin_db, false), 1e-12), buf});
    }
    if (!(a.phase_margin_deg >= t.min_phase_margin_deg)) {
      std::snprintf(buf, sizeof buf, "%s: phase margin %.4g deg below the threshold %.4g deg",
                    a.name.c_str(), a.phase_margin_deg, t.min_phase_margin_deg);
      out.push_back({Requirement::PhaseMargin, a.name, a.phase_margin_deg, t.min_phase_margin_deg,
                     std::max(beyond(a.phase_margin_deg, t.min_phase_margin_deg, false), 1e-12),
                     buf});
    }
  }
  return out;
}

bool RequirementSet::any() const {
  return loops() || settling_time || overshoot || rise_time || saturation;
}

RequirementSet requirementSet(const config::Requirements& r) {
  RequirementSet s;
  if (!r.enabled) return s;
  s.stability = r.stability || r.safety_export;
  s.gain_margin = r.gain_margin_db.has_value() || r.safety_export;
  s.phase_margin = r.phase_margin_deg.has_value() || r.safety_export;
  if (r.gain_margin_db) s.safety.min_gain_margin_db = *r.gain_margin_db;
  if (r.phase_margin_deg) s.safety.min_phase_margin_deg = *r.phase_margin_deg;
  const auto take = [](const std::optional<double>& v, bool& on, double& bound) {
    on = v.has_value();
    if (on) bound = *v;
  };
  take(r.settling_time, s.settling_time, s.max_settling_time);
  take(r.overshoot, s.overshoot, s.max_overshoot);
  take(r.rise_time, s.rise_time, s.max_rise_time);
  take(r.saturation, s.saturation, s.max_saturation);
  return s;
}

double RequirementScore::total() const {
  double t = 0;
  for (double a : amount) t += a;
  return t;
}

void RequirementScore::merge(const RequirementScore& o) {
  for (std::size_t i = 0; i < kRequirements; ++i) amount[i] = std::max(amount[i], o.amount[i]);
}

RequirementScore uncheckable(const RequirementSet& s) {
  RequirementScore r;
  const bool on[kRequirements] = {s.stability, s.gain_margin, s.phase_margin, s.settling_time,
                                  s.overshoot, s.rise_time,   s.saturation};
  for (std::size_t i = 0; i < kRequirements; ++i)
    if (on[i]) r.amount[i] = kUncheckable;
  return r;
}

RequirementScore loopScore(const std::vector<LoopAnalysis>& loops, const RequirementSet& s,
                           const std::string& only_loop) {
  RequirementScore r;
  std::vector<LoopAnalysis> mine;
  for (const LoopAnalysis& a : loops)
    if (only_loop.empty() || a.name == only_loop || a.name == "coupled") mine.push_back(a);
  for (const Violation& v : checkLoops(mine, s.safety)) {
    const bool on = (v.requirement == Requirement::Stability && s.stability) ||
                    (v.requirement == Requirement::GainMargin && s.gain_margin) ||
                    (v.requirement == Requirement::PhaseMargin && s.phase_margin);
    if (on) raise(r, v.requirement, v.amount);
  }
  return r;
}

RequirementScore stepScore(const metrics::PlaneMetrics& m, const RequirementSet& s) {
  RequirementScore r;
  if (!m.valid)
    return uncheckable(RequirementSet{
        false, false, false, {}, s.settling_time, s.overshoot, s.rise_time, s.saturation});
  if (s.settling_time)
    raise(r, Requirement::SettlingTime,
          m.settled ? beyond(m.settling_time, s.max_settling_time, true)
                    : std::max(beyond(m.settling_time, s.max_settling_time, true), 1.0));
  if (s.overshoot) raise(r, Requirement::Overshoot, beyond(m.overshoot, s.max_overshoot, true));
  if (s.rise_time)
    raise(r, Requirement::RiseTime,
          m.risen ? beyond(m.rise_time, s.max_rise_time, true)
                  : std::max(beyond(m.rise_time, s.max_rise_time, true), 1.0));
  if (s.saturation)
    raise(r, Requirement::Saturation, beyond(m.sat_fraction, s.max_saturation, true));
  return r;
}

}  // namespace tras::engine
