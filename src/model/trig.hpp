#pragma once
// Sine and cosine of one argument together, for the plant models' pitch terms: Cody-Waite
// reduction by pi/2 (three-part constant: exact for |x| <= kSinCosMax) and Taylor polynomials on
// [-pi/4, pi/4] (truncation < 1e-19 relative), the quadrant chosen by selects. Written with
// + - * abs, comparisons and select only, in a fixed order, so that the same code gives the same
// bits on double and on every SIMD lane width (no FMA contraction may be enabled where it runs).
// Outside |x| <= kSinCosMax (and for NaN) the double overload falls back to libm.
#include <cmath>

#include "model/scalar.hpp"

namespace tras::model {

/// |x| up to which the reduction is exact (|k| < 2^17 multiples of pi/2, 33-bit constant parts).
inline constexpr double kSinCosMax = 1.0e5;

/// select(m, a, b) = m ? a : b for plain scalars (SIMD lane types bring their own, found by ADL).
template <class T>
requires std::is_arithmetic_v<T>
TRAS_ALWAYS_INLINE T select(bool m, const T& a, const T& b) {
  return m ? a : b;
}

namespace detail {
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
  const T r = ((x - k * kP1) - k * kP2) - k * kP3;  // |r| <= pi/4 (+ rounding)
  const T z = r * r;
  // sin r = r + r^3 (S1 + z (S2 + ...)), cos r = 1 - z/2 + z^2 (C2 + z (C3 + ...)): 1/n!.
  const T ps = ((((((((-8.22063524662433e-18 * z + 2.8114572543455206e-15) * z -
                       7.647163731819816e-13) * z + 1.6059043836821613e-10) * z -
                     2.505210838544172e-08) * z + 2.7557319223985893e-06) * z -
                   0.0001984126984126984) * z + 0.008333333333333333) * z -
                 0.16666666666666666);
  const T pc = ((((((((-1.5619206968586225e-16 * z + 4.779477332387385e-14) * z -
                       1.1470745597729725e-11) * z + 2.08767569878681e-09) * z -
                     2.755731922398589e-07) * z + 2.48015873015873e-05) * z -
                   0.001388888888888889) * z + 0.041666666666666664));
  const T sr = r + (r * z) * ps;
  const T cr = (1.0 - 0.5 * z) + (z * z) * pc;
  // Quadrant q = k mod 4 from m = k - 4 round(k / 4), m in {-2, -1, 0, 1, 2} (ties either way).
  const T m = k - 4.0 * ((k * 0.25 + kRound) - kRound);
  const T a = abs(m);
  const auto odd = a == 1.0;                     // q = 1 or 3: sin and cos swap
  const auto half = a == 2.0;                    // q = 2
  const auto sin_neg = half | (m == -1.0);       // q = 2, 3
  const auto cos_neg = half | (m == 1.0);        // q = 1, 2
  const T s0 = select(odd, cr, sr), c0 = select(odd, sr, cr);
  s = select(sin_neg, -s0, s0);
  c = select(cos_neg, -c0, c0);
}
}  // namespace detail

/// s = sin x, c = cos x (double): within ~1 ulp of the exact values for |x| <= kSinCosMax
/// (tests/model/test_trig.cpp states the measured maximum), libm beyond and for NaN/Inf.
TRAS_ALWAYS_INLINE void sinCos(double x, double& s, double& c) {
  if (!(std::abs(x) <= kSinCosMax)) {
    s = std::sin(x), c = std::cos(x);
    return;
  }
  detail::sinCosReduced(x, s, c);
}

/// Other scalars (ceres::Jet, Eigen::AutoDiffScalar): their own sin and cos (found by ADL).
/// SIMD lane types bring their own, more specialised overload (the double bits on each lane).
template <class T>
requires(!std::is_arithmetic_v<T>)
TRAS_ALWAYS_INLINE void sinCos(const T& x, T& s, T& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

}  // namespace tras::model
