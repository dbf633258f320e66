// The README `tras export` writes next to the gain files carries the current docs (compiled in)
// and the controller's own facts; and the documented DILQRC sample (docs/simulink-dilqrc.md: the
// order of operations and the saturated integrator update with the exported Gamma_S) is the
// runtime's step, bit for bit, through saturation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "export/formats.hpp"
#include "runtime/dilqrc.hpp"
#include "runtime/gain_file.hpp"
#include "tests/export/export_test_util.hpp"

namespace {

std::string doc(const std::string& name) {
  return tras::test::readFile(std::string(TRAS_SOURCE_DIR) + "/docs/" + name);
}

TEST(Readme, CarriesTheCurrentDocsAndTheControllersFacts) {
  const auto gs = tras::test::gainSetOf("dilqrc_inteco_hover", /*force=*/true);
  const std::string r = tras::exporter::toReadme(gs, "g", {"json", "m"});
  const std::string bringup = doc("rig-bringup.md"), simulink = doc("simulink-dilqrc.md");
  ASSERT_GT(bringup.size(), 1000u);
  ASSERT_GT(simulink.size(), 1000u);
  EXPECT_NE(r.find(bringup), std::string::npos) << "the compiled-in docs/rig-bringup.md is stale";
  EXPECT_NE(r.find(simulink), std::string::npos) << "the compiled-in simulink doc is stale";
  EXPECT_NE(r.find("`g.json`"), std::string::npos);
  EXPECT_EQ(r.find("`g.mat`"), std::string::npos);  // not written
  EXPECT_NE(r.find("Safety checks FAILED; exported with --force"), std::string::npos);
  EXPECT_NE(r.find("vertical: phase margin"), std::string::npos);
  // margins labelled sampled (the discrete loop the rig runs) and continuous
  EXPECT_NE(r.find("**sampled** = the discrete loop the rig runs"), std::string::npos);
  EXPECT_NE(r.find(" deg (sampled); continuous: gain margin "), std::string::npos) << r;
  // The hover trim of the vertical plane (u0) and its rotor-speed trim (y0) are listed.
  EXPECT_NE(r.find(tras::runtime::json::formatNumber(gs.gains.blocks[1].u0[0])), std::string::npos);
  EXPECT_NE(r.find(tras::runtime::json::formatNumber(gs.gains.blocks[1].y0[1])), std::string::npos);
  // A CCPIDC gets the bring-up text but not the DILQRC block mapping.
  const auto pid = tras::test::gainSetOf("ccpidc_manual", /*force=*/true);
  const std::string rp = tras::exporter::toReadme(pid, "p", {"json"});
  EXPECT_NE(rp.find(bringup), std::string::npos);
  EXPECT_EQ(rp.find(simulink), std::string::npos);
}

// The documented sample with the exported variables, written out as the doc says, against
// runtime::Dilqrc on the sampled design model with a reference large enough to saturate.
TEST(Readme, DocumentedSampleIsTheRuntimeStepThroughSaturation) {
  const auto gs = tras::test::gainSetOf("dilqrc_paper");
  const tras::runtime::DilqrcBlock& b = gs.gains.blocks[0];
  const tras::exporter::PlaneDesign& d = gs.design[0];
  ASSERT_EQ(d.Gamma_S.size(), 1u);
  // Gamma_S1 = (1 - exp(-Kb Ke Ts)) / (Kb Ke) for one input (the doc's closed form).
  const double m = b.Kb * b.Ke[0];
  EXPECT_NEAR(d.Gamma_S[0](0, 0), (1 - std::exp(-m * b.Ts)) / m, 1e-15);
  tras::runtime::DilqrcGains<3, 1, 1> g;
  ASSERT_TRUE(tras::runtime::toGains(b, g, "h").ok);
  tras::runtime::Dilqrc<3, 1, 1> rt(g);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // plant (sampled design model), deviation
  double xh[3] = {0, 0, 0}, xa = 0;             // the documented controller's state
  int saturated = 0;
  for (int k = 0; k < 1500; ++k) {
    const double r = k < 750 ? 1.0 : -0.5;  // rad: far beyond the linear range
    const double y = b.y0[0] + (d.Cd * x)(0);
    // 1. control law from the state; 2. saturation.
    double u = b.u0[0];
    for (int j = 0; j < 3; ++j) u -= b.K[static_cast<std::size_t>(j)] * xh[j];
    u += b.Ke[0] * xa;
    const double us = u > b.u_max[0] ? b.u_max[0] : u < b.u_min[0] ? b.u_min[0] : u;
    const bool sat = us != u;
    saturated += sat;
    // 3. integrator: Gamma_p (d), p = the saturation pattern; Ts when unsaturated.
    const double gamma = sat ? d.Gamma_S[0](0, 0) : b.Ts;
    xa += gamma * ((r - y) + b.Kb * (us - u));
    // 4. observer from the old state, the saturated command and the measurement.
    double next[3];
    for (int i = 0; i < 3; ++i) {
      double v = 0;
      for (int j = 0; j < 3; ++j) v += b.F[static_cast<std::size_t>(i * 3 + j)] * xh[j];
      v += b.Gu[static_cast<std::size_t>(i)] * (us - b.u0[0]);
      v += b.Gy[static_cast<std::size_t>(i)] * (y - b.y0[0]);
      next[i] = v;
    }
    for (int i = 0; i < 3; ++i) xh[i] = next[i];
    const auto o = rt.step({y}, {r});
    ASSERT_EQ(o.u[0], u) << "k = " << k;
    ASSERT_EQ(o.u_sat[0], us) << "k = " << k;
    ASSERT_EQ(o.saturated[0], sat) << "k = " << k;
    ASSERT_EQ(rt.x_a()[0], xa) << "k = " << k;
    for (int i = 0; i < 3; ++i) ASSERT_EQ(rt.x_hat()[static_cast<std::size_t>(i)], xh[i]);
    // 5. the saturated command drives the plant over the sample.
    x = d.Ad * x + d.Bd * (us - b.u0[0]);
  }
  EXPECT_GT(saturated, 20) << "the test must exercise the saturated branch";
  EXPECT_LT(saturated, 1500);
}

}  // namespace
