// Requirements as constraints: the shared safety check, feasibility-first campaigns (a case
// whose unconstrained optimum is infeasible), the no-feasible report, and observer tuning
// parameters beyond the scalar factor.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "config/campaign_file.hpp"
#include "engine/campaign.hpp"
#include "engine/loop_analysis.hpp"
#include "engine/requirements.hpp"
#include "results/campaign_checks.hpp"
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
      test::stepScenarioDir("tras_requirements_test", {"step8", 8, "dp5", 0.8, 0.3, true});
  return d;
}

// Horizontal plane only: Q11 over three decades (R from the base), the observer factor 0.3..8.
const std::string kSearch =
    "search:\n"
    "  - {name: horizontal.Q11, lower: 20, upper: 20000, scale: log}\n"
    "  - {name: horizontal.observer_factor, lower: 0.3, upper: 8, scale: log}\n";

std::string campaignText(const std::string& extra, const std::string& tuner = "lhs",
                         const std::string& options = "{}", int budget = 24,
                         const std::string& search = kSearch) {
  return "format: tras-campaign/1\nname: req\nscenarios:\n  - {file: step8.yaml}\n"
         "controller: {base: " +
         kSrc + "/scenarios/controllers/dilqrc_paper.yaml}\n" + search +
         "objective: {metric: st_plus_ov, unsettled_penalty: 100}\n"
         "tuner: {name: " +
         tuner + ", options: " + options + "}\nbudget: " + std::to_string(budget) +
         "\nseed: 3\nthreads: 2\n" + extra;
}

std::string writeCampaign(const std::string& name, const std::string& text) {
  const fs::path p = tmpDir() / name;
  std::ofstream(p) << text;
  return p.string();
}

engine::RunOptions opts(const std::string& id) {
  engine::RunOptions o;
  o.results_root = (tmpDir() / "results").string();
  o.run_id = id;
  return o;
}

struct Candidate {
  std::vector<double> values;
  double cost = 0, pm = 0, gm = 0;
};

/// Every evaluation of a run's journal with the horizontal margins of its design.
std::vector<Candidate> candidates(const config::CampaignFile& c, const std::string& run_dir) {
  const auto j = results::readJournal((fs::path(run_dir) / "journal.jsonl").string());
  std::vector<Candidate> out;
  const engine::ControllerSpec base = engine::controllerSpec(c.base);
  for (const json& e : j.evals) {
    Candidate k;
    for (const auto& p : c.search) k.values.push_back(e.at("parameters").at(p.name).get<double>());
    k.cost = e.at("cost").get<double>();
    const auto b = engine::buildController(engine::applyParameters(base, c.search, k.values));
    const auto loops = engine::analyzeLoops(b);
    k.pm = loops[0].phase_margin_deg, k.gm = loops[0].gain_margin_db;
    out.push_back(k);
  }
  return out;
}

template <class F>
void expectInputError(F f, const std::string& key_part, const std::string& what_part) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError at " << key_part;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key_part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what_part), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Requirements, LoopCheckMessagesAndAmounts) {
  engine::LoopAnalysis a;
  a.name = "horizontal";
  a.spectral_radius = 1.0;  // at the bound: unstable by export's rule (must be < 1)
  a.has_margins = true;
  a.gain_margin_db = 3, a.phase_margin_deg = 45;
  const auto v = engine::checkLoops({a}, {});
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].requirement, engine::Requirement::Stability);
  EXPECT_GT(v[0].amount, 0);
  EXPECT_EQ(v[1].message, "horizontal: gain margin 3 dB below the threshold 6 dB");
  EXPECT_DOUBLE_EQ(v[1].amount, 0.5);  // (6 - 3) / 6
  // A loop without margins (coupled) is checked for stability only.
  a.has_margins = false, a.spectral_radius = 0.99;
  EXPECT_TRUE(engine::checkLoops({a}, {}).empty());
}

TEST(Requirements, TuningsLoopAnalysisGivesExportsNumbers) {
  const auto cf = config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_paper.yaml");
  const auto b = engine::buildController(cf);
  const auto full = engine::analyzeLoops(b);
  const auto fast = engine::analyzeSampledLoops(b);
  ASSERT_EQ(full.size(), 2u);
  ASSERT_EQ(fast.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(fast[i].name, full[i].name);
    EXPECT_EQ(fast[i].spectral_radius, full[i].spectral_radius);
    EXPECT_EQ(fast[i].gain_margin_db, full[i].gain_margin_db);
    EXPECT_EQ(fast[i].phase_margin_deg, full[i].phase_margin_deg);
  }
  const auto v = engine::analyzeSampledLoops(b, "vertical");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].phase_margin_deg, full[1].phase_margin_deg);
}

