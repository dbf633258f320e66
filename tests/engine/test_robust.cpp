// Robust tuning over sampled plant models: the draws (deterministic, common to all candidates,
// within their distributions), thread-count and resume independence, the aggregation, and a case
// whose worst-case optimum differs from the nominal one.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "config/campaign_file.hpp"
#include "config/model_file.hpp"
#include "config/uncertainty_file.hpp"
#include "engine/campaign.hpp"
#include "engine/uncertainty.hpp"
#include "results/journal.hpp"
#include "step_fixture.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;
using namespace tras;
using nlohmann::json;

namespace {

const std::string kSrc = TRAS_SOURCE_DIR;

fs::path tmpDir() {
  static const fs::path d =
      test::stepScenarioDir("tras_robust_test", {"step6", 6, "rk4", 0.5, 0.2, false});
  return d;
}

const std::string kUncertainty =
    "uncertainty:\n"
    "  models: 3\n"
    "  aggregate: cvar\n"
    "  level: 0.5\n"
    "  parameters:\n"
    "    - {name: E_h, relative: 0.2}\n"
    "    - {name: k_fh, relative: 0.2}\n"
    "    - {name: delay_samples, range: [0, 2]}\n"
    "  normal: {names: [J_v, k_fv], covariance: [[1e-6, 0], [0, 1e-8]]}\n";

std::string campaignText(const std::string& extra, const std::string& search, int budget,
                         const std::string& tuner = "pso",
                         const std::string& options = "{swarm: 6, iterations: 3}",
                         const std::string& metric = "st_plus_ov") {
  return "format: tras-campaign/1\nname: rob\nscenarios:\n  - {file: step6.yaml}\n"
         "controller: {base: " +
         kSrc + "/scenarios/controllers/dilqrc_paper.yaml}\n" + search +
         "objective: {metric: " + metric +
         ", unsettled_penalty: 100}\n"
         "tuner: {name: " +
         tuner + ", options: " + options + "}\nbudget: " + std::to_string(budget) +
         "\nseed: 5\nthreads: 2\n" + extra;
}

const std::string kSearch =
    "search:\n"
    "  - {name: horizontal.Q11, lower: 50, upper: 5000, scale: log}\n"
    "  - {name: vertical.Q11, lower: 500, upper: 50000, scale: log}\n";

std::string writeCampaign(const std::string& name, const std::string& text) {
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

std::vector<std::string> evalLines(const std::string& run_dir) {
  std::ifstream in(fs::path(run_dir) / "journal.jsonl");
  std::vector<std::string> v;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) v.push_back(line);
  return v;
}

}  // namespace

TEST(Robust, AggregationOverModels) {
  using A = config::Uncertainty::Aggregate;
  const std::vector<double> c{3, 1, 5, 2, 4};
  EXPECT_DOUBLE_EQ(engine::aggregateModels(c, A::Mean, 0), 3.0);
  EXPECT_DOUBLE_EQ(engine::aggregateModels(c, A::Worst, 0), 5.0);
  EXPECT_DOUBLE_EQ(engine::aggregateModels(c, A::Cvar, 0.6), 4.5);   // worst 40 %: 5, 4
  EXPECT_DOUBLE_EQ(engine::aggregateModels(c, A::Cvar, 0.99), 5.0);  // at least one model
  EXPECT_DOUBLE_EQ(engine::aggregateModels(c, A::Cvar, 0.01), 3.0);  // all: the mean
}

