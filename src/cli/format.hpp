#pragma once
// Text and JSON formatting shared by the `tras` subcommands.
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <string>

#include "results/json_util.hpp"

namespace tras::cli {

using results::matrixJson;  // JSON helpers live with the run files
using results::num;

/// "name =" followed by one indented line of "%12.6g" entries per row.
void printMatrix(const char* name, const Eigen::MatrixXd& M);

/// "  name =" followed by all entries (column-major) on one line.
void printRow(const char* name, const Eigen::MatrixXd& M);

/// Refuses (InputError naming `option`) a value that names a file or folder inside an output
/// directory but could leave it: containing '/', '\\' or "..", or empty when `allow_empty` is
/// false.
void requirePlainName(const std::string& value, const std::string& option,
                      bool allow_empty = false);

/// --threads: 0 (all cores) or a positive count, said in words (CLI11's NonNegativeNumber
/// prints its bound, 1.8e308, in full).
CLI::Validator threadCount();
/// A positive whole number (--seeds, --budget), said in words.
CLI::Validator positiveCount();

/// For a word that is no subcommand of `app`: "; did you mean 'simulate'?" naming the nearest
/// subcommand (edit distance <= 3), else "".
std::string nearestSubcommand(const CLI::App& app, const std::string& word);

/// "1 figure", "2 figures".
std::string counted(std::size_t n, const std::string& noun);

/// The end-of-run report (report.md, report.html, figures) of `run_dir`; a failure is a
/// warning on stderr, never the command's failure. Prints the report path unless quiet.
void writeRunReport(const std::string& run_dir, bool quiet);

}  // namespace tras::cli
