// `tras analyze DESIGN_FILE`: per plane the DILQRC design (K, K_e, L), the closed-loop
// eigenvalues with damping, margins of the loop broken at the plant input, bandwidth and step
// metrics of the Eq. 28 closed loop, next to the paper's §7 estimates; writes the frequency
// responses (loop and closed loop) as CSV.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/format.hpp"
#include "config/design_file.hpp"
#include "control/analysis.hpp"
#include "control/closed_loop.hpp"
#include "engine/design_plant.hpp"
#include "engine/run_record.hpp"
#include "results/analysis_files.hpp"
#include "results/manifest.hpp"
#include "results/run_dir.hpp"
#include "util/error.hpp"

namespace tras::cli {
namespace {

namespace fs = std::filesystem;
using control::PlaneAnalysis;
using control::PlaneDesign;

struct Options {
  std::string file, out;
  bool json = false;
  bool force = false;
};

void printMargins(const char* what, const control::Margins& m) {
  std::printf("  %-40s GM %7.2f dB at %8.4g rad/s, PM %7.2f deg at %8.4g rad/s\n", what,
              m.gain_margin_db, m.gm_frequency, m.phase_margin_deg, m.pm_frequency);
}

int analyzeFile(const Options& o) {
  const config::DesignFile df = config::loadDesignFile(o.file);
  const fs::path dir =
      o.out.empty() ? fs::path("results") / ("analyze-" + df.name) : fs::path(o.out);
  const auto lock = results::prepareRunDir(dir, o.force);
  const auto manifest = [&] {
    results::writeManifest(dir, results::newManifest(results::RunKind::Analyze, df.name,
                                                     {results::hashInput("design", o.file)}));
  };
  if (o.json) {
    std::cout << engine::analyzeDesign(df, dir, /*write_json=*/true).dump(2) << "\n";
    manifest();
    return 0;
  }
  // analysis.json and the frequency responses (what `tras report DIR` reads).
  (void)engine::analyzeDesign(df, dir, /*write_json=*/true);
  bool any_paper = false;
  const std::vector<PlaneDesign> designs = engine::designPlanes(df);
  fs::create_directories(dir);
  std::printf("design %s (%s)\n", df.name.c_str(), o.file.c_str());
  if (!df.description.empty()) std::printf("%s\n", df.description.c_str());
  for (std::size_t i = 0; i < designs.size(); ++i) {
    const config::PlaneDesignEntry& e = df.planes[i];
    const PlaneDesign& d = designs[i];
    const PlaneAnalysis a = control::analyzePlane(d);
    const results::PaperSection7 pv = results::paperSection7(e.plane);
    const fs::path csv = dir / (e.key + "_freqresp.csv");
    results::writeFrequencyResponse(csv, d);
    std::printf("\n== %s plane: %s\n", e.key.c_str(), e.plant_source.c_str());
    std::printf("  integral %s, R = %g, observer %s, Ts = %g s\n",
                results::integralConvention(d.spec).c_str(), d.spec.R,
                results::observerText(d.spec.observer).c_str(), d.spec.Ts);
    printRow("K", d.K);
    std::printf("  K_e  = %.6g   (u = -K xhat + K_e x_a, x_a' = r - y)\n", d.Ke);
    printRow("L'", d.L.transpose());
    std::printf("  closed-loop eigenvalues (Eq. 28):\n  %28s %12s %10s\n", "pole", "wn rad/s",
                "zeta");
    for (const auto& p : a.damp)
      std::printf("  %13.6g %+13.6gi %12.6g %10.4f\n", p.pole.real(), p.pole.imag(), p.wn, p.zeta);
    printMargins("continuous loop at the plant input:", a.margins);
    char sl[64];
    std::snprintf(sl, sizeof sl, "sampled loop, as the rig runs (Ts %g):", d.spec.Ts);
    printMargins(sl, a.margins_sampled);
    printMargins("continuous state-feedback loop:", a.margins_state_feedback);
    std::printf("  sampled closed loop: spectral radius %.6f (%s)\n", a.spectral_radius,
                a.sampled_stable ? "stable" : "UNSTABLE");
    std::printf("  bandwidth r -> y (-3 dB): %.4g rad/s\n", a.bandwidth);
    std::printf(
        "  step r -> y: rise %.4g s, settling (2%%) %.4g s, overshoot %.3g %%, peak %.4g at %.4g "
        "s\n",
        a.step.rise_time, a.step.settling_time, a.step.overshoot, a.step.peak, a.step.peak_time);
    // The paper's section 7 values belong to its own designs: plants as printed (Eqs. 11/12).
    if (results::isPaperPlant(e.plant_source)) {
      any_paper = true;
      std::printf("  %-22s %12s %14s\n", "", "ours", "paper s.7 (*)");
      std::printf("  %-22s %12.3f %14.2f\n", "bandwidth [rad/s]", a.bandwidth, pv.bw);
      std::printf("  %-22s %12.2f %14.0f\n", "gain margin [dB] (c)", a.margins.gain_margin_db,
                  pv.gm_db);
      std::printf("  %-22s %12.2f %14.0f\n", "phase margin [deg] (c)", a.margins.phase_margin_deg,
                  pv.pm_deg);
    }
    std::printf("  frequency response: %s\n", csv.string().c_str());
  }
  if (any_paper)
    std::printf(
        "\n(*) the paper's estimates from MATLAB/Simulink linear analysis of their loops (their\n"
        "    loop-opening point is not stated); ours (c): the continuous-time loop broken at the\n"
        "    plant input (the sampled loop's margins are printed above).\n");
  std::printf("\nwrote %s/{analysis.json, <plane>_freqresp.csv, manifest.json}\n",
              dir.string().c_str());
  manifest();
  return 0;
}

}  // namespace

void addAnalyzeCommand(CLI::App& app, std::function<int()>& run) {
  static Options o;
  auto* c = app.add_subcommand(
      "analyze",
      "Design the DILQRC of each plane in a design file (tras-design/1: plant, Q, R, integral\n"
      "convention, observer, Ts) and analyse its linear closed loop (paper Eq. 28): K, K_e, L,\n"
      "eigenvalues with damping, gain/phase margins at the plant input, bandwidth, step metrics,\n"
      "next to the paper's section 7 values. Writes <plane>_freqresp.csv into DIR.");
  c->add_option("DESIGN_FILE", o.file, "design file (e.g. scenarios/designs/paper_table3.yaml)")
      ->required();
  c->add_option("--out", o.out, "output directory (default results/analyze-<design name>)");
  c->add_flag("--json", o.json, "print JSON instead of text");
  c->add_flag("--force", o.force, "replace an earlier run in the output directory");
  c->callback([&run] { run = [] { return analyzeFile(o); }; });
}

}  // namespace tras::cli