TEST(Robust, DrawsAreDeterministicWithinTheirDistributionsAndIndependentOfN) {
  auto c = engine::loadCampaign(writeCampaign("d.yaml", campaignText(kUncertainty, kSearch, 12)));
  c.uncertainty.models = 400;
  const auto a = engine::drawModels(c);
  const auto b = engine::drawModels(c);
  ASSERT_EQ(a.size(), 400u);
  c.uncertainty.models = 7;
  const auto few = engine::drawModels(c);
  double mj = 0, mk = 0, vj = 0, vk = 0, cjk = 0;
  const double jv = config::parameterValue(c.scenarios[0].scenario.model.model, "J_v");
  const double kfv = config::parameterValue(c.scenarios[0].scenario.model.model, "k_fv");
  std::set<int> delays;
  for (std::size_t m = 0; m < a.size(); ++m) {
    ASSERT_EQ(a[m].values, b[m].values);
    if (m < few.size()) {
      EXPECT_EQ(a[m].values, few[m].values);  // model m does not depend on N
    }
    ASSERT_EQ(a[m].values.size(), 5u);
    EXPECT_GE(a[m].values[0].second, 0.8);  // E_h factor
    EXPECT_LT(a[m].values[0].second, 1.2);
    delays.insert(static_cast<int>(a[m].values[2].second));
    EXPECT_EQ(a[m].values[2].second, std::floor(a[m].values[2].second));
    const double dj = a[m].values[3].second - jv, dk = a[m].values[4].second - kfv;
    mj += dj, mk += dk, vj += dj * dj, vk += dk * dk, cjk += dj * dk;
  }
  EXPECT_EQ(delays, (std::set<int>{0, 1, 2}));
  const double n = 400;
  EXPECT_NEAR(mj / n, 0, 3 * 1e-3 / std::sqrt(n));
  EXPECT_NEAR(vj / n, 1e-6, 0.2e-6);
  EXPECT_NEAR(vk / n, 1e-8, 0.2e-8);
  EXPECT_NEAR(cjk / n / 1e-7, 0, 0.2);
  // The sampled scenarios carry the draw.
  const auto s = engine::sampledScenarios(c, 3);
  EXPECT_EQ(s[0].closed.delay_samples, static_cast<int>(a[3].values[2].second));
  EXPECT_NEAR(
      config::parameterValue(s[0].model.model, "E_h"),
      a[3].values[0].second * config::parameterValue(c.scenarios[0].scenario.model.model, "E_h"),
      1e-15);
}

TEST(Robust, IdenticalForOneTwoFourThreadsAndAfterResume) {
  const auto c =
      engine::loadCampaign(writeCampaign("t.yaml", campaignText(kUncertainty, kSearch, 18)));
  const auto r1 = engine::runCampaign(c, opts("t1", 1));
  const auto r2 = engine::runCampaign(c, opts("t2", 2));
  const auto r4 = engine::runCampaign(c, opts("t4", 4));
  ASSERT_TRUE(r1.completed);
  for (const auto* r : {&r2, &r4})
    for (std::size_t i = 0; i < r1.phases.size(); ++i) {
      EXPECT_EQ(r1.phases[i].x, r->phases[i].x);
      EXPECT_EQ(r1.phases[i].cost, r->phases[i].cost);
    }
  const auto l1 = evalLines(r1.run_dir);
  ASSERT_EQ(l1.size(), 36u);
  EXPECT_EQ(l1, evalLines(r2.run_dir));
  EXPECT_EQ(l1, evalLines(r4.run_dir));
  const json first = json::parse(l1.front());
  EXPECT_EQ(first.at("model_costs").size(), 3u);
  EXPECT_EQ(first.at("scenarios").size(), 3u);  // one scenario on three models
  // Interrupted after 4 batches, resumed: the same journal and best.
  auto o = opts("cut", 2);
  int batches = 0;
  o.after_batch = [&](const engine::BatchReport&) { return ++batches < 4; };
  EXPECT_FALSE(engine::runCampaign(c, o).completed);
  auto ro = opts("cut", 1);
  ro.resume = true;
  const auto res = engine::runCampaign(c, ro);
  ASSERT_TRUE(res.completed);
  EXPECT_EQ(res.replayed, 24u);
  EXPECT_EQ(evalLines(res.run_dir), l1);
  EXPECT_EQ(res.phases.back().cost, r1.phases.back().cost);
  // The spread files.
  std::ifstream in(fs::path(r1.run_dir) / "robust.json");
  const json rj = json::parse(in);
  EXPECT_EQ(rj.at("models").get<int>(), 3);
  ASSERT_EQ(rj.at("controllers").size(), 2u);  // base, robust
  EXPECT_EQ(rj.at("controllers")[1].at("label"), "robust");
  const json st = rj.at("controllers")[1].at("scenarios")[0].at("planes").at("horizontal").at("st");
  EXPECT_LE(st.at("min").get<double>(), st.at("median").get<double>());
  EXPECT_LE(st.at("median").get<double>(), st.at("worst").get<double>());
  EXPECT_TRUE(fs::exists(fs::path(r1.run_dir) / "robust.csv"));
}

