#pragma once
// Tuner comparison: the same campaign run by several tuners x seeds at the same budget, and a
// table of the best cost reached (median, min, max over seeds) against evaluations spent.
// Writes <results_root>/<campaign>/<id>/: runs/<tuner>_seed<k>/ (ordinary campaign runs,
// each with its history.csv), table.csv, table.md.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "config/campaign_file.hpp"

namespace tras::engine {

/// "pso", or a name followed by options: "pso constriction=1 c1=2.05 c2=2.05 w=1".
struct TunerSpec {
  std::string label;  ///< the spec as written
  config::TunerChoice tuner;
};
/// Parses a spec; a tuner with no options given takes the campaign's options when its name
/// is the campaign's tuner. Bad syntax: InputError at key `what`.
TunerSpec parseTunerSpec(const std::string& spec, const config::CampaignFile& c,
                         const std::string& what);

struct ComparisonOptions {
  std::string results_root = "results";
  std::string id;  ///< empty: "compare-" + timestamp
  std::vector<TunerSpec> tuners;
  std::vector<std::uint64_t> seeds;
  std::size_t budget = 0;                                ///< 0: the campaign's (per phase)
  std::vector<double> checkpoints{0.1, 0.25, 0.5, 1.0};  ///< fractions of the budget
  int threads = -1;
  std::function<void(const std::string& run, std::size_t done, std::size_t total)> on_run;
};

struct ComparisonRow {
  std::string tuner, phase;
  std::size_t evaluations = 0;
  double median = 0, min = 0, max = 0;
  std::size_t seeds = 0;  ///< seeds that reached the checkpoint
};

struct ComparisonResult {
  std::string dir;
  std::vector<ComparisonRow> rows;
  std::string markdown;
  double seconds = 0;
};

ComparisonResult compareTuners(const config::CampaignFile& c, const ComparisonOptions& o);

}  // namespace tras::engine
