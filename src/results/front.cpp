#include "results/front.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "results/json_util.hpp"
#include "results/names.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::results {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double d : v) a.push_back(num(d));
  return a;
}
}  // namespace

void writeFront(const fs::path& dir, const FrontRecord& f) {
  json pts = json::array();
  for (const FrontPoint& p : f.points)
    pts.push_back({{"x", numbers(p.x)}, {"f", numbers(p.f)}, {"violation", num(p.violation)}});
  json j = {{"format", kFrontFormat}, {"objectives", f.objectives}, {"parameters", f.parameters},
            {"points", pts},          {"picked", f.picked},         {"pick_rule", f.pick_rule}};
  if (f.pick_rule == "weights") j["weights"] = f.weights;
  util::writeFileAtomic(dir / file::kFront, j.dump(2) + "\n");
  std::ostringstream s;
  s.precision(17);
  for (const auto& n : f.parameters) s << n << ',';
  for (const auto& n : f.objectives) s << n << ',';
  s << "picked\n";
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    for (double v : f.points[i].x) s << v << ',';
    for (double v : f.points[i].f) s << v << ',';
    s << (i == f.picked ? 1 : 0) << '\n';
  }
  util::writeFileAtomic(dir / file::kFrontCsv, s.view());
}

FrontRecord readFront(const fs::path& file) {
  const json j = readJsonFile(file);
  FrontRecord f;
  const std::string where = file.string();
  try {
    if (j.at("format").get<std::string>() != kFrontFormat)
      throw InputError(where, "format", std::string("expected ") + kFrontFormat);
    f.objectives = j.at("objectives").get<std::vector<std::string>>();
    f.parameters = j.at("parameters").get<std::vector<std::string>>();
    for (const json& p : j.at("points")) {
      FrontPoint fp;
      for (const json& v : p.at("x")) fp.x.push_back(v.is_null() ? NAN : v.get<double>());
      for (const json& v : p.at("f")) fp.f.push_back(v.is_null() ? NAN : v.get<double>());
      fp.violation = numberOr(p, "violation", 0.0);
      if (fp.x.size() != f.parameters.size() || fp.f.size() != f.objectives.size())
        throw InputError(where, "points",
                         "expected x and f of the parameters' and objectives' sizes");
      f.points.push_back(std::move(fp));
    }
    f.picked = j.at("picked").get<std::size_t>();
    f.pick_rule = j.at("pick_rule").get<std::string>();
    if (j.contains("weights")) f.weights = j.at("weights").get<std::vector<double>>();
  } catch (const json::exception& e) {
    throw InputError(where, "", std::string("not a tras-front/1 file: ") + e.what());
  }
  if (!f.points.empty() && f.picked >= f.points.size())
    throw InputError(where, "picked", "expected an index below the number of points");
  return f;
}

}  // namespace tras::results
