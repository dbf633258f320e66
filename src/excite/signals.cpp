#include "excite/signals.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "util/format.hpp"

namespace tras::excite {
namespace {
constexpr double kPi = std::numbers::pi;

/// Feedback taps (exponents of x^n + ... + 1) of a primitive polynomial per register length:
/// the maximal-length LFSR table (period 2^n - 1; tests/excite checks every period up to 20).
const std::vector<int>& taps(int n) {
  static const std::vector<int> t[31] = {{},
                                         {},
                                         {2, 1},
                                         {3, 2},
                                         {4, 3},
                                         {5, 3},
                                         {6, 5},
                                         {7, 6},
                                         {8, 6, 5, 4},
                                         {9, 5},
                                         {10, 7},
                                         {11, 9},
                                         {12, 6, 4, 1},
                                         {13, 4, 3, 1},
                                         {14, 5, 3, 1},
                                         {15, 14},
                                         {16, 15, 13, 4},
                                         {17, 14},
                                         {18, 11},
                                         {19, 6, 2, 1},
                                         {20, 17},
                                         {21, 19},
                                         {22, 21},
                                         {23, 18},
                                         {24, 23, 22, 17},
                                         {25, 22},
                                         {26, 6, 2, 1},
                                         {27, 5, 2, 1},
                                         {28, 25},
                                         {29, 27},
                                         {30, 6, 4, 1}};
  if (n < 2 || n > 30) throw std::invalid_argument("PRBS order outside 2..30");
  return t[n];
}

/// splitmix64: the seeded random phases, identical on every platform.
struct SplitMix {
  std::uint64_t s;
  double uniform() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) / 9007199254740992.0;
  }
};

const char* kindName(Kind k) {
  switch (k) {
    case Kind::Prbs:
      return "prbs";
    case Kind::Chirp:
      return "chirp";
    case Kind::Multisine:
      return "multisine";
    case Kind::Constant:
      break;
  }
  return "constant";
}
}  // namespace

std::vector<std::uint8_t> mlsBits(int order) {
  std::uint32_t mask = 0;
  for (int t : taps(order)) mask |= 1u << (order - t);
  const std::uint32_t period = (1u << order) - 1;
  std::vector<std::uint8_t> bits(period);
  std::uint32_t s = period;  // all ones, as idinput
  for (std::uint32_t k = 0; k < period; ++k) {
    bits[k] = static_cast<std::uint8_t>(s & 1u);
    const std::uint32_t fb = static_cast<std::uint32_t>(__builtin_parity(s & mask));
    s = (s >> 1) | (fb << (order - 1));
  }
  return bits;
}

std::vector<double> prbs(int order, int clock, int n, double lo, double hi) {
  const auto bits = mlsBits(order);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    x[k] = bits[static_cast<std::size_t>(k / clock) % bits.size()] ? hi : lo;
  return x;
}

double chirpFrequency(double f0, double f1, Sweep sweep, double T, double t) {
  return sweep == Sweep::Linear ? f0 + (f1 - f0) * t / T : f0 * std::pow(f1 / f0, t / T);
}

std::vector<double> chirp(double f0, double f1, Sweep sweep, double amplitude, int n, double Ts) {
  std::vector<double> x(static_cast<std::size_t>(n));
  const double T = n * Ts;
  const double r = std::log(f1 / f0);
  for (int k = 0; k < n; ++k) {
    const double t = k * Ts;
    double phase;
    if (sweep == Sweep::Linear)
      phase = 2 * kPi * (f0 * t + 0.5 * (f1 - f0) * t * t / T);
    else if (std::abs(r) < 1e-12)
      phase = 2 * kPi * f0 * t;
    else
      phase = 2 * kPi * f0 * T / r * (std::exp(r * t / T) - 1);
    x[k] = amplitude * std::sin(phase);
  }
  return x;
}

std::vector<double> multisine(const std::vector<int>& lines, int period, int n, double amplitude,
                              Phases phases, std::uint64_t seed) {
  const std::size_t K = lines.size();
  std::vector<double> phi(K);
  SplitMix rng{seed};
  for (std::size_t i = 0; i < K; ++i)
    phi[i] = phases == Phases::Schroeder ? -kPi * static_cast<double>(i + 1) *
                                               static_cast<double>(i) / static_cast<double>(K)
                                         : 2 * kPi * rng.uniform();
  std::vector<double> one(static_cast<std::size_t>(period), 0.0);
  for (int k = 0; k < period; ++k) {
    double s = 0;
    for (std::size_t i = 0; i < K; ++i)
      s += std::cos(2 * kPi * static_cast<double>((static_cast<long long>(lines[i]) * k) % period) /
                        period +
                    phi[i]);
    one[k] = s;
  }
  double peak = 0;
  for (double v : one) peak = std::max(peak, std::abs(v));
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) x[k] = peak > 0 ? amplitude * one[k % period] / peak : 0.0;
  return x;
}

