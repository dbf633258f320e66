// model::sinCos against long double sinl/cosl (x87, 64-bit mantissa: the reference is ~2^-11
// ulp of a double away from the exact value). Error in ulp = |got - exact| / ulp(exact rounded
// to double). The assertions and their tolerances:
//   |x| <= pi, 100, 1e5 (uniform random) and the doubles next to k pi/4:  max error <= 1.0 ulp
//     (measured, sin / cos: 0.797 / 0.773, 0.794 / 0.812, 0.803 / 0.790, 0.837 / 0.824 ulp)
//   |x| < 1e-8:           sin x == x, cos x == 1 exactly (the correctly rounded values)
//   x = +0, -0:           sin == +0 (also for -0: the sign of zero is not kept), cos == 1
//   sin(-x) == -sin(x), cos(-x) == cos(x) bit for bit (every operation is sign-symmetric)
//   |x| <= kSinCosSmall (no reduction): bit for bit detail::sinCosReduced (what lanes run)
//   |x| > kSinCosMax, NaN, +-Inf: bit for bit std::sin / std::cos (the libm fallback)
//   AutoDiff scalars: the generic overload, value and derivative bit for bit libm's
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <unsupported/Eigen/AutoDiff>

#include "model/trig.hpp"

using tras::model::kSinCosMax;
using tras::model::kSinCosSmall;
using tras::model::sinCos;

namespace {

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

/// |got - exact| in units of the last place of exact (as a double).
double ulpError(double got, long double exact) {
  const double e = static_cast<double>(exact);
  if (e == 0.0) return got == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  int ex = 0;
  std::frexp(e, &ex);
  const long double ulp = std::ldexp(1.0L, ex - 53);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

struct MaxError {
  double sin = 0, cos = 0;
  void add(double x) {
    double s = 0, c = 0;
    sinCos(x, s, c);
    const long double xl = x;
    sin = std::max(sin, ulpError(s, sinl(xl)));
    cos = std::max(cos, ulpError(c, cosl(xl)));
  }
};

MaxError uniform(double range, int samples, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> d(-range, range);
  MaxError m;
  for (int i = 0; i < samples; ++i) m.add(d(g));
  return m;
}

}  // namespace

TEST(SinCos, UniformArgumentsWithinOneUlp) {
  struct Row {
    double range;
    int samples;
  };
  for (const Row& row : {Row{3.141592653589793, 200000}, Row{100.0, 200000}, Row{1e5, 200000}}) {
    const MaxError m = uniform(row.range, row.samples, 15);
    std::printf("|x| <= %g: max error sin %.3f ulp, cos %.3f ulp\n", row.range, m.sin, m.cos);
    EXPECT_LE(m.sin, 1.0) << "|x| <= " << row.range;
    EXPECT_LE(m.cos, 1.0) << "|x| <= " << row.range;
  }
}

TEST(SinCos, NextToMultiplesOfQuarterPiWithinOneUlp) {
  // The quadrant boundaries (k odd) and the zeros of sin and cos (k even), where the reduced
  // argument is smallest: every k up to |x| = 1000, then every 7th, each with 2 neighbours aside.
  MaxError m;
  const long double quarter_pi = 0.785398163397448309615660845819875721L;
  for (long k = -127000; k <= 127000; ++k) {
    if (std::abs(k) > 1300 && k % 7 != 0) continue;
    const double x0 = static_cast<double>(static_cast<long double>(k) * quarter_pi);
    if (std::abs(x0) > kSinCosMax) continue;
    double lo = x0, hi = x0;
    m.add(x0);
    for (int i = 0; i < 2; ++i) {
      lo = std::nextafter(lo, -1e300), hi = std::nextafter(hi, 1e300);
      m.add(lo), m.add(hi);
    }
  }
  std::printf("next to k pi/4: max error sin %.3f ulp, cos %.3f ulp\n", m.sin, m.cos);
  EXPECT_LE(m.sin, 1.0);
  EXPECT_LE(m.cos, 1.0);
}

TEST(SinCos, ExactAtAndNearZero) {
  double s = 1, c = 0;
  sinCos(0.0, s, c);
  EXPECT_EQ(bits(s), bits(0.0));
  EXPECT_EQ(c, 1.0);
  sinCos(-0.0, s, c);
  EXPECT_EQ(s, 0.0);  // +0: the sign of zero is not kept (libm gives -0)
  EXPECT_EQ(c, 1.0);
  for (double x : {1e-9, -3e-9, 1e-100, 5e-324, -2.2250738585072014e-308}) {
    sinCos(x, s, c);
    EXPECT_EQ(s, x) << x;
    EXPECT_EQ(c, 1.0) << x;
  }
}

TEST(SinCos, OddSineEvenCosineBitForBit) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> d(0.0, kSinCosMax);
  for (int i = 0; i < 20000; ++i) {
    const double x = i < 10000 ? d(g) : d(g) * 1e-4;
    double sp = 0, cp = 0, sm = 0, cm = 0;
    sinCos(x, sp, cp);
    sinCos(-x, sm, cm);
    ASSERT_EQ(bits(sm), bits(-sp)) << x;
    ASSERT_EQ(bits(cm), bits(cp)) << x;
  }
}

