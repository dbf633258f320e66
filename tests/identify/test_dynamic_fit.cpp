// Dynamic identification on synthetic `inteco` data (noise, encoder and tachometer
// quantisation, transport delays): parameters come back within 2 % and the delays exactly,
// also with a rotor-speed offset (the speed maps), two different delays and the cable spring;
// the bound and unidentifiable-combination warnings fire on cases built for them; the block
// bootstrap's spread covers the truth on noisy data.
#include <gtest/gtest.h>

#include "config/model_file.hpp"
#include "identify/dynamic_fit.hpp"
#include "identify/simulate.hpp"
#include "synthetic.hpp"

using namespace tras;
using namespace tras::identify;

namespace {

model::IntecoParams<double> baseParams() {
  const auto lm =
      config::loadModelFile(std::string(TRAS_SOURCE_DIR) + "/scenarios/models/inteco_poly.yaml");
  return std::get<model::IntecoModel<double>>(lm.model).params();
}

const std::vector<std::pair<const char*, double>> kTruthFactors = {
    {"inv_I_h", 1.10}, {"inv_I_v", 0.90}, {"D_h", 1.15}, {"J_v", 0.92},  {"k_fh", 1.20},
    {"k_fv", 0.85},    {"g_c", 1.08},     {"g_s", 0.95}, {"k_hv", 1.20}, {"c_vh", 0.90}};

bool hasWarning(const DynamicFitResult& r, const std::string& a, const std::string& b = "") {
  for (const auto& w : r.warnings)
    if (w.find(a) != std::string::npos && w.find(b) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(IdentifyDynamic, RecoversTenParametersAndTheDelay) {
  const auto base = baseParams();
  auto truth = base;
  for (auto [k, f] : kTruthFactors) param(truth, paramIndex(k)) *= f;
  test::SynthOptions so;
  so.duration = 30;
  const Series d = test::makeSynthetic(truth, so);
  // The record stays off the end stops (a record resting on a stop carries no information).
  for (double a : d.s[kAlphaH]) ASSERT_LT(std::abs(a), 5.5);
  for (double a : d.s[kAlphaV]) ASSERT_LT(std::abs(a), 1.4);
  DynamicFitOptions o;
  for (auto [k, f] : kTruthFactors)
    o.free.push_back({paramIndex(k), 0.0, 10 * param(base, paramIndex(k))});
  o.segment_s = 5;
  o.delay[0] = o.delay[1] = {0, 0, 3};
  o.threads = 2;
  const DynamicFitResult r = fitDynamic(base, d, o);
  EXPECT_EQ(r.delay.h, 1);
  EXPECT_EQ(r.delay.v, 1);
  for (const auto& e : r.estimates) {
    const double t = param(truth, paramIndex(e.key));
    EXPECT_NEAR(e.value, t, 0.02 * std::abs(t)) << e.key << " initial " << e.initial;
    EXPECT_TRUE(std::isfinite(e.std_error)) << e.key;
    // The standard error is consistent with the actual error (within 5 sigma) and small.
    EXPECT_LT(std::abs(e.value - t), 5 * e.std_error + 1e-3 * std::abs(t)) << e.key;
    EXPECT_LT(e.std_error, 0.02 * std::abs(t)) << e.key;
    EXPECT_FALSE(e.at_bound) << e.key;
  }
  // Each delay pair is solved once.
  for (std::size_t a = 0; a < r.delay_costs.size(); ++a)
    for (std::size_t b = a + 1; b < r.delay_costs.size(); ++b)
      EXPECT_FALSE(r.delay_costs[a].first == r.delay_costs[b].first);
  // Multiple-shooting fit on the estimation data: near-perfect on every output.
  for (int j = 0; j < 4; ++j) {
    std::vector<double> y, yh;
    for (std::size_t k = 0; k < d.size(); ++k)
      y.push_back(d.s[kOutputSignals[j]][k]), yh.push_back(r.y_sim[k][j]);
    EXPECT_GT(fitPercent(y, yh), 95.0) << j;
  }
  std::printf("dynamic fit: %d iterations, %.2f s, delay costs:", r.iterations, r.wall_s);
  for (auto [dl, c] : r.delay_costs) std::printf(" %d/%d:%.4g", dl.h, dl.v, c);
  std::printf("\n");
}

// A rig whose main rotor runs 60 rpm faster (and 3 % steeper) than its characteristic says,
// with different delays on the two inputs and the cable's restoring torque on azimuth: eleven
// free parameters incl. the main rotor's speed map, all within 2 %, both delays exact.
TEST(IdentifyDynamic, RecoversRotorOffsetTwoDelaysAndSpring) {
  const auto base = baseParams();
  auto truth = base;
  truth.inv_I_h *= 1.1, truth.inv_I_v *= 0.9, truth.D_h *= 1.15, truth.J_v *= 0.92;
  truth.k_fh *= 1.2, truth.k_fv *= 0.85, truth.g_c *= 1.08, truth.g_s *= 0.95;
  truth.k_spring = 0.004;
  truth.main = truth.main.mappedSpeed(1.03, 60.0);
  test::SynthOptions so;
  so.duration = 40;
  so.delay = 1, so.delay_v = 3;
  const Series d = test::makeSynthetic(truth, so);
  DynamicFitOptions o;
  for (const char* k : {"inv_I_h", "inv_I_v", "D_h", "J_v", "k_fh", "k_fv", "g_c", "g_s"})
    o.free.push_back({paramIndex(k), 0.0, 10 * param(base, paramIndex(k))});
  o.free.push_back({paramIndex("k_spring"), 0.0, 0.05});
  o.free.push_back({kMainScale, 0.5, 2.0});
  o.free.push_back({kMainOffset, -500.0, 500.0});
  o.segment_s = 5;
  o.delay[0] = o.delay[1] = {0, 0, 5};
  o.threads = 2;
  const DynamicFitResult r = fitDynamic(base, d, o);
  EXPECT_EQ(r.delay.h, 1);
  EXPECT_EQ(r.delay.v, 3);
  std::array<double, kTheta> want{};
  for (int i = 0; i < kParams; ++i) want[i] = param(truth, i);
  want[kMainScale] = 1.03, want[kMainOffset] = 60.0;
  for (const auto& e : r.estimates) {
    const double t = want[paramIndex(e.key)];
    EXPECT_NEAR(e.value, t, 0.02 * std::abs(t)) << e.key;
  }
  // The baked model reproduces the rotor speed without the bias.
  std::vector<double> y, yh;
  for (std::size_t k = 0; k < d.size(); ++k) y.push_back(d.s[kWv][k]), yh.push_back(r.y_sim[k][3]);
  EXPECT_GT(fitPercent(y, yh), 95.0);
  std::printf("11 parameters + speed map: %d iterations, %.2f s (delay search %.2f s)\n",
              r.iterations, r.wall_s, r.delay_search_s);
}

TEST(IdentifyDynamic, FitPercentDefinition) {
  EXPECT_DOUBLE_EQ(fitPercent({1, 2, 3}, {1, 2, 3}), 100.0);
  // ||y - yhat|| = ||y - mean||: 0 %.
  EXPECT_NEAR(fitPercent({1, 2, 3}, {2, 2, 2}), 0.0, 1e-12);
}

TEST(IdentifyDynamic, WarnsAtABound) {
  // The truth of J_v lies above the allowed range: the fit ends on the bound and says so.
  const auto base = baseParams();
  auto truth = base;
  truth.J_v *= 1.3;
  test::SynthOptions so;
  so.duration = 15;
  const Series d = test::makeSynthetic(truth, so);
  DynamicFitOptions o;
  o.free = {{paramIndex("J_v"), 0.5 * base.J_v, 1.1 * base.J_v},
            {paramIndex("k_fv"), 0.0, 10 * base.k_fv}};
  o.delay[0] = o.delay[1] = {1, 1, 1};
  const DynamicFitResult r = fitDynamic(base, d, o);
  EXPECT_TRUE(r.estimates[0].at_bound);
  EXPECT_NEAR(r.estimates[0].value, 1.1 * base.J_v, 1e-9);
  EXPECT_FALSE(r.estimates[1].at_bound);
  EXPECT_TRUE(hasWarning(r, "J_v", "upper bound")) << (r.warnings.empty() ? "" : r.warnings[0]);
}

TEST(IdentifyDynamic, NamesTheUnidentifiableCombination) {
  // Azimuth plane: the thrust arm l_t with the inertia, friction and reaction torque: a common
  // scale of all five (and of the momentum) leaves the trajectory unchanged.
  const auto base = baseParams();
  test::SynthOptions so;
  so.duration = 10;
  const Series d = test::makeSynthetic(base, so);
  DynamicFitOptions o;
  for (const char* k : {"l_t", "D_h", "E_h", "k_fh", "c_vh"})
    o.free.push_back({paramIndex(k), 0.0, 10 * param(base, paramIndex(k))});
  o.delay[0] = o.delay[1] = {1, 1, 1};
  o.max_iterations = 30;
  const DynamicFitResult r = fitDynamic(base, d, o);
  bool named = false;
  for (const auto& w : r.warnings)
    if (w.find("not identifiable") != std::string::npos) {
      named = true;
      for (const char* k : {"l_t", "D_h", "E_h", "k_fh", "c_vh"})
        EXPECT_NE(w.find(k), std::string::npos) << k << ": " << w;
      std::printf("%s\n", w.c_str());
    }
  EXPECT_TRUE(named);
  for (const auto& e : r.estimates) EXPECT_TRUE(std::isnan(e.std_error)) << e.key;
  // A well-posed subset raises no such warning.
  o.free = {{paramIndex("D_h"), 0.0, 1.0}, {paramIndex("k_fh"), 0.0, 1.0}};
  EXPECT_FALSE(hasWarning(fitDynamic(base, d, o), "not identifiable"));
}

TEST(IdentifyDynamic, BootstrapSpreadCoversTheTruth) {
  const auto base = baseParams();
  auto truth = base;
  truth.D_h *= 1.15, truth.J_v *= 0.92, truth.k_fh *= 1.2, truth.k_fv *= 0.85;
  test::SynthOptions so;
  so.duration = 30;
  so.angle_noise = 3e-3, so.rpm_noise = 30;  // ~10x the default noise
  so.seed = 777;
  const Series d = test::makeSynthetic(truth, so);
  DynamicFitOptions o;
  for (const char* k : {"D_h", "J_v", "k_fh", "k_fv"})
    o.free.push_back({paramIndex(k), 0.0, 10 * param(base, paramIndex(k))});
  o.delay[0] = o.delay[1] = {1, 1, 1};
  o.bootstrap.refits = 20;
  o.threads = 2;
  const DynamicFitResult r = fitDynamic(base, d, o);
  ASSERT_EQ(r.bootstrap_samples.size(), 20u);
  for (const auto& e : r.estimates) {
    const double t = param(truth, paramIndex(e.key));
    ASSERT_TRUE(std::isfinite(e.spread)) << e.key;
    EXPECT_GT(e.spread, 0.0) << e.key;
    EXPECT_LT(std::abs(e.value - t), 3 * e.spread) << e.key << " spread " << e.spread;
    // Without model error the spread and the linearised standard error agree in size.
    EXPECT_GT(e.spread / e.std_error, 0.3) << e.key;
    EXPECT_LT(e.spread / e.std_error, 2.5) << e.key;
    std::printf("%-5s truth %.6g estimate %.6g s.e. %.3g spread %.3g\n", e.key.c_str(), t, e.value,
                e.std_error, e.spread);
  }
}
