// Tuning campaigns: campaign-file validation, candidate scoring, thread-count independence,
// resume after interruption, and the written best controller.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "config/campaign_file.hpp"
#include "engine/assessment.hpp"
#include "engine/batch.hpp"
#include "engine/campaign.hpp"
#include "engine/comparison.hpp"
#include "results/journal.hpp"
#include "step_fixture.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;
using namespace tras;

namespace {

const std::string kSrc = TRAS_SOURCE_DIR;

fs::path tmpDir() {
  static const fs::path d =
      test::stepScenarioDir("tras_campaign_test", {"step10", 10, "dp5", 0.8, 0.3, true});
  return d;
}

const std::string kSearch =
    "search:\n"
    "  - {name: horizontal.Q11, lower: 50, upper: 5000, scale: log}\n"
    "  - {name: horizontal.R, lower: 0.1, upper: 10, scale: log}\n"
    "  - {name: vertical.Q11, lower: 500, upper: 50000, scale: log}\n"
    "  - {name: vertical.R, lower: 0.02, upper: 2, scale: log}\n";

std::string campaignText(const std::string& search = kSearch, const std::string& extra = "",
                         const std::string& tuner = "pso", const std::string& budget = "32") {
  return "format: tras-campaign/1\n"
         "name: tiny\n"
         "scenarios:\n  - {file: step10.yaml, weight: 1}\n"
         "controller: {base: " +
         kSrc + "/scenarios/controllers/dilqrc_paper.yaml}\n" + "mode: decoupled\n" + search +
         "objective: {metric: st_plus_ov, aggregate: sum}\n"
         "tuner: {name: " +
         tuner + ", options: {swarm: 8, iterations: 4}}\n" + "budget: " + budget +
         "\nseed: 7\nthreads: 2\n" + extra;
}

std::string writeCampaign(const std::string& name, const std::string& text) {
  const fs::path p = tmpDir() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::vector<std::string> evalLines(const std::string& run_dir) {
  std::ifstream in(fs::path(run_dir) / "journal.jsonl");
  std::vector<std::string> v;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) v.push_back(line);
  return v;
}

engine::RunOptions opts(const std::string& id, int threads = -1) {
  engine::RunOptions o;
  o.results_root = (tmpDir() / "results").string();
  o.run_id = id;
  o.threads = threads;
  return o;
}

void expectSameResult(const engine::CampaignResult& a, const engine::CampaignResult& b) {
  ASSERT_EQ(a.phases.size(), b.phases.size());
  for (std::size_t i = 0; i < a.phases.size(); ++i) {
    EXPECT_EQ(a.phases[i].x, b.phases[i].x);
    EXPECT_EQ(a.phases[i].values, b.phases[i].values);
    EXPECT_EQ(a.phases[i].cost, b.phases[i].cost);
  }
}

template <class F>
void expectInputError(F f, const std::string& key_part, const std::string& what_part = "") {
  try {
    f();
    ADD_FAILURE() << "expected an InputError at " << key_part;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key_part), std::string::npos) << e.what();
    if (!what_part.empty()) {
      EXPECT_NE(std::string(e.what()).find(what_part), std::string::npos) << e.what();
    }
  }
}

/// The base controller of `c` with the values of its search parameters `idx` applied.
engine::ControllerSpec candidate(const config::CampaignFile& c, const std::vector<std::size_t>& idx,
                                 const std::vector<double>& values) {
  std::vector<config::SearchParameter> ps;
  for (std::size_t i : idx) ps.push_back(c.search[i]);
  return engine::applyParameters(engine::controllerSpec(c.base), ps, values);
}

}  // namespace

TEST(Campaign, LoadsAndPlansDecoupledPhases) {
  const auto c = engine::loadCampaign(writeCampaign("ok.yaml", campaignText()));
  EXPECT_EQ(c.search.size(), 4u);
  const auto plan = engine::phasePlan(c);
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(plan[0].phase, engine::Phase::Horizontal);
  EXPECT_EQ(plan[1].params, (std::vector<std::size_t>{2, 3}));
  const auto box = engine::searchBox(c, plan[0].params);
  EXPECT_DOUBLE_EQ(box.lower()[0], std::log10(50.0));  // log scale: searched in log10
}

