// engine::evaluateLanes against engine::evaluate, bit for bit, at every lane width this CPU
// runs: the paper (RK4, polynomials) and inteco (DP5, tables) models; saturating, delayed,
// quantised, noisy and disturbed runs; lanes that fail early (end stop, overspeed, non-finite)
// beside lanes that do not; fewer candidates than lanes; the fallbacks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "config/controller_file.hpp"
#include "config/scenario.hpp"
#include "engine/controller.hpp"
#include "engine/evaluate_lanes.hpp"

namespace {
using namespace tras;
const std::string kSrc = TRAS_SOURCE_DIR;
using Ctl = sim::DecoupledDilqrc<1, 1>;
using Gains = runtime::DilqrcGains<3, 1, 1>;

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expectSameMetrics(const metrics::PlaneMetrics& a, const metrics::PlaneMetrics& b,
                       const std::string& what) {
  EXPECT_EQ(a.valid, b.valid) << what;
  EXPECT_EQ(a.failure, b.failure) << what;
  EXPECT_EQ(a.has_step, b.has_step) << what;
  EXPECT_EQ(a.risen, b.risen) << what;
  EXPECT_EQ(a.settled, b.settled) << what;
  EXPECT_EQ(a.samples, b.samples) << what;
  const double da[] = {a.t0,         a.y_init,    a.y_ref,         a.y_final,
                       a.duration,   a.rise_time, a.settling_time, a.overshoot,
                       a.undershoot, a.peak,      a.peak_time,     a.steady_state_error,
                       a.iae,        a.ise,       a.itae,          a.iac,
                       a.tv,         a.u_max,     a.u_sat_max,     a.sat_fraction};
  const double db[] = {b.t0,         b.y_init,    b.y_ref,         b.y_final,
                       b.duration,   b.rise_time, b.settling_time, b.overshoot,
                       b.undershoot, b.peak,      b.peak_time,     b.steady_state_error,
                       b.iae,        b.ise,       b.itae,          b.iac,
                       b.tv,         b.u_max,     b.u_sat_max,     b.sat_fraction};
  for (std::size_t i = 0; i < std::size(da); ++i)
    EXPECT_TRUE(sameBits(da[i], db[i]))
        << what << " metric field " << i << ": " << da[i] << " vs " << db[i];
}

/// Lane i of ev equals the one-lane evaluation ref, bit for bit.
void expectSame(const engine::Evaluation& ev, const engine::Evaluation& ref,
                const std::string& what) {
  const auto &a = ev.trace, &b = ref.trace;
  ASSERT_EQ(a.t.size(), b.t.size()) << what;
  ASSERT_EQ(a.y_seen.size(), b.y_seen.size()) << what;
  ASSERT_EQ(a.u.size(), b.u.size()) << what;
  ASSERT_EQ(a.u_sat.size(), b.u_sat.size()) << what;
  ASSERT_EQ(a.r.size(), b.r.size()) << what;
  EXPECT_EQ(a.x.size(), b.x.size()) << what;
  EXPECT_EQ(a.y_meas.size(), b.y_meas.size()) << what;
  EXPECT_EQ(a.u_plant.size(), b.u_plant.size()) << what;
  EXPECT_EQ(a.est.size(), b.est.size()) << what;
  EXPECT_EQ(a.flags.size(), b.flags.size()) << what;
  int bad = 0;
  for (std::size_t k = 0; k < a.t.size(); ++k)
    for (int j = 0; j < 2; ++j) {
      const bool same = sameBits(a.t[k], b.t[k]) && sameBits(a.r[k][j], b.r[k][j]) &&
                        sameBits(a.y_seen[k][j], b.y_seen[k][j]) &&
                        sameBits(a.u[k][j], b.u[k][j]) && sameBits(a.u_sat[k][j], b.u_sat[k][j]);
      if (!same && bad++ < 3)
        ADD_FAILURE() << what << " sample " << k << " plane " << j << ": y " << a.y_seen[k][j]
                      << " vs " << b.y_seen[k][j] << ", u " << a.u[k][j] << " vs " << b.u[k][j];
    }
  EXPECT_EQ(bad, 0) << what;
  EXPECT_EQ(a.samples_at_limit, b.samples_at_limit) << what;
  EXPECT_EQ(a.failed, b.failed) << what;
  EXPECT_EQ(a.failure, b.failure) << what;
  EXPECT_TRUE(sameBits(a.fail_time, b.fail_time)) << what;
  EXPECT_EQ(ev.failed, ref.failed) << what;
  EXPECT_EQ(ev.failure, ref.failure) << what;
  EXPECT_TRUE(sameBits(ev.penalty, ref.penalty)) << what;
  expectSameMetrics(ev.horizontal, ref.horizontal, what + " horizontal");
  expectSameMetrics(ev.vertical, ref.vertical, what + " vertical");
}

/// Candidates around the paper controller: gains scaled, tighter limits (saturation), other
/// Kb, and the failing ones asked for (end stop: K of the wrong sign; non-finite: enormous K
/// with infinite controller limits).
std::vector<engine::AnyController> candidates(const Ctl& base, int n, bool with_failures) {
  const Gains gh0 = base.horizontal().gains(), gv0 = base.vertical().gains();
  std::vector<engine::AnyController> out;
  for (int i = 0; i < n; ++i) {
    Gains gh = gh0, gv = gv0;
    const double f = 0.6 + 0.1 * i;
    for (auto& k : gh.K[0]) k *= f;
    for (auto& k : gv.K[0]) k *= 2.0 - f;
    gh.Ke[0][0] *= 0.8 + 0.05 * i;
    gv.Kb = 0.5 + 0.25 * (i % 4);
    if (i % 3 == 1) gh.u_max[0] = 0.4, gv.u_min[0] = -0.2;  // saturates
    if (with_failures && i == 2)
      for (auto& k : gh.K[0]) k *= -1.0;  // runs away: an end stop or overspeed
    if (with_failures && i == 4) {
      for (auto& k : gv.K[0]) k *= 1e300;
      gv.u_min[0] = -std::numeric_limits<double>::infinity();
      gv.u_max[0] = std::numeric_limits<double>::infinity();
    }
    out.emplace_back(Ctl(gh, gv));
  }
  return out;
}

struct Case {
  config::Scenario scenario;
  engine::PreparedScenario prepared;
  engine::BuiltController built;
};

/// On the heap: prepared points at scenario.
std::unique_ptr<Case> makeCase(const std::string& scenario) {
  auto c = std::make_unique<Case>(Case{config::loadScenario(kSrc + scenario),
                                       {},
                                       engine::buildController(config::loadControllerFile(
                                           kSrc + "/scenarios/controllers/dilqrc_paper.yaml"))});
  c->prepared = engine::prepare(c->scenario, /*record_full=*/false);
  return c;
}

/// Every width this CPU runs (and 1) against evaluate(), on n candidates.
void checkAllWidths(const engine::PreparedScenario& p, const std::vector<engine::AnyController>& c,
                    const std::string& what, int* failures_seen = nullptr) {
  std::vector<const engine::AnyController*> ptr;
  for (const auto& x : c) ptr.push_back(&x);
  std::vector<engine::Evaluation> ref(c.size());
  int failed = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    engine::evaluate(p, c[i], ref[i]);
    failed += ref[i].failed;
    if (ref[i].failed)
      std::printf("  %s: candidate %zu: %s (%zu samples)\n", what.c_str(), i,
                  ref[i].failure.c_str(), ref[i].trace.t.size());
  }
  if (failures_seen) *failures_seen = failed;
  for (int w : {1, 2, 4, 8}) {
    if (!engine::laneWidthRuns(w)) continue;
    std::vector<engine::Evaluation> ev(c.size());
    engine::evaluateLanes(p, ptr, ev, w);
    for (std::size_t i = 0; i < c.size(); ++i)
      expectSame(ev[i], ref[i], what + " W=" + std::to_string(w) + " lane " + std::to_string(i));
    // Reused evaluations (a campaign's per-thread buffers) give the same.
    engine::evaluateLanes(p, ptr, ev, w);
    for (std::size_t i = 0; i < c.size(); ++i)
      expectSame(ev[i], ref[i], what + " W=" + std::to_string(w) + " reused " + std::to_string(i));
  }
}

