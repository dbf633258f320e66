// Timing statistics on synthetic stamps: nearest-rank percentiles, period error, lateness,
// latency (only rows that have one), misses.
#include <gtest/gtest.h>

#include "rig/timing.hpp"

namespace {
using tras::results::TimingRow;
using tras::rig::statsOf;
using tras::rig::summarise;

TEST(Timing, NearestRankPercentiles) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);  // 1..100, any order
  const auto s = statsOf(v);
  EXPECT_EQ(s.n, 100u);
  EXPECT_DOUBLE_EQ(s.p50_us, 50);
  EXPECT_DOUBLE_EQ(s.p99_us, 99);
  EXPECT_DOUBLE_EQ(s.max_us, 100);
  EXPECT_DOUBLE_EQ(s.mean_us, 50.5);
  const auto one = statsOf({7.5});
  EXPECT_DOUBLE_EQ(one.p50_us, 7.5);
  EXPECT_DOUBLE_EQ(one.p99_us, 7.5);
  const auto none = statsOf({});
  EXPECT_EQ(none.n, 0u);
  EXPECT_EQ(none.max_us, 0);
}

TEST(Timing, SummaryOfSyntheticStamps) {
  // 10 ms periods; wake-ups late by 0, 20, 0, 100, 0 us; latency on all but the miss.
  const std::int64_t T = 10'000'000;
  const std::int64_t late_ns[5] = {0, 20'000, 0, 100'000, 0};
  std::vector<TimingRow> rows;
  for (int k = 0; k < 5; ++k) {
    TimingRow r;
    r.k = static_cast<std::uint32_t>(k);
    r.scheduled_ns = 1'000'000'000 + k * T;
    r.wake_ns = r.scheduled_ns + late_ns[k];
    r.compute_ns = 5'000;
    r.miss = k == 3;
    r.latency_ns = r.miss ? -1 : 60'000 + 10'000 * k;
    rows.push_back(r);
  }
  const auto t = summarise(rows, 0.01);
  EXPECT_EQ(t.misses, 1u);
  // Period errors: |20|, |-20|, |100|, |-100| us.
  EXPECT_EQ(t.period_error.n, 4u);
  EXPECT_NEAR(t.period_error.p50_us, 20, 1e-9);
  EXPECT_NEAR(t.period_error.max_us, 100, 1e-9);
  EXPECT_NEAR(t.wake_late.max_us, 100, 1e-9);
  EXPECT_NEAR(t.wake_late.p50_us, 0, 1e-9);
  EXPECT_EQ(t.latency.n, 4u);  // the miss has none
  EXPECT_NEAR(t.latency.p50_us, 70, 1e-9);
  EXPECT_NEAR(t.latency.max_us, 100, 1e-9);
  EXPECT_NEAR(t.compute.mean_us, 5, 1e-9);
}

}  // namespace
