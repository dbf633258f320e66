#pragma once
// Sine and cosine of one argument together, for the plant models' pitch terms: Cody-Waite
// reduction by pi/2 (three-part constant, the reduced argument kept as a pair r + cc: exact for
// |x| <= kSinCosMax) and Taylor polynomials on [-pi/4, pi/4] (truncation < 1e-19 relative), the
// quadrant chosen by selects. Written with + - * abs, comparisons and select only, in a fixed
// order, so that the same code gives the same bits on double and on every SIMD lane width (no
// FMA contraction may be enabled where it runs). Outside |x| <= kSinCosMax (and for NaN) the
// double overload falls back to libm. Accuracy (tests/model/test_trig.cpp): < 1 ulp.
#include <cmath>

#include "model/scalar.hpp"

namespace tras::model {

/// |x| up to which the reduction is exact (|k| < 2^17 multiples of pi/2, 33-bit constant parts).
inline constexpr double kSinCosMax = 1.0e5;
/// |x| up to which the double overload skips the reduction (k = 0 below pi/4): a shorter
/// dependency chain, the same bits as the reduced path (tests/model/test_trig.cpp).
inline constexpr double kSinCosSmall = 0.785;

/// select(m, a, b) = m ? a : b for plain scalars (SIMD lane types bring their own, found by ADL).
template <class T>
// clang-format off
requires std::is_arithmetic_v<T>
TRAS_ALWAYS_INLINE T select(bool m, const T& a, const T& b) {  // clang-format on
  return m ? a : b;
}

namespace detail {
/// sin and cos of r + cc for |r| <= pi/4 (+ rounding) and |cc| tiny against r (or 0).
/// kNoCorrection: cc is +0 (the same bits, two products and sums fewer).
template <class T, bool kNoCorrection = false>
TRAS_ALWAYS_INLINE void sinCosPoly(const T& r, const T& cc, T& sr, T& cr) {
  const T z = r * r, z2 = z * z, z4 = z2 * z2;
  // sin r = r + r z (S1 + S2 z + ... + S8 z^7), cos r = 1 - z/2 + z^2 (C2 + C3 z + ... + C9 z^7),
  // the Taylor coefficients (+-1/n!; truncation < 2e-19 relative on [-pi/4, pi/4]) evaluated by
  // Estrin's scheme (pairs, then z^2, z^4: a short dependency chain).
  const T ps = ((-0.16666666666666666 + 0.008333333333333333 * z) +
                z2 * (-0.0001984126984126984 + 2.7557319223985893e-06 * z)) +
               z4 * ((-2.505210838544172e-08 + 1.6059043836821613e-10 * z) +
                     z2 * (-7.647163731819816e-13 + 2.8114572543455206e-15 * z));
  const T pc = ((0.041666666666666664 - 0.001388888888888889 * z) +
                z2 * (2.48015873015873e-05 - 2.755731922398589e-07 * z)) +
               z4 * ((2.08767569878681e-09 - 1.1470745597729725e-11 * z) +
                     z2 * (4.779477332387385e-14 - 1.5619206968586225e-16 * z));
  // sin(r + cc) = sin r + cc cos r, cos(r + cc) = cos r - cc sin r to first order in cc (with
  // cos r ~ h, sin r ~ r there); h = 1 - z/2 and its exact rounding error (1 - h) - z/2.
  const T h = 1.0 - 0.5 * z;
  if constexpr (kNoCorrection) {
    // cc = +0: cc h = +0 and cc r = +-0 change no bit of sr, cr (adding +0 to r z ps only
    // turns -0 into +0, which r + . absorbs; z^2 pc >= +0 and subtracting +-0 leaves it).
    (void)cc;
    sr = r + (r * z) * ps;
    cr = h + (((1.0 - h) - 0.5 * z) + z2 * pc);
  } else {
    sr = r + ((r * z) * ps + cc * h);
    cr = h + (((1.0 - h) - 0.5 * z) + (z2 * pc - cc * r));
  }
}

/// The reduced-range core, valid for |x| <= kSinCosMax (not checked here).
template <class T>
TRAS_ALWAYS_INLINE void sinCosReduced(const T& x, T& s, T& c) {
  using std::abs;
  constexpr double kTwoOverPi = 0.6366197723675814;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: (v + kRound) - kRound rounds v
  constexpr double kP1 = 1.5707963267341256;     // pi/2 = kP1 + kP2 + kP3; kP1, kP2: 33 bits
  constexpr double kP2 = 6.077100506303966e-11;
  constexpr double kP3 = 2.0222662487959506e-21;
  const T k = (x * kTwoOverPi + kRound) - kRound;  // nearest multiple of pi/2
  // x - k pi/2 = r + cc to ~2^-100 relative: k kP1 and k kP2 are exact products, x - k kP1 is
  // exact, (t1 - r) - p2 the exact rounding error of r; |r| <= pi/4 (+ rounding), |cc| small.
  const T t1 = x - k * kP1, p2 = k * kP2;
  const T r = t1 - p2;
  const T cc = ((t1 - r) - p2) - k * kP3;
  T sr, cr;
  sinCosPoly(r, cc, sr, cr);
  // Quadrant q = k mod 4 from m = k - 4 round(k / 4), m in {-2, -1, 0, 1, 2} (ties either way).
  const T m = k - 4.0 * ((k * 0.25 + kRound) - kRound);
  const T a = abs(m);
  const auto odd = a == 1.0;                // q = 1 or 3: sin and cos swap
  const auto half = a == 2.0;               // q = 2
  const auto sin_neg = half | (m == -1.0);  // q = 2, 3
  const auto cos_neg = half | (m == 1.0);   // q = 1, 2
  const T s0 = select(odd, cr, sr), c0 = select(odd, sr, cr);
  s = select(sin_neg, -s0, s0);
  c = select(cos_neg, -c0, c0);
}
}  // namespace detail

/// s = sin x, c = cos x (double): within 1 ulp of the exact values for |x| <= kSinCosMax
/// (tests/model/test_trig.cpp states the measured maximum; sin(-0) gives +0), libm beyond and
/// for NaN/Inf.
TRAS_ALWAYS_INLINE void sinCos(double x, double& s, double& c) {
  if (std::abs(x) <= kSinCosSmall) {  // k = 0: r = x and cc = +0 exactly, the same bits as below
    detail::sinCosPoly<double, true>(x, 0.0, s, c);
    return;
  }
  if (!(std::abs(x) <= kSinCosMax)) {
    s = std::sin(x), c = std::cos(x);
    return;
  }
  detail::sinCosReduced(x, s, c);
}

/// Other scalars (ceres::Jet, Eigen::AutoDiffScalar): their own sin and cos (found by ADL).
/// SIMD lane types bring their own, more specialised overload (the double bits on each lane).
template <class T>
requires(!std::is_arithmetic_v<T>) TRAS_ALWAYS_INLINE void sinCos(const T& x, T& s, T& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

}  // namespace tras::model
