#include "cli/format.hpp"

#include <cmath>
#include <cstdio>
#include <exception>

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

void writeRunReport(const std::string& run_dir, bool quiet) {
  try {
    const report::ReportResult r = report::writeReport(run_dir);
    if (!quiet)
      std::printf("  report: %s (%zu figures%s)\n", r.html.c_str(), r.figures.size(),
                  r.gnuplot_found ? "" : "; gnuplot not found: tables only");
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

}  // namespace tras::cli
