#pragma once
// Excitation specs (YAML, format tras-excitation/1): per input (open loop: u_h, u_v) or per
// plane's reference (closed loop: r_h, r_v) one signal — PRBS, chirp, multisine or constant —
// about an offset, with amplitude and rate limits, a duration, Ts, a lead-in and lead-out at the
// offset, and optionally the scenario that simulates the experiment. Example: scenarios/excite/.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tras::excite {

enum class Kind { Constant, Prbs, Chirp, Multisine };
enum class Sweep { Linear, Log };
enum class Phases { Schroeder, Random };

/// One designed signal: x = offset + deviation, clipped to [min, max], then rate limited.
struct SignalSpec {
  std::string name;  ///< u_h, u_v (open loop) or r_h, r_v (closed loop)
  Kind kind = Kind::Constant;
  double offset = 0;                 ///< operating point; the lead-in/lead-out value
  double amplitude = 0;              ///< peak deviation from the offset
  double min = -1e300, max = 1e300;  ///< amplitude limits (absolute values)
  double rate_limit = 0;             ///< units per second; 0: none
  // PRBS (MATLAB idinput 'prbs'): band [0, B] of the Nyquist frequency -> each bit held
  // clock = round(1/B) samples; register length `order` (0: the shortest covering the window).
  double band_high = 1;
  int clock = 1, order = 0;
  std::optional<std::pair<double, double>> levels;  ///< absolute [lo, hi] instead of amplitude
  // Chirp: f0 -> f1 (Hz) over the window, linear or logarithmic.
  double f0_hz = 0, f1_hz = 0;
  Sweep sweep = Sweep::Linear;
  // Multisine: `periods` periods in the window; lines k (frequency k / period) from `band_hz`
  // (every `every`-th) or listed in `frequencies_hz`; equal amplitudes, scaled to `amplitude`.
  int periods = 1, every = 1;
  std::vector<int> lines;  ///< resolved harmonic numbers (set by the loader)
  Phases phases = Phases::Schroeder;
};

struct ExcitationSpec {
  std::string file, name, description;
  bool closed_loop = false;
  double Ts = 0.01;
  int lead_in = 0, window = 0, lead_out = 0;  ///< samples
  std::uint64_t seed = 1;
  std::vector<SignalSpec> signals;  ///< u_h, u_v or r_h, r_v, in that order
  /// The `scenario:` section's text (YAML, re-emitted; plant.model resolved to an absolute
  /// path) or empty: no scenario is written.
  std::string scenario_yaml;
  int samples() const { return lead_in + window + lead_out + 1; }  ///< rows, t = 0 .. end
};

/// Reads and validates a spec; defects are InputErrors naming file, key and line.
ExcitationSpec loadExcitationSpec(const std::string& file);
/// The same from text (tests, the fuzz harness); `file` names it and anchors relative paths.
ExcitationSpec loadExcitationString(const std::string& text, const std::string& file);

}  // namespace tras::excite