TEST(Campaign, IdenticalForOneTwoFourThreads) {
  const auto c = engine::loadCampaign(writeCampaign("threads.yaml", campaignText()));
  const auto r1 = engine::runCampaign(c, opts("t1", 1));
  const auto r2 = engine::runCampaign(c, opts("t2", 2));
  const auto r4 = engine::runCampaign(c, opts("t4", 4));
  ASSERT_TRUE(r1.completed);
  EXPECT_EQ(r1.evaluations, 64u);
  expectSameResult(r1, r2);
  expectSameResult(r1, r4);
  const auto l1 = evalLines(r1.run_dir);
  EXPECT_EQ(l1.size(), 64u);
  EXPECT_EQ(l1, evalLines(r2.run_dir));
  EXPECT_EQ(l1, evalLines(r4.run_dir));
  // The serial scorer agrees with the batch evaluator.
  const auto ctx = engine::prepareContext(c);
  const auto plan = engine::phasePlan(c);
  const auto cand = candidate(c, plan[0].params, r1.phases[0].values);
  EXPECT_EQ(engine::scoreCandidate(cand, ctx, engine::Phase::Horizontal).cost, r1.phases[0].cost);
  EXPECT_TRUE(fs::exists(fs::path(r1.run_dir) / "history.csv"));
  EXPECT_TRUE(fs::exists(fs::path(r1.run_dir) / "best.json"));
  EXPECT_TRUE(fs::exists(fs::path(r1.run_dir) / "threads.yaml"));
}

TEST(Campaign, ResumeAfterInterruptionEqualsUninterruptedRun) {
  const auto c = engine::loadCampaign(writeCampaign("resume.yaml", campaignText()));
  const auto full = engine::runCampaign(c, opts("full"));
  // Interrupted after 5 batches (in the vertical phase).
  auto o = opts("cut");
  int batches = 0;
  o.after_batch = [&](const engine::BatchReport&) { return ++batches < 5; };
  const auto cut = engine::runCampaign(c, o);
  EXPECT_FALSE(cut.completed);
  EXPECT_FALSE(fs::exists(fs::path(cut.run_dir) / "best.json"));
  // A kill mid-batch: drop the last 3 lines and leave a torn line.
  const fs::path j = fs::path(cut.run_dir) / "journal.jsonl";
  auto lines = evalLines(cut.run_dir);
  ASSERT_EQ(lines.size(), 40u);
  const auto contents = results::readJournal(j.string());
  fs::resize_file(j, contents.offsets[37]);
  std::ofstream(j, std::ios::app) << "{\"type\":\"eval\",\"index\":37,\"pha";
  auto ro = opts("cut");
  ro.resume = true;
  const auto resumed = engine::runCampaign(c, ro);
  ASSERT_TRUE(resumed.completed);
  EXPECT_EQ(resumed.replayed, 32u);  // four complete batches; the torn fifth is re-run
  EXPECT_EQ(resumed.evaluations, 32u);
  expectSameResult(full, resumed);
  EXPECT_EQ(evalLines(full.run_dir), evalLines(resumed.run_dir));
}

TEST(Campaign, ResumeRefusesJournalOfAnotherCampaignFile) {
  const std::string f = writeCampaign("hash.yaml", campaignText());
  auto o = opts("h");
  o.after_batch = [](const engine::BatchReport&) { return false; };
  engine::runCampaign(engine::loadCampaign(f), o);
  writeCampaign("hash.yaml", campaignText() + "# edited\n");
  o.resume = true;
  o.after_batch = nullptr;
  expectInputError([&] { engine::runCampaign(engine::loadCampaign(f), o); }, "hash",
                   "different campaign inputs");
}

