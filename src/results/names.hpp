#pragma once
// The names of a run directory's files, their columns and their keys (tras-run/1), in one
// place: writers and readers in every room spell them through these constants.
#include <array>
#include <string>
#include <string_view>

namespace tras::results {

/// Format tags.
inline constexpr std::string_view kRunFormat = "tras-run/1";          ///< manifest.json
inline constexpr std::string_view kJournalFormat = "tras-journal/1";  ///< journal.jsonl header
inline constexpr std::string_view kTablesFormat = "tras-tables/1";    ///< tables.json
inline constexpr std::string_view kIdentificationFormat = "tras-identification/1";

/// File and folder names.
namespace file {
inline constexpr const char* kManifest = "manifest.json";
inline constexpr const char* kInputs = "inputs";  ///< copies of the input files
inline constexpr const char* kTraces = "traces.csv";
inline constexpr const char* kMetricsJson = "metrics.json";
inline constexpr const char* kMetricsCsv = "metrics.csv";
inline constexpr const char* kSummary = "summary.json";  ///< open-loop summary
inline constexpr const char* kJournal = "journal.jsonl";
inline constexpr const char* kHistory = "history.csv";
inline constexpr const char* kBest = "best.json";
inline constexpr const char* kBestController = "best_controller.yaml";
inline constexpr const char* kBestDesign = "best_design.yaml";
inline constexpr const char* kFront = "front.json";  ///< multi-objective runs (results/front.hpp)
inline constexpr const char* kFrontCsv = "front.csv";
inline constexpr const char* kBestRuns = "best";  ///< best/<scenario stem>/ closed-loop runs
inline constexpr const char* kAnalysis = "analysis.json";
inline constexpr const char* kAnalysisDir = "analysis";          ///< a tune run's design analysis
inline constexpr const char* kFreqRespSuffix = "_freqresp.csv";  ///< <plane>_freqresp.csv
inline constexpr const char* kEvaluation = "evaluation";         ///< evaluation/<scenario>/<label>/
inline constexpr const char* kObserver = "observer";    ///< evaluation/observer/{fast,slow}
inline constexpr const char* kBaselines = "baselines";  ///< baselines/<campaign>/run/
inline constexpr const char* kTablesJson = "tables.json";
inline constexpr const char* kTablesMd = "tables.md";
inline constexpr const char* kRequirements = "requirements.json";  ///< the tuned controller's
inline constexpr const char* kRobustJson = "robust.json";          ///< robust spread (engine)
inline constexpr const char* kIdentification = "identification.json";
inline constexpr const char* kFitEstimation = "fit_estimation.csv";
inline constexpr const char* kFitValidation = "fit_validation.csv";
inline constexpr const char* kFitEstimationFree = "fit_estimation_free_run.csv";
inline constexpr const char* kKStepEstimation = "kstep_estimation.csv";
inline constexpr const char* kKStepValidation = "kstep_validation.csv";
inline constexpr const char* kUncertainty = "uncertainty.yaml";  ///< tras-uncertainty/1
inline constexpr const char* kStaticFit = "static_fit.csv";
inline constexpr const char* kModel = "model.yaml";  ///< the identified model
inline constexpr const char* kReplay = "replay.yaml";
inline constexpr const char* kReplayInputs = "replay_inputs.csv";
inline constexpr const char* kCompareCsv = "table.csv";
inline constexpr const char* kCompareMd = "table.md";
inline constexpr const char* kCompareRuns = "runs";
inline constexpr const char* kRigJson = "rig.json";    ///< tras rig / tras plant summary
inline constexpr const char* kTiming = "timing.csv";   ///< per-sample timing of a rig/plant run
inline constexpr const char* kReportMd = "report.md";  ///< written by tras report, not listed
inline constexpr const char* kReportHtml = "report.html";
inline constexpr const char* kDashboardHtml = "dashboard.html";  ///< tune runs, tras report
inline constexpr const char* kFigures = "figures";
}  // namespace file

/// traces.csv of a closed-loop run: time, references, the angle the controller sees, the
/// measured outputs, plant states, u (unsaturated, saturated, at the plant), observer states,
/// integrator states, active-limit bits.
inline constexpr std::array<std::string_view, 30> kClosedLoopTraceColumns = {
    "t",       "r_h",     "r_v",   "alpha_h", "alpha_v", "alpha_h_meas", "alpha_v_meas",
    "w_h_rpm", "w_v_rpm", "x1",    "x2",      "x3",      "x4",           "x5",
    "x6",      "u_h",     "u_v",   "u_h_sat", "u_v_sat", "u_h_plant",    "u_v_plant",
    "xhat1",   "xhat2",   "xhat3", "xhat4",   "xhat5",   "xhat6",        "xa_h",
    "xa_v",    "limits"};
/// traces.csv of an open-loop run.
inline constexpr std::array<std::string_view, 14> kOpenLoopTraceColumns = {
    "t",  "u_h", "u_v", "alpha_h", "alpha_v", "w_h_rpm", "w_v_rpm",
    "x1", "x2",  "x3",  "x4",      "x5",      "x6",      "limits"};
/// metrics.csv: one row per plane.
inline constexpr std::array<std::string_view, 12> kMetricsCsvColumns = {
    "plane", "rise_time_s", "settling_time_s", "overshoot_pct", "iae",    "ise", "itae",
    "iac",   "tv",          "u_max",           "sat_fraction",  "settled"};
/// history.csv: the best cost per tuner iteration.
inline constexpr std::array<std::string_view, 5> kHistoryColumns = {
    "phase", "iteration", "evaluations", "batch_best", "best_cost"};
/// <plane>_freqresp.csv of a design analysis.
inline constexpr std::array<std::string_view, 5> kFreqRespColumns = {
    "w_rad_s", "loop_mag_db", "loop_phase_deg", "closed_loop_mag_db", "closed_loop_phase_deg"};
/// static_fit.csv of an identification.
inline constexpr std::array<std::string_view, 5> kStaticFitColumns = {
    "characteristic", "x", "measured", "fitted", "paper"};
/// replay_inputs.csv.
inline constexpr std::array<std::string_view, 3> kReplayColumns = {"t", "u_h", "u_v"};
/// fit_*.csv: "t" then per fitted output <y>_meas, <y>_sim, <y>_res.
inline constexpr std::string_view kFitTime = "t";
inline constexpr std::string_view kMeasSuffix = "_meas", kSimSuffix = "_sim", kResSuffix = "_res";
/// Output names of the identification (fit_*.csv, identification.json "fit").
inline constexpr std::array<const char*, 4> kOutputNames = {"alpha_h", "alpha_v", "w_h_rpm",
                                                            "w_v_rpm"};
/// Plane names as used in metrics, analysis and tables.
inline constexpr std::array<const char*, 2> kPlaneNames = {"horizontal", "vertical"};

/// The header line of a CSV with these columns ("a,b,c\n").
template <std::size_t N>
std::string csvHeader(const std::array<std::string_view, N>& cols) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) (s += i ? "," : "") += cols[i];
  return s + "\n";
}

}  // namespace tras::results
