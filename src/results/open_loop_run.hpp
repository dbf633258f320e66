#pragma once
// An open-loop run directory (tras simulate of an `input:` scenario): traces.csv, summary.json,
// inputs/ and manifest.json.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/open_loop.hpp"

namespace tras::results {

struct Range {
  double min = 1e300, max = -1e300, final_value = 0;
  void add(double v);
};

/// summary.json: the run's settings and the ranges of its outputs.
struct OpenLoopSummary {
  std::string scenario, model, model_file, integrator;
  int substeps = 1;
  double Ts = 0, duration = 0;
  std::size_t samples = 0;
  bool failed = false;
  std::string failure;
  Range alpha_h, alpha_v, w_h, w_v;  ///< rad, rad, rpm, rpm
  std::array<int, 4> samples_at_limit{};
  double wall_time_s = 0;
};
/// Names of the four limits (summary.json "samples_at_limit").
extern const std::array<const char*, 4> kLimitNames;

/// traces.csv of an open-loop trace (kOpenLoopTraceColumns).
void writeOpenLoopTraces(const std::filesystem::path& file, const sim::Trace& tr);

/// Fills the ranges and counts of `s` from the trace, writes dir/{traces.csv, summary.json},
/// copies `inputs` (role, path) into dir/inputs/ and writes the manifest (simulate-open-loop).
OpenLoopSummary writeOpenLoopRun(const std::filesystem::path& dir, OpenLoopSummary s,
                                 const sim::Trace& tr,
                                 const std::vector<std::pair<std::string, std::string>>& inputs);

/// summary.json of an open-loop run; InputError naming the file and key on a defect.
OpenLoopSummary readOpenLoopSummary(const std::filesystem::path& dir);

}  // namespace tras::results
