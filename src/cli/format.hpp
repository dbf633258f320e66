#pragma once
// Text and JSON formatting shared by the `tras` subcommands.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "engine/run_files.hpp"

namespace tras::cli {

using engine::matrixJson;  // JSON helpers live with the run files
using engine::num;

/// "name =" followed by one indented line of "%12.6g" entries per row.
void printMatrix(const char* name, const Eigen::MatrixXd& M);

/// "  name =" followed by all entries (column-major) on one line.
void printRow(const char* name, const Eigen::MatrixXd& M);

}  // namespace tras::cli
