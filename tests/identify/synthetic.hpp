#pragma once
// Synthetic identification data from the `inteco` model (the library's RK4 step and end-stop
// projection): a PD loop on the measured azimuth plus multisine excitation on both rotors,
// a transport delay, encoder quantisation (4096 counts per turn), tachometer steps of 4.7 rpm
// and white noise. The recorded input is the controller's command (before the delay).
#include <cmath>
#include <cstdint>
#include <numbers>

#include "identify/series.hpp"
#include "model/inteco.hpp"
#include "sim/integrators.hpp"

namespace tras::identify::test {

struct SynthOptions {
  double duration = 30, Ts = 0.01;
  int delay = 1;                               ///< samples, on u_h (and on u_v unless delay_v >= 0)
  int delay_v = -1;                            ///< samples on u_v; < 0: the same as `delay`
  double angle_noise = 2e-4, rpm_noise = 3.0;  ///< white noise std (rad, rpm)
  std::uint64_t seed = 12345;
};

/// Deterministic Gaussian numbers (64-bit LCG + Box-Muller), identical on every platform.
class Gauss {
 public:
  explicit Gauss(std::uint64_t s) : s_(s) {}
  double operator()() {
    const double u1 = (next() + 0.5) / 9007199254740992.0, u2 = (next() + 0.5) / 9007199254740992.0;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
  }

 private:
  double next() {
    s_ = s_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s_ >> 11);
  }
  std::uint64_t s_;
};

inline Series makeSynthetic(const model::IntecoParams<double>& truth, const SynthOptions& o) {
  const model::IntecoModel<double> m(truth);
  const int N = static_cast<int>(std::lround(o.duration / o.Ts)) + 1;
  Series s;
  s.file = "synthetic";
  s.Ts = o.Ts;
  for (auto& v : s.s) v.resize(N);
  s.t.resize(N);
  Gauss g(o.seed);
  const double q = 2 * std::numbers::pi / 4096, qr = 4.7;
  model::State<double> x = m.stateFrom(0, 0, 0, -0.49, 0, 0);
  std::vector<model::Input<double>> cmd(N);
  const double tau = 2 * std::numbers::pi;
  for (int k = 0; k < N; ++k) {
    const double t = k * o.Ts;
    s.t[k] = t;
    const auto y = m.output(x);
    s.s[kAlphaH][k] = std::round((y[0] + o.angle_noise * g()) / q) * q;
    s.s[kAlphaV][k] = std::round((y[1] + o.angle_noise * g()) / q) * q;
    s.s[kWh][k] = std::round((y[2] + o.rpm_noise * g()) / qr) * qr;
    s.s[kWv][k] = std::round((y[3] + o.rpm_noise * g()) / qr) * qr;
    // PD on the measured azimuth (rate by a 10-sample difference) keeps it off its stops.
    const int kb = std::max(0, k - 10);
    const double rate = k > 0 ? (s.s[kAlphaH][k] - s.s[kAlphaH][kb]) / ((k - kb) * o.Ts) : 0.0;
    double uh = -0.02 + 0.25 * std::sin(tau * 0.13 * t) + 0.15 * std::sin(tau * 0.37 * t + 1) +
                0.1 * std::sin(tau * 0.9 * t + 2) - 0.3 * s.s[kAlphaH][k] - 0.3 * rate;
    double uv = 0.28 + 0.1 * std::sin(tau * 0.07 * t) + 0.06 * std::sin(tau * 0.23 * t + 0.5) +
                0.06 * std::sin(tau * 0.61 * t + 1) + 0.04 * std::sin(tau * 1.3 * t + 2);
    uh = std::clamp(uh, -0.8, 0.8), uv = std::clamp(uv, -0.5, 1.0);
    s.s[kUh][k] = uh, s.s[kUv][k] = uv;
    cmd[k] = model::Input<double>(uh, uv);
    const int dv = o.delay_v >= 0 ? o.delay_v : o.delay;
    const model::Input<double> u(cmd[std::max(0, k - o.delay)][0], cmd[std::max(0, k - dv)][1]);
    sim::rk4Step(m, x, u, o.Ts);
    m.project(x);
  }
  return s;
}

}  // namespace tras::identify::test