TEST(Requirements, StepScoreIsRelativeExcess) {
  config::Requirements r;
  r.enabled = true, r.settling_time = 2.0, r.overshoot = 10.0, r.saturation = 0.1;
  const engine::RequirementSet s = engine::requirementSet(r);
  metrics::PlaneMetrics m;
  m.valid = m.settled = m.risen = true;
  m.settling_time = 3.0, m.overshoot = 5.0, m.sat_fraction = 0.3;
  const auto sc = engine::stepScore(m, s);
  EXPECT_DOUBLE_EQ(sc.amount[static_cast<int>(engine::Requirement::SettlingTime)], 0.5);
  EXPECT_DOUBLE_EQ(sc.amount[static_cast<int>(engine::Requirement::Overshoot)], 0.0);
  EXPECT_NEAR(sc.amount[static_cast<int>(engine::Requirement::Saturation)], 2.0, 1e-12);
  EXPECT_NEAR(sc.total(), 2.5, 1e-12);
  // safety: export takes export's thresholds.
  config::Requirements e;
  e.enabled = e.safety_export = true;
  const engine::RequirementSet es = engine::requirementSet(e);
  EXPECT_TRUE(es.stability && es.gain_margin && es.phase_margin);
  EXPECT_EQ(es.safety.min_gain_margin_db, engine::SafetyThresholds{}.min_gain_margin_db);
  EXPECT_EQ(es.safety.min_phase_margin_deg, engine::SafetyThresholds{}.min_phase_margin_deg);
}

TEST(Requirements, MarginRequirementNeverReturnsAnInfeasibleBest) {
  // The same LHS points with and without the requirement (LHS does not adapt): the constrained
  // best must be the cheapest candidate meeting the bound, never the (infeasible) unconstrained
  // optimum.
  const auto free = engine::loadCampaign(writeCampaign("free.yaml", campaignText("")));
  const auto rf = engine::runCampaign(free, opts("free"));
  const auto all = candidates(free, rf.run_dir);
  ASSERT_EQ(all.size(), 24u);
  const auto best =
      std::min_element(all.begin(), all.end(), [](auto& a, auto& b) { return a.cost < b.cost; });
  double pm_max = 0;
  for (const auto& k : all) pm_max = std::max(pm_max, k.pm);
  // Built so that the unconstrained optimum is infeasible: the bound lies above its PM.
  ASSERT_LT(best->pm, pm_max - 2) << "the case does not separate the optimum";
  const double bound = 0.5 * (best->pm + pm_max);
  char req[128];
  std::snprintf(req, sizeof req, "requirements: {phase_margin_deg: %.6f}\n", bound);
  const auto con = engine::loadCampaign(writeCampaign("con.yaml", campaignText(req)));
  const auto rc = engine::runCampaign(con, opts("con"));
  ASSERT_TRUE(rc.completed);
  ASSERT_EQ(rc.phases.size(), 1u);
  EXPECT_TRUE(rc.phases[0].feasible);
  EXPECT_EQ(rc.phases[0].violation, 0.0);
  double feasible_min = std::numeric_limits<double>::infinity();
  std::size_t feasible = 0;
  for (const auto& k : all)
    if (k.pm >= bound) feasible_min = std::min(feasible_min, k.cost), ++feasible;
  EXPECT_EQ(rc.phases[0].cost, feasible_min);
  EXPECT_GT(rc.phases[0].cost, best->cost);
  EXPECT_EQ(rc.phases[0].feasible_evaluations, feasible);
  EXPECT_EQ(rc.phases[0].violated_counts.at("phase_margin"), all.size() - feasible);
  // The tuned controller meets the bound on its design model.
  const auto b = engine::buildController(rc.tuned_spec);
  EXPECT_GE(engine::analyzeLoops(b)[0].phase_margin_deg, bound);
  // Journal and best.json carry the verdict.
  const auto j = results::readJournal((fs::path(rc.run_dir) / "journal.jsonl").string());
  EXPECT_TRUE(j.evals.front().contains("violation"));
  std::ifstream in(fs::path(rc.run_dir) / "best.json");
  const json bj = json::parse(in);
  EXPECT_TRUE(bj.at("phases")[0].at("requirements").at("feasible").get<bool>());
  // requirements.json: the tuned controller's worst PM (sampled loop) against the bound, and
  // how many evaluations violated it.
  const auto rr = results::readRequirementsRecord(rc.run_dir);
  ASSERT_TRUE(rr);
  EXPECT_TRUE(rr->feasible);
  EXPECT_EQ(rr->evaluations, all.size());
  EXPECT_EQ(rr->feasible_evaluations, feasible);
  ASSERT_EQ(rr->rows.size(), 1u);
  const auto& pmr = rr->rows[0];
  EXPECT_EQ(pmr.requirement, "phase_margin");
  EXPECT_TRUE(pmr.lower_bound && pmr.met);
  EXPECT_NEAR(pmr.bound, bound, 1e-6);
  EXPECT_EQ(pmr.value, engine::analyzeLoops(b)[0].phase_margin_deg);
  EXPECT_EQ(pmr.where, engine::analyzeLoops(b)[0].name);
  EXPECT_EQ(pmr.binding, pmr.value - bound < results::kBindingSlack * bound);
  EXPECT_EQ(pmr.violated_evaluations, all.size() - feasible);
  EXPECT_FALSE(results::readRequirementsRecord(rf.run_dir));  // no requirements: no file
  // Unconstrained runs write neither.
  const auto jf = results::readJournal((fs::path(rf.run_dir) / "journal.jsonl").string());
  EXPECT_FALSE(jf.evals.front().contains("violation"));

  // PSO and constrained COBYLA on the same requirement end feasible too.
  for (const char* t : {"pso", "cobyla"}) {
    const std::string o = std::string(t) == "pso" ? "{swarm: 8, iterations: 4}" : "{}";
    const auto pc = engine::loadCampaign(
        writeCampaign(std::string("con_") + t + ".yaml", campaignText(req, t, o, 32)));
    const auto rp = engine::runCampaign(pc, opts(std::string("con_") + t));
    EXPECT_TRUE(rp.phases[0].feasible) << t;
    EXPECT_GE(engine::analyzeLoops(engine::buildController(rp.tuned_spec))[0].phase_margin_deg,
              bound)
        << t;
  }
}