TEST(EvaluateLanes, IntecoDp5QuantisedWithFailuresBitIdentical) {
  auto hold = makeCase("/scenarios/paper_step_tuning.yaml");
  Case& c = *hold;
  ASSERT_EQ(c.scenario.integrator.method, sim::Method::Dp5);
  const auto& base = std::get<Ctl>(c.built.controller);
  // Infinite plant limits for the non-finite lane (the scenario's own: +-1).
  c.prepared.options.u_min = {-1e308, -std::numeric_limits<double>::infinity()};
  c.prepared.options.u_max = {1e308, std::numeric_limits<double>::infinity()};
  int failed = 0;
  checkAllWidths(c.prepared, candidates(base, 11, true), "inteco dp5", &failed);
  EXPECT_GE(failed, 2) << "the failing candidates fail";
}

TEST(EvaluateLanes, PaperRk4DelayNoiseDisturbancesBitIdentical) {
  auto hold = makeCase("/bench/reference/scenario.yaml");
  Case& c = *hold;
  ASSERT_EQ(c.scenario.integrator.method, sim::Method::Rk4);
  engine::PreparedScenario& p = c.prepared;
  p.options.delay_samples = 3;
  p.options.angle_quantum = 2 * 3.141592653589793 / 4096;
  p.options.rpm_quantum = 5.0;
  p.options.fail_at_end_stop = true;
  p.options.max_rotor_rpm = 12000;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> N(0.0, 1e-3);
  for (std::size_t k = 0; k < p.inputs.noise.size(); ++k) {
    p.inputs.noise[k] = {N(rng), N(rng)};
    if (k >= 500 && k < 700) p.inputs.d_in[k] = {0.2, -0.1};
    if (k >= 1500) p.inputs.d_out[k] = {0.05, 0.02};
  }
  const auto& base = std::get<Ctl>(c.built.controller);
  const auto cs = candidates(base, 9, true);
  // The overspeed limit between the candidates' peak rotor speeds: some lanes overspeed.
  engine::PreparedScenario full = p;
  full.options.record_full = true;
  std::vector<double> peak;
  for (const auto& x : cs) {
    const engine::Evaluation e = engine::evaluate(full, x);
    double w = 0;
    for (const auto& y : e.trace.y_meas) w = std::max({w, std::abs(y[2]), std::abs(y[3])});
    peak.push_back(w);
  }
  std::sort(peak.begin(), peak.end());
  p.options.max_rotor_rpm = 0.5 * (peak[3] + peak[4]);
  int failed = 0;
  checkAllWidths(p, cs, "paper rk4", &failed);
  EXPECT_GE(failed, 3);
}

