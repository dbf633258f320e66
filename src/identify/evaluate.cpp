#include <cmath>

#include "identify/simulate.hpp"

namespace tras::identify {

double fitPercent(const std::vector<double>& y, const std::vector<double>& yhat) {
  if (y.empty() || y.size() != yhat.size()) return std::nan("");
  double mean = 0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double e = 0, s = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    e += (y[i] - yhat[i]) * (y[i] - yhat[i]);
    s += (y[i] - mean) * (y[i] - mean);
  }
  if (s <= 0) return std::nan("");
  return 100.0 * (1.0 - std::sqrt(e) / std::sqrt(s));
}

model::State<double> stateFromData(const model::IntecoParams<double>& p, const Series& d,
                                   std::size_t k, int half) {
  const long n = static_cast<long>(d.size());
  const long a = std::max(0L, static_cast<long>(k) - half);
  const long b = std::min(n - 1, static_cast<long>(k) + half);
  auto rate = [&](int sig) {
    if (!d.has(sig) || b <= a) return 0.0;
    return (d.s[sig][b] - d.s[sig][a]) / (d.t[b] - d.t[a]);
  };
  auto val = [&](int sig) { return d.has(sig) ? d.s[sig][k] : 0.0; };
  return model::IntecoModel<double>::stateFrom(p, val(kAlphaH), rate(kAlphaH), val(kWh),
                                               val(kAlphaV), rate(kAlphaV), val(kWv));
}

std::vector<std::array<double, 4>> freeRun(const model::IntecoParams<double>& p, const Series& d,
                                           const model::State<double>& x0, int delay,
                                           int substeps) {
  const model::IntecoModel<double> m(p);
  std::vector<std::array<double, 4>> y(d.size());
  simulateRecord(m, x0, d, 0, d.size() - 1, delay, substeps, [&](std::size_t k, const auto& x) {
    const auto o = m.output(x);
    y[k] = {o[0], o[1], o[2], o[3]};
  });
  return y;
}

void kStepAhead(const model::IntecoParams<double>& p, const Series& d, int out, int k, int delay,
                int substeps, int stride, std::vector<double>& y, std::vector<double>& yhat) {
  const model::IntecoModel<double> m(p);
  y.clear(), yhat.clear();
  const int sig = kOutputSignals[out];
  for (std::size_t s = 0; s + k < d.size(); s += stride) {
    double pred = 0;
    simulateRecord(m, stateFromData(p, d, s), d, s, k, delay, substeps,
                   [&](std::size_t j, const auto& x) {
                     if (j == static_cast<std::size_t>(k)) pred = m.output(x)[out];
                   });
    y.push_back(d.s[sig][s + k]);
    yhat.push_back(pred);
  }
}

}  // namespace tras::identify
