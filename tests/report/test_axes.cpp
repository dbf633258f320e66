// The figures' axis rules: the control axis spans the saturated signals (an unsaturated spike
// is clipped and marked), the Bode phase is unwrapped from the low-frequency end as MATLAB
// draws it.
#include <gtest/gtest.h>

#include <cmath>

#include "report/axes.hpp"

namespace tras::report {
namespace {

TEST(ControlAxis, SaturationLimitsNotASpikeSetTheAxis) {
  // Saturated at [-1, 1]; the unsaturated signal spikes to 8797 (issue 17).
  const std::vector<double> sat = {0.2, 1.0, 1.0, -1.0, 0.3};
  const std::vector<double> raw = {0.2, 8797.0, 3.0, -40.0, 0.3};
  const ControlAxis a = controlAxis({sat}, {raw});
  EXPECT_NEAR(a.lo, -1.2, 1e-12);  // span 2, margin 10 %
  EXPECT_NEAR(a.hi, 1.2, 1e-12);
  EXPECT_TRUE(a.clipped);
  EXPECT_DOUBLE_EQ(a.max_unsaturated, 8797.0);
  const auto m = clippedMarks(raw, a);
  ASSERT_EQ(m.size(), raw.size());
  EXPECT_TRUE(std::isnan(m[0]));
  EXPECT_DOUBLE_EQ(m[1], a.hi);
  EXPECT_DOUBLE_EQ(m[2], a.hi);
  EXPECT_DOUBLE_EQ(m[3], a.lo);
  EXPECT_TRUE(std::isnan(m[4]));
}

TEST(ControlAxis, UnsaturatedWithinTheLimitsIsNotClipped) {
  const ControlAxis a = controlAxis({{0.1, 0.5, 0.4}}, {{0.1, 0.54, 0.4}});
  EXPECT_NEAR(a.lo, 0.1 - 0.05, 1e-12);  // span 0.4 -> margin 0.05 (the minimum)
  EXPECT_NEAR(a.hi, 0.5 + 0.05, 1e-12);
  EXPECT_FALSE(a.clipped);
  // A flat signal gets a span of 0.1 around it.
  const ControlAxis f = controlAxis({{0.3, 0.3}}, {});
  EXPECT_NEAR(f.lo, 0.25 - 0.05, 1e-12);
  EXPECT_NEAR(f.hi, 0.35 + 0.05, 1e-12);
  // No signal at all: the normalised limits.
  const ControlAxis n = controlAxis({}, {});
  EXPECT_LT(n.lo, -1.0);
  EXPECT_GT(n.hi, 1.0);
}

TEST(UnwrapPhase, StartsBelow90AndHasNoJumps) {
  // A loop with a double integrator: the wrapped phase starts just below +180 (rounding) and
  // jumps to -180 later; MATLAB draws -180.x at the low-frequency end and continues smoothly.
  const std::vector<double> wrapped = {179.5, 175.0, 170.0, -175.0, -120.0, 170.0, 150.0};
  const auto u = unwrapPhase(wrapped);
  const std::vector<double> want = {-180.5, -185.0, -190.0, -175.0, -120.0, -190.0, -210.0};
  ASSERT_EQ(u.size(), want.size());
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(u[i], want[i], 1e-12) << i;
  for (std::size_t i = 1; i < u.size(); ++i) EXPECT_LE(std::abs(u[i] - u[i - 1]), 180.0);
  // A phase already in (-270, 90] at the start is kept; NaN stays NaN.
  const auto k = unwrapPhase({-90.0, std::nan(""), -100.0, 90.0});
  EXPECT_DOUBLE_EQ(k[0], -90.0);
  EXPECT_TRUE(std::isnan(k[1]));
  EXPECT_DOUBLE_EQ(k[2], -100.0);
  EXPECT_DOUBLE_EQ(k[3], -270.0);  // -100 -> 90 is a 190° jump: unwrapped to -270
  EXPECT_DOUBLE_EQ(unwrapPhase({90.0})[0], 90.0);
  EXPECT_DOUBLE_EQ(unwrapPhase({-270.0})[0], 90.0);
  EXPECT_DOUBLE_EQ(unwrapPhase({400.0})[0], 40.0);
}

}  // namespace
}  // namespace tras::report
