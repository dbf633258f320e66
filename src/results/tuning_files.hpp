#pragma once
// The files of a tuning run besides the journal: best.json (the best parameters per phase and
// the tuned controller's scores) and history.csv (the best cost per tuner iteration).
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace tras::results {

struct BestPhase {
  std::string phase;                         ///< "horizontal" | "vertical" | "joint"
  std::map<std::string, double> parameters;  ///< search parameter name -> physical value
  std::vector<double> x;                     ///< the tuner's point
  double cost = 0;
  std::size_t evaluations = 0, iterations = 0;
  // A campaign with requirements only (written then, absent otherwise): the best's
  // feasibility and total violation, the feasible evaluations, per requirement the number of
  // evaluations violating it, and the one violated most often when nothing was feasible.
  bool requirements = false, feasible = true;
  double violation = 0;
  std::size_t feasible_evaluations = 0;
  std::map<std::string, std::size_t> violated_counts;
  std::string most_violated;
};

/// The tuned controller's outcome on one campaign scenario.
struct ScenarioOutcome {
  struct Plane {
    double st = 0, ov = 0, iae = 0;
  };
  std::string file, status;  ///< scenario file name; "ok" | "run_failed" | "design_failed"
  double cost_both_planes = 0;
  Plane horizontal, vertical;
};

struct BestRecord {
  std::string campaign, hash, tuner, controller;  ///< controller: best_controller.yaml
  std::uint64_t seed = 0;
  std::vector<BestPhase> phases;
  std::vector<ScenarioOutcome> tuned_on_scenarios;
};

/// best.json ("parameters" there is every phase's parameters merged).
void writeBest(const std::filesystem::path& file, const BestRecord& b);
/// InputError naming the file and key on a defect.
BestRecord readBest(const std::filesystem::path& file);

struct HistoryRow {
  std::string phase;
  std::size_t iteration = 0, evaluations = 0;
  double batch_best = 0, best_cost = 0;
};
/// history.csv (kHistoryColumns, 17 significant digits).
void writeHistory(const std::filesystem::path& file, const std::vector<HistoryRow>& rows);
/// InputError naming the file and line on a defect.
std::vector<HistoryRow> readHistory(const std::filesystem::path& file);

}  // namespace tras::results

namespace tras::results {

/// table.csv of `tras compare`: best cost over seeds after a number of evaluations.
struct CompareRow {
  std::string tuner, phase;
  std::size_t evaluations = 0;
  double median = 0, min = 0, max = 0;
  std::size_t seeds = 0;
};
inline constexpr std::array<std::string_view, 7> kCompareColumns = {
    "tuner", "phase", "evaluations", "median", "min", "max", "seeds"};
void writeCompareTable(const std::filesystem::path& file, const std::vector<CompareRow>& rows);
std::vector<CompareRow> readCompareTable(const std::filesystem::path& file);

}  // namespace tras::results