TEST(Robust, WorstCaseOptimumDiffersFromTheNominalAndIsBetterOnTheWorstModel) {
  // Horizontal plane only, an aggressive-to-gentle range of Q11/R scored by IAE; the models
  // carry up to 6 samples of transport delay and ±30 % azimuth inertia and friction. The same 16
  // LHS points are scored nominally and over the models (worst case): fast gains win nominally,
  // the delayed models punish them.
  const std::string search =
      "search:\n  - {name: horizontal.log10_Q11_over_R, lower: 1, upper: 5}\n";
  const std::string unc =
      "uncertainty:\n  models: 6\n  aggregate: worst\n  parameters:\n"
      "    - {name: E_h, relative: 0.3}\n    - {name: D_h, relative: 0.3}\n"
      "    - {name: k_fh, relative: 0.3}\n    - {name: delay_samples, range: [0, 6]}\n";
  const std::string iae = "{weighted: {iae: 1}}";
  const auto nom = engine::loadCampaign(
      writeCampaign("nom.yaml", campaignText("", search, 16, "lhs", "{}", iae)));
  const auto rob = engine::loadCampaign(
      writeCampaign("wc.yaml", campaignText(unc, search, 16, "lhs", "{}", iae)));
  const auto rn = engine::runCampaign(nom, opts("nom"));
  const auto rr = engine::runCampaign(rob, opts("wc"));
  ASSERT_TRUE(rn.completed && rr.completed);
  EXPECT_NE(rn.phases[0].values, rr.phases[0].values)
      << "nominal " << rn.phases[0].values[0] << ", worst-case " << rr.phases[0].values[0];
  // On the sampled models (worst case), the robust best beats the nominal best.
  const auto ctx = engine::prepareContext(rob);
  const auto worst_nominal = engine::scoreCandidate(rn.tuned_spec, ctx, engine::Phase::Horizontal);
  const auto worst_robust = engine::scoreCandidate(rr.tuned_spec, ctx, engine::Phase::Horizontal);
  EXPECT_EQ(worst_robust.cost, rr.phases[0].cost);
  EXPECT_LT(worst_robust.cost, worst_nominal.cost);
  // ... and the nominal best is better on the nominal model (the trade).
  const auto nctx = engine::prepareContext(nom);
  EXPECT_LT(engine::scoreCandidate(rn.tuned_spec, nctx, engine::Phase::Horizontal).cost,
            engine::scoreCandidate(rr.tuned_spec, nctx, engine::Phase::Horizontal).cost);
}

