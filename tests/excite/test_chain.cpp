// The experiment chain a user runs: `tras excite` designs closed-loop reference excitation,
// `tras simulate` plays its scenario on a "true" plant (D_h +10 %, J_v -8 %) with
// measurement noise, encoder and tachometer quantisation and a one-sample delay, and
// `tras identify` on the simulated traces recovers the true parameters and the delay.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "util/file.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kSrc = TRAS_SOURCE_DIR;

int run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(TRAS_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string replaced(std::string s, const std::string& a, const std::string& b) {
  const std::size_t p = s.find(a);
  EXPECT_NE(p, std::string::npos) << a;
  if (p != std::string::npos) s.replace(p, a.size(), b);
  return s;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}
}  // namespace

TEST(ExciteCli, BadSpecIsExitTwoAndEarlierFilesAreKeptWithoutForce) {
  const fs::path d = fs::temp_directory_path() / "tras_excite_cli";
  fs::remove_all(d);
  fs::create_directories(d);
  write(d / "bad.yaml",
        "format: tras-excitation/1\nname: b\nloop: open\nTs: 0.01\nduration: 1\nsignals:\n"
        "  u_h: {kind: prbs, amplitude: 0.1, band: [0, 0.3]}\n  u_v: {kind: constant}\n");
  EXPECT_EQ(
      run("excite " + (d / "bad.yaml").string() + " --out " + (d / "o").string(), d / "bad.log"),
      2);
  EXPECT_NE(tras::util::readFile((d / "bad.log").string()).find("signals.u_h.band"),
            std::string::npos);
  const std::string ok = "excite " + kSrc + "/scenarios/excite/open_loop_inputs.yaml --out " +
                         (d / "o").string() + " --quiet";
  ASSERT_EQ(run(ok, d / "ok.log"), 0) << tras::util::readFile((d / "ok.log").string());
  EXPECT_EQ(run(ok, d / "again.log"), 2);
  EXPECT_NE(tras::util::readFile((d / "again.log").string()).find("pass --force"),
            std::string::npos);
  EXPECT_EQ(run(ok + " --force", d / "force.log"), 0);
  for (const char* f : {"excitation.csv", "excitation.mat", "scenario.yaml"})
    EXPECT_TRUE(fs::exists(d / "o" / f)) << f;
  fs::remove_all(d);
}

TEST(ExciteChain, ExciteSimulateIdentifyRecoversThePlant) {
  const fs::path d = fs::temp_directory_path() / "tras_excite_chain";
  fs::remove_all(d);
  fs::create_directories(d);
  // The true plant: inteco with D_h +10 % and J_v -8 %.
  std::string m = tras::util::readFile(kSrc + "/scenarios/models/inteco.yaml");
  for (std::size_t p = m.find("file: ../data/"); p != std::string::npos;
       p = m.find("file: ../data/"))
    m.replace(p, 14, "file: " + kSrc + "/scenarios/data/");
  const std::map<std::string, double> truth = {{"D_h", 0.0237903793335 * 1.10},
                                               {"J_v", 0.0300580808 * 0.92}};
  m = replaced(m, "D_h: {value: 0.0237903793335,", "D_h: {value: 0.02616941726685,");
  m = replaced(m, "J_v: {value: 0.0300580808,", "J_v: {value: 0.027653434336,");
  write(d / "truth.yaml", m);
  write(d / "spec.yaml",
        "format: tras-excitation/1\nname: chain\nloop: closed\nTs: 0.01\nduration: 40\n"
        "lead_in_s: 2\nlead_out_s: 1\nseed: 5\nsignals:\n"
        "  r_h: {kind: multisine, amplitude: 0.4, band_hz: [0.05, 1.5], periods: 2, limits: "
        "[-0.6, 0.6], rate_limit: 2}\n"
        "  r_v: {kind: prbs, amplitude: 0.15, band: [0, 0.02], order: 6, rate_limit: 0.6}\n"
        "scenario:\n  plant: {model: truth.yaml, integrator: rk4, substeps: 2}\n"
        "  noise:\n    horizontal: {kind: white, stddev: 0.0005, seed: 1}\n"
        "    vertical: {kind: white, stddev: 0.0005, seed: 2}\n"
        "  quantisation: {encoder_counts_per_turn: 4096, rpm_step: 4.7}\n"
        "  delay_samples: 1\n");
  ASSERT_EQ(run("excite " + (d / "spec.yaml").string() + " --out " + (d / "ex").string(),
                d / "excite.log"),
            0)
      << tras::util::readFile((d / "excite.log").string());
  ASSERT_EQ(run("simulate " + (d / "ex/scenario.yaml").string() + " --controller " + kSrc +
                    "/scenarios/controllers/dilqrc_inteco_hover.yaml --out " +
                    (d / "sim").string() + " --quiet --no-report",
                d / "simulate.log"),
            0)
      << tras::util::readFile((d / "simulate.log").string());
  // Identify from the simulated record: the controller's saturated command as the input (the
  // plant sees it one sample later), the measured angles and the quantised rotor speeds.
  write(d / "identify.yaml",
        "format: tras-identify/1\nname: chain\nmodel: " + kSrc +
            "/scenarios/models/inteco.yaml\ndata:\n  estimation:\n    file: sim/traces.csv\n"
            "    mapping: {t: t, u_h: u_h_sat, u_v: u_v_sat, alpha_h: alpha_h, alpha_v: alpha_v, "
            "w_h: w_h_rpm, w_v: w_v_rpm}\n  validation_split: 0.25\ndynamic:\n  free:\n"
            "    D_h: {min: 0.001, max: 0.2}\n    J_v: {min: 0.001, max: 0.3}\n"
            "  outputs: {alpha_h: 1, alpha_v: 1, w_h: 1, w_v: 1}\n  segment_s: 5\n"
            "  delay: {initial: 0, min: 0, max: 2}\n  threads: 2\n");
  ASSERT_EQ(run("identify " + (d / "identify.yaml").string() + " --out " + (d / "id").string() +
                    " --quiet --no-report",
                d / "identify.log"),
            0)
      << tras::util::readFile((d / "identify.log").string());
  const auto j =
      nlohmann::json::parse(tras::util::readFile((d / "id/identification.json").string()));
  EXPECT_EQ(j["dynamic"]["delay_samples_h"], 1);
  EXPECT_EQ(j["dynamic"]["delay_samples_v"], 1);
  ASSERT_EQ(j["dynamic"]["estimates"].size(), truth.size());
  for (const auto& e : j["dynamic"]["estimates"]) {
    const double t = truth.at(e["key"]);
    std::printf("%s: %.6g (truth %.6g, %+.3f %%; s.e. %.2g %%)\n",
                e["key"].get<std::string>().c_str(), e["value"].get<double>(), t,
                100 * (e["value"].get<double>() / t - 1), 100 * e["std_error"].get<double>() / t);
    EXPECT_NEAR(e["value"].get<double>(), t, 0.02 * t) << e["key"];
  }
  for (const char* y : {"alpha_h", "alpha_v", "w_h_rpm", "w_v_rpm"})
    std::printf("%s: validation fit %.2f %%\n", y,
                j["dynamic"]["fit"][y]["validation_pct"].get<double>());
  EXPECT_GT(j["dynamic"]["fit"]["alpha_h"]["validation_pct"].get<double>(), 90.0);
  EXPECT_GT(j["dynamic"]["fit"]["alpha_v"]["validation_pct"].get<double>(), 90.0);
  fs::remove_all(d);
}