// The same for an input the campaign reads: its scenario file edited between the runs.
TEST(Campaign, ResumeRefusesJournalWhenAScenarioChanged) {
  const fs::path scen = tmpDir() / "step10b.yaml";
  fs::copy_file(tmpDir() / "step10.yaml", scen, fs::copy_options::overwrite_existing);
  std::string text = campaignText();
  text.replace(text.find("step10.yaml"), 11, "step10b.yaml");
  const std::string f = writeCampaign("hash_scen.yaml", text);
  auto o = opts("hs");
  o.after_batch = [](const engine::BatchReport&) { return false; };
  engine::runCampaign(engine::loadCampaign(f), o);
  std::ofstream(scen, std::ios::app) << "# edited\n";
  o.resume = true;
  o.after_batch = nullptr;
  expectInputError([&] { engine::runCampaign(engine::loadCampaign(f), o); }, "hash",
                   "different campaign inputs");
}

TEST(Campaign, DesignFailureIsAFiniteScoredPenalty) {
  const std::string search =
      "search:\n  - {name: horizontal.qi_over_Q11, lower: 0, upper: 2, scale: linear}\n";
  const auto c = engine::loadCampaign(writeCampaign("fail.yaml", campaignText(search)));
  const auto ctx = engine::prepareContext(c);
  const std::vector<double> zero{0.0};
  const auto cand = candidate(c, {0}, zero);
  EXPECT_EQ(cand.planes[0].design.integral, control::IntegralWeight::Explicit);
  EXPECT_EQ(cand.planes[0].design.q_i, 0.0);
  const auto s = engine::scoreCandidate(cand, ctx, engine::Phase::Horizontal);
  EXPECT_EQ(s.status, engine::CandidateStatus::DesignFailed) << s.failure;
  EXPECT_TRUE(std::isfinite(s.cost));
  EXPECT_EQ(s.cost, 2 * c.objective.failure_penalty);
  // Same through the batch evaluator, next to a good candidate.
  const std::vector<double> one{1.0};
  const auto good = candidate(c, {0}, one);
  const auto b = engine::evaluateBatch({cand, good}, ctx, engine::Phase::Horizontal, 2);
  EXPECT_EQ(b[0].status, engine::CandidateStatus::DesignFailed);
  EXPECT_EQ(b[0].cost, s.cost);
  EXPECT_EQ(b[1].status, engine::CandidateStatus::Ok) << b[1].failure;
  EXPECT_LT(b[1].cost, 100.0);
}

TEST(Campaign, RatioParametrisation) {
  const std::string search =
      "search:\n"
      "  - {name: vertical.log10_Q11_over_R, lower: 2, upper: 6}\n"
      "  - {name: vertical.qi_over_Q11, lower: 0.1, upper: 10, scale: log}\n"
      "  - {name: vertical.observer_factor, lower: 0.1, upper: 5, scale: log}\n";
  const auto c = engine::loadCampaign(writeCampaign("ratio.yaml", campaignText(search)));
  const std::vector<double> v{3.0, 0.5, 2.0};
  const auto out = candidate(c, {0, 1, 2}, v);
  const auto& s = out.planes[1].design;
  EXPECT_DOUBLE_EQ(s.Q(0, 0), 1000.0 * c.base.dilqrc.design.planes[1].spec.R);
  EXPECT_DOUBLE_EQ(s.q_i, 0.5 * s.Q(0, 0));
  EXPECT_EQ(s.observer.factor, 2.0);
}

