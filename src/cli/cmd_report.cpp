// `tras report RUN_DIR`: figures (gnuplot) and report.md + self-contained report.html of a run
// directory written by simulate, analyze, tune or the identification.
#include <cstdio>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/format.hpp"
#include "report/dashboard.hpp"
#include "report/report.hpp"
#include "util/error.hpp"

namespace tras::cli {
namespace {

struct Options {
  std::string dir;
  std::string formats = "png,svg";
  bool no_figures = false;
  bool quiet = false;
  bool dashboard_only = false;
};

int dashboard(const Options& o) {
  const tras::report::DashboardResult d = tras::report::writeDashboard(o.dir);
  if (!o.quiet) {
    for (const auto& n : d.notes) std::printf("  note: %s\n", n.c_str());
    std::printf(
        "  wrote %s (%s, %s%s)\n", d.file.c_str(), counted(d.evaluations, "evaluation").c_str(),
        counted(d.runs, "response run").c_str(),
        d.front_points ? (", Pareto front of " + std::to_string(d.front_points)).c_str() : "");
  }
  return 0;
}

int report(const Options& o) {
  if (o.dashboard_only) return dashboard(o);
  tras::report::ReportOptions ro;
  ro.figures = !o.no_figures;
  ro.png = ro.svg = false;
  std::stringstream ss(o.formats);
  std::string f;
  while (std::getline(ss, f, ',')) {
    if (f == "png")
      ro.png = true;
    else if (f == "svg")
      ro.svg = true;
    else
      throw InputError("--format", f, "expected a comma-separated list of png and svg");
  }
  if (!ro.png && !ro.svg) throw InputError("--format", o.formats, "expected png, svg or png,svg");
  ro.gnuplot = "";  // TRAS_GNUPLOT or gnuplot
  const tras::report::ReportResult r = tras::report::writeReport(o.dir, ro);
  if (!o.quiet) {
    std::string kinds;
    for (const auto& k : r.kinds) kinds += (kinds.empty() ? "" : ", ") + k;
    std::printf("report of %s (%s)\n", o.dir.c_str(), kinds.empty() ? "evaluation" : kinds.c_str());
    for (const auto& n : r.notes) std::printf("  note: %s\n", n.c_str());
    std::size_t images = 0;
    for (const auto& fig : r.figures) images += fig.images.size();
    if (!o.no_figures)
      std::printf("  %s (%s) in %s/figures/%s\n", counted(r.figures.size(), "figure").c_str(),
                  counted(images, "image file").c_str(), o.dir.c_str(),
                  r.gnuplot_found ? "" : " (gnuplot missing: scripts only)");
    std::printf("  wrote %s and %s\n", r.markdown.c_str(), r.html.c_str());
    if (!r.dashboard.empty()) std::printf("  wrote %s\n", r.dashboard.c_str());
  }
  return 0;
}

}  // namespace

void addReportCommand(CLI::App& app, std::function<int()>& run) {
  static Options o;
  auto* c = app.add_subcommand(
      "report",
      "Write the report of a run directory: figures drawn by gnuplot (scripts and data kept in\n"
      "RUN_DIR/figures/), report.md and a self-contained report.html (figures embedded, no\n"
      "external files) with the inputs, the metrics tables, the comparison with the paper's\n"
      "tables for a paper scenario and the figures. The run's kind comes from its\n"
      "manifest.json (tras-run/1): `tras simulate` runs (closed or open loop), `tras tune`\n"
      "runs (history, best parameters, evaluation/, analysis/, tables.json), `tras analyze\n"
      "--out` folders (Bode with bandwidth and margins), identification runs (fits,\n"
      "residuals, static characteristics) and `tras compare` folders. Without gnuplot the\n"
      "report says so and still has every table.");
  c->add_option("RUN_DIR", o.dir, "run directory (e.g. results/paper-step__dilqrc_paper)")
      ->required();
  c->add_flag("--no-figures", o.no_figures, "tables only: do not run gnuplot");
  c->add_option("--format", o.formats, "figure formats: png, svg or png,svg (default)");
  c->add_flag("--quiet,-q", o.quiet, "print nothing but errors");
  c->add_flag("--dashboard", o.dashboard_only,
              "tune runs: write only dashboard.html (interactive, offline; also written with "
              "every report of a tune run)");
  c->footer(
      "gnuplot: the executable in $TRAS_GNUPLOT, else `gnuplot` on the PATH (pngcairo terminal,\n"
      "else png). Exit codes: 0 written, 2 not a run directory or a bad option, 3 an output could "
      "not\n"
      "be written, 1 internal error.");
  c->callback([&run] { run = [] { return report(o); }; });
}

}  // namespace tras::cli
