#pragma once
// The Pareto front of a multi-objective tuning run (format tras-front/1):
//   front.json {"format", "objectives": [names], "parameters": [names], "points": [{"x":
//              [physical parameter values], "f": [objectives], "violation"}], "picked": index,
//              "pick_rule": "knee" | "weights", "weights"?: [...]}
//   front.csv  the parameter names, the objective names, then picked (0/1); one row a point.
// Points sorted by the objectives (lexicographically); every one non-dominated.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace tras::results {

inline constexpr const char* kFrontFormat = "tras-front/1";

struct FrontPoint {
  std::vector<double> x, f;
  double violation = 0;
};
struct FrontRecord {
  std::vector<std::string> objectives, parameters;
  std::vector<FrontPoint> points;
  std::size_t picked = 0;
  std::string pick_rule = "knee";  ///< "knee" | "weights"
  std::vector<double> weights;     ///< pick_rule weights only
};

/// front.json and front.csv into `dir` (atomically).
void writeFront(const std::filesystem::path& dir, const FrontRecord& f);
/// front.json; InputError naming the file and key on a defect.
FrontRecord readFront(const std::filesystem::path& file);

}  // namespace tras::results
