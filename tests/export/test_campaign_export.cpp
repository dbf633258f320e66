// End to end: a (small) campaign's best controller exports from its run directory to all four
// formats with the campaign recorded, `verify` accepts every file, and the runtime loaded from
// the exported JSON reproduces the engine's trace of the tuned controller bitwise.
#include <gtest/gtest.h>

#include <string>

#include "config/scenario.hpp"
#include "engine/campaign.hpp"
#include "engine/evaluate.hpp"
#include "export/formats.hpp"
#include "runtime/gain_file.hpp"
#include "sim/closed_loop.hpp"
#include "sim/integrators.hpp"
#include "tests/export/export_test_util.hpp"

namespace {

namespace fs = std::filesystem;

TEST(CampaignExport, BestControllerExportsVerifiesAndMatchesTheEngine) {
  const fs::path dir = tras::test::tempDir("gains_campaign");
  const std::string src = TRAS_SOURCE_DIR;
  // The paper's campaign, shrunk to 2 x 4 random evaluations per plane.
  const std::string campaign =
      "format: tras-campaign/1\nname: tiny\ndescription: test\n"
      "scenarios:\n  - {file: " +
      src +
      "/scenarios/paper_step.yaml, weight: 1}\n"
      "controller:\n  base: " +
      src +
      "/scenarios/controllers/dilqrc_paper.yaml\n"
      "mode: decoupled\nsearch:\n"
      "  - {name: horizontal.Q11, lower: 300, upper: 1000, scale: log}\n"
      "  - {name: vertical.Q11, lower: 3000, upper: 10000, scale: log}\n"
      "objective: {metric: st_plus_ov, aggregate: sum}\n"
      "tuner: {name: random, options: {batch: 4}}\nbudget: 4\nseed: 3\nthreads: 1\n";
  tras::test::writeFile(dir / "tiny.yaml", campaign);
  tras::engine::RunOptions ro;
  ro.results_root = (dir / "results").string();
  ro.run_id = "r1";
  const auto res =
      tras::engine::runCampaign(tras::engine::loadCampaign((dir / "tiny.yaml").string()), ro);
  ASSERT_TRUE(res.completed);
  const fs::path run = dir / "results" / "tiny" / "r1";

  tras::exporter::ExportOptions eo;
  const tras::exporter::GainSet gs = tras::exporter::fromSource(run.string(), eo);
  EXPECT_EQ(gs.provenance.campaign, "tiny");
  EXPECT_EQ(gs.provenance.run_id, "r1");
  EXPECT_EQ(gs.provenance.campaign_fnv1a64.size(), 16u);
  bool has_campaign = false, has_scenario = false;
  for (const auto& f : gs.provenance.files) {
    has_campaign |= f.role == "campaign" && f.sha256.size() == 64;
    has_scenario |= f.role == "scenario" && f.sha256.size() == 64;
  }
  EXPECT_TRUE(has_campaign);
  EXPECT_TRUE(has_scenario);

  const fs::path out = dir / "out";
  fs::create_directories(out);
  tras::test::writeFile(out / "g.json", tras::exporter::toJson(gs));
  tras::test::writeFile(out / "g.m", tras::exporter::toMScript(gs));
  tras::test::writeFile(out / "g.h", tras::exporter::toCHeader(gs));
  tras::exporter::writeMat(gs, (out / "g.mat").string());
  for (const char* ext : {"json", "mat", "m", "h"}) {
    const auto v = tras::exporter::verify((out / (std::string("g.") + ext)).string(), 0.01);
    EXPECT_TRUE(v.ok) << ext << ": " << v.error;
  }

  // SIL: the tuned controller (engine) vs the runtime built from the exported file.
  const auto s = tras::config::loadScenario(src + "/scenarios/paper_step.yaml");
  const auto ev = tras::engine::evaluate(
      s, tras::engine::buildController(
             tras::config::loadControllerFile((run / "best_controller.yaml").string()))
             .controller);
  tras::runtime::DecoupledDilqrcGains<1, 1> g;
  const auto st = tras::runtime::loadInto((out / "g.json").string(), g);
  ASSERT_TRUE(st.ok) << st.message();
  const tras::sim::DecoupledDilqrc<1, 1> rig(g.h, g.v);
  const auto er = tras::engine::evaluate(s, tras::engine::AnyController(rig));
  ASSERT_EQ(er.trace.t.size(), ev.trace.t.size());
  double d = 0;
  for (std::size_t k = 0; k < er.trace.t.size(); ++k)
    for (int j = 0; j < 2; ++j) {
      d = std::max(d, std::abs(er.trace.u[k][j] - ev.trace.u[k][j]));
      d = std::max(d, std::abs(er.trace.y_seen[k][static_cast<std::size_t>(j)] -
                               ev.trace.y_seen[k][static_cast<std::size_t>(j)]));
    }
  EXPECT_EQ(d, 0.0);
  EXPECT_EQ(er.horizontal.settling_time, ev.horizontal.settling_time);
  fs::remove_all(dir);
}

}  // namespace
