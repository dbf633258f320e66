#pragma once
// JSON helpers of the run files: numbers that may be non-finite, matrices, reading a file.
#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace tras::results {

/// `v` as a JSON number, or null if it is not finite (JSON has no Inf/NaN).
nlohmann::json num(double v);
/// A JSON number; null, absent or not a number: `null_value` (NaN by default).
double numberOr(const nlohmann::json& j, const char* key, double null_value);
double number(const nlohmann::json& j, const char* key);
/// A matrix as a JSON array of rows.
nlohmann::json matrixJson(const Eigen::MatrixXd& M);
/// Parses a JSON file; InputError naming the file if it cannot be read or parsed.
nlohmann::json readJsonFile(const std::filesystem::path& file);
/// Writes `j` (2-space indent, final newline); InputError if it cannot be written.
void writeJsonFile(const std::filesystem::path& file, const nlohmann::json& j);
/// Copies `file` into dir/inputs/ and returns the copy's path relative to dir.
std::string copyInput(const std::string& file, const std::filesystem::path& dir);

}  // namespace tras::results