double crestFactor(const std::vector<double>& x, double offset) {
  double peak = 0, ss = 0;
  for (double v : x) peak = std::max(peak, std::abs(v - offset)), ss += (v - offset) * (v - offset);
  return ss > 0 ? peak / std::sqrt(ss / static_cast<double>(x.size())) : 0.0;
}

Limited applyLimits(std::vector<double>& x, double lo, double hi, double max_step) {
  Limited r;
  for (double& v : x)
    if (v < lo || v > hi) v = std::clamp(v, lo, hi), ++r.clipped;
  if (max_step > 0)
    for (std::size_t k = 1; k < x.size(); ++k) {
      const double d = x[k] - x[k - 1];
      if (d > max_step || d < -max_step) {
        x[k] = std::clamp(x[k - 1] + (d > 0 ? max_step : -max_step), lo, hi);
        ++r.rate_limited;
      }
    }
  return r;
}

Record design(const ExcitationSpec& spec) {
  Record rec;
  rec.Ts = spec.Ts, rec.lead_in = spec.lead_in, rec.window = spec.window;
  const int N = spec.samples(), M = spec.window;
  rec.t.resize(static_cast<std::size_t>(N));
  for (int k = 0; k < N; ++k) rec.t[k] = k * spec.Ts;
  for (std::size_t i = 0; i < spec.signals.size(); ++i) {
    const SignalSpec& s = spec.signals[i];
    SignalReport rep;
    rep.name = s.name, rep.kind = kindName(s.kind);
    std::vector<double> d(static_cast<std::size_t>(M), 0.0);
    switch (s.kind) {
      case Kind::Prbs: {
        const double lo = s.levels ? s.levels->first - s.offset : -s.amplitude;
        const double hi = s.levels ? s.levels->second - s.offset : s.amplitude;
        d = prbs(s.order, s.clock, M, lo, hi);
        const long long period = ((1LL << s.order) - 1) * s.clock;
        rep.detail = util::format(
            "register %d (period %lld samples = %.6g s, %s), bit held %d "
            "samples, band 0..%.6g Hz",
            s.order, period, period * spec.Ts,
            M % period == 0 ? util::format("%lld whole periods", M / period).c_str()
            : M < period    ? "window shorter than a period"
                            : "window not a whole number of periods",
            s.clock, s.band_high * 0.5 / spec.Ts);
        break;
      }
      case Kind::Chirp:
        d = chirp(s.f0_hz, s.f1_hz, s.sweep, s.amplitude, M, spec.Ts);
        rep.detail =
            util::format("%s sweep %.6g -> %.6g Hz over %.6g s",
                         s.sweep == Sweep::Log ? "log" : "linear", s.f0_hz, s.f1_hz, M * spec.Ts);
        break;
      case Kind::Multisine: {
        const int period = M / s.periods;
        d = multisine(s.lines, period, M, s.amplitude, s.phases, spec.seed * 0x100000001B3ULL + i);
        rep.crest_designed = crestFactor(d, 0.0);
        const double df = 1 / (period * spec.Ts);
        rep.detail = util::format(
            "%zu lines %.6g..%.6g Hz (grid %.6g Hz, %d period%s), %s phases, "
            "designed crest factor %.4g",
            s.lines.size(), s.lines.front() * df, s.lines.back() * df, df, s.periods,
            s.periods > 1 ? "s" : "", s.phases == Phases::Schroeder ? "Schroeder" : "random",
            rep.crest_designed);
        break;
      }
      case Kind::Constant:
        rep.detail = "held at the offset";
        break;
    }
    std::vector<double> x(static_cast<std::size_t>(N), s.offset);
    for (int k = 0; k < M; ++k) x[spec.lead_in + k] = s.offset + d[k];
    rep.limited = applyLimits(x, s.min, s.max, s.rate_limit * spec.Ts);
    rep.min = *std::min_element(x.begin(), x.end());
    rep.max = *std::max_element(x.begin(), x.end());
    for (std::size_t k = 1; k < x.size(); ++k)
      rep.max_rate = std::max(rep.max_rate, std::abs(x[k] - x[k - 1]) / spec.Ts);
    const std::vector<double> w(x.begin() + spec.lead_in, x.begin() + spec.lead_in + M);
    rep.crest = crestFactor(w, s.offset);
    rec.x.push_back(std::move(x));
    rec.reports.push_back(std::move(rep));
  }
  return rec;
}

}  // namespace tras::excite