TEST(Requirements, NoFeasibleCandidateIsReportedWithTheMostViolatedRequirement) {
  const auto c = engine::loadCampaign(writeCampaign(
      "none.yaml",
      campaignText("requirements: {settling_time: 0.05, safety: export}\n", "lhs", "{}", 8)));
  const auto r = engine::runCampaign(c, opts("none"));
  ASSERT_TRUE(r.completed);
  EXPECT_FALSE(r.phases[0].feasible);
  EXPECT_GT(r.phases[0].violation, 0);
  EXPECT_EQ(r.phases[0].feasible_evaluations, 0u);
  EXPECT_EQ(r.phases[0].violated_counts.at("settling_time"), 8u);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("no feasible candidate"), std::string::npos);
  EXPECT_NE(r.warnings.back().find("settling_time (8 of 8"), std::string::npos)
      << r.warnings.back();
  std::ifstream in(fs::path(r.run_dir) / "best.json");
  const json bj = json::parse(in);
  EXPECT_EQ(bj.at("phases")[0].at("requirements").at("most_violated").get<std::string>(),
            "settling_time (8 of 8 evaluations)");
  // requirements.json: the settling-time bound is violated by the tuned controller's slowest
  // plane (its full run in best/), and by all 8 evaluations.
  const auto rr = results::readRequirementsRecord(r.run_dir);
  ASSERT_TRUE(rr);
  EXPECT_FALSE(rr->feasible);
  bool st_found = false;
  for (const auto& x : rr->rows)
    if (x.requirement == "settling_time") {
      st_found = true;
      EXPECT_FALSE(x.met);
      EXPECT_FALSE(x.lower_bound);
      EXPECT_EQ(x.bound, 0.05);
      EXPECT_EQ(x.violated_evaluations, 8u);
      EXPECT_NE(x.where.find(": "), std::string::npos) << x.where;
      EXPECT_TRUE(!std::isfinite(x.value) || x.value > 0.05) << x.value;
    }
  EXPECT_TRUE(st_found);
  std::size_t names = 0;
  for (const auto& x : rr->rows)
    names += x.requirement == "stability" || x.requirement == "gain_margin" ||
             x.requirement == "phase_margin";
  EXPECT_EQ(names, 3u);  // safety: export = stability + both margins
}

