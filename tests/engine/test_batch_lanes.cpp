// The batch evaluator on SIMD lanes (engine::evaluateLanes): groups of candidates on one
// scenario, cut by slices, with design failures among them, score as the serial one-by-one
// scorer bit for bit; the paper campaign (its tuning, a short PSO) writes the same journal,
// history and best for every lane width (TRAS_LANES = 1, 4, 8: child processes, since the width
// is the process's) and thread count.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/batch.hpp"
#include "engine/campaign.hpp"
#include "engine/evaluate_lanes.hpp"
#include "tests/engine/batch_slices.hpp"

namespace fs = std::filesystem;
using namespace tras;

namespace {

const std::string kSrc = TRAS_SOURCE_DIR;

/// 11 horizontal-phase candidates over the paper's box, two of them design failures (3, 9).
std::vector<engine::ControllerSpec> batchOf(const config::CampaignFile& c) {
  const engine::ControllerSpec base = engine::controllerSpec(c.base);
  const std::vector<config::SearchParameter> ps{c.search[0], c.search[1]};
  std::vector<engine::ControllerSpec> b;
  for (int i = 0; i < 11; ++i) {
    const double u = i / 10.0, v = (i * 7 % 11) / 10.0;
    const std::vector<double> x{c.search[0].lower * std::pow(100.0, u),
                                c.search[1].lower * std::pow(100.0, v)};
    b.push_back(engine::applyParameters(base, ps, x));
  }
  b[3].planes[0].design.R = -1;  // no Riccati solution: a design failure inside a lane group
  b[9].planes[0].design.R = -1;
  return b;
}

void expectSameScores(const std::vector<engine::CandidateScore>& got,
                      const std::vector<engine::CandidateScore>& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].cost, want[i].cost) << what << ", candidate " << i;
    EXPECT_EQ(got[i].status, want[i].status) << what << ", candidate " << i;
    EXPECT_EQ(got[i].failure, want[i].failure) << what << ", candidate " << i;
    EXPECT_EQ(got[i].violation, want[i].violation) << what << ", candidate " << i;
    EXPECT_EQ(got[i].model_costs, want[i].model_costs) << what << ", candidate " << i;
    ASSERT_EQ(got[i].scenarios.size(), want[i].scenarios.size());
    for (std::size_t j = 0; j < got[i].scenarios.size(); ++j) {
      const auto &a = got[i].scenarios[j], &b = want[i].scenarios[j];
      EXPECT_EQ(a.cost, b.cost) << what << ", candidate " << i << ", run " << j;
      for (const auto& [p, q] : {std::pair{a.horizontal, b.horizontal}, {a.vertical, b.vertical}}) {
        EXPECT_EQ(p.st, q.st);
        EXPECT_EQ(p.ov, q.ov);
        EXPECT_EQ(p.iae, q.iae);
        EXPECT_EQ(p.tv, q.tv);
        EXPECT_EQ(p.iac, q.iac);
      }
    }
  }
}

/// Slices of [0, n·S) in `parts`, each evaluated on its own candidates as a worker does.
std::vector<engine::CandidateScore> bySlices(const std::vector<engine::ControllerSpec>& batch,
                                             const engine::CampaignContext& ctx, std::size_t parts,
                                             int threads) {
  return test::evaluateBySlices(batch, ctx, engine::Phase::Horizontal, parts, threads);
}

/// The paper campaign (paper.yaml: its scenario, controller, search, objective and PSO
/// settings) with a short PSO: 13 particles (groups of 8 and 4 leave partial ones) x 4.
std::string shortPaperCampaign(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path f = dir / "paper_short.yaml";
  std::ofstream(f)
      << "format: tras-campaign/1\nname: paper_short\n"
         "scenarios:\n  - {file: "
      << kSrc << "/scenarios/paper_step_tuning.yaml, weight: 1}\n"
      << "controller: {base: " << kSrc << "/scenarios/controllers/dilqrc_paper.yaml}\n"
      << "mode: decoupled\nsearch:\n"
         "  - {name: horizontal.Q11, lower: 53.8933, upper: 5389.33, scale: log}\n"
         "  - {name: horizontal.R,   lower: 0.094,   upper: 9.4,     scale: log}\n"
         "  - {name: vertical.Q11,   lower: 609.730, upper: 60973.0, scale: log}\n"
         "  - {name: vertical.R,     lower: 0.016,   upper: 1.6,     scale: log}\n"
         "objective: {metric: st_plus_ov, aggregate: sum, failure_penalty: 1000, "
         "unsettled_penalty: 100}\n"
         "tuner:\n  name: pso\n  options: {swarm: 13, iterations: 4, w: 1, w_damp: 0.99, c1: 2, "
         "c2: 2, vclamp: 0.1}\n"
         "budget: 52\nseed: 1\nthreads: 0\n";
  return f.string();
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The journal without its header line (which names the run).
std::string evalLines(const fs::path& run_dir) {
  const std::string j = slurp(run_dir / "journal.jsonl");
  const std::size_t nl = j.find('\n');
  return nl == std::string::npos ? "" : j.substr(nl + 1);
}

}  // namespace

