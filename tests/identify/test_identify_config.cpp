// Identification options that Ceres would reject, or that make no sense, are refused when the
// config is loaded (InputError naming the key); `tras identify` then exits 2 and writes nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "identify/identify_config.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kSrc = TRAS_SOURCE_DIR;

// A valid config (dynamic + static) with `dyn` and `stat` appended to those sections and `data`
// to the data section.
std::string config(const std::string& dyn, const std::string& stat = "",
                   const std::string& data = "") {
  return "format: tras-identify/1\nname: cfg\nmodel: " + kSrc +
         "/scenarios/models/inteco_poly.yaml\n"
         "data:\n  estimation: {file: " +
         kSrc + "/scenarios/identify/synthetic_40s.csv}\n  validation_split: 0.25\n" + data +
         "dynamic:\n  free: {k_fh: {min: 0, max: 0.1}}\n" + dyn + "static:\n  tail: " + kSrc +
         "/scenarios/data/tras_static_tail_rotor.csv\n  main: " + kSrc +
         "/scenarios/data/tras_static_main_rotor.csv\n  paper_model: " + kSrc +
         "/scenarios/models/paper.yaml\n" + stat;
}

fs::path writeConfig(const std::string& text, const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tras_identify_cfg_" + std::to_string(getpid()));
  fs::create_directories(d);
  std::ofstream(d / name) << text;
  return d / name;
}

struct Case {
  std::string dyn, stat, data;
  std::string key;       // expected InputError::key()
  std::string fragment;  // expected in the message
};

const Case kCases[] = {
    {"  max_iterations: 0\n", "", "", "dynamic.max_iterations", "at least 1"},
    {"  max_iterations: -1\n", "", "", "dynamic.max_iterations", "at least 1"},
    {"  threads: 0\n", "", "", "dynamic.threads", "1..256"},
    {"  threads: -4\n", "", "", "dynamic.threads", "1..256"},
    {"  threads: 257\n", "", "", "dynamic.threads", "1..256"},
    {"  threads: 100000\n", "", "", "dynamic.threads", "1..256"},
    {"  continuity_weight: -1\n", "", "", "dynamic.continuity_weight", ">= 0"},
    {"  continuity_weight: .nan\n", "", "", "dynamic.continuity_weight", "finite number"},
    {"  continuity_weight: .inf\n", "", "", "dynamic.continuity_weight", "finite number"},
    {"  segment_s: 0\n", "", "", "dynamic.segment_s", "positive"},
    {"  segment_s: -5\n", "", "", "dynamic.segment_s", "positive"},
    {"  segment_s: 0.015\n", "", "  resample: true\n  Ts: 0.01\n", "dynamic.segment_s",
     "at least two samples (2 x Ts = 0.020000 s)"},
    {"  correlation_warning: 1.5\n", "", "", "dynamic.correlation_warning", "in (0, 1)"},
    {"  k_step_stride: 0\n", "", "", "dynamic.k_step_stride", "1..100000"},
    {"  k_step: 0\n", "", "", "dynamic.k_step", "1..100000"},
    {"  k_step_horizons_s: []\n", "", "", "dynamic.k_step_horizons_s", "1..10 horizons"},
    {"  k_step_horizons_s: [0.1, -1]\n", "", "", "dynamic.k_step_horizons_s[1]", "(0, 600]"},
    {"  lead_in_s: -1\n", "", "", "dynamic.lead_in_s", "0..60 s"},
    {"  bootstrap: {refits: 1}\n", "", "", "dynamic.bootstrap.refits", "at least 2"},
    {"  bootstrap: {refits: -3}\n", "", "", "dynamic.bootstrap.refits", "0..1000"},
    {"  bootstrap: {block_s: -1}\n", "", "", "dynamic.bootstrap.block_s", "0..3600"},
    {"  bootstrap: {max_iterations: 0}\n", "", "", "dynamic.bootstrap.max_iterations", "1..10000"},
    {"  bootstrap: {refit: 5}\n", "", "", "dynamic.bootstrap.refit", "unknown key"},
    {"  delay: {u_h: {min: 2, max: 1}}\n", "", "", "dynamic.delay.u_h", "min <= initial"},
    {"  delay: {u_h: {max: 2}, x: 1}\n", "", "", "dynamic.delay.x", "unknown key"},
    {"", "  loss: huber\n  loss_scale: 0\n", "", "static.loss_scale", "positive"},
    {"", "  loss: huber\n  loss_scale: -0.1\n", "", "static.loss_scale", "positive"},
};

