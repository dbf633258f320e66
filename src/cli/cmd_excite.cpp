// `tras excite SPEC`: excitation design (PRBS, chirp, multisine per input or reference) written
// as CSV, .mat and the scenario that simulates the experiment; writes results/excite-<name>/.
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "excite/signals.hpp"
#include "excite/spec.hpp"
#include "excite/writers.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/format.hpp"

namespace tras::cli {
namespace {
namespace fs = std::filesystem;

struct ExciteOptions {
  std::string spec, out;
  bool quiet = false, force = false;
};

int excite(const ExciteOptions& o) {
  const excite::ExcitationSpec spec = excite::loadExcitationSpec(o.spec);
  const fs::path dir =
      o.out.empty() ? fs::path("results") / ("excite-" + spec.name) : fs::path(o.out);
  std::vector<std::string> files = {excite::kCsvFile, excite::kMatFile};
  if (!spec.scenario_yaml.empty()) files.push_back(excite::kScenarioFile);
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError(dir.string(), "--out", "exists and is not a folder");
  if (!o.force)
    for (const auto& f : files)
      if (fs::exists(dir / f))
        throw InputError((dir / f).string(), "--out",
                         "exists already (an earlier design): pass --force to replace it");
  util::createDirectories(dir, "--out");
  const excite::Record rec = excite::design(spec);
  excite::writeCsv(rec, spec, (dir / excite::kCsvFile).string());
  excite::writeMat(rec, spec, (dir / excite::kMatFile).string());
  if (!spec.scenario_yaml.empty())
    excite::writeScenario(rec, spec, (dir / excite::kScenarioFile).string());
  if (!o.quiet) {
    std::cout << util::format("%s: %zu samples at Ts = %g s (lead-in %g s, window %g s)\n",
                              spec.name.c_str(), rec.t.size(), spec.Ts, spec.lead_in * spec.Ts,
                              spec.window * spec.Ts);
    for (const auto& r : rec.reports) {
      std::cout << util::format(
          "  %-4s %-9s range [%.6g, %.6g], max rate %.6g /s, crest factor %.4g; %s\n",
          r.name.c_str(), r.kind.c_str(), r.min, r.max, r.max_rate, r.crest, r.detail.c_str());
      if (r.limited.clipped || r.limited.rate_limited)
        std::cout << util::format(
            "       limits changed %d samples (amplitude) and %d (rate): the spectrum is no "
            "longer exactly the designed one\n",
            r.limited.clipped, r.limited.rate_limited);
    }
    std::cout << "wrote " << dir.string() << "/ (";
    for (std::size_t i = 0; i < files.size(); ++i) std::cout << (i ? ", " : "") << files[i];
    std::cout << ")\n";
  }
  return 0;
}

}  // namespace

void addExciteCommand(CLI::App& app, std::function<int()>& run) {
  static ExciteOptions o;
  auto* c = app.add_subcommand(
      "excite",
      "Design an identification experiment (a tras-excitation/1 spec): per input (open loop:\n"
      "u_h, u_v) or per plane's reference (closed loop: r_h, r_v) a PRBS (as MATLAB's idinput\n"
      "'prbs': band [0 B], register length, levels), a linear/log chirp or a multisine\n"
      "(Schroeder or seeded random phases, crest factor reported) about an offset, with\n"
      "amplitude and rate limits, a lead-in and lead-out at the offset. Writes\n"
      "results/excite-<name>/: excitation.csv (t + one column per signal), excitation.mat\n"
      "(Simulink structure with time for From Workspace, and plain vectors) and, with a\n"
      "`scenario:` section, scenario.yaml (`tras simulate` runs the experiment).");
  c->add_option("spec", o.spec, "excitation spec (tras-excitation/1)")->required();
  c->add_option("--out", o.out, "output directory (default results/excite-<name>)");
  c->add_flag("--force", o.force, "replace earlier excitation files in the output directory");
  c->add_flag("--quiet", o.quiet, "no summary output");
  c->callback([&run] { run = [] { return excite(o); }; });
}

}  // namespace tras::cli
