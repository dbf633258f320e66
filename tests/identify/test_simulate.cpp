// The fit's simulation is the simulator's: simulateRecord (double) equals sim::FixedStepper's
// RK4 bit for bit, also at an end stop; on ceres::Jet the values agree (to rounding: Jet
// division multiplies by the reciprocal) and a state clamped at a stop carries no derivative
// (the projection, documented in simulate.hpp).
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include "config/model_file.hpp"
#include "identify/simulate.hpp"
#include "sim/integrators.hpp"

using namespace tras;
using namespace tras::identify;

namespace {

using Jet = ceres::Jet<double, 2>;

model::IntecoModel<double> inteco(model::EndStop mode) {
  auto lm = config::loadModelFile(TRAS_SOURCE_DIR "/scenarios/models/inteco_poly.yaml");
  auto m = std::get<model::IntecoModel<double>>(lm.model);
  m.params().limits.end_stop = mode;
  return m;
}

/// 5 s of full main-rotor thrust, then 3 s of reverse thrust: pitch runs into its upper stop,
/// rests there, and (inelastic stop) leaves it.
Series pushIntoStop() {
  Series d;
  d.file = "synthetic";
  d.Ts = 0.01;
  const int n = 801;
  for (auto& v : d.s) v.assign(n, 0.0);
  d.t.resize(n);
  for (int k = 0; k < n; ++k) d.t[k] = k * d.Ts, d.s[kUv][k] = k < 500 ? 1.0 : -0.6;
  return d;
}

}  // namespace

TEST(IdentifySimulation, IsTheSimulatorsRk4WithProjectionBitForBit) {
  for (const auto mode : {model::EndStop::Book, model::EndStop::Inelastic}) {
    const auto m = inteco(mode);
    const Series d = pushIntoStop();
    const model::State<double> x0 = m.stateFrom(0, 0, 0, 0, 0, 0);
    std::vector<model::State<double>> fit;
    simulateRecord(m, x0, d, 0, d.size() - 1, Delays{}, 2,
                   [&](std::size_t, const model::State<double>& x) { fit.push_back(x); });
    sim::FixedStepper<model::IntecoModel<double>> st(m, sim::Method::Rk4, 2);
    model::State<double> x = x0;
    int at_stop = 0;
    for (std::size_t k = 0; k < d.size(); ++k) {
      for (int i = 0; i < model::kStates; ++i) ASSERT_EQ(fit[k][i], x[i]) << k << " " << i;
      if (k + 1 < d.size() &&
          (st.advance(x, model::Input<double>(0.0, d.s[kUv][k]), d.Ts) & model::kStopV))
        ++at_stop;
    }
    EXPECT_GT(at_stop, 50);                   // the record really rests at the stop
    if (mode == model::EndStop::Inelastic) {  // and leaves it (the book's stop winds up)
      EXPECT_LT(x[model::kAlphaV], m.params().limits.alpha_v_max - 0.1);
    }
  }
}

TEST(IdentifySimulation, JetValuesMatchTheDoublesAndAClampedStateHasNoDerivative) {
  const auto m = inteco(model::EndStop::Inelastic);
  const Series d = pushIntoStop();
  // Parameters as Jets: d/d J_v (part 0) and d/d g_s (part 1).
  model::IntecoParams<Jet> pj = m.params().cast<Jet>();
  pj.J_v.v[0] = 1.0, pj.g_s.v[1] = 1.0;
  const model::IntecoModel<Jet> mj(pj);
  const model::State<double> x0 = m.stateFrom(0, 0, 0, 0, 0, 0);
  std::vector<model::State<double>> xs;
  simulateRecord(m, x0, d, 0, 499, Delays{}, 1,
                 [&](std::size_t, const model::State<double>& x) { xs.push_back(x); });
  model::State<Jet> xj0;
  for (int i = 0; i < model::kStates; ++i) xj0[i] = Jet(x0[i]);
  std::size_t checked = 0, free_moving = 0;
  simulateRecord(mj, xj0, d, 0, 499, Delays{}, 1, [&](std::size_t k, const model::State<Jet>& x) {
    for (int i = 0; i < model::kStates; ++i)
      ASSERT_NEAR(x[i].a, xs[k][i], 1e-9 * (1 + std::abs(xs[k][i]))) << k << " " << i;
    if (x[model::kAlphaV].a == m.params().limits.alpha_v_max) {
      EXPECT_EQ(x[model::kAlphaV].v.norm(), 0.0) << k;  // held at the stop: a constant
      EXPECT_EQ(x[model::kMomentumV].a, 0.0) << k;      // inelastic: no momentum into it
      ++checked;
    } else if (k > 5 && x[model::kAlphaV].v.norm() > 0) {
      ++free_moving;  // before the stop the pitch depends on J_v and g_s
    }
  });
  EXPECT_GT(checked, 50u);
  EXPECT_GT(free_moving, 10u);
}