// Nominal (1 scenario) and robust (3 sampled models: 3 runs per candidate) contexts: the batch,
// on 1 and 2 threads and in slices that cut lane groups, scores as scoreCandidate (design and
// one evaluate() per run).
TEST(BatchLanes, GroupsAndSlicesScoreAsTheSerialScorer) {
  std::printf("lane width %d\n", engine::laneWidth());
  for (int models : {0, 3}) {
    config::CampaignFile c = engine::loadCampaign(kSrc + "/scenarios/campaigns/paper_robust.yaml");
    c.uncertainty.models = static_cast<std::size_t>(models);
    const engine::CampaignContext ctx = engine::prepareContext(c);
    const std::vector<engine::ControllerSpec> batch = batchOf(c);
    std::vector<engine::CandidateScore> serial;
    for (const auto& b : batch)
      serial.push_back(engine::scoreCandidate(b, ctx, engine::Phase::Horizontal));
    ASSERT_EQ(serial[3].status, engine::CandidateStatus::DesignFailed);
    ASSERT_EQ(serial[9].status, engine::CandidateStatus::DesignFailed);
    EXPECT_EQ(serial[0].status, engine::CandidateStatus::Ok);
    if (models == 0) {  // a settled candidate (ST + OV ~ 3.4) and one that does not settle (+100)
      EXPECT_LT(serial[0].cost, 5);
      EXPECT_GT(serial[8].cost, 100);
    }
    const std::string m = std::to_string(models) + " models";
    for (int threads : {1, 2})
      expectSameScores(engine::evaluateBatch(batch, ctx, engine::Phase::Horizontal, threads),
                       serial, m + ", " + std::to_string(threads) + " threads");
    for (std::size_t parts : {2u, 3u, 5u, 11u})
      expectSameScores(bySlices(batch, ctx, parts, 2), serial,
                       m + ", " + std::to_string(parts) + " slices");
  }
}

// Run by CampaignIdenticalForLaneWidthsAndThreads in a child process with TRAS_LANES set: the
// short paper campaign on 1 and 2 threads into $TRAS_BATCH_LANES_OUT, and the groups test.
TEST(BatchLanes, DISABLED_CampaignChild) {
  const char* out = std::getenv("TRAS_BATCH_LANES_OUT");
  ASSERT_NE(out, nullptr);
  const config::CampaignFile c = engine::loadCampaign(shortPaperCampaign(out));
  for (int threads : {1, 2}) {
    engine::RunOptions o;
    o.results_root = (fs::path(out) / "results").string();
    o.run_id = "t" + std::to_string(threads);
    o.threads = threads;
    const engine::CampaignResult r = engine::runCampaign(c, o);
    ASSERT_TRUE(r.completed);
    EXPECT_EQ(r.evaluations, 104u);
  }
  std::ofstream(fs::path(out) / "width") << engine::laneWidth();
}

TEST(BatchLanes, CampaignIdenticalForLaneWidthsAndThreads) {
  const fs::path root =
      fs::temp_directory_path() / ("tras_batch_lanes_" + std::to_string(getpid()));
  fs::remove_all(root);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::string journal, history, best;
  for (int lanes : {1, 4, 8}) {
    const fs::path out = root / ("lanes" + std::to_string(lanes));
    const std::string cmd = "TRAS_LANES=" + std::to_string(lanes) + " TRAS_BATCH_LANES_OUT='" +
                            out.string() + "' '" + self +
                            "' --gtest_also_run_disabled_tests "
                            "--gtest_filter='BatchLanes.DISABLED_CampaignChild:BatchLanes."
                            "GroupsAndSlicesScoreAsTheSerialScorer' > '" +
                            (root / ("child" + std::to_string(lanes) + ".log")).string() + "' 2>&1";
    fs::create_directories(root);
    ASSERT_EQ(std::system(cmd.c_str()), 0)
        << "TRAS_LANES=" << lanes << ":\n"
        << slurp(root / ("child" + std::to_string(lanes) + ".log"));
    std::printf("TRAS_LANES=%d: lane width %s\n", lanes, slurp(out / "width").c_str());
    for (const char* t : {"t1", "t2"}) {
      const fs::path run = out / "results" / "paper_short" / t;
      const std::string j = evalLines(run), h = slurp(run / "history.csv"),
                        b = slurp(run / "best.json");
      ASSERT_FALSE(j.empty()) << run;
      ASSERT_FALSE(h.empty() || b.empty()) << run;
      if (journal.empty()) {
        journal = j, history = h, best = b;
        continue;
      }
      EXPECT_EQ(j, journal) << "journal of TRAS_LANES=" << lanes << ", " << t;
      EXPECT_EQ(h, history) << "history of TRAS_LANES=" << lanes << ", " << t;
      EXPECT_EQ(b, best) << "best of TRAS_LANES=" << lanes << ", " << t;
    }
  }
  fs::remove_all(root);
}
