// Dynamic identification on synthetic `inteco` data (noise, encoder and tachometer
// quantisation, a one-sample delay): ten parameters come back within 2 % and the delay exactly.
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
  o.delay = 0, o.delay_min = 0, o.delay_max = 3;
  o.threads = 2;
  const DynamicFitResult r = fitDynamic(base, d, o);
  EXPECT_EQ(r.delay, 1);
  for (const auto& e : r.estimates) {
    const double t = param(truth, paramIndex(e.key));
    EXPECT_NEAR(e.value, t, 0.02 * std::abs(t)) << e.key << " initial " << e.initial;
    EXPECT_TRUE(std::isfinite(e.std_error)) << e.key;
    // The standard error is consistent with the actual error (within 5 sigma) and small.
    EXPECT_LT(std::abs(e.value - t), 5 * e.std_error + 1e-3 * std::abs(t)) << e.key;
    EXPECT_LT(e.std_error, 0.02 * std::abs(t)) << e.key;
  }
  // Multiple-shooting fit on the estimation data: near-perfect on every output.
  for (int j = 0; j < 4; ++j) {
    std::vector<double> y, yh;
    for (std::size_t k = 0; k < d.size(); ++k)
      y.push_back(d.s[kOutputSignals[j]][k]), yh.push_back(r.y_sim[k][j]);
    EXPECT_GT(fitPercent(y, yh), 95.0) << j;
  }
  std::printf("dynamic fit: %d iterations, %.2f s, delay costs:", r.iterations, r.wall_s);
  for (auto [dl, c] : r.delay_costs) std::printf(" %d:%.4g", dl, c);
  std::printf("\n");
}

// The cable's restoring torque on azimuth (model-spec "What real units show"): absent from the
// base model (k_spring = 0), present in the data; it comes back with the friction and inertia.
TEST(IdentifyDynamic, RecoversTheCableSpringOnAzimuth) {
  const auto base = baseParams();
  ASSERT_EQ(base.k_spring, 0.0);  // optional in the model file, default off
  auto truth = base;
  truth.k_spring = 0.004;  // N m/rad
  truth.k_fh *= 1.2;
  test::SynthOptions so;
  so.duration = 20;
  so.delay = 0;
  const Series d = test::makeSynthetic(truth, so);
  DynamicFitOptions o;
  o.free = {{paramIndex("k_spring"), 0.0, 0.05},
            {paramIndex("k_fh"), 0.0, 10 * base.k_fh},
            {paramIndex("D_h"), 0.0, 10 * base.D_h}};
  o.segment_s = 5;
  o.threads = 2;
  const DynamicFitResult r = fitDynamic(base, d, o);
  for (const auto& e : r.estimates) {
    const double t = param(truth, paramIndex(e.key));
    EXPECT_NEAR(e.value, t, 0.02 * std::abs(t)) << e.key << " initial " << e.initial;
  }
}

TEST(IdentifyDynamic, FitPercentDefinition) {
  EXPECT_DOUBLE_EQ(fitPercent({1, 2, 3}, {1, 2, 3}), 100.0);
  // ||y - yhat|| = ||y - mean||: 0 %.
  EXPECT_NEAR(fitPercent({1, 2, 3}, {2, 2, 2}), 0.0, 1e-12);
}

TEST(IdentifyDynamic, WarnsWhenParametersAreNotSeparable) {
  // Azimuth plane: freeing the thrust arm l_t with the inertia, friction and reaction torque
  // leaves one common scale undetermined; the fit must say so (correlation or rank warning).
  const auto base = baseParams();
  test::SynthOptions so;
  so.duration = 10;
  const Series d = test::makeSynthetic(base, so);
  DynamicFitOptions o;
  for (const char* k : {"l_t", "D_h", "E_h", "k_fh", "c_vh"})
    o.free.push_back({paramIndex(k), 0.0, 10 * param(base, paramIndex(k))});
  o.delay = o.delay_min = o.delay_max = 1;
  o.max_iterations = 30;
  const DynamicFitResult r = fitDynamic(base, d, o);
  ASSERT_FALSE(r.warnings.empty());
  std::printf("%s\n", r.warnings.front().c_str());
}
