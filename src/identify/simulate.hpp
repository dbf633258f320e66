#pragma once
// Simulation of the `inteco` model along a recorded input (any scalar type), and the fit
// measures of the report: fit %, free-run and k-step-ahead predictions.
#include <array>
#include <vector>

#include "identify/params.hpp"
#include "identify/series.hpp"
#include "sim/integrators.hpp"

namespace tras::identify {

/// Transport delays of the two inputs (samples): u_h reaches the tail rotor `h` samples late,
/// u_v the main rotor `v` samples late.
struct Delays {
  int h = 0, v = 0;
  bool operator==(const Delays&) const = default;
};

/// The recorded input at sample k, each input delayed by its own delay (held before 0).
inline model::Input<double> inputAt(const Series& d, long k, Delays delay) {
  const long n = static_cast<long>(d.size());
  auto at = [&](int sig, int dl) {
    if (!d.has(sig)) return 0.0;
    long j = k - dl;
    j = j < 0 ? 0 : (j >= n ? n - 1 : j);
    return d.s[sig][j];
  };
  return model::Input<double>(at(kUh, delay.h), at(kUv, delay.v));
}

/// Simulates from state x at sample `start` over `steps` samples; f(k, x) sees the state at
/// sample start + k for k = 0..steps. The input is held over each sample (zero-order hold).
/// Integration: the simulator's RK4 (sim::fixedSteps) WITH the end-stop and rotor-bound
/// projection after each substep (sim::ProjectLimits), so that the fitted plant is the plant of
/// `tras simulate` and of tuning (replay.yaml reproduces the fit also at a stop). The clamp is
/// not smooth: on a ceres::Jet it sets the value and zeroes the derivative part (a state held at
/// a stop does not move with the parameters), so the cost stays continuous with a kink where a
/// trajectory starts to touch a stop, the same kind of kink the derivative's gates already have.
template <class T, class F>
void simulateRecord(const model::IntecoModel<T>& m, model::State<T> x, const Series& d,
                    std::size_t start, std::size_t steps, Delays delay, int substeps, F&& f) {
  const double h = d.Ts / substeps;
  for (std::size_t k = 0;; ++k) {
    f(k, x);
    if (k == steps) break;
    const model::Input<double> ud = inputAt(d, static_cast<long>(start + k), delay);
    const model::Input<T> u{T(ud[0]), T(ud[1])};
    sim::fixedSteps(sim::Method::Rk4, m, x, u, h, substeps, sim::ProjectLimits{});
  }
}

/// 100 (1 - ||y - yhat|| / ||y - mean(y)||).
double fitPercent(const std::vector<double>& y, const std::vector<double>& yhat);
/// A state at sample k from the data: measured angles and speeds, rates by central differences
/// over +-`half` samples (unmeasured signals are 0).
model::State<double> stateFromData(const model::IntecoParams<double>& p, const Series& d,
                                   std::size_t k, int half = 5);
/// The same from samples up to k only (no look-ahead): rates from a least-squares parabola
/// through the last `past` + 1 samples, evaluated at k (the k-step predictions' start states).
model::State<double> causalStateFromData(const model::IntecoParams<double>& p, const Series& d,
                                         std::size_t k, int past = 10);
/// Free-run outputs (a_h, a_v, w_h, w_v) over the whole record from x0.
std::vector<std::array<double, 4>> freeRun(const model::IntecoParams<double>& p, const Series& d,
                                           const model::State<double>& x0, Delays delay,
                                           int substeps);
/// k-step-ahead predictions of all four outputs for several horizons (samples): for every start
/// s >= `first` (stride `stride`), one simulation of max(k) samples from causalStateFromData(s);
/// pred[h][i] is the prediction of sample target[h][i] = s + k[h].
struct KStep {
  std::vector<int> k;
  std::vector<std::vector<std::size_t>> target;
  std::vector<std::vector<std::array<double, 4>>> pred;
};
KStep kStepAhead(const model::IntecoParams<double>& p, const Series& d, const std::vector<int>& k,
                 Delays delay, int substeps, int stride, std::size_t first = 0);
/// fit % of output j (0..3) of k-step horizon h.
double kStepFit(const KStep& ks, const Series& d, std::size_t h, int j);

}  // namespace tras::identify