TEST(Requirements, BadSectionsAreRefused) {
  expectInputError(
      [&] { engine::loadCampaign(writeCampaign("b1.yaml", campaignText("requirements: {}\n"))); },
      "requirements", "at least one requirement");
  expectInputError(
      [&] {
        engine::loadCampaign(
            writeCampaign("b2.yaml", campaignText("requirements: {overshoot: -1}\n")));
      },
      "requirements.overshoot", "non-negative");
  expectInputError(
      [&] {
        engine::loadCampaign(writeCampaign("b3.yaml", campaignText("requirements: {gm: 6}\n")));
      },
      "requirements", "gm");
}

// ---- observer tuning ---------------------------------------------------------------------------

namespace {

/// A controller whose horizontal observer has explicit poles (a complex pair and a real one).
std::string polesController() {
  const fs::path d = tmpDir() / "poles_design.yaml";
  std::ofstream(d) << "format: tras-design/1\nname: poles\n"
                      "horizontal:\n  plant: {printed: eq11}\n  Q: [538.933, 0, 0]\n  R: 0.94\n"
                      "  integral: {convention: paper}\n"
                      "  observer: {poles: [[-20, 5], [-20, -5], -30]}\n  Ts: 0.01\n"
                      "vertical:\n  plant: {printed: eq12}\n  Q: [6097.30, 0, 0]\n  R: 0.16\n"
                      "  integral: {convention: paper}\n  observer: {factor: 0.25}\n  Ts: 0.01\n";
  const fs::path c = tmpDir() / "poles_controller.yaml";
  std::ofstream(c) << "format: tras-controller/1\nname: poles\ncontroller: dilqrc\n"
                      "design: poles_design.yaml\nanti_windup: {Kb: 1}\n"
                      "saturation: {u_h: [-1, 1], u_v: [-1, 1]}\n";
  return c.string();
}

std::string withBase(std::string text, const std::string& base) {
  const std::string from = kSrc + "/scenarios/controllers/dilqrc_paper.yaml";
  text.replace(text.find(from), from.size(), base);
  return text;
}

}  // namespace

TEST(ObserverTuning, PoleFactorsKeepConjugatePairs) {
  const std::string text = withBase(
      campaignText("", "lhs", "{}", 4,
                   "search:\n  - {name: horizontal.observer_pole_factor1, lower: 0.5, upper: 4}\n"
                   "  - {name: horizontal.observer_pole_factor3, lower: 0.5, upper: 4}\n"),
      polesController());
  const auto c = engine::loadCampaign(writeCampaign("poles.yaml", text));
  EXPECT_EQ(c.search[0].setting, config::Setting::ObserverPoleFactor);
  EXPECT_EQ(c.search[1].index, 2);
  const auto spec =
      engine::applyParameters(engine::controllerSpec(c.base), c.search, std::vector{2.0, 3.0});
  const Eigen::VectorXcd& p = spec.planes[0].design.observer.poles;
  EXPECT_EQ(p[0], std::complex<double>(-40, 10));
  EXPECT_EQ(p[1], std::complex<double>(-40, -10));  // the partner, same factor
  EXPECT_EQ(p[2], std::complex<double>(-90, 0));
  const auto b = engine::buildController(spec);  // designs: the observer has these poles
  Eigen::VectorXcd got = b.designs[0].observer_poles;
  std::vector<double> re;
  for (Eigen::Index i = 0; i < got.size(); ++i) re.push_back(got[i].real());
  std::sort(re.begin(), re.end());
  EXPECT_NEAR(re[0], -90, 1e-6);
  EXPECT_NEAR(re[1], -40, 1e-6);
  // Both poles of the pair searched: refused (the pair would stop being conjugate).
  const std::string both = withBase(
      campaignText("", "lhs", "{}", 4,
                   "search:\n  - {name: horizontal.observer_pole_factor1, lower: 0.5, upper: 4}\n"
                   "  - {name: horizontal.observer_pole_factor2, lower: 0.5, upper: 4}\n"),
      polesController());
  expectInputError([&] { engine::loadCampaign(writeCampaign("both.yaml", both)); },
                   "search[1].name", "conjugate");
}

