#include "tuners/pareto.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tras::tuners {

bool dominates(const Objectives& a, const Objectives& b) {
  bool strictly = false;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    if (a[k] > b[k]) return false;
    strictly |= a[k] < b[k];
  }
  return strictly;
}

std::vector<std::size_t> nonDominated(const std::vector<Objectives>& f) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (std::all_of(f[i].begin(), f[i].end(), [](double v) { return std::isfinite(v); }))
      idx.push_back(i);
  std::stable_sort(idx.begin(), idx.end(),
                   [&f](std::size_t a, std::size_t b) { return f[a] < f[b]; });
  std::vector<std::size_t> out;
  for (std::size_t i : idx) {
    if (!out.empty() && f[out.back()] == f[i]) continue;  // equal vector: keep the first
    // Sorted lexicographically: only an earlier vector can dominate a later one.
    bool dominated = false;
    for (std::size_t j : out)
      if (dominates(f[j], f[i])) {
        dominated = true;
        break;
      }
    if (!dominated) out.push_back(i);
  }
  return out;
}

std::size_t pickPoint(const std::vector<Objectives>& front, const std::vector<double>& weights) {
  if (front.empty()) return 0;
  const std::size_t m = front[0].size();
  if (!weights.empty() && weights.size() != m)
    throw std::invalid_argument("pick: " + std::to_string(weights.size()) + " weights for " +
                                std::to_string(m) + " objectives");
  std::vector<double> lo(m, std::numeric_limits<double>::infinity()), hi(m, -lo[0]);
  for (const auto& f : front)
    for (std::size_t k = 0; k < m; ++k)
      lo[k] = std::min(lo[k], f[k]), hi[k] = std::max(hi[k], f[k]);
  std::size_t best = 0;
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < front.size(); ++i) {
    double score = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const double n = hi[k] > lo[k] ? (front[i][k] - lo[k]) / (hi[k] - lo[k]) : 0.0;
      score += weights.empty() ? n * n : weights[k] * n;
    }
    if (score < best_score) best = i, best_score = score;
  }
  return best;
}

double igd(const std::vector<Objectives>& front, const std::vector<Objectives>& reference) {
  if (front.empty()) return std::numeric_limits<double>::infinity();
  double sum = 0;
  for (const auto& r : reference) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& f : front) {
      double s = 0;
      for (std::size_t k = 0; k < r.size(); ++k) s += (f[k] - r[k]) * (f[k] - r[k]);
      d = std::min(d, s);
    }
    sum += std::sqrt(d);
  }
  return reference.empty() ? 0 : sum / static_cast<double>(reference.size());
}

}  // namespace tras::tuners