TEST(EvaluateLanes, FewerCandidatesThanLanesAndFallbacks) {
  auto hold = makeCase("/scenarios/paper_step_tuning.yaml");
  Case& c = *hold;
  const auto& base = std::get<Ctl>(c.built.controller);
  checkAllWidths(c.prepared, candidates(base, 3, false), "3 candidates");
  // A CCPIDC and an invalid DILQRC among them: one by one, the same values.
  auto cs = candidates(base, 5, false);
  cs.emplace_back(engine::buildController(config::loadControllerFile(
                                              kSrc + "/scenarios/controllers/ccpidc_manual.yaml"))
                      .controller);
  Gains bad = base.horizontal().gains();
  bad.Kb = -1.0;  // not valid(): the runtime's motors-off step
  cs.emplace_back(Ctl(bad, base.vertical().gains()));
  checkAllWidths(c.prepared, cs, "mixed");
  // Full traces: one by one (the lanes record the tuning form only).
  engine::PreparedScenario full = engine::prepare(c.scenario, /*record_full=*/true);
  checkAllWidths(full, candidates(base, 2, false), "record_full");
}

TEST(EvaluateLanes, LaneWidthIsOneThatRuns) {
  const int w = engine::laneWidth();
  EXPECT_TRUE(w == 1 || w == 2 || w == 4 || w == 8) << w;
  EXPECT_TRUE(engine::laneWidthRuns(w));
  EXPECT_TRUE(engine::laneWidthRuns(1));
  EXPECT_FALSE(engine::laneWidthRuns(3));
}

}  // namespace
