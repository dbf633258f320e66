// `tras report` on real runs: `tras simulate` (closed loop) and `tras analyze --out --json`
// outputs; the figures' data equal traces.csv, the tables the metrics, the margins read off the
// written frequency response agree with the analysis' own, and bad input exits 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "report/freqresp.hpp"
#include "report/gnuplot.hpp"
#include "report/table.hpp"
#include "tests/report/fixtures.hpp"

namespace tras::report {
namespace {
using namespace tras::report::test;

int tras(const std::string& args, const fs::path& out = "/dev/null") {
  const std::string cmd = "cd '" + std::string(TRAS_SOURCE_DIR) + "' && " + TRAS_BINARY + " " +
                          args + " > '" + out.string() + "' 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(ReportCli, SimulateThenReport) {
  const fs::path d = freshDir("cli-sim");
  ASSERT_EQ(tras("simulate scenarios/paper_step.yaml --controller "
                 "scenarios/controllers/dilqrc_paper.yaml --quiet --out " +
                 (d / "run").string()),
            0);
  ASSERT_EQ(tras("report " + (d / "run").string(), d / "out.txt"), 0) << slurp(d / "out.txt");
  EXPECT_NE(slurp(d / "out.txt").find("report.html"), std::string::npos);
  const auto traces = readTable((d / "run" / "traces.csv").string());
  const auto metrics = readTable((d / "run" / "metrics.csv").string());
  ASSERT_TRUE(traces && metrics);
  const std::string md = slurp(d / "run" / "report.md");
  // the metrics row of the horizontal plane, as metrics.csv has it (2 decimals)
  const auto rt = metrics->numbers("rise_time_s"), iae = metrics->numbers("iae");
  char row[128];
  std::snprintf(row, sizeof row, "| dilqrc_paper | horizontal | %.2f |", rt[0]);
  EXPECT_NE(md.find(row), std::string::npos) << md;
  std::snprintf(row, sizeof row, "| vertical | IAE | %.2f | 0.52 |", iae[1]);  // Table 5
  EXPECT_NE(md.find(row), std::string::npos) << md;
  EXPECT_NE(md.find("`inputs/paper_table3.yaml`"), std::string::npos);
  if (!findGnuplot("").found) GTEST_SKIP() << "gnuplot is not installed: figures not checked";
  const auto blocks = readDat(d / "run" / "figures" / "response.dat");
  const Block* av = findBlock(blocks, 2, "dilqrc_paper: α_v");
  const Block* rv = findBlock(blocks, 2, "reference r_v");
  ASSERT_TRUE(av && rv);
  const auto t = traces->numbers("t"), a = traces->numbers("alpha_v"), r = traces->numbers("r_v");
  ASSERT_EQ(av->y.size(), a.size());
  for (std::size_t k : {std::size_t{0}, std::size_t{77}, a.size() / 2, a.size() - 1}) {
    EXPECT_DOUBLE_EQ(av->x[k], t[k]);
    EXPECT_NEAR(av->y[k], a[k], 1e-9 * (1 + std::abs(a[k])));
    EXPECT_DOUBLE_EQ(rv->y[k], r[k]);
  }
  const auto cb = readDat(d / "run" / "figures" / "control.dat");
  const Block* us = findBlock(cb, 2, "dilqrc_paper: u_v saturated");
  ASSERT_TRUE(us);
  const auto u = traces->numbers("u_v_sat");
  EXPECT_NEAR(us->y[123], u[123], 1e-9);
  EXPECT_TRUE(fs::exists(d / "run" / "figures" / "response.png"));
  EXPECT_TRUE(fs::exists(d / "run" / "figures" / "control.svg"));
}

TEST(ReportCli, AnalyzeMarksAgreeWithTheSampledResponse) {
  const fs::path d = freshDir("cli-analyze");
  // stdout goes beside the folder (a file in it before the run would make it a foreign folder,
  // which analyze refuses), then into it, where `tras report` reads analysis.json.
  const fs::path json_out = d.string() + ".analysis.json";
  ASSERT_EQ(
      tras("analyze scenarios/designs/paper_table3.yaml --json --out " + d.string(), json_out), 0);
  fs::rename(json_out, d / "analysis.json");
  const auto j = nlohmann::json::parse(slurp(d / "analysis.json"));
  for (const char* p : {"horizontal", "vertical"}) {
    const auto t = readTable((d / (std::string(p) + "_freqresp.csv")).string());
    ASSERT_TRUE(t);
    const Marks m = marksFromResponse(*t);
    const auto& pj = j["planes"][p];
    // independent computations: the state-space analysis vs crossings of the 401-point CSV
    EXPECT_NEAR(m.bw, pj["bandwidth"].get<double>(), 0.01 * m.bw) << p;
    EXPECT_NEAR(m.gm_db, pj["margins"]["gain_margin_db"].get<double>(), 0.05) << p;
    EXPECT_NEAR(m.gm_w, pj["margins"]["gm_frequency"].get<double>(), 0.01 * m.gm_w) << p;
    EXPECT_NEAR(m.pm_deg, pj["margins"]["phase_margin_deg"].get<double>(), 0.2) << p;
    EXPECT_NEAR(m.pm_w, pj["margins"]["pm_frequency"].get<double>(), 0.01 * m.pm_w) << p;
  }
  ASSERT_EQ(tras("report --no-figures " + d.string(), d / "out.txt"), 0) << slurp(d / "out.txt");
  const std::string md = slurp(d / "report.md");
  // continuous, then sampled margins; the paper's section 7 beside (the printed plants)
  const auto& h = j["planes"]["horizontal"];
  char row[160];
  std::snprintf(row, sizeof row, "| horizontal | %.3f | %.2f at ", h["bandwidth"].get<double>(),
                h["margins"]["gain_margin_db"].get<double>());
  EXPECT_NE(md.find(row), std::string::npos) << md;
  std::snprintf(row, sizeof row, "rad/s | %.2f at ",
                h["sampled"]["margins"]["gain_margin_db"].get<double>());
  EXPECT_NE(md.find(row), std::string::npos) << md;
  EXPECT_NE(md.find(" | 1.43 | 14 | 175 |"), std::string::npos) << md;
  EXPECT_NE(md.find("continuous = the design model's continuous-time loop"), std::string::npos);
}

TEST(ReportCli, BadInputExits2) {
  const fs::path d = freshDir("cli-bad");
  EXPECT_EQ(tras("report " + (d / "missing").string()), 2);
  EXPECT_EQ(tras("report " + d.string()), 2);  // empty: not a run directory
  writeClosedRun(d / "run", "paper-step", "x", "dilqrc", 1.0);
  EXPECT_EQ(tras("report --format gif " + (d / "run").string()), 2);
  EXPECT_EQ(tras("report --no-figures --quiet " + (d / "run").string()), 0);
}

}  // namespace
}  // namespace tras::report