TEST(ObserverTuning, KalmanNoiseCovariancesAreSearchParameters) {
  const std::string text = withBase(
      campaignText("", "lhs", "{}", 4,
                   "search:\n  - {name: vertical.kalman_Qn11, lower: 0.001, upper: 10, scale: "
                   "log}\n  - {name: vertical.kalman_Rn11, lower: 1e-6, upper: 1, scale: log}\n"),
      kSrc + "/scenarios/controllers/dilqrc_inteco_hover.yaml");
  const auto c = engine::loadCampaign(writeCampaign("kalman.yaml", text));
  const auto base = engine::controllerSpec(c.base);
  const auto a = engine::applyParameters(base, c.search, std::vector{5.0, 1e-3});
  EXPECT_EQ(a.planes[1].design.observer.Qn(0, 0), 5.0);
  EXPECT_EQ(a.planes[1].design.observer.Rn(0, 0), 1e-3);
  const auto b = engine::applyParameters(base, c.search, std::vector{0.01, 1e-3});
  const auto la = engine::buildController(a).designs[1].L;
  const auto lb = engine::buildController(b).designs[1].L;
  EXPECT_GT((la - lb).norm(), 1e-3 * la.norm());  // Qn changes the Kalman gain
}

TEST(ObserverTuning, ParametersOfAnotherObserverKindAreRefused) {
  // Kalman parameters on a factor observer (the paper's horizontal plane).
  expectInputError(
      [&] {
        engine::loadCampaign(writeCampaign(
            "k_on_f.yaml",
            campaignText("", "lhs", "{}", 4,
                         "search:\n  - {name: horizontal.kalman_Qn11, lower: 0.1, upper: 1}\n")));
      },
      "search[0].name", "needs a Kalman observer");
  // Pole factors on a factor observer.
  expectInputError(
      [&] {
        engine::loadCampaign(writeCampaign(
            "p_on_f.yaml",
            campaignText(
                "", "lhs", "{}", 4,
                "search:\n  - {name: vertical.observer_pole_factor1, lower: 0.1, upper: 1}\n")));
      },
      "search[0].name", "needs explicit observer poles");
  // An Rn entry the filter does not have (angle and rotor speed measured: Rn is 2 x 2).
  expectInputError(
      [&] {
        engine::loadCampaign(writeCampaign(
            "k_big.yaml",
            withBase(
                campaignText("", "lhs", "{}", 4,
                             "search:\n  - {name: vertical.kalman_Rn22, lower: 0.1, upper: 1}\n"
                             "  - {name: horizontal.kalman_Rn22, lower: 0.1, upper: 1}\n"),
                kSrc + "/scenarios/controllers/dilqrc_inteco_hover.yaml")));
      },
      "search[1].name", "needs a Kalman observer");
  // ... and one it has is accepted (the horizontal plane's base is a factor observer).
  EXPECT_NO_THROW(engine::loadCampaign(writeCampaign(
      "k_ok.yaml",
      withBase(campaignText("", "lhs", "{}", 4,
                            "search:\n  - {name: vertical.kalman_Rn22, lower: 0.1, upper: 1}\n"),
               kSrc + "/scenarios/controllers/dilqrc_inteco_hover.yaml"))));
}

TEST(ObserverTuning, ACampaignWhoseCandidatesAllScoreTheSameWarns) {
  // The paper model's planes are decoupled: with no horizontal step the azimuth stays at rest
  // whatever its gains, so every horizontal candidate scores the same.
  std::ofstream(tmpDir() / "rest.yaml")
      << "format: tras-scenario/1\nname: rest\nplant: {model: " << kSrc
      << "/scenarios/models/paper.yaml, integrator: rk4, substeps: 1}\nTs: 0.01\nduration: 3\n"
         "initial_state: {alpha_h: 0, alpha_v: 0}\nreference:\n"
         "  horizontal: {type: constant, value: 0}\n"
         "  vertical: {type: step, time: 0, initial: 0, final: 0.1}\n";
  std::string text = campaignText("", "lhs", "{}", 6,
                                  "search:\n  - {name: horizontal.Q11, lower: 50, upper: 500}\n");
  text.replace(text.find("step8.yaml"), 10, "rest.yaml");
  const auto c = engine::loadCampaign(writeCampaign("same.yaml", text));
  const auto r = engine::runCampaign(c, opts("same"));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("all 6 candidates scored the same"), std::string::npos)
      << r.warnings[0];
  // A campaign whose candidates differ does not warn (the margin test's runs above).
  const auto d =
      engine::loadCampaign(writeCampaign("differ.yaml", campaignText("", "lhs", "{}", 6)));
  EXPECT_TRUE(engine::runCampaign(d, opts("differ")).warnings.empty());
}
