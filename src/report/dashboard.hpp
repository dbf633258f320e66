#pragma once
// The campaign dashboard: one self-contained interactive HTML file per tune run
// (<run dir>/dashboard.html) — history with best-so-far, parallel coordinates, slices, cost per
// scenario, feasibility, the Pareto front (front.json) and the tuned responses — drawn as SVG by
// a small inline script from one JSON blob of the run's files. No network, no external files.
#include <cstddef>
#include <string>
#include <vector>

namespace tras::report {

/// The data the dashboard shows (tras-dashboard/1) as compact JSON text, read from a tune run
/// directory through src/results: journal, best.json, tables.json, best/ and evaluation/ runs
/// (traces downsampled to at most kDashboardTracePoints samples), front.json. Missing or
/// unreadable parts are notes ("notes" array).
std::string dashboardData(const std::string& run_dir);
inline constexpr std::size_t kDashboardTracePoints = 1000;

struct DashboardResult {
  std::string file;                ///< <run dir>/dashboard.html
  std::size_t evaluations = 0;     ///< journal rows drawn
  std::size_t front_points = 0;    ///< Pareto points (0: no front.json)
  std::size_t runs = 0;            ///< response runs embedded
  std::vector<std::string> notes;  ///< parts that were missing or unreadable
};

/// Writes <run_dir>/dashboard.html. InputError if run_dir is not a tune run directory.
DashboardResult writeDashboard(const std::string& run_dir);

}  // namespace tras::report