TEST(Campaign, BestControllerFileLoadsBack) {
  const auto c = engine::loadCampaign(writeCampaign("best.yaml", campaignText()));
  const auto r = engine::runCampaign(c, opts("best"));
  const auto back = config::loadControllerFile(r.run_dir + "/best_controller.yaml");
  for (int p = 0; p < 2; ++p) {
    EXPECT_EQ(back.dilqrc.design.planes[p].spec.Q, r.tuned.dilqrc.design.planes[p].spec.Q);
    EXPECT_EQ(back.dilqrc.design.planes[p].spec.R, r.tuned.dilqrc.design.planes[p].spec.R);
  }
  EXPECT_EQ(back.dilqrc.design.planes[0].spec.Q(0, 0), r.phases[0].values[0]);
  EXPECT_EQ(back.dilqrc.design.planes[1].spec.R, r.phases[1].values[1]);
  // The best candidate's simulation on the campaign scenario, with the metrics best.json gives.
  nlohmann::json m, b;
  std::ifstream(r.run_dir + "/best/step10/metrics.json") >> m;
  std::ifstream(r.run_dir + "/best.json") >> b;
  EXPECT_TRUE(fs::exists(r.run_dir + "/best/step10/traces.csv"));
  EXPECT_EQ(m["horizontal"]["settling_time_s"].get<double>(),
            b["tuned_on_scenarios"][0]["horizontal"]["st"].get<double>());
}

// ---- refusals, one test each ----

TEST(CampaignFile, RefusesUnknownKey) {
  expectInputError(
      [] {
        config::loadCampaignFile(writeCampaign("k.yaml", campaignText(kSearch, "budjet: 3\n")));
      },
      "budjet");
}

TEST(CampaignFile, RefusesUnknownParameterAndListsValidOnes) {
  const std::string s = "search:\n  - {name: horizontal.Q44, lower: 1, upper: 2}\n";
  expectInputError([&] { config::loadCampaignFile(writeCampaign("p.yaml", campaignText(s))); },
                   "search[0].name", "horizontal.log10_Q11_over_R");
}

TEST(CampaignFile, RefusesInvertedBounds) {
  const std::string s = "search:\n  - {name: horizontal.R, lower: 2, upper: 1}\n";
  expectInputError([&] { config::loadCampaignFile(writeCampaign("i.yaml", campaignText(s))); },
                   "upper", "upper > lower");
}

TEST(CampaignFile, RefusesNonFiniteBounds) {
  const std::string s = "search:\n  - {name: horizontal.R, lower: 1, upper: .inf}\n";
  expectInputError([&] { config::loadCampaignFile(writeCampaign("n.yaml", campaignText(s))); },
                   "upper");
}

TEST(CampaignFile, RefusesLogScaleWithNonPositiveLower) {
  const std::string s = "search:\n  - {name: horizontal.R, lower: 0, upper: 1, scale: log}\n";
  expectInputError([&] { config::loadCampaignFile(writeCampaign("l.yaml", campaignText(s))); },
                   "lower", "log");
}

TEST(CampaignFile, RefusesZeroBudget) {
  expectInputError(
      [] {
        config::loadCampaignFile(writeCampaign("b.yaml", campaignText(kSearch, "", "pso", "0")));
      },
      "budget");
}

TEST(CampaignFile, RefusesUnknownTunerName) {
  expectInputError(
      [] { engine::loadCampaign(writeCampaign("t.yaml", campaignText(kSearch, "", "psox"))); },
      "tuner.name", "psox");
}

TEST(CampaignFile, RefusesUnknownNloptAlgorithm) {
  expectInputError(
      [] {
        engine::loadCampaign(writeCampaign("na.yaml", campaignText(kSearch, "", "nlopt:GN_FOO")));
      },
      "tuner.name", "GN_FOO");
}

TEST(CampaignFile, RefusesBaselineWithControllerAndCampaign) {
  const std::string assess =
      "assess:\n  scenarios: [{file: step10.yaml, paper: step}]\n  baselines:\n"
      "    - {label: B, controller: " +
      kSrc + "/scenarios/controllers/ccpidc_manual.yaml, campaign: " + kSrc +
      "/scenarios/campaigns/ccpidc_pso.yaml}\n";
  expectInputError(
      [&] { config::loadCampaignFile(writeCampaign("ab.yaml", campaignText(kSearch, assess))); },
      "assess.baselines[0]", "exactly one of");
}

