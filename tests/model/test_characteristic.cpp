// Rotor characteristics: table interpolation/extrapolation (Simulink semantics) and clamped
// polynomials; the same code on AutoDiff scalars.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "model/characteristic.hpp"

using tras::model::Characteristic;

namespace {
Characteristic<double> table() {
  return Characteristic<double>::table({-100, 0, 200}, {-1, 0, 0.5}, {-2, 0, 4});
}
}  // namespace

TEST(Characteristic, TableInterpolatesLinearly) {
  const auto c = table();
  EXPECT_DOUBLE_EQ(c.control(-50), -0.5);
  EXPECT_DOUBLE_EQ(c.control(100), 0.25);
  EXPECT_DOUBLE_EQ(c.thrust(150), 3.0);
  EXPECT_DOUBLE_EQ(c.thrust(0), 0.0);  // at a breakpoint: the table value
}

TEST(Characteristic, TableExtrapolatesLinearlyBeyondBothEnds) {
  const auto c = table();
  EXPECT_DOUBLE_EQ(c.control(400), 0.5 + 200 * (0.5 / 200));  // last segment's slope
  EXPECT_DOUBLE_EQ(c.control(-300), -1 - 200 * (1.0 / 100));  // first segment's slope
  EXPECT_DOUBLE_EQ(c.thrust(-200), -4.0);
  EXPECT_TRUE(std::isinf(c.speedMax()));
}

TEST(Characteristic, PolynomialIsClampedToItsRange) {
  // 2 w^2 + 3 w + 1 on [-1, 2] (highest power first).
  const auto c = Characteristic<double>::polynomial({1, 0}, {2, 3, 1}, -1, 2);
  EXPECT_DOUBLE_EQ(c.thrust(1), 6.0);
  EXPECT_DOUBLE_EQ(c.thrust(5), 15.0);  // held at w = 2
  EXPECT_DOUBLE_EQ(c.thrust(-3), 0.0);  // held at w = -1
  EXPECT_DOUBLE_EQ(c.control(1.5), 1.5);
}

TEST(Characteristic, AutoDiffGivesSegmentSlopeAndZeroOutsidePolynomialRange) {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const auto t = table().cast<AD>();
  const AD w(100.0, 1, 0);
  EXPECT_DOUBLE_EQ(t.thrust(w).derivatives()[0], 4.0 / 200);
  const auto p = Characteristic<double>::polynomial({1, 0}, {2, 3, 1}, -1, 2).cast<AD>();
  EXPECT_DOUBLE_EQ(p.thrust(AD(1.0, 1, 0)).derivatives()[0], 7.0);
  EXPECT_DOUBLE_EQ(p.thrust(AD(3.0, 1, 0)).derivatives()[0], 0.0);
}

// The bucketed segment search gives exactly the segment of a plain binary search (upper_bound
// - 1, clamped): at every breakpoint, just below and above it, between, beyond both ends, and
// at random speeds, on the measured main-rotor table (uneven spacing).
TEST(Characteristic, TableSegmentSearchEqualsBinarySearch) {
  const std::vector<double> w = {-2100, -1900, -1500, -1480, -900, -300, -299.5, 0,
                                 10,    500,   1200,  1950,  2000, 2080, 3000};
  std::vector<double> c(w.size()), f(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) c[i] = std::sin(0.001 * w[i]) + 0.1 * i, f[i] = i * i;
  const auto ch = Characteristic<double>::table(w, c, f);
  auto reference = [&](double x) {
    const auto it = std::upper_bound(w.begin(), w.end(), x);
    const std::ptrdiff_t i = std::clamp<std::ptrdiff_t>((it - w.begin()) - 1, 0,
                                                        static_cast<std::ptrdiff_t>(w.size()) - 2);
    const double s = (c[i + 1] - c[i]) / (w[i + 1] - w[i]);
    return c[i] + (x - w[i]) * s;
  };
  std::vector<double> xs;
  for (double b : w)
    for (double d : {-1e-9, 0.0, 1e-9, 0.37, -0.37}) xs.push_back(b + d);
  xs.push_back(-1e6), xs.push_back(1e6);
  std::uint64_t state = 12345;
  for (int k = 0; k < 20000; ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    xs.push_back(-2500.0 + 6000.0 * static_cast<double>(state >> 11) * 0x1.0p-53);
  }
  for (double x : xs) ASSERT_EQ(ch.control(x), reference(x)) << "w = " << x;
}

