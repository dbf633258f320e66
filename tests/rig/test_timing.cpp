// Timing statistics on synthetic stamps: nearest-rank percentiles, period error, lateness,
// latency (only rows that have one), misses.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rig/timing.hpp"
#include "util/error.hpp"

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

namespace {
namespace fs = std::filesystem;

TEST(RigFiles, SummaryRoundTripsAndTimingCsvHasItsColumns) {
  const fs::path d = fs::temp_directory_path() / ("rig_files_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  tras::results::RigSummary s;
  s.role = "rig", s.scenario = "sc", s.gain_file = "g.json", s.controller_kind = "dilqrc";
  s.Ts = 0.01, s.samples_planned = 301, s.samples_run = 120;
  s.stop_reason = "timeout", s.stop_detail = "no measurement";
  s.sched_fifo = true, s.priority = 80, s.realtime_note = "";
  s.period_error = {1.5, 9.5, 20.25, 2.0, 119};
  s.latency = {100, 200, 300, 110, 120};
  s.misses = 3, s.lost = 3, s.late = 1, s.stop_datagrams_sent = 3;
  tras::results::writeRigSummary(d, s);
  const auto r = tras::results::readRigSummary(d);
  EXPECT_EQ(r.role, "rig");
  EXPECT_EQ(r.stop_reason, "timeout");
  EXPECT_EQ(r.samples_run, 120u);
  EXPECT_TRUE(r.sched_fifo);
  EXPECT_EQ(r.period_error.p99_us, 9.5);
  EXPECT_EQ(r.period_error.n, 119u);
  EXPECT_EQ(r.latency.max_us, 300);
  EXPECT_EQ(r.misses, 3u);
  EXPECT_EQ(r.final_command[0], 0.0);
  std::vector<TimingRow> rows(2);
  rows[0].scheduled_ns = 1000, rows[0].wake_ns = 1000, rows[0].latency_ns = 5000;
  rows[1].k = 1, rows[1].scheduled_ns = 10'001'000, rows[1].wake_ns = 10'003'000;
  rows[1].miss = true;
  tras::results::writeTimingCsv(d, rows);
  std::ifstream f(d / "timing.csv");
  std::string header, r0, r1;
  std::getline(f, header), std::getline(f, r0), std::getline(f, r1);
  EXPECT_EQ(header, "k,t_s,wake_late_us,period_us,latency_us,compute_us,miss");
  EXPECT_EQ(r1.substr(0, 17), "1,0.010000,2.000,");  // 2 us late, then the 10002 us period
  EXPECT_EQ(r1.back(), '1');                         // a miss, no latency
  // A summary of another format is refused naming the key.
  std::ofstream(d / "rig.json") << "{\"format\": \"tras-rig/2\"}";
  EXPECT_THROW(tras::results::readRigSummary(d), tras::InputError);
  fs::remove_all(d);
}

}  // namespace
