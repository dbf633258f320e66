#include "results/json_util.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "results/names.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/file.hpp"

namespace tras::results {
namespace fs = std::filesystem;

nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

double numberOr(const nlohmann::json& j, const char* key, double null_value) {
  if (!j.is_object() || !j.contains(key)) return null_value;
  const auto& v = j.at(key);
  if (v.is_number()) return v.get<double>();
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  return null_value;
}

double number(const nlohmann::json& j, const char* key) {
  return numberOr(j, key, std::numeric_limits<double>::quiet_NaN());
}

nlohmann::json matrixJson(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < M.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < M.cols(); ++c) row.push_back(M(r, c));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json readJsonFile(const fs::path& file) {
  const std::string bytes = util::readFile(file.string());
  try {
    return nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), "", std::string("expected JSON (") + e.what() + ")");
  }
}

void writeJsonFile(const fs::path& file, const nlohmann::json& j) {
  util::writeFileAtomic(file, j.dump(2) + "\n");
}

std::string copyInput(const std::string& file, const fs::path& dir) {
  const fs::path rel = fs::path(file::kInputs) / fs::path(file).filename();
  fs::create_directories(dir / file::kInputs);
  util::copyFileAtomic(file, dir / rel);
  return rel.generic_string();
}

}  // namespace tras::results
