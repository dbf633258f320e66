#pragma once
// A real-time rehearsal run directory (`tras rig`: kind "rig"; `tras plant`: kind "plant"):
// rig.json (summary: real-time settings, timing statistics, misses, stop reason), timing.csv
// (per-sample wake-up, period, latency, compute time, miss), traces.csv (the closed-loop
// columns that side knows, same names), inputs/ and manifest.json.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tras::results {

inline constexpr std::string_view kRigFormat = "tras-rig/1";  ///< rig.json

/// p50 / p99 / max (nearest rank) of a per-sample quantity, microseconds; n = samples used.
struct TimingStats {
  double p50_us = 0, p99_us = 0, max_us = 0, mean_us = 0;
  std::size_t n = 0;
};

/// One sample's timing (ns, CLOCK_MONOTONIC). Latency: plant's sending of the measurement ->
/// the command received (plant) or sent (rig); -1 when there was none.
struct TimingRow {
  std::uint32_t k = 0;
  std::int64_t scheduled_ns = 0, wake_ns = 0, latency_ns = -1, compute_ns = 0;
  bool miss = false;
};

/// rig.json.
struct RigSummary {
  std::string role;  ///< "rig" | "plant"
  std::string scenario, gain_file, controller_kind;
  double Ts = 0;
  std::uint32_t samples_planned = 0, samples_run = 0;
  std::string stop_reason, stop_detail;  ///< protocol reason name ("finished", "timeout", ...)
  bool sched_fifo = false, mlockall = false;
  int priority = 0;
  std::string realtime_note;
  TimingStats period_error;  ///< |actual period - Ts| between consecutive wake-ups
  TimingStats wake_late;     ///< wake-up - scheduled time
  TimingStats latency;       ///< see TimingRow
  TimingStats compute;       ///< controller step (rig) / integration (plant)
  std::uint32_t misses = 0;  ///< samples whose datagram did not arrive within its period
  std::uint32_t lost = 0, late = 0, bad_datagrams = 0;
  std::array<double, 2> final_command{0, 0};  ///< the last command sent (rig) / applied (plant)
  std::uint32_t stop_datagrams_sent = 0;
};

/// timing.csv columns.
inline constexpr std::array<std::string_view, 7> kTimingColumns = {
    "k", "t_s", "wake_late_us", "period_us", "latency_us", "compute_us", "miss"};

/// Writes dir/rig.json.
void writeRigSummary(const std::filesystem::path& dir, const RigSummary& s);
/// Reads dir/rig.json; InputError naming the file and key on a defect.
RigSummary readRigSummary(const std::filesystem::path& dir);
/// Writes dir/timing.csv (t_s relative to the first scheduled time; period of row 0 empty).
void writeTimingCsv(const std::filesystem::path& dir, const std::vector<TimingRow>& rows);
/// A CSV of named columns (each of equal length), %.10g; the rig's and plant's traces.csv.
void writeColumnsCsv(const std::filesystem::path& file, const std::vector<std::string>& names,
                     const std::vector<std::vector<double>>& columns);

}  // namespace tras::results