namespace {
std::uint64_t bitsOf(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
}  // namespace

// The double clamp (maxsd/minsd) gives the bits of the two ifs it replaced, for every argument:
// control = 1 x + (-0) is x itself (-0 kept), so control(w) is the clamped argument.
TEST(Characteristic, PolynomialClampIsTheTwoIfsBitForBit) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<double, double>> ranges = {
      {-7546, 7771}, {0.0, 10.0}, {-0.0, 0.0}, {3.0, 3.0}, {-inf, inf}, {nan, 5.0}, {-5.0, nan}};
  std::vector<double> ws = {0.0, -0.0, 1.0, -1.0, 7771.0, -7546.0, 1e308, -1e308, inf, -inf, nan};
  for (double w = -9000; w <= 9000; w += 37.25) ws.push_back(w);
  for (const auto& [lo, hi] : ranges) {
    for (double b : {lo, hi})
      if (std::isfinite(b))
        ws.insert(ws.end(), {std::nextafter(b, -inf), b, std::nextafter(b, inf)});
    const auto c = Characteristic<double>::polynomial({1.0, -0.0}, {1.0, -0.0}, lo, hi);
    for (double w : ws) {
      double expected = w;
      if (w < lo) expected = lo;
      if (w > hi) expected = hi;
      EXPECT_EQ(bitsOf(c.control(w)), bitsOf(expected))
          << "w " << w << " in [" << lo << ", " << hi << "]";
      EXPECT_EQ(bitsOf(c.thrust(w)), bitsOf(expected));
    }
  }
}

// Degree 5 (six coefficients each) takes its own unrolled path; one of another count goes through
// the count switch. Both must be Horner's scheme on the clamped argument, bit for bit.
TEST(Characteristic, PolynomialPathsAreHornersSchemeBitForBit) {
  const std::vector<double> c6 = {-1.08e-20, 5.25e-18, 1.43e-12, -8.13e-10, 0.0001534, 0.002067};
  const std::vector<double> t6 = {-4.869e-20, -5.035e-17, 4.64e-12, 7.562e-9, 2.435e-5, -0.003716};
  const std::vector<double> t5(t6.begin() + 1, t6.end());
  const auto horner = [](const std::vector<double>& c, double x) {
    double a = c[0];
    for (std::size_t k = 1; k < c.size(); ++k) a = a * x + c[k];
    return a;
  };
  const double lo = -7546, hi = 7771;
  const auto fast = Characteristic<double>::polynomial(c6, t6, lo, hi);   // 6 and 6
  const auto mixed = Characteristic<double>::polynomial(c6, t5, lo, hi);  // 6 and 5: the switch
  for (double w = -9000; w <= 9000; w += 3.0625) {
    for (double v : {w, std::nextafter(w, 0.0), -w}) {
      const double x = std::clamp(v, lo, hi);
      EXPECT_EQ(bitsOf(fast.control(v)), bitsOf(horner(c6, x))) << v;
      EXPECT_EQ(bitsOf(fast.thrust(v)), bitsOf(horner(t6, x))) << v;
      EXPECT_EQ(bitsOf(mixed.control(v)), bitsOf(horner(c6, x))) << v;
      EXPECT_EQ(bitsOf(mixed.thrust(v)), bitsOf(horner(t5, x))) << v;
    }
  }
}

TEST(Characteristic, PolynomialRefusesAReversedRange) {
  EXPECT_THROW(Characteristic<double>::polynomial({1.0}, {1.0}, 5.0, 3.0), std::invalid_argument);
  EXPECT_NO_THROW(Characteristic<double>::polynomial({1.0}, {1.0}, 3.0, 3.0));
}
