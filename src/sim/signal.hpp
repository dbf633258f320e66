#pragma once
// Time signals for inputs and references: constant, step, sine, sum of sines, square, ramp,
// piecewise-linear table. Evaluated once onto the sample grid before a run, so the run loop
// reads a plain array.
#include <variant>
#include <vector>

namespace tras::sim {

struct Constant {
  double value = 0;
};
struct Step {
  double time = 0, initial = 0, final_value = 0;  ///< initial before `time`, final from it on
};
struct Sine {
  double amplitude = 0, frequency_hz = 0, phase_rad = 0, offset = 0;
};
struct SumOfSines {
  double offset = 0;
  std::vector<Sine> components;  ///< their offsets are ignored
};
/// offset + amplitude for sin(2 pi f t + phase) >= 0, offset - amplitude otherwise.
struct Square {
  double amplitude = 0, frequency_hz = 0, phase_rad = 0, offset = 0;
};
/// initial until `start`, then initial + slope (t - start).
struct Ramp {
  double start = 0, slope = 0, initial = 0;
};
/// Linear interpolation between (t, v) points, held constant outside.
struct Table {
  std::vector<double> t, v;
};

using Signal = std::variant<Constant, Step, Sine, SumOfSines, Square, Ramp, Table>;

/// Value of a signal at time t.
double evaluate(const Signal& s, double t);
/// An upper bound of |s(t)| over [0, duration] (exact for constant, step, ramp, table); not
/// finite when the signal overflows there (a ramp slope of 1e308).
double maxAbsOver(const Signal& s, double duration);
/// Values at t_k = k Ts, k = 0..n-1.
std::vector<double> sample(const Signal& s, double Ts, int n);
/// Highest frequency (Hz) the signal contains (0 for non-periodic ones); for Nyquist checks.
double maxFrequency(const Signal& s);

}  // namespace tras::sim
