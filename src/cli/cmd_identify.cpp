// `tras identify CONFIG`: system identification from recorded data (static rotor fits and the
// dynamic multiple-shooting fit); writes results/identify-<config stem>/.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/format.hpp"
#include "identify/identify_config.hpp"
#include "identify/run.hpp"
#include "results/run_dir.hpp"

namespace tras::cli {
namespace {
namespace fs = std::filesystem;

struct IdentifyOptions {
  std::string config;
  std::string out;
  bool quiet = false;
  bool no_report = false;
  bool force = false;
  int threads = 0;
};

int identify(const IdentifyOptions& o) {
  identify::IdentifyConfig c = identify::loadIdentifyConfig(o.config);
  if (o.threads > 0) c.fit.threads = o.threads;
  const fs::path dir =
      o.out.empty() ? fs::path("results") / ("identify-" + fs::path(o.config).stem().string())
                    : fs::path(o.out);
  const auto lock = results::prepareRunDir(dir, o.force);
  std::ostringstream sink;
  std::ostream& log = o.quiet ? static_cast<std::ostream&>(sink) : std::cout;
  const std::string model = identify::runIdentify(c, dir.string(), log);
  if (!o.quiet)
    std::cout << "wrote " << dir.string() << "/ (model.yaml, identification.json, manifest.json, "
              << (c.dynamic ? "fit_*.csv, replay.yaml, " : "")
              << (c.has_static ? "static_fit.csv, " : "") << "inputs/)\nidentified model: " << model
              << "\n";
  if (!o.no_report) writeRunReport(dir.string(), o.quiet);
  return 0;
}

}  // namespace

void addIdentifyCommand(CLI::App& app, std::function<int()>& run) {
  static IdentifyOptions o;
  auto* c = app.add_subcommand(
      "identify",
      "Identify model parameters from recorded data (a tras-identify/1 config: data files in\n"
      "CSV or MATLAB .mat (v5, v7.3, Simulink structure with time) with a signal mapping, the\n"
      "base model, free parameters with bounds, outputs and weights, shooting segments, the\n"
      "delay search, the validation split, and static rotor-characteristic fits). Writes\n"
      "results/identify-<config stem>/: model.yaml (loads in simulate/tune),\n"
      "identification.json, fit_estimation.csv, fit_validation.csv, static_fit.csv,\n"
      "replay.yaml, inputs/, manifest.json and the report. Bad data (non-increasing or non-uniform "
      "time, NaN/Inf, length\n"
      "mismatch, implausible units) exits 2 naming the file, signal and sample; an output that\n"
      "cannot be written exits 3; an --out folder holding another run is refused unless --force.");
  c->add_option("config", o.config, "identification config (tras-identify/1)")->required();
  c->add_option("--out", o.out, "output directory (default results/identify-<config stem>)");
  c->add_option("--threads", o.threads, "Ceres threads (default: the config's, else 1)");
  c->add_flag("--quiet", o.quiet, "no progress output");
  c->add_flag("--force", o.force,
              "replace an earlier run in the output directory (else an existing run is refused)");
  c->add_flag("--no-report", o.no_report, "skip report.md/report.html and the figures");
  c->callback([&run] { run = [] { return identify(o); }; });
}

}  // namespace tras::cli
