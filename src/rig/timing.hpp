#pragma once
// Timing statistics of a real-time run from its per-sample stamps (results::TimingRow):
// period error, wake-up lateness, latency, compute time (p50 / p99 / max, nearest rank).
#include <vector>

#include "results/rig_run.hpp"

namespace tras::rig {

/// p50 / p99 / max / mean of `us` (microseconds; order irrelevant); all zero when empty.
results::TimingStats statsOf(std::vector<double> us);

/// The four statistics of a run's rows: period error |wake_k - wake_{k-1} - Ts| (k >= 1),
/// wake-up lateness (wake - scheduled), latency (rows with latency_ns >= 0), compute time.
struct RunTiming {
  results::TimingStats period_error, wake_late, latency, compute;
  unsigned misses = 0;
};
RunTiming summarise(const std::vector<results::TimingRow>& rows, double Ts);

}  // namespace tras::rig