TEST(SinCos, UnreducedPathGivesTheReducedPathsBits) {
  // The double overload skips the reduction for |x| <= kSinCosSmall; SIMD lanes always reduce.
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> d(-0.9, 0.9);
  std::vector<double> xs = {0.0, -0.0, kSinCosSmall, -kSinCosSmall, 5e-324, -1e-300};
  for (int i = 0; i < 100000; ++i) xs.push_back(i % 4 == 0 ? d(g) * 1e-4 : d(g));
  for (double x : xs) {
    double s = 0, c = 0, sr = 0, cr = 0;
    sinCos(x, s, c);
    tras::model::detail::sinCosReduced(x, sr, cr);
    ASSERT_EQ(bits(s), bits(sr)) << x;
    ASSERT_EQ(bits(c), bits(cr)) << x;
  }
}

TEST(SinCos, LibmBeyondTheReducedRangeAndForNonFinite) {
  const double inf = std::numeric_limits<double>::infinity();
  const double beyond = std::nextafter(kSinCosMax, inf);
  for (double x : {beyond, -beyond, 1e6, -3.5e7, 1e300, -1.7e308}) {
    double s = 0, c = 0;
    sinCos(x, s, c);
    EXPECT_EQ(bits(s), bits(std::sin(x))) << x;
    EXPECT_EQ(bits(c), bits(std::cos(x))) << x;
  }
  for (double x : {std::numeric_limits<double>::quiet_NaN(), inf, -inf}) {
    double s = 0, c = 0;
    sinCos(x, s, c);
    EXPECT_TRUE(std::isnan(s)) << x;
    EXPECT_TRUE(std::isnan(c)) << x;
  }
  // The edge itself is reduced (and accurate).
  MaxError m;
  m.add(kSinCosMax), m.add(-kSinCosMax);
  EXPECT_LE(std::max(m.sin, m.cos), 1.0);
}

TEST(SinCos, OtherScalarsUseTheirOwnSinAndCos) {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  const AD x(0.7, 2, 0);  // d/dx0
  AD s, c;
  sinCos(x, s, c);
  EXPECT_EQ(bits(s.value()), bits(std::sin(0.7)));
  EXPECT_EQ(bits(c.value()), bits(std::cos(0.7)));
  EXPECT_EQ(bits(s.derivatives()[0]), bits(std::cos(0.7)));
  EXPECT_EQ(bits(c.derivatives()[0]), bits(-std::sin(0.7)));
  EXPECT_EQ(s.derivatives()[1], 0.0);
}
