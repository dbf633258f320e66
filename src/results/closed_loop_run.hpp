#pragma once
// A closed-loop run directory (tras simulate with --controller, the best/ and evaluation/
// runs of a campaign): traces.csv, metrics.json, metrics.csv, inputs/ and manifest.json.
#include <array>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "metrics/metrics.hpp"
#include "results/manifest.hpp"
#include "sim/closed_loop.hpp"

namespace tras::results {

/// What metrics.json records besides the traces.
struct ClosedLoopRecord {
  std::string scenario, controller, model;
  std::string controller_kind;  ///< "dilqrc" | "ccpidc"
  bool failed = false;
  std::string failure;
  double penalty = 0;
  double settling_band = 0.05;
  bool settling_measured_final = false;  ///< else around the reference
  metrics::PlaneMetrics horizontal, vertical;
  double wall_time_s = 0;
  /// Per plane the IAE of an output that never moved (results/verdict.hpp): written from the
  /// trace as each plane's `iae_standing_still`; NaN when read from a file without it.
  std::array<double, 2> still_iae{std::nan(""), std::nan("")};
};

/// Every metric of a plane, named as in metrics.csv (and cost_st_plus_ov).
nlohmann::json metricsJson(const metrics::PlaneMetrics& m);
/// A metric by its metrics.json name (rise_time_s, settling_time_s, overshoot_pct, iae, ...);
/// NaN for an unknown name.
double metricValue(const metrics::PlaneMetrics& m, std::string_view name);

/// traces.csv of a closed-loop trace (kClosedLoopTraceColumns).
void writeClosedLoopTraces(const std::filesystem::path& file, const sim::ClosedLoopTrace& tr);

/// Writes dir/{traces.csv, metrics.json, metrics.csv}, copies `inputs` (role, path) into
/// dir/inputs/ and writes the manifest (simulate-closed-loop).
void writeClosedLoopRun(const std::filesystem::path& dir, const ClosedLoopRecord& rec,
                        const sim::ClosedLoopTrace& tr,
                        const std::vector<std::pair<std::string, std::string>>& inputs);

/// metrics.json of a closed-loop run; InputError naming the file and key on a defect.
ClosedLoopRecord readClosedLoopRecord(const std::filesystem::path& dir);

}  // namespace tras::results
