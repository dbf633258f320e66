#include "cli/format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "report/report.hpp"
#include "util/error.hpp"

namespace tras::cli {

void printMatrix(const char* name, const Eigen::MatrixXd& M) {
  std::printf("%s =\n", name);
  for (int r = 0; r < M.rows(); ++r) {
    std::printf("  ");
    for (int c = 0; c < M.cols(); ++c) std::printf(" %12.6g", M(r, c));
    std::printf("\n");
  }
}

void printRow(const char* name, const Eigen::MatrixXd& M) {
  std::printf("  %-4s =", name);
  for (int i = 0; i < M.size(); ++i) std::printf(" %.6g", M(i));
  std::printf("\n");
}

std::string counted(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

void writeRunReport(const std::string& run_dir, bool quiet) {
  try {
    const report::ReportResult r = report::writeReport(run_dir);
    if (!quiet)
      std::printf("  report: %s (%s%s)\n", r.html.c_str(),
                  counted(r.figures.size(), "figure").c_str(),
                  r.gnuplot_found ? "" : "; gnuplot not found: tables only");
    if (!quiet && !r.dashboard.empty()) std::printf("  dashboard: %s\n", r.dashboard.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: report not written: %s\n", e.what());
  }
}

void requirePlainName(const std::string& value, const std::string& option, bool allow_empty) {
  if (value.empty() && allow_empty) return;
  if (value.empty() || value.find_first_of("/\\") != std::string::npos ||
      value.find("..") != std::string::npos)
    throw InputError("", option,
                     "expected a plain name (no '/', '\\' or '..': it names an entry inside the "
                     "output directory); got '" +
                         value + "'");
}

namespace {
CLI::Validator countValidator(bool zero_ok, const std::string& what) {
  return CLI::Validator(
      [zero_ok, what](std::string& v) -> std::string {
        std::size_t end = 0;
        long long n = -1;
        try {
          n = std::stoll(v, &end);
        } catch (const std::exception&) {
          end = 0;
        }
        if (end != v.size() || n < (zero_ok ? 0 : 1))
          return "expected " + what + ", got '" + v + "'";
        return "";
      },
      zero_ok ? "0 or more" : "1 or more");
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return d[b.size()];
}
}  // namespace

CLI::Validator threadCount() {
  return countValidator(true, "0 (all cores) or a positive count of worker threads");
}
CLI::Validator positiveCount() {
  return countValidator(false, "a positive whole number");
}

std::string nearestSubcommand(const CLI::App& app, const std::string& word) {
  std::string best;
  std::size_t bd = 4;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::size_t d = editDistance(word, sub->get_name());
    if (d < bd) bd = d, best = sub->get_name();
  }
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

}  // namespace tras::cli