TEST(IdentifyConfig, RefusesOptionsCeresWouldRejectNamingTheKey) {
  int i = 0;
  for (const Case& c : kCases) {
    const fs::path f =
        writeConfig(config(c.dyn, c.stat, c.data), "case" + std::to_string(i++) + ".yaml");
    try {
      tras::identify::loadIdentifyConfig(f.string());
      ADD_FAILURE() << "accepted: " << c.dyn << c.stat;
    } catch (const tras::InputError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
    }
  }
}

TEST(IdentifyConfig, AcceptsTheLimits) {
  const auto c = tras::identify::loadIdentifyConfig(
      writeConfig(config("  max_iterations: 1\n  threads: 256\n  continuity_weight: 0\n"
                         "  segment_s: 0.02\n",
                         "  loss: cauchy\n  loss_scale: 1e-3\n", "  resample: true\n  Ts: 0.01\n"),
                  "limits.yaml")
          .string());
  EXPECT_EQ(c.fit.max_iterations, 1);
  EXPECT_EQ(c.fit.threads, 256);
  EXPECT_EQ(c.fit.continuity_weight, 0.0);
  EXPECT_EQ(c.fit.segment_s, 0.02);
  EXPECT_EQ(c.static_opt.loss_scale, 1e-3);
}

// End to end: the refused option exits 2 naming the key and leaves no model.yaml behind.
TEST(IdentifyConfig, CliExitsTwoAndWritesNoModel) {
  const fs::path f = writeConfig(config("  max_iterations: -1\n"), "cli.yaml");
  const fs::path out = f.parent_path() / "out";
  fs::remove_all(out);
  const fs::path log = f.parent_path() / "cli.log";
  const std::string cmd = std::string(TRAS_BINARY) + " identify " + f.string() + " --out " +
                          out.string() + " > " + log.string() + " 2>&1";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 2);
  std::ifstream in(log);
  const std::string msg{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_NE(msg.find("dynamic.max_iterations: expected at least 1"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(out / "model.yaml"));
}
}  // namespace

TEST(IdentifyConfig, SpeedMapsAndPerInputDelays) {
  std::string text = config("  delay: {u_h: {initial: 1, min: 0, max: 3}, u_v: {max: 2}}\n");
  const std::string free = "  free: {k_fh: {min: 0, max: 0.1}}\n";
  auto with = [&](const std::string& f) {
    std::string t = text;
    t.replace(t.find(free), free.size(), f);
    return t;
  };
  const auto c = tras::identify::loadIdentifyConfig(
      writeConfig(
          with("  free: {main.speed_offset: {min: -300, max: 300}, tail.speed_scale: {}}\n"),
          "maps.yaml")
          .string());
  ASSERT_EQ(c.fit.free.size(), 2u);
  EXPECT_EQ(c.fit.free[0].index, tras::identify::kMainOffset);
  EXPECT_EQ(c.fit.free[1].index, tras::identify::kTailScale);
  EXPECT_EQ(c.fit.free[1].lower, 0.5);  // a scale without bounds gets [0.5, 2]
  EXPECT_EQ(c.fit.free[1].upper, 2.0);
  EXPECT_EQ(c.fit.delay[0].initial, 1);
  EXPECT_EQ(c.fit.delay[0].max, 3);
  EXPECT_EQ(c.fit.delay[1].min, 0);
  EXPECT_EQ(c.fit.delay[1].max, 2);
  const std::pair<std::string, std::string> bad[] = {
      {"  free: {main.speed_scale: {min: 0, max: 2}}\n", "min > 0 for a speed scale"},
      {"  free: {main.speed_offset: {min: 10, max: 20}}\n", "lies outside [min, max]"},
      {"  free: {main.speed_offset: {}, a_v: {}}\n", "rotor-speed damping a_v"},
  };
  int i = 0;
  for (const auto& [f, frag] : bad) {
    const fs::path p = writeConfig(with(f), "map_bad" + std::to_string(i++) + ".yaml");
    try {
      tras::identify::loadIdentifyConfig(p.string());
      ADD_FAILURE() << "accepted: " << f;
    } catch (const tras::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("dynamic.free."), std::string::npos) << e.what();
    }
  }
}
