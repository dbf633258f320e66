// Multi-objective campaigns (objectives:, NSGA-II / MOEA/D): the front files, the pick as the
// best, thread-count independence and resume; pagmo's single-objective tuners in a campaign.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/campaign.hpp"
#include "results/front.hpp"
#include "step_fixture.hpp"
#include "tuners/pareto.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;
using namespace tras;

namespace {

const std::string kSrc = TRAS_SOURCE_DIR;

fs::path tmpDir() {
  static const fs::path d =
      test::stepScenarioDir("tras_front_test", {"step10", 10, "dp5", 0.8, 0.3, true});
  return d;
}

// The paper pair (both planes' Q11, R) on a 10 s step, joint.
std::string frontText(const std::string& extra = "", const std::string& tuner = "nsga2",
                      const std::string& mode = "joint",
                      const std::string& objectives = "[st_ov, tv]") {
  return "format: tras-campaign/1\nname: front\n"
         "scenarios:\n  - {file: step10.yaml, weight: 1}\n"
         "controller: {base: " +
         kSrc + "/scenarios/controllers/dilqrc_paper.yaml}\nmode: " + mode +
         "\nsearch:\n"
         "  - {name: horizontal.Q11, lower: 50, upper: 5000, scale: log}\n"
         "  - {name: horizontal.R, lower: 0.1, upper: 10, scale: log}\n"
         "  - {name: vertical.Q11, lower: 500, upper: 50000, scale: log}\n"
         "  - {name: vertical.R, lower: 0.02, upper: 2, scale: log}\n"
         "objective: {metric: st_plus_ov, aggregate: sum, unsettled_penalty: 100}\n"
         "objectives: " +
         objectives + "\ntuner: {name: " + tuner +
         ", options: {population: 8}}\nbudget: 32\nseed: 3\nthreads: 2\n" + extra;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = tmpDir() / name;
  std::ofstream(p) << text;
  return p.string();
}

engine::RunOptions opts(const std::string& id, int threads = -1) {
  engine::RunOptions o;
  o.results_root = (tmpDir() / "results").string();
  o.run_id = id;
  o.threads = threads;
  return o;
}

std::vector<std::vector<double>> journalObjectives(const std::string& run_dir) {
  std::ifstream in(fs::path(run_dir) / "journal.jsonl");
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> out;
  while (std::getline(in, line))
    out.push_back(nlohmann::json::parse(line).at("objectives").get<std::vector<double>>());
  return out;
}

template <class F>
void expectInputError(F f, const std::string& key, const std::string& what = "") {
  try {
    f();
    ADD_FAILURE() << "expected an InputError at " << key;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Front, PaperPairFrontWithItsKneeAsTheBest) {
  const auto c = engine::loadCampaign(write("front.yaml", frontText()));
  ASSERT_EQ(c.objectives.size(), 2u);
  const engine::CampaignResult r = engine::runCampaign(c, opts("t2", 2));
  ASSERT_TRUE(r.completed);
  ASSERT_EQ(r.phases.size(), 1u);
  const results::FrontRecord f = results::readFront(fs::path(r.run_dir) / "front.json");
  EXPECT_EQ(f.objectives, (std::vector<std::string>{"st_ov", "tv"}));
  EXPECT_EQ(f.parameters.size(), 4u);
  ASSERT_GE(f.points.size(), 2u);
  EXPECT_EQ(r.phases[0].front_size, f.points.size());
  ASSERT_LT(f.picked, f.points.size());
  EXPECT_EQ(f.pick_rule, "knee");
  // The picked point is non-dominated among every evaluation of the journal, and is the best.
  const auto all = journalObjectives(r.run_dir);
  ASSERT_EQ(all.size(), 32u);
  for (const auto& o : all) EXPECT_FALSE(tras::tuners::dominates(o, f.points[f.picked].f));
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(r.phases[0].values[k], f.points[f.picked].x[k],
                1e-12 * std::abs(f.points[f.picked].x[k]));
  // The front's objectives are ST + OV and TV summed over the planes: ST + OV ≥ 0, TV > 0.
  for (const auto& p : f.points) EXPECT_GT(p.f[1], 0.0);
  // front.csv: a header and one row per point, one of them picked.
  std::ifstream csv(fs::path(r.run_dir) / "front.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "horizontal.Q11,horizontal.R,vertical.Q11,vertical.R,st_ov,tv,picked");
  int rows = 0, picked = 0;
  while (std::getline(csv, line)) ++rows, picked += line.back() == '1';
  EXPECT_EQ(rows, static_cast<int>(f.points.size()));
  EXPECT_EQ(picked, 1);
  EXPECT_TRUE(fs::exists(fs::path(r.run_dir) / "best_controller.yaml"));

  // One thread: the same front; an interrupted run resumed: the same front.
  const engine::CampaignResult r1 = engine::runCampaign(c, opts("t1", 1));
  EXPECT_EQ(results::readFront(fs::path(r1.run_dir) / "front.json").points.size(), f.points.size());
  EXPECT_EQ(r1.phases[0].values, r.phases[0].values);
  EXPECT_EQ(journalObjectives(r1.run_dir), all);
  engine::RunOptions o = opts("resumed", 2);
  o.after_batch = [](const engine::BatchReport& b) { return b.iteration < 2; };
  EXPECT_FALSE(engine::runCampaign(c, o).completed);
  o.after_batch = nullptr;
  o.resume = true;
  const engine::CampaignResult rr = engine::runCampaign(c, o);
  ASSERT_TRUE(rr.completed);
  EXPECT_GT(rr.replayed, 0u);
  EXPECT_EQ(rr.phases[0].values, r.phases[0].values);
  EXPECT_EQ(journalObjectives(rr.run_dir), all);
}

TEST(Front, WeightedPickAndMoead) {
  const auto c =
      engine::loadCampaign(write("front_w.yaml", frontText("pick: {weights: [1, 0]}\n", "moead")));
  const engine::CampaignResult r = engine::runCampaign(c, opts("w"));
  ASSERT_TRUE(r.completed);
  const results::FrontRecord f = results::readFront(fs::path(r.run_dir) / "front.json");
  EXPECT_EQ(f.pick_rule, "weights");
  // weights [1, 0]: the front's smallest ST + OV (the first point: sorted by objectives).
  EXPECT_EQ(f.picked, 0u);
  for (const auto& p : f.points) EXPECT_GE(p.f[0], f.points[f.picked].f[0]);
}

TEST(Front, BadInput) {
  expectInputError(
      [] { engine::loadCampaign(write("b1.yaml", frontText("", "nsga2", "decoupled"))); }, "mode",
      "joint");
  expectInputError(
      [] { engine::loadCampaign(write("b2.yaml", frontText("", "nsga2", "joint", "[st_ov]"))); },
      "objectives", "2 or 3");
  expectInputError(
      [] {
        engine::loadCampaign(write("b3.yaml", frontText("", "nsga2", "joint", "[st_ov, tvv]")));
      },
      "objectives", "tvv");
  expectInputError(
      [] {
        engine::loadCampaign(
            write("b4.yaml", frontText("", "nsga2", "joint", "[st_ov, tv:worst]")));
      },
      "objectives", "uncertainty");
  expectInputError(
      [] { engine::loadCampaign(write("b5.yaml", frontText("pick: {weights: [1]}\n"))); },
      "pick.weights", "2 non-negative");
  expectInputError([] { engine::loadCampaign(write("b6.yaml", frontText("", "pso"))); },
                   "tuner.name", "nsga2");
  std::string single = frontText("", "nsga2", "decoupled");
  single.replace(single.find("objectives: [st_ov, tv]\n"), 24, "");
  expectInputError([&] { engine::loadCampaign(write("b7.yaml", single)); }, "tuner.name",
                   "multi-objective");
}

TEST(PagmoCampaign, CmaesDecoupledThreadsAndResume) {
  std::string text = frontText("", "pagmo:cmaes", "decoupled");
  text.replace(text.find("objectives: [st_ov, tv]\n"), 24, "");
  const auto c = engine::loadCampaign(write("cmaes.yaml", text));
  EXPECT_TRUE(c.objectives.empty());
  const engine::CampaignResult a = engine::runCampaign(c, opts("c2", 2));
  const engine::CampaignResult b = engine::runCampaign(c, opts("c1", 1));
  ASSERT_TRUE(a.completed);
  ASSERT_EQ(a.phases.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.phases[i].values, b.phases[i].values);
    EXPECT_EQ(a.phases[i].cost, b.phases[i].cost);
    EXPECT_EQ(a.phases[i].evaluations, 32u);
    EXPECT_LT(a.phases[i].cost, 100.0);  // settles (no unsettled penalty)
  }
  engine::RunOptions o = opts("cr", 2);
  o.after_batch = [](const engine::BatchReport& r) { return r.total_evaluations < 40; };
  EXPECT_FALSE(engine::runCampaign(c, o).completed);
  o.after_batch = nullptr;
  o.resume = true;
  const engine::CampaignResult r = engine::runCampaign(c, o);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(r.phases[i].values, a.phases[i].values);
}

TEST(Front, RobustMeanAndWorstObjectives) {
  // Three sampled models: st_ov:worst is the largest per-model ST + OV, st_ov:mean their mean,
  // so worst ≥ mean for every candidate, with equality only where all models agree.
  const auto c = engine::loadCampaign(
      write("front_robust.yaml",
            frontText("uncertainty:\n  models: 3\n  parameters:\n    - {name: J_v, relative: 0.2}\n"
                      "    - {name: delay_samples, range: [0, 2]}\n",
                      "nsga2", "joint", "[st_ov:mean, st_ov:worst]")));
  ASSERT_EQ(c.objectives.size(), 2u);
  EXPECT_EQ(c.objectives[1].models, config::FrontObjective::Models::Worst);
  const engine::CampaignResult r = engine::runCampaign(c, opts("robust"));
  ASSERT_TRUE(r.completed);
  const auto all = journalObjectives(r.run_dir);
  ASSERT_EQ(all.size(), 32u);
  int strictly = 0;
  for (const auto& o : all) {
    EXPECT_GE(o[1], o[0]);
    strictly += o[1] > o[0];
  }
  EXPECT_GT(strictly, 16);  // the models differ for most candidates
}
