#pragma once
// The paper's published tables (tras-paper-tables/1, scenarios/data/paper_tables.yaml): Table 3
// (tuned Q11, R per plane) and, per experiment and controller, the per-plane metrics of
// Tables 4-7. Absent values are NaN.
#include <array>
#include <map>
#include <string>

namespace tras::config {

struct PaperPlaneValues {
  double rt, st, ov, iae, iac, tv;  ///< NaN where the paper gives none
};

struct PaperTables {
  std::string file, source;
  std::array<double, 2> q11{}, r{};  ///< Table 3: horizontal, vertical
  /// experiments[experiment][controller] = {horizontal, vertical}
  std::map<std::string, std::map<std::string, std::array<PaperPlaneValues, 2>>> experiments;
};

/// Reads and validates a paper tables file; defects are InputErrors naming file and key.
PaperTables loadPaperTables(const std::string& file);

}  // namespace tras::config
