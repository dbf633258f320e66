#pragma once
// The paper's experimental tables (Al-Haddad & Wahid, Tables 4-7) for its three closed-loop
// experiments, per controller (DILQRC, the manufacturer's CCPIDC) and plane.
#include <optional>
#include <string>
#include <vector>

namespace tras::report {

struct PaperRow {
  std::string metric;  ///< rise_time_s, settling_time_s, overshoot_pct, iae, iac, tv
  double horizontal, vertical;
};

struct PaperTable {
  std::string experiment;  ///< "step", "square", "disturbance"
  std::string source;      ///< "Tables 4 and 5" ...
  std::vector<PaperRow> rows;
};

/// The experiment of a scenario name or file stem (paper-step, paper_step, ...), "" if none.
std::string paperExperiment(const std::string& scenario);
/// The paper's values for an experiment and controller kind ("dilqrc" or "ccpidc").
std::optional<PaperTable> paperTable(const std::string& experiment, const std::string& kind);

}  // namespace tras::report