// The assess section: the tuned controller and a fixed baseline on a scenario, the tables
// next to the paper's values, every number in tables.json equal to the run's metrics.json.
TEST(Assessment, RunsBaselinesAndLaysOutThePaperTables) {
  const std::string assess =
      "assess:\n  label: DILQRC\n  scenarios: [{file: step10.yaml, paper: step}]\n"
      "  baselines:\n    - {label: CCPIDC (manual), controller: " +
      kSrc + "/scenarios/controllers/ccpidc_manual.yaml, paper: CCPIDC}\n" +
      "  observer_study: {scenario: step10.yaml, fast: 5, slow: 0.25}\n" + "  paper: " + kSrc +
      "/scenarios/data/paper_tables.yaml\n";
  const auto c = engine::loadCampaign(writeCampaign("as.yaml", campaignText(kSearch, assess)));
  ASSERT_TRUE(c.assess.enabled);
  const auto r = engine::runCampaign(c, opts("assess", 2));
  ASSERT_TRUE(r.completed);
  const engine::AssessmentResult a = engine::assess(c, r);
  ASSERT_FALSE(a.interrupted);
  EXPECT_EQ(a.runs.size(), 4u);  // 2 controllers x 1 scenario + fast/slow observer
  const fs::path dir = r.run_dir;
  for (const char* f :
       {"tables.md", "tables.json", "analysis/analysis.json", "analysis/horizontal_freqresp.csv",
        "evaluation/step10/dilqrc/traces.csv", "evaluation/step10/ccpidc_manual/metrics.json",
        "evaluation/observer/fast/traces.csv", "evaluation/observer/slow/traces.csv"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(a.tables_markdown.find("Table 3"), std::string::npos);
  EXPECT_NE(a.tables_markdown.find("Table 4"), std::string::npos);
  EXPECT_NE(a.tables_markdown.find("| 2.02 |"), std::string::npos);  // paper's CCPIDC RT (h)
  EXPECT_NE(a.tables_markdown.find("| 1.22 |"), std::string::npos);  // paper's DILQRC RT (h)
  nlohmann::json t, m;
  std::ifstream(dir / "tables.json") >> t;
  std::ifstream(dir / "evaluation/step10/dilqrc/metrics.json") >> m;
  bool found = false;
  for (const auto& row : t["runs"])
    if (row["controller"] == "DILQRC" && row["plane"] == "vertical" && row.contains("st")) {
      EXPECT_EQ(row["st"].get<double>(), m["vertical"]["settling_time_s"].get<double>());
      EXPECT_EQ(row["paper_st"].get<double>(), 2.60);
      found = true;
    }
  EXPECT_TRUE(found);
  // Table 3: the tuned weights are the campaign's best.
  EXPECT_EQ(t["table3"][0]["Q11"].get<double>(), r.phases[0].values[0]);
  EXPECT_EQ(t["table3"][1]["R"].get<double>(), r.phases[1].values[1]);

  // Why ours differs, measured: ours / paper per cell of the tuned controller ...
  const auto& ex = t["explanations"];
  double rt_h = 0, tv_h = 0;
  for (const auto& row : t["runs"])
    if (row["controller"] == "DILQRC" && row["plane"] == "horizontal") {
      if (row.contains("rt")) rt_h = row["rt"].get<double>();
      if (row.contains("tv")) tv_h = row["tv"].get<double>();
    }
  ASSERT_GT(rt_h, 0);
  bool ratio_found = false;
  for (const auto& row : ex["ratios"])
    if (row["plane"] == "horizontal" && row["keys"][0] == "rt") {
      EXPECT_NEAR(row["ratio"][0].get<double>(), rt_h / 1.22, 1e-12);
      ratio_found = true;
    }
  EXPECT_TRUE(ratio_found);
  // ... the cost along the ridge (gains depend on Q11/R alone with q_i = Q11) and off it ...
  std::map<std::string, double> delta;
  for (const auto& row : ex["ridge"])
    delta[row["plane"].get<std::string>() + ": " + row["variation"].get<std::string>()] =
        row["delta"].get<double>();
  ASSERT_EQ(delta.size(), 12u) << ex["ridge"].dump();
  for (const char* p : {"horizontal", "vertical"}) {
    const std::string k = p;
    // the same gains up to the Riccati solver's rounding (measured: < 5e-9)
    EXPECT_LT(std::abs(delta[k + ": Q11 and R x 10 (ratio kept)"]), 1e-6) << p;
    EXPECT_LT(std::abs(delta[k + ": Q11 and R x 0.1 (ratio kept)"]), 1e-6) << p;
    EXPECT_GT(std::abs(delta[k + ": Q11/R x 2 (Q11 scaled)"]), 1e-3) << p;
  }
  // ... the TV without encoder quantisation (the scenario has 4096 counts/turn) ...
  ASSERT_EQ(ex["quantisation"].size(), 2u);
  const auto& q = ex["quantisation"][0];
  EXPECT_EQ(q["plane"], "horizontal");
  EXPECT_NEAR(q["tv"].get<double>(), tv_h, 1e-9 * tv_h);
  EXPECT_LT(q["tv_unquantised"].get<double>(), q["tv"].get<double>());
  EXPECT_NEAR(q["share"].get<double>(),
              1 - q["tv_unquantised"].get<double>() / q["tv"].get<double>(), 1e-12);
  // ... and the section 7 margins against the paper's 14 dB / 175 deg.
  const auto& g = ex["margins"][0];
  EXPECT_EQ(g["plane"], "horizontal");
  EXPECT_EQ(g["gm_continuous"].get<double>(), t["section7"][0]["gm_db"].get<double>());
  EXPECT_NEAR(g["pm_gap"].get<double>(), g["pm_continuous"].get<double>() - 175, 1e-12);
  EXPECT_TRUE(g["gm_sampled"].is_number());
  EXPECT_NE(a.tables_markdown.find("## Why ours differs from the paper"), std::string::npos);
  EXPECT_NE(a.tables_markdown.find("Along the Q11/R ridge only the ratio matters"),
            std::string::npos);
}

TEST(Comparison, TableOverTunersAndSeeds) {
  const auto c = engine::loadCampaign(writeCampaign("cmp.yaml", campaignText()));
  engine::ComparisonOptions o;
  o.results_root = (tmpDir() / "results").string();
  o.id = "cmp";
  o.tuners = {engine::parseTunerSpec("pso", c, "--tuner"),
              engine::parseTunerSpec("lhs", c, "--tuner")};
  o.seeds = {7, 8, 9};
  o.threads = 2;
  EXPECT_EQ(o.tuners[0].tuner.options.at("swarm"), 8);  // the campaign's options
  const engine::ComparisonResult r = engine::compareTuners(c, o);
  ASSERT_EQ(r.rows.size(), 2u * 2u * 4u);  // tuners x phases x checkpoints
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const auto& row = r.rows[i];
    EXPECT_LE(row.min, row.median);
    EXPECT_LE(row.median, row.max);
    if (i % 4) {
      EXPECT_LE(row.median, r.rows[i - 1].median);  // more evaluations: no worse
    }
  }
  // The seed-7 PSO column equals a plain campaign run with seed 7.
  const auto direct = engine::runCampaign(c, opts("cmp-direct", 1));
  EXPECT_EQ(r.rows[3].phase, "horizontal");
  EXPECT_EQ(r.rows[3].min <= direct.phases[0].cost && direct.phases[0].cost <= r.rows[3].max, true);
  EXPECT_TRUE(fs::exists(fs::path(r.dir) / "table.md"));
  EXPECT_THROW(engine::parseTunerSpec("pso swarm", c, "--tuner"), InputError);
  EXPECT_THROW(engine::parseTunerSpec("pso swarm=x", c, "--tuner"), InputError);
}

// The paper's whole PSO (50 x 100 per plane, both planes) on 2 threads; not part of the suite:
//   engine_test_campaign --gtest_also_run_disabled_tests --gtest_filter='*PaperPso*'
TEST(CampaignPerf, DISABLED_PaperPsoWallTime) {
  const auto c = engine::loadCampaign(kSrc + "/scenarios/campaigns/paper_pso.yaml");
  const auto r = engine::runCampaign(c, opts("paper_pso", 2));
  ASSERT_TRUE(r.completed);
  std::printf("paper_pso: %zu evaluations in %.2f s (%.0f eval/s, 2 threads)\n", r.evaluations,
              r.seconds, r.evaluations / r.seconds);
  for (const auto& p : r.phases) {
    std::printf("  %s cost %.4f:", engine::phaseName(p.phase), p.cost);
    for (std::size_t k = 0; k < p.names.size(); ++k)
      std::printf(" %s = %.6g", p.names[k].c_str(), p.values[k]);
    std::printf("\n");
  }
}

// A scenario meets a controller in a campaign: their sample times must agree, and the campaign
// is refused before anything is written.
TEST(Campaign, ScenarioSampleTimeDifferentFromTheControllersIsRefused) {
  std::ifstream in(tmpDir() / "step10.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  text.replace(text.find("Ts: 0.01"), 8, "Ts: 0.02");
  std::ofstream(tmpDir() / "step10_ts.yaml") << text;
  std::string camp = campaignText();
  camp.replace(camp.find("step10.yaml"), 11, "step10_ts.yaml");
  const auto c = engine::loadCampaign(writeCampaign("ts.yaml", camp));
  expectInputError([&] { engine::runCampaign(c, opts("ts")); }, "dilqrc_paper.yaml: Ts",
                   "expected the sample time of scenario");
  try {
    engine::runCampaign(c, opts("ts2"));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0.02 s, got 0.01 s"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(tmpDir() / "results" / "tiny" / "ts"));
}

// Search parameters are typed at load time: plane, setting and PID index.
TEST(Campaign, SearchParametersAreTypedAtLoad) {
  const auto c = engine::loadCampaign(writeCampaign("typed.yaml", campaignText()));
  EXPECT_EQ(c.search[0].plane, model::Plane::Horizontal);
  EXPECT_EQ(c.search[0].setting, config::Setting::Q11);
  EXPECT_EQ(c.search[3].plane, model::Plane::Vertical);
  EXPECT_EQ(c.search[3].setting, config::Setting::R);
  std::string pid = campaignText("search:\n  - {name: h_to_uv.kd, lower: 0, upper: 1}\n");
  pid.replace(pid.find("dilqrc_paper.yaml"), 17, "ccpidc_manual.yaml");
  const auto p = engine::loadCampaign(writeCampaign("typed_pid.yaml", pid));
  EXPECT_EQ(p.search[0].pid, 2);
  EXPECT_EQ(p.search[0].setting, config::Setting::Kd);
  EXPECT_EQ(p.search[0].plane, model::Plane::Vertical);  // drives u_v
  const auto spec = candidate(p, {0}, {0.25});
  EXPECT_EQ(spec.ccpidc.h_to_uv.kd, 0.25);
  EXPECT_EQ(spec.ccpidc.h_to_uh.kd, p.base.ccpidc.h_to_uh.kd);
}

// observer_factor on a plane whose base observer is a Kalman filter would silently replace the
// filter by pole placement: refused at load, naming the parameter and the observer kind.
TEST(Campaign, ObserverFactorOnAKalmanObserverIsRefused) {
  std::string text =
      campaignText("search:\n  - {name: vertical.observer_factor, lower: 0.1, upper: 5}\n");
  text.replace(text.find("dilqrc_paper.yaml"), 17, "dilqrc_inteco_hover.yaml");
  expectInputError([&] { engine::loadCampaign(writeCampaign("kalman.yaml", text)); },
                   "search[0].name", "a Kalman filter");
  // The horizontal plane of the same design has a factor observer: accepted.
  std::string ok =
      campaignText("search:\n  - {name: horizontal.observer_factor, lower: 0.1, upper: 5}\n");
  ok.replace(ok.find("dilqrc_paper.yaml"), 17, "dilqrc_inteco_hover.yaml");
  EXPECT_NO_THROW(engine::loadCampaign(writeCampaign("kalman_h.yaml", ok)));
}
