// results/verdict and its rendering: a failed, mostly saturated or non-tracking run is marked in
// tables.md / tables.json (NOT A RESULT, numbers in parentheses, a note), never plain numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "results/tables.hpp"
#include "results/verdict.hpp"

namespace fs = std::filesystem;
using namespace tras;

namespace {
// A 10 s trace at Ts = 0.01: r_v a sine of amplitude 0.2, y starting at `y0` and staying there.
sim::ClosedLoopTrace stillTrace(double y0) {
  sim::ClosedLoopTrace tr;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    tr.t.push_back(t);
    tr.r.push_back({0.0, 0.2 * std::sin(2 * M_PI * 0.05 * t)});
    tr.y_seen.push_back({0.0, y0});
  }
  return tr;
}
}  // namespace

TEST(Verdict, StandingStillIaeIsTheReferencesDistanceFromTheStart) {
  auto want = [](double y0) {
    double w = 0;
    for (int k = 0; k <= 1000; ++k)
      w += 0.01 * std::abs(0.2 * std::sin(0.1 * M_PI * 0.01 * k) - y0);
    return w;
  };
  // Over 10 s (half a period of 0.05 Hz) |0.2 sin| averages 0.2 * 2 / pi = 0.127 rad.
  EXPECT_NEAR(results::standingStillIae(stillTrace(0.0), 1), want(0.0), 1e-9);
  EXPECT_NEAR(want(0.0), 0.2 * 2 / M_PI * 10, 0.01);
  EXPECT_DOUBLE_EQ(results::standingStillIae(stillTrace(0.0), 0), 0.0);  // a constant 0 reference
  // From the pitch's rest angle: |r + 0.5| everywhere.
  EXPECT_NEAR(results::standingStillIae(stillTrace(-0.5), 1), want(-0.5), 1e-9);
  EXPECT_NEAR(want(-0.5), 0.5 * 10.01 + 0.2 * 2 / M_PI * 10, 0.01);
}

TEST(Verdict, ThresholdsSaturatedAndTracking) {
  metrics::PlaneMetrics m;
  m.sat_fraction = 0.5, m.iae = 0.99;
  results::PlaneVerdict v = results::planeVerdict(m, 1.0);
  EXPECT_TRUE(v.ok());
  EXPECT_NEAR(v.tracking_ratio, 0.99, 1e-12);
  EXPECT_EQ(results::verdictText(v), "");
  m.sat_fraction = 0.51, m.iae = 1.0;
  v = results::planeVerdict(m, 1.0);
  EXPECT_TRUE(v.saturated);
  EXPECT_TRUE(v.not_tracking);  // IAE equal to standing still: no better than not moving
  EXPECT_EQ(results::verdictText(v),
            "saturated 51 % of the run; does not track its reference (IAE 1.00 x that of an "
            "output that never moved)");
  m.iae = 50;  // nothing to track: not judged
  EXPECT_FALSE(results::planeVerdict(m, 0.0).not_tracking);
  EXPECT_TRUE(std::isnan(results::planeVerdict(m, std::nan("")).tracking_ratio));
}

TEST(Verdict, TablesMarkNonResultsAndKeepThemInJson) {
  results::AssessmentTables t;
  t.campaign = "c", t.label = "DILQRC";
  results::MetricTable m;
  m.title = "Observer study", m.scenario = "observer", m.keys = {"iae", "tv"};
  results::MetricRow good;
  good.controller = "slow", good.plane = "vertical", good.ours = {1.81, 457.56};
  good.paper = {std::nan(""), std::nan("")}, good.sat_fraction = 0.013, good.tracking_ratio = 0.36;
  results::MetricRow bad = good;
  bad.controller = "fast", bad.ours = {19.59, 4295.13}, bad.sat_fraction = 0.988;
  bad.tracking_ratio = 3.85;
  results::MetricRow failed = good;
  failed.controller = "x", failed.failed = true, failed.failure = "end stop at t = 2 s";
  m.rows = {good, bad, failed};
  t.tables.push_back(m);

  const std::string md = results::tablesMarkdown(t);
  EXPECT_NE(md.find("| slow | vertical | 1.81 | – | 457.56 | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("| fast (NOT A RESULT) | vertical | (19.59) | – | (4295.13) | – |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| x (FAILED) | vertical | (1.81) |"), std::string::npos) << md;
  EXPECT_NE(md.find("> fast, vertical: saturated 99 % of the run; does not track its reference "
                    "(IAE 3.85 x"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("> x, vertical: the run failed (end stop at t = 2 s)."), std::string::npos)
      << md;
  EXPECT_FALSE(good.why().size());

  const fs::path dir = fs::temp_directory_path() / "tras_verdict_tables";
  fs::create_directories(dir);
  results::writeTables(dir, t);
  const results::AssessmentTables back = results::readTables(dir);
  ASSERT_EQ(back.tables.size(), 1u);
  ASSERT_EQ(back.tables[0].rows.size(), 3u);
  EXPECT_TRUE(back.tables[0].rows[0].isResult());
  EXPECT_FALSE(back.tables[0].rows[1].isResult());
  EXPECT_NEAR(back.tables[0].rows[1].sat_fraction, 0.988, 1e-12);
  EXPECT_NEAR(back.tables[0].rows[1].tracking_ratio, 3.85, 1e-12);
  EXPECT_EQ(back.tables[0].rows[2].failure, "end stop at t = 2 s");
  EXPECT_EQ(results::tablesMarkdown(back), md);
}
