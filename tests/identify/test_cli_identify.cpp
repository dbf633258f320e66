// End to end: `tras identify` on the shipped synthetic config writes a model file that loads
// and runs through `tras simulate`; bad input exits 2 naming the file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "config/csv.hpp"
#include "config/model_file.hpp"
#include "config/uncertainty_file.hpp"
#include "util/file.hpp"

namespace fs = std::filesystem;

namespace {
int run(const std::string& args, const std::string& log) {
  const std::string cmd = std::string(TRAS_BINARY) + " " + args + " > " + log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
std::string slurp(const std::string& f) {
  return tras::util::tryReadFile(f).value_or("");
}
}  // namespace

TEST(IdentifyCli, SyntheticConfigRecoversTruthAndTheModelSimulates) {
  const fs::path out = fs::temp_directory_path() / "tras_identify_cli";
  fs::remove_all(out);
  const std::string src = TRAS_SOURCE_DIR;
  ASSERT_EQ(run("identify " + src + "/scenarios/identify/synthetic.yaml --out " + out.string(),
                (out.string() + ".log")),
            0)
      << slurp(out.string() + ".log");
  for (const char* f : {"model.yaml", "identification.json", "report.md", "fit_estimation.csv",
                        "fit_validation.csv", "static_fit.csv", "replay.yaml",
                        "fit_estimation_free_run.csv", "kstep_validation.csv", "uncertainty.yaml",
                        "inputs/synthetic.yaml", "inputs/synthetic_40s.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto j = nlohmann::json::parse(slurp((out / "identification.json").string()));
  EXPECT_EQ(j["dynamic"]["delay_samples_h"], 1);
  EXPECT_EQ(j["dynamic"]["delay_samples_v"], 1);
  EXPECT_GT(j["dynamic"]["fit"]["alpha_v"]["estimation_free_run_pct"].get<double>(), 90.0);
  ASSERT_EQ(j["dynamic"]["fit"]["w_v_rpm"]["horizon_pct"].size(), 3u);
  EXPECT_GT(j["dynamic"]["fit"]["w_v_rpm"]["horizon_pct"][0].get<double>(), 90.0);
  // The uncertainty file loads against the model written beside it (names, nominal values).
  const auto u = tras::config::loadUncertaintyFile((out / "uncertainty.yaml").string());
  EXPECT_EQ(u.parameters.size(), j["dynamic"]["estimates"].size());
  EXPECT_EQ(u.samples.size(), 10u);
  // The truth of make_synthetic.cpp (first line of the data file).
  const std::map<std::string, double> truth = {{"inv_I_h", 40700},       {"inv_I_v", 5490},
                                               {"D_h", 0.02735893623},   {"J_v", 0.02765343434},
                                               {"k_fh", 0.007067954376}, {"k_fv", 0.010803075},
                                               {"g_c", 0.0540621648},    {"g_s", 0.088920741},
                                               {"k_hv", 0.005009944783}, {"c_vh", 0.01603803406}};
  ASSERT_EQ(j["dynamic"]["estimates"].size(), truth.size());
  for (const auto& e : j["dynamic"]["estimates"]) {
    const double t = truth.at(e["key"]);
    EXPECT_NEAR(e["value"].get<double>(), t, 0.02 * std::abs(t)) << e["key"];
  }
  EXPECT_GT(j["dynamic"]["fit"]["alpha_v"]["validation_pct"].get<double>(), 90.0);
  EXPECT_GT(j["dynamic"]["fit"]["alpha_h"]["k_step_validation_pct"].get<double>(), 90.0);
  // The model file loads with the project's loader and carries the estimates.
  const auto lm = tras::config::loadModelFile((out / "model.yaml").string());
  EXPECT_NEAR(tras::config::parameterValue(lm.model, "J_v"), truth.at("J_v"),
              0.02 * truth.at("J_v"));
  // ... and runs through `tras simulate`, reproducing the validation free run.
  ASSERT_EQ(run("simulate " + (out / "replay.yaml").string() + " --quiet --out " +
                    (out / "replay").string(),
                out.string() + ".sim.log"),
            0)
      << slurp(out.string() + ".sim.log");
  const auto tr = tras::config::readCsv((out / "replay" / "traces.csv").string());
  const auto fv = tras::config::readCsv((out / "fit_validation.csv").string());
  ASSERT_EQ(tr.column("alpha_v").size(), fv.column("alpha_v_sim").size());
  for (std::size_t k = 0; k < tr.column("alpha_v").size(); k += 97) {
    EXPECT_NEAR(tr.column("alpha_v")[k], fv.column("alpha_v_sim")[k], 1e-6);
    EXPECT_NEAR(tr.column("w_h_rpm")[k], fv.column("w_h_rpm_sim")[k], 1e-3);
  }
}

TEST(IdentifyCli, BadDataExitsTwoNamingTheFile) {
  const fs::path dir = fs::temp_directory_path() / "tras_identify_cli_bad";
  fs::remove_all(dir);  // a folder left by an earlier run would be refused as another run
  fs::create_directories(dir);
  {
    std::ofstream d(dir / "bad.csv");
    d << "t,u_h,u_v,alpha_h,alpha_v,w_h_rpm,w_v_rpm\n";
    for (int k = 0; k < 20; ++k) d << (k == 11 ? 0.05 : 0.01 * k) << ",0.1,0.3,0,0,10,10\n";
    std::ofstream c(dir / "bad.yaml");
    c << "format: tras-identify/1\nname: bad\nmodel: " << TRAS_SOURCE_DIR
      << "/scenarios/models/inteco.yaml\ndata:\n  estimation: {file: bad.csv}\ndynamic:\n  free: "
         "{k_fh: {}}\n";
  }
  const std::string log = (dir / "log.txt").string();
  EXPECT_EQ(
      run("identify " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string(), log), 2);
  const std::string msg = slurp(log);
  EXPECT_NE(msg.find("bad.csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find("time, sample 11"), std::string::npos) << msg;
  // The same again into the folder the failed run left (its inputs/, no manifest): refused as an
  // unfinished run, and --force replaces it (the data error again, not a folder error).
  EXPECT_EQ(
      run("identify " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string(), log), 2);
  ASSERT_TRUE(fs::exists(dir / "out" / "inputs"));  // the failed run copied its inputs first
  EXPECT_NE(slurp(log).find("unfinished run"), std::string::npos) << slurp(log);
  EXPECT_EQ(run("identify " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string() +
                    " --force",
                log),
            2);
  EXPECT_NE(slurp(log).find("time, sample 11"), std::string::npos) << slurp(log);
}

TEST(IdentifyCli, RealRigLogLayoutLoadsAndTheCutIsPrinted) {
  // The rig's real-time log layout (rig_real_layout.mat, see mat_v5_fixtures.hpp): three rt_*
  // structures with time, rt_angles one sample earlier. A short fit, for the data path only.
  const fs::path dir = fs::temp_directory_path() / "tras_identify_cli_mat";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string fix = std::string(TRAS_SOURCE_DIR) + "/tests/identify/fixtures/";
  {
    std::ofstream c(dir / "mat.yaml");
    c << "format: tras-identify/1\nname: mat\nmodel: " << TRAS_SOURCE_DIR
      << "/scenarios/models/inteco.yaml\ndata:\n  estimation:\n    file: " << fix
      << "rig_real_layout.mat\n    mapping:\n"
         "      u_h: {var: rt_inputs, signal: 1, column: 1}\n"
         "      u_v: {var: rt_inputs, signal: 1, column: 2}\n"
         "      alpha_h: {var: rt_angles, signal: 1}\n"
         "      alpha_v: {var: rt_angles, signal: 2}\n"
         "      w_h: {var: rt_speeds, signal: 1}\n"
         "      w_v: {var: rt_speeds, signal: 2}\n"
         "dynamic:\n  free: {k_fv: {min: 0, max: 1}}\n  outputs: {alpha_v: 1}\n"
         "  segment_s: 0.1\n  max_iterations: 2\n  covariance: false\n";
  }
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(
      run("identify " + (dir / "mat.yaml").string() + " --out " + (dir / "out").string(), log), 0)
      << slurp(log);
  const std::string msg = slurp(log);
  EXPECT_NE(
      msg.find("rig_real_layout.mat: aligned on the common time range [0.01, 0.5] s: "
               "'rt_angles.time' (0 to 0.5 s) lost 1 sample(s) at the start and 0 at the end"),
      std::string::npos)
      << msg;
  EXPECT_NE(msg.find("estimation data: 50 samples at Ts = 0.01 s"), std::string::npos) << msg;
  const auto j = nlohmann::json::parse(slurp((dir / "out" / "identification.json").string()));
  ASSERT_EQ(j["dynamic"]["data_alignment"].size(), 1u);
}
