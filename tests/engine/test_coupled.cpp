// The coupled DILQRC end to end: the shipped coupled controller on the paper's step scenario,
// and its runtime gains against the design (observer = ZOH of (A − LC, [B L]), trim offsets).
#include <gtest/gtest.h>

#include <cmath>

#include "config/controller_file.hpp"
#include "config/scenario.hpp"
#include "engine/controller.hpp"
#include "engine/design_plant.hpp"
#include "engine/evaluate.hpp"
#include "engine/gains.hpp"

using namespace tras;

namespace {
const std::string kSrc = TRAS_SOURCE_DIR;
}  // namespace

TEST(Coupled, ShippedControllerBuildsCoupled) {
  const auto c = config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_coupled.yaml");
  ASSERT_TRUE(c.dilqrc.design.coupled.has_value());
  EXPECT_TRUE(c.dilqrc.design.planes.empty());
  EXPECT_DOUBLE_EQ(c.Ts, 0.01);
  const engine::BuiltController bc = engine::buildController(c);
  ASSERT_TRUE(bc.coupled.has_value());
  EXPECT_TRUE(bc.designs.empty());
  ASSERT_TRUE(std::holds_alternative<sim::CoupledDilqrc<4>>(bc.controller));
  const config::DesignFile resolved = engine::resolvedDesign(c.dilqrc.design);
  const auto& e = *resolved.coupled;
  EXPECT_NEAR(e.u0[1], 0.3048, 1e-3);  // hover trim
  EXPECT_NEAR(e.y0[3], e.x0[5], 1e-12);
  const auto g = engine::runtimeGainsCoupled<4>(*bc.coupled, {e.x0, e.u0, e.y0}, {}, c.Ts);
  EXPECT_TRUE(g.valid());
  EXPECT_EQ(g.K[1][3], bc.coupled->K(1, 3));
  EXPECT_EQ(g.Ke[0][1], bc.coupled->Ke(0, 1));
  EXPECT_EQ(g.u0[1], e.u0[1]);
}
