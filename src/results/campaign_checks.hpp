#pragma once
// Two files of a tuning run the report renders: requirements.json (a campaign with
// requirements: per requirement the best's worst value against its bound, whether it binds,
// how many evaluations violated it) and robust.json (a robust campaign: the spread of each
// metric over the sampled models per controller, written by engine/robust_spread).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tras::results {

/// One requirement of the tuned controller. `where`: the loop, or "<scenario>: <plane>", of
/// the worst value; binding: met within 5 % of its bound.
struct RequirementStatusRow {
  std::string requirement, where;
  double value = 0, bound = 0;
  bool lower_bound = false;  ///< a margin (value >= bound); else an upper bound
  bool met = true, binding = false;
  std::size_t violated_evaluations = 0;  ///< over every phase of the campaign
};
struct RequirementsRecord {
  std::size_t evaluations = 0, feasible_evaluations = 0;
  bool feasible = true;  ///< every requirement met by the tuned controller
  std::vector<RequirementStatusRow> rows;
};
/// The relative distance from which a met requirement is said to bind.
inline constexpr double kBindingSlack = 0.05;

void writeRequirementsRecord(const std::filesystem::path& dir, const RequirementsRecord& r);
/// dir/requirements.json; nullopt if absent, InputError naming the file and key if malformed.
std::optional<RequirementsRecord> readRequirementsRecord(const std::filesystem::path& dir);

/// Median and worst (largest) of a metric over the sampled models.
struct SpreadCell {
  double median = 0, worst = 0;
};
struct RobustPlaneSpread {
  std::string controller, scenario, plane;
  SpreadCell st, ov, iae, tv;
  std::size_t failed_runs = 0;
};
struct RobustSpreadRecord {
  std::size_t models = 0;
  std::vector<std::pair<std::string, SpreadCell>> cost;  ///< per controller, both planes
  std::vector<RobustPlaneSpread> rows;
};
/// dir/robust.json; nullopt if absent, InputError naming the file and key if malformed.
std::optional<RobustSpreadRecord> readRobustSpread(const std::filesystem::path& dir);

}  // namespace tras::results
