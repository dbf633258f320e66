// The initial state of a free run from a short lead-in (Ceres, automatic differentiation over
// the six states only; parameters fixed): its own translation unit, as every Ceres cost.
#include <ceres/ceres.h>

#include <cmath>

#include "identify/dynamic_fit.hpp"

namespace tras::identify {
namespace {

double stdev(const std::vector<double>& v, std::size_t a, std::size_t b) {
  double m = 0, q = 0;
  for (std::size_t k = a; k < b; ++k) m += v[k];
  m /= static_cast<double>(b - a);
  for (std::size_t k = a; k < b; ++k) q += (v[k] - m) * (v[k] - m);
  return std::sqrt(q / static_cast<double>(b - a));
}

struct LeadIn {
  const model::IntecoParams<double>* p;
  const Series* d;
  std::size_t start, n;
  Delays delay;
  int substeps;
  std::array<double, 4> w;

  template <class T>
  bool operator()(const T* x0, T* r) const {
    const model::IntecoModel<T> m(p->template cast<T>());
    model::State<T> x;
    for (int i = 0; i < 6; ++i) x[i] = x0[i];
    int ri = 0;
    simulateRecord(m, x, *d, start, n, delay, substeps,
                   [&](std::size_t k, const model::State<T>& xk) {
                     const model::Output<T> y = m.output(xk);
                     for (int j = 0; j < 4; ++j)
                       if (w[j] > 0) r[ri++] = w[j] * (y[j] - d->s[kOutputSignals[j]][start + k]);
                   });
    return true;
  }
};

}  // namespace

model::State<double> estimateInitialState(const model::IntecoParams<double>& p, const Series& d,
                                          std::size_t start, std::size_t n, Delays delay,
                                          int substeps, const std::array<double, 4>& weights) {
  const model::State<double> guess = stateFromData(p, d, start);
  if (start >= d.size()) return guess;
  n = std::min(n, d.size() - 1 - start);
  if (n < 3) return guess;
  std::array<double, 4> w{};
  int nout = 0;
  for (int j = 0; j < 4; ++j) {
    const int sig = kOutputSignals[j];
    if (!d.has(sig) || !(weights[j] > 0)) continue;
    // Residuals relative to each output's spread over the lead-in (a floor for a flat one).
    const double s = std::max(stdev(d.s[sig], start, start + n + 1), j < 2 ? 1e-3 : 1.0);
    w[j] = weights[j] / s;
    ++nout;
  }
  if (nout == 0) return guess;
  std::array<double, 6> x{};
  for (int i = 0; i < 6; ++i) x[i] = guess[i];
  ceres::Problem problem;
  auto* cost = new LeadIn{&p, &d, start, n, delay, std::max(1, substeps), w};
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LeadIn, ceres::DYNAMIC, 6>(
                               cost, static_cast<int>(n + 1) * nout),
                           nullptr, x.data());
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 50;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  model::State<double> out;
  for (int i = 0; i < 6; ++i) out[i] = std::isfinite(x[i]) ? x[i] : guess[i];
  return sum.final_cost <= sum.initial_cost ? out : guess;
}

}  // namespace tras::identify
