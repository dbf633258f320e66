#pragma once
// The excitation signals as sample sequences: maximal-length PRBS (MATLAB idinput 'prbs'),
// linear/log chirp, multisine with Schroeder or seeded random phases; the amplitude and rate
// limits; and the designed record (lead-in, window, lead-out) with what each signal became.
#include <cstdint>
#include <string>
#include <vector>

#include "excite/spec.hpp"

namespace tras::excite {

/// One period (2^order - 1 bits) of the maximal-length sequence of `order` (2..30), as 0/1.
std::vector<std::uint8_t> mlsBits(int order);
/// Deviation from the offset over `n` samples: each bit held `clock` samples (the sequence
/// repeats when n exceeds its period); bit 1 -> hi, bit 0 -> lo.
std::vector<double> prbs(int order, int clock, int n, double lo, double hi);
/// amplitude * sin(phase(t)) with the instantaneous frequency f0 -> f1 over n samples.
std::vector<double> chirp(double f0, double f1, Sweep sweep, double amplitude, int n, double Ts);
/// Instantaneous frequency (Hz) of the chirp at time t of its window (t in [0, T]).
double chirpFrequency(double f0, double f1, Sweep sweep, double T, double t);
/// Sum of cosines on harmonics `lines` of the period `period` samples, repeated over n samples,
/// scaled so that max |x| = amplitude; phases Schroeder (-pi k(k-1)/K) or uniform from `seed`.
std::vector<double> multisine(const std::vector<int>& lines, int period, int n, double amplitude,
                              Phases phases, std::uint64_t seed);
/// Peak over RMS of a sequence's deviation from `offset`.
double crestFactor(const std::vector<double>& x, double offset);

struct Limited {
  int clipped = 0, rate_limited = 0;  ///< samples each limit changed
};
/// Clips x to [lo, hi], then limits |x[k] - x[k-1]| to `max_step` (> 0; from x[0]) in place.
Limited applyLimits(std::vector<double>& x, double lo, double hi, double max_step);

/// What a designed signal is (for the terminal and the tests).
struct SignalReport {
  std::string name, kind;
  double min = 0, max = 0, max_rate = 0;  ///< over the record; rate in units/s
  double crest = 0;                       ///< over the window, after the limits
  double crest_designed = 0;              ///< multisine: before the limits
  Limited limited;
  std::string detail;  ///< "order 10, period 10.23 s, band 0..2.5 Hz" etc.
};

struct Record {
  double Ts = 0.01;
  int lead_in = 0, window = 0;
  std::vector<double> t;               ///< k Ts, k = 0 .. samples-1
  std::vector<std::vector<double>> x;  ///< per signal, same length as t
  std::vector<SignalReport> reports;
};

/// Designs every signal of a spec (deterministic: the same spec and seed give the same bits).
Record design(const ExcitationSpec& spec);

}  // namespace tras::excite
