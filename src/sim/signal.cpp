#include "sim/signal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tras::sim {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Eval {
  double t;
  double operator()(const Constant& s) const { return s.value; }
  double operator()(const Step& s) const { return t >= s.time ? s.final_value : s.initial; }
  double operator()(const Sine& s) const {
    return s.offset + s.amplitude * std::sin(kTwoPi * s.frequency_hz * t + s.phase_rad);
  }
  double operator()(const SumOfSines& s) const {
    double v = s.offset;
    for (const Sine& c : s.components)
      v += c.amplitude * std::sin(kTwoPi * c.frequency_hz * t + c.phase_rad);
    return v;
  }
  double operator()(const Square& s) const {
    const double arg = std::sin(kTwoPi * s.frequency_hz * t + s.phase_rad);
    return s.offset + (arg >= 0 ? s.amplitude : -s.amplitude);
  }
  double operator()(const Ramp& s) const {
    return t < s.start ? s.initial : s.initial + s.slope * (t - s.start);
  }
  double operator()(const Table& s) const {
    if (s.t.empty()) return 0.0;
    if (t <= s.t.front()) return s.v.front();
    if (t >= s.t.back()) return s.v.back();
    const auto it = std::upper_bound(s.t.begin(), s.t.end(), t);
    const std::size_t i = static_cast<std::size_t>(it - s.t.begin()) - 1;
    const double a = (t - s.t[i]) / (s.t[i + 1] - s.t[i]);
    return s.v[i] + a * (s.v[i + 1] - s.v[i]);
  }
};

/// max |s(t)| over [0, T] (an upper bound for the periodic shapes); inf when it overflows.
struct MaxAbs {
  double T;
  double operator()(const Constant& s) const { return std::abs(s.value); }
  double operator()(const Step& s) const {
    return std::max(std::abs(s.initial), std::abs(s.final_value));
  }
  double operator()(const Sine& s) const { return std::abs(s.offset) + std::abs(s.amplitude); }
  double operator()(const SumOfSines& s) const {
    double v = std::abs(s.offset);
    for (const Sine& c : s.components) v += std::abs(c.amplitude);
    return v;
  }
  double operator()(const Square& s) const { return std::abs(s.offset) + std::abs(s.amplitude); }
  double operator()(const Ramp& s) const {
    const double end = T > s.start ? s.initial + s.slope * (T - s.start) : s.initial;
    return std::max(std::abs(s.initial), std::abs(end));
  }
  double operator()(const Table& s) const {
    double v = 0;
    for (double x : s.v) v = std::max(v, std::abs(x));
    return v;
  }
};

struct MaxFreq {
  double operator()(const Sine& s) const { return s.frequency_hz; }
  double operator()(const Square& s) const { return s.frequency_hz; }
  double operator()(const SumOfSines& s) const {
    double f = 0;
    for (const Sine& c : s.components) f = std::max(f, c.frequency_hz);
    return f;
  }
  template <class Other>
  double operator()(const Other&) const {
    return 0.0;
  }
};
}  // namespace

double maxAbsOver(const Signal& s, double duration) {
  return std::visit(MaxAbs{duration}, s);
}

double evaluate(const Signal& s, double t) {
  return std::visit(Eval{t}, s);
}

std::vector<double> sample(const Signal& s, double Ts, int n) {
  std::vector<double> v(static_cast<std::size_t>(std::max(n, 0)));
  for (int k = 0; k < n; ++k) v[k] = evaluate(s, k * Ts);
  return v;
}

double maxFrequency(const Signal& s) {
  return std::visit(MaxFreq{}, s);
}

}  // namespace tras::sim
