#pragma once
// tables.json (tras-tables/1): the assessment after a campaign as data — Table 3 (tuned
// weights), section 7 (linear analysis), Tables 4-7 and the observer study (ours | paper per
// metric). tables.md and the report's tables are both rendered from it (textTables).
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace tras::results {

struct Table3Row {
  std::string plane;
  double Q11, R;
  std::vector<double> K;
  double Ke, paper_Q11, paper_R;  ///< NaN without the paper's values
};

struct Section7Row {
  std::string plane;
  double bandwidth, paper_bandwidth, gm_db, paper_gm_db, pm_deg, paper_pm_deg;
};

/// A metric table: rows controller x plane, per key (rt st ov iae iac tv) ours and the paper's.
struct MetricRow {
  std::string controller, plane;
  bool failed = false;
  bool unsettled = false;           ///< the run did not settle (ST = run length)
  std::vector<double> ours, paper;  ///< per key; NaN where absent
  std::string failure;              ///< why the run failed (failed = true)
  double sat_fraction = 0;          ///< share of the run with the control saturated
  double tracking_ratio = std::numeric_limits<double>::quiet_NaN();  ///< results/verdict.hpp
  /// False for a failed run, a plane saturated most of the run or one that does not track: its
  /// row is marked and explained under the table, its numbers are not results.
  bool isResult() const;
  std::string why() const;  ///< what makes it no result; "" for a result
};
struct MetricTable {
  std::string title, scenario, experiment;  ///< experiment: step | square | disturbance | ""
  std::vector<std::string> keys;
  std::vector<MetricRow> rows;
};

/// Why ours differs from the paper, measured by the assessment (engine/explain.hpp) and
/// rendered as a separate section after the tables ("explanations" in tables.json).
struct RatioRow {  ///< ours / paper per cell of the tuned controller's rows
  std::string table, plane;
  std::vector<std::string> keys;
  std::vector<double> ratio;  ///< NaN where the paper has no value
};
struct RidgeRow {  ///< the campaign's cost of the tuned design with its weights varied
  std::string plane, variation;
  double Q11, R, cost, delta;  ///< delta = cost - the tuned design's cost
};
struct QuantisationRow {  ///< TV with the scenario's encoder quantisation and without it
  std::string scenario, plane;
  double counts_per_turn, tv, tv_unquantised, share;  ///< share = 1 - tv_unquantised / tv
};
struct MarginGapRow {  ///< the tuned design's margins (continuous, sampled) vs the paper's
  std::string plane;
  double gm_continuous, gm_sampled, paper_gm, gm_gap;  ///< gap = continuous - paper
  double pm_continuous, pm_sampled, paper_pm, pm_gap;
};
struct Explanations {
  std::vector<RatioRow> ratios;
  std::vector<RidgeRow> ridge;
  std::vector<QuantisationRow> quantisation;
  std::vector<MarginGapRow> margins;
  std::vector<std::string> findings;  ///< one sentence per measured reason
  bool empty() const {
    return ratios.empty() && ridge.empty() && quantisation.empty() && margins.empty();
  }
};

struct AssessmentTables {
  std::string campaign, label;     ///< the campaign's name, the tuned controller's label
  std::vector<std::string> notes;  ///< how each controller came about
  std::vector<Table3Row> table3;   ///< empty unless the tuned controller is a DILQRC
  std::vector<Section7Row> section7;
  std::vector<MetricTable> tables;
  Explanations explanations;  ///< empty in files written before it existed
};

/// A rendered table: cells as text, right-aligned columns marked.
struct TextTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<bool> right;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;  ///< printed under the table (marked rows explained)
};
/// The heading, the introduction and the notes.
std::string tablesHeading(const AssessmentTables& t);
std::string tablesIntroduction();
/// Every table of `t` as text, in order (Table 3, section 7, the metric tables).
std::vector<TextTable> textTables(const AssessmentTables& t);
/// The explanations' tables (after the others, their own section; none when empty).
std::vector<TextTable> explanationTables(const AssessmentTables& t);
std::string explanationsHeading();
/// tables.md: the tables, then (when measured) the explanations' section.
std::string tablesMarkdown(const AssessmentTables& t);

/// dir/tables.json (with "runs": every metric row flattened, for scripts).
void writeTables(const std::filesystem::path& dir, const AssessmentTables& t);
/// dir/tables.json; InputError naming the file and key on a defect.
AssessmentTables readTables(const std::filesystem::path& dir);

}  // namespace tras::results