TEST(Robust, BadSectionsAreRefused) {
  const auto refused = [&](const std::string& unc, const std::string& key,
                           const std::string& what) {
    try {
      engine::loadCampaign(writeCampaign("bad.yaml", campaignText(unc, kSearch, 12)));
      ADD_FAILURE() << "expected an InputError at " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused("uncertainty:\n  models: 3\n  parameters:\n    - {name: J_x, relative: 0.1}\n",
          "uncertainty.parameters[0].name", "unknown parameter 'J_x'");
  refused(
      "uncertainty:\n  models: 3\n  level: 0.9\n  parameters:\n    - {name: J_v, relative: 0.1}\n",
      "uncertainty.level", "only with aggregate: cvar");
  refused("uncertainty:\n  models: 3\n  file: x.yaml\n", "uncertainty.file", "x.yaml");
  refused(
      "uncertainty:\n  models: 3\n  parameters:\n    - {name: delay_samples, range: [0, 1.5]}\n",
      "uncertainty.parameters[0].range", "whole");
  refused("uncertainty:\n  models: 0\n  parameters:\n    - {name: J_v, relative: 0.1}\n",
          "uncertainty.models", "number of models");
}

TEST(Robust, SamplesTheUncertaintyFileIdentificationWrites) {
  // An identification's uncertainty.yaml (two model keys and a rotor speed map, a singular
  // covariance: k_fv fully correlated with J_v) becomes the campaign's normal block.
  const std::string model = kSrc + "/scenarios/models/inteco.yaml";
  const auto nominal = config::loadModelFile(model);
  config::UncertaintyFile u;
  u.model = model;
  u.method = "block-bootstrap";
  u.parameters = {"J_v", "k_fv", "main.speed_offset"};
  u.nominal = {config::parameterValue(nominal.model, "J_v"),
               config::parameterValue(nominal.model, "k_fv"), 0.0};
  const double sj = 0.1 * u.nominal[0], sk = 0.1 * u.nominal[1];
  u.covariance.resize(3, 3);
  u.covariance << sj * sj, sj * sk, 0, sj * sk, sk * sk, 0, 0, 0, 400.0;
  std::ofstream(tmpDir() / "unc.yaml") << config::uncertaintyFileYaml(u);
  const std::string extra = "uncertainty: {models: 200, file: unc.yaml}\n";
  auto c = engine::loadCampaign(writeCampaign("f.yaml", campaignText(extra, kSearch, 12)));
  ASSERT_EQ(c.uncertainty.normal.names, u.parameters);
  const auto a = engine::drawModels(c);
  ASSERT_EQ(a.size(), 200u);
  double m0 = 0, v0 = 0, v2 = 0;
  for (const auto& d : a) {
    ASSERT_EQ(d.values.size(), 3u);
    const double z0 = (d.values[0].second - u.nominal[0]) / sj;
    const double z1 = (d.values[1].second - u.nominal[1]) / sk;
    EXPECT_NEAR(z0, z1, 1e-6);  // the singular direction is kept (to rounding of the factor)
    m0 += z0, v0 += z0 * z0, v2 += d.values[2].second * d.values[2].second;
  }
  EXPECT_NEAR(m0 / 200, 0, 3 / std::sqrt(200.0));
  EXPECT_NEAR(v0 / 200, 1, 0.25);
  EXPECT_NEAR(v2 / 200, 400, 100);
  // A sampled scenario carries the keys and the speed map; the same draw every time.
  const auto s = engine::sampledScenarios(c, 5);
  EXPECT_NEAR(config::parameterValue(s[0].model.model, "J_v"), a[5].values[0].second, 1e-15);
  const auto yaml = [](const config::AnyModel& m) {
    return config::modelFileYaml(std::get<model::IntecoModel<double>>(m).params(), "x");
  };
  EXPECT_NE(yaml(s[0].model.model), yaml(c.scenarios[0].scenario.model.model));
  EXPECT_EQ(yaml(engine::sampledScenarios(c, 5)[0].model.model), yaml(s[0].model.model));
  // file: and normal: together, or a file whose parameter the model lacks, are refused.
  const std::string both =
      "uncertainty: {models: 2, file: unc.yaml, normal: {names: [J_v], covariance: [[1]]}}\n";
  EXPECT_THROW(engine::loadCampaign(writeCampaign("g.yaml", campaignText(both, kSearch, 12))),
               InputError);
}
