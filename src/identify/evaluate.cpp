#include <algorithm>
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

model::State<double> causalStateFromData(const model::IntecoParams<double>& p, const Series& d,
                                         std::size_t k, int past) {
  const long a = std::max(0L, static_cast<long>(k) - past);
  const long kk = static_cast<long>(k);
  // Least-squares parabola y = c0 + c1 tau + c2 tau^2 (tau = t - t_k) through samples a..k;
  // its slope at tau = 0 is c1. Fewer than 3 samples: the one-sided difference.
  auto rate = [&](int sig) {
    if (!d.has(sig) || kk - a < 1) return 0.0;
    if (kk - a < 2) return (d.s[sig][kk] - d.s[sig][a]) / (d.t[kk] - d.t[a]);
    double S[5] = {0, 0, 0, 0, 0}, B[3] = {0, 0, 0};
    for (long j = a; j <= kk; ++j) {
      const double tau = d.t[j] - d.t[kk], y = d.s[sig][j];
      double pw = 1;
      for (int e = 0; e < 5; ++e) {
        S[e] += pw;
        if (e < 3) B[e] += pw * y;
        pw *= tau;
      }
    }
    // Normal equations [S0 S1 S2; S1 S2 S3; S2 S3 S4] c = B, solved by Cramer's rule for c1.
    auto det3 = [](double a11, double a12, double a13, double a21, double a22, double a23,
                   double a31, double a32, double a33) {
      return a11 * (a22 * a33 - a23 * a32) - a12 * (a21 * a33 - a23 * a31) +
             a13 * (a21 * a32 - a22 * a31);
    };
    const double D = det3(S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4]);
    const double D1 = det3(S[0], B[0], S[2], S[1], B[1], S[3], S[2], B[2], S[4]);
    return D != 0 ? D1 / D : 0.0;
  };
  auto val = [&](int sig) { return d.has(sig) ? d.s[sig][k] : 0.0; };
  return model::IntecoModel<double>::stateFrom(p, val(kAlphaH), rate(kAlphaH), val(kWh),
                                               val(kAlphaV), rate(kAlphaV), val(kWv));
}

std::vector<std::array<double, 4>> freeRun(const model::IntecoParams<double>& p, const Series& d,
                                           const model::State<double>& x0, Delays delay,
                                           int substeps) {
  const model::IntecoModel<double> m(p);
  std::vector<std::array<double, 4>> y(d.size());
  simulateRecord(m, x0, d, 0, d.size() - 1, delay, substeps, [&](std::size_t k, const auto& x) {
    const auto o = m.output(x);
    y[k] = {o[0], o[1], o[2], o[3]};
  });
  return y;
}

KStep kStepAhead(const model::IntecoParams<double>& p, const Series& d, const std::vector<int>& k,
                 Delays delay, int substeps, int stride, std::size_t first) {
  const model::IntecoModel<double> m(p);
  KStep ks;
  ks.k = k;
  ks.target.resize(k.size());
  ks.pred.resize(k.size());
  int kmax = 0;
  for (int h : k) kmax = std::max(kmax, h);
  if (kmax < 1) return ks;
  for (std::size_t s = first; s + 1 < d.size();
       s += static_cast<std::size_t>(std::max(1, stride))) {
    const std::size_t steps =
        std::min<std::size_t>(static_cast<std::size_t>(kmax), d.size() - 1 - s);
    simulateRecord(m, causalStateFromData(p, d, s), d, s, steps, delay, substeps,
                   [&](std::size_t j, const auto& x) {
                     for (std::size_t h = 0; h < k.size(); ++h)
                       if (j == static_cast<std::size_t>(k[h])) {
                         const auto o = m.output(x);
                         ks.target[h].push_back(s + j);
                         ks.pred[h].push_back({o[0], o[1], o[2], o[3]});
                       }
                   });
  }
  return ks;
}

double kStepFit(const KStep& ks, const Series& d, std::size_t h, int j) {
  const int sig = kOutputSignals[j];
  if (!d.has(sig) || h >= ks.k.size()) return std::nan("");
  std::vector<double> y, yh;
  for (std::size_t i = 0; i < ks.target[h].size(); ++i)
    y.push_back(d.s[sig][ks.target[h][i]]), yh.push_back(ks.pred[h][i][j]);
  return fitPercent(y, yh);
}

}  // namespace tras::identify
