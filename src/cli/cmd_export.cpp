// `tras export RUN_DIR_OR_CONTROLLER_FILE --format json,mat,m,h --out DIR`: the gains the engine
// would run, as a tras-gains/1 file and its MATLAB/Octave and C-header forms (src/export), after
// the safety checks on the design model (refused unless --force, which is recorded).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/format.hpp"
#include "export/formats.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::cli {
namespace {
namespace fs = std::filesystem;

struct Options {
  std::string source;
  std::string formats = "json,mat,m,h";
  std::string out = ".";
  std::string stem;
  bool force = false;
  std::string model;
  exporter::SafetyThresholds thresholds;
};

void writeText(const fs::path& p, const std::string& text) {
  util::writeFileAtomic(p, text);
}

int runExport(const Options& o) {
  requirePlainName(o.stem, "--name", /*allow_empty=*/true);
  std::vector<std::string> formats;
  std::stringstream ss(o.formats);
  for (std::string f; std::getline(ss, f, ',');) {
    if (f != "json" && f != "mat" && f != "m" && f != "h")
      throw InputError("", "--format",
                       "expected a comma-separated list of json, mat, m, h; got '" + f + "'");
    formats.push_back(f);
  }
  if (formats.empty()) throw InputError("", "--format", "expected at least one format");
  exporter::ExportOptions eo;
  eo.force = o.force;
  eo.thresholds = o.thresholds;
  eo.ccpidc_model = o.model;
  const exporter::GainSet s = exporter::fromSource(o.source, eo);
  const std::string stem = o.stem.empty() ? s.gains.name : o.stem;
  if (o.stem.empty()) requirePlainName(stem, "--name (default: the controller's name)");
  const fs::path dir(o.out);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(dir.string(), "--out", "exists and is not a folder");
  util::createDirectories(dir, "--out");
  const std::string checksum = exporter::toDocument(s).find("checksum")->find("value")->string;
  std::printf("export %s: %s (%s), Ts = %g s, checksum %s\n", s.gains.name.c_str(),
              s.gains.controller.c_str(), s.gains.structure.c_str(), s.gains.Ts, checksum.c_str());
  for (const auto& a : s.analysis) {
    if (a.has_margins)
      std::printf(
          "  %-10s spectral radius %.6f  GM %.2f dB  PM %.1f deg (sampled: the discrete loop "
          "the rig runs)\n  %-10s continuous design-model loop: GM %.2f dB  PM %.1f deg\n",
          a.name.c_str(), a.spectral_radius, a.gain_margin_db, a.phase_margin_deg, "",
          a.gain_margin_db_continuous, a.phase_margin_deg_continuous);
    else
      std::printf("  %-10s spectral radius %.6f (MIMO loop: margins not computed)\n",
                  a.name.c_str(), a.spectral_radius);
  }
  if (s.safety_passed)
    std::printf("  safety: passed (sampled GM >= %g dB, PM >= %g deg, spectral radius < %g)\n",
                s.thresholds.min_gain_margin_db, s.thresholds.min_phase_margin_deg,
                s.thresholds.max_spectral_radius);
  else
    for (const auto& v : s.violations) std::printf("  safety: FORCED past: %s\n", v.c_str());
  for (const std::string& f : formats) {
    const fs::path p = dir / (stem + "." + f);
    if (f == "json")
      writeText(p, exporter::toJson(s));
    else if (f == "m")
      writeText(p, exporter::toMScript(s));
    else if (f == "h")
      writeText(p, exporter::toCHeader(s));
    else
      exporter::writeMat(s, p.string());
    std::printf("  wrote %s\n", p.string().c_str());
  }
  // Signals, units, order of operations, checks and bring-up (docs/rig-bringup.md) next to them.
  const fs::path readme = dir / (stem + ".README.md");
  writeText(readme, exporter::toReadme(s, stem, formats));
  std::printf("  wrote %s\n", readme.string().c_str());
  return 0;
}

}  // namespace

void addExportCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand(
      "export",
      "Export a controller's gains for the rig runtime: a tras-gains/1 JSON file (canonical,\n"
      "checksummed), a MATLAB/Octave .mat and .m (Simulink variable names) and a C header.\n"
      "SOURCE: a controller file or a campaign run directory (its best_controller.yaml).");
  c->footer(
      "Safety: gains whose sampled closed loop on the design model has spectral radius >= 1, or\n"
      "a plane's gain / phase margin (loop broken at the plant input, sampled) below the\n"
      "thresholds, are refused (exit 2) unless --force, which is recorded in every file. A CCPIDC\n"
      "has no design model: --model FILE closes it on that model's hover linearisation.\n"
      "Files: OUT/NAME.json, .mat, .m, .h; schema and variable names in src/export/SCHEMA.md;\n"
      "OUT/NAME.README.md: signals, units, the order of operations, what the checks guarantee,\n"
      "a bring-up checklist (docs/rig-bringup.md) and the Simulink block mapping.\n"
      "Check them with `tras verify FILE`.");
  c->add_option("source", o->source, "controller file or campaign run directory")->required();
  c->add_option("--format", o->formats, "comma-separated: json, mat, m, h (default all)");
  c->add_option("--out", o->out, "output directory (default .)");
  c->add_option("--name", o->stem, "file stem (default: the controller's name)");
  c->add_flag("--force", o->force, "export even if the safety checks fail (recorded)");
  c->add_option("--model", o->model,
                "CCPIDC: model file whose hover linearisation closes the loop for the stability "
                "check (default from a run directory: the campaign's first scenario's model)");
  c->add_option("--min-gm", o->thresholds.min_gain_margin_db,
                "minimum gain margin per plane, dB (default 6)");
  c->add_option("--min-pm", o->thresholds.min_phase_margin_deg,
                "minimum phase margin per plane, deg (default 30)");
  c->add_option("--max-radius", o->thresholds.max_spectral_radius,
                "sampled closed-loop spectral radius must be below this (default 1)");
  c->callback([o, &run] { run = [o] { return runExport(*o); }; });
}

}  // namespace tras::cli
