#include "rig/timing.hpp"

#include <algorithm>
#include <cmath>

namespace tras::rig {

results::TimingStats statsOf(std::vector<double> us) {
  results::TimingStats s;
  s.n = us.size();
  if (us.empty()) return s;
  std::sort(us.begin(), us.end());
  // Nearest rank: the smallest value with at least p of the samples at or below it.
  auto rank = [&](double p) {
    const auto r = static_cast<std::size_t>(std::ceil(p * static_cast<double>(us.size())));
    return us[std::min(us.size(), std::max<std::size_t>(r, 1)) - 1];
  };
  s.p50_us = rank(0.50);
  s.p99_us = rank(0.99);
  s.max_us = us.back();
  double sum = 0;
  for (double v : us) sum += v;
  s.mean_us = sum / static_cast<double>(us.size());
  return s;
}

RunTiming summarise(const std::vector<results::TimingRow>& rows, double Ts) {
  std::vector<double> period, late, latency, compute;
  RunTiming t;
  const double ts_us = Ts * 1e6;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const results::TimingRow& r = rows[i];
    if (i > 0)
      period.push_back(
          std::abs(1e-3 * static_cast<double>(r.wake_ns - rows[i - 1].wake_ns) - ts_us));
    late.push_back(1e-3 * static_cast<double>(r.wake_ns - r.scheduled_ns));
    if (r.latency_ns >= 0) latency.push_back(1e-3 * static_cast<double>(r.latency_ns));
    compute.push_back(1e-3 * static_cast<double>(r.compute_ns));
    if (r.miss) ++t.misses;
  }
  t.period_error = statsOf(std::move(period));
  t.wake_late = statsOf(std::move(late));
  t.latency = statsOf(std::move(latency));
  t.compute = statsOf(std::move(compute));
  return t;
}

}  // namespace tras::rig
