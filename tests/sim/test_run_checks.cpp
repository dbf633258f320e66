// The closed loop's per-sample checks: sim::detail::healthy (two packed compares) decides as
// the plain formula allFinite(x) && !(|w_h| > w_max) && !(|w_v| > w_max) on every kind of value.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sim/closed_loop.hpp"

namespace {
using tras::model::State;
using tras::sim::detail::allFinite;
using tras::sim::detail::healthy;

bool plain(const State<double>& x, double w_h, double w_v, double w_max) {
  return allFinite(x) && !(std::abs(w_h) > w_max) && !(std::abs(w_v) > w_max);
}

const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kMax = std::numeric_limits<double>::max();
const double kDenorm = std::numeric_limits<double>::denorm_min();

TEST(RunChecks, HealthyEqualsThePlainFormula) {
  const std::vector<double> entries = {0.0,   -0.0,    1.5,  -2e300, kMax,
                                       -kMax, kDenorm, kInf, -kInf,  kNaN};
  const double w_max = 12000;
  const std::vector<double> speeds = {
      0.0,      -0.0, 11999.999, 12000.0, -12000.0, std::nextafter(12000.0, kInf),
      -12000.5, kInf, -kInf,     kNaN};
  int finite_states = 0, failures = 0;
  for (int i = 0; i < 6; ++i)
    for (double v : entries) {
      State<double> x;
      x << 0.1, -0.2, 0.3, -0.4, 0.5, -0.6;
      x[i] = v;
      finite_states += allFinite(x);
      for (double wh : speeds)
        for (double wv : speeds) {
          const bool expected = plain(x, wh, wv, w_max);
          failures += !expected;
          EXPECT_EQ(healthy(x, wh, wv, w_max), expected)
              << "entry " << i << " = " << v << ", w_h " << wh << ", w_v " << wv;
        }
    }
  EXPECT_EQ(finite_states, 6 * 7);       // 7 finite values per entry
  EXPECT_GT(failures, 6 * 10 * 10 / 2);  // both outcomes are exercised
}

TEST(RunChecks, NaNSpeedIsNotAnOverspeedAndInfiniteBoundAcceptsAll) {
  State<double> x = State<double>::Zero();
  EXPECT_TRUE(healthy(x, kNaN, 0.0, 100.0));  // |NaN| > max is false, as the plain checks
  EXPECT_TRUE(healthy(x, 1e300, -1e300, kInf));
  EXPECT_FALSE(healthy(x, 1e300, 0.0, 1e299));
  EXPECT_TRUE(healthy(x, 100.0, -100.0, 100.0));  // at the limit is not beyond it
}
}  // namespace
