#pragma once
// Run reports: reads a run directory through src/results (its manifest.json names the kind:
// simulate, tune, analyze, identify, compare), draws its figures with gnuplot (scripts and data
// kept in RUN_DIR/figures/) and writes report.md and a self-contained report.html (figures
// embedded, no external references) into it; for a tune run also the interactive dashboard.html.
#include <string>
#include <vector>

namespace tras::report {

/// What to produce.
struct ReportOptions {
  bool figures = true;    ///< false: tables only (no gnuplot run)
  bool png = true;        ///< write PNG figures (pngcairo, else png terminal)
  bool svg = true;        ///< write SVG figures
  std::string gnuplot;    ///< gnuplot executable (PATH lookup); "": $TRAS_GNUPLOT, else gnuplot
  bool dashboard = true;  ///< tune runs: also write dashboard.html (report/dashboard.hpp)
};

/// One figure written (paths absolute or relative as run_dir was given).
struct FigureFile {
  std::string name;                 ///< stem, e.g. "response_horizontal"
  std::string title;                ///< the figure's title
  std::string script, data;         ///< figures/<name>.gp and figures/<name>.dat
  std::vector<std::string> images;  ///< figures/<name>.png / .svg that exist
};

struct ReportResult {
  std::vector<std::string> kinds;   ///< closed-loop, open-loop, campaign (+ analysis), analysis,
                                    ///< identification, comparison
  std::string markdown, html;       ///< report.md and report.html paths
  std::string dashboard;            ///< dashboard.html of a tune run ("" if not written)
  std::vector<FigureFile> figures;  ///< figures drawn (empty without gnuplot)
  bool gnuplot_found = false;       ///< a usable gnuplot was found
  std::vector<std::string> notes;   ///< missing files, failed figures, what was skipped
};

/// Writes the report of `run_dir`. A run directory that does not exist or has no valid
/// manifest.json is an InputError; missing or unreadable parts are notes in the report, not
/// errors.
ReportResult writeReport(const std::string& run_dir, const ReportOptions& options = {});

/// True if `file` (a report.md) was written by writeReport (it carries its marker line).
bool isGeneratedReport(const std::string& file);

}  // namespace tras::report
