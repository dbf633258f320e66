// Two-lane passes of metrics::compute; see scan.hpp. A lane is either a sample (order-free
// reductions) or one running sum (two sums advanced together, each in sample order).
#include "metrics/scan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tras::metrics::scan {
namespace {

typedef double V __attribute__((vector_size(16)));
typedef std::int64_t M __attribute__((vector_size(16)));

constexpr std::int64_t kAbsMask = 0x7fffffffffffffff;

V load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
V splat(double x) {
  return V{x, x};
}
V vabs(V x) {  // std::abs: the sign bit cleared
#if defined(__SSE2__)
  return _mm_and_pd(x, (__m128d)M{kAbsMask, kAbsMask});  // stays in the double domain
#else
  return (V)((M)x & M{kAbsMask, kAbsMask});
#endif
}
V vmax(V a, V b) {  // std::max(a, b) in each lane
  return (M)(a < b) ? b : a;
}
V vmin(V a, V b) {  // std::min(a, b) in each lane
  return (M)(b < a) ? b : a;
}
// Lane masks (all bits set or clear) of comparisons, and tests of them. SSE2 intrinsics where
// available: GCC re-normalises a vector comparison that is cast to a register type.
#if defined(__SSE2__)
using Mask = __m128d;
Mask le(V a, V b) {
  return _mm_cmple_pd(a, b);
}
Mask eq(V a, V b) {
  return _mm_cmpeq_pd(a, b);
}
Mask both(Mask a, Mask b) {
  return _mm_and_pd(a, b);
}
Mask either(Mask a, Mask b) {
  return _mm_or_pd(a, b);
}
bool any(Mask m) {
  return _mm_movemask_pd(m) != 0;
}
bool all(Mask m) {
  return _mm_movemask_pd(m) == 3;
}
#else
using Mask = M;
Mask le(V a, V b) {
  return (M)(a <= b);
}
Mask eq(V a, V b) {
  return (M)(a == b);
}
Mask both(Mask a, Mask b) {
  return a & b;
}
Mask either(Mask a, Mask b) {
  return a | b;
}
bool any(Mask m) {
  return (m[0] | m[1]) != 0;
}
bool all(Mask m) {
  return (m[0] & m[1]) != 0;
}
#endif

/// The lanes {x_k, z_k} and {x_{k+1}, z_{k+1}} of x = {x_k, x_{k+1}}, z = {z_k, z_{k+1}}.
V low(V x, V z) {
  return __builtin_shufflevector(x, z, 0, 2);
}
V high(V x, V z) {
  return __builtin_shufflevector(x, z, 1, 3);
}

/// kC: 0 no control signal, 1 IAC and TV on us, 2 on u.
template <int kC>
Integrals integralsImpl(const double* t, const double* r, const double* y, const double* u,
                        const double* us, std::size_t a, std::size_t b, double sat_tol) {
  constexpr bool kControl = kC != 0;
  const double* const c = kC == 1 ? us : u;
  const double ta = t[a];
  double iae = 0.0, ise = 0.0, itae = 0.0, iac = 0.0, tv = 0.0;
  double jump = 0.0, u_max = 0.0, u_sat_max = 0.0, dsum = 0.0;
  std::size_t saturated = 0;
  // One sample k in scalar arithmetic, the definitions of metrics.hpp as they read.
  const auto one = [&](std::size_t k) {
    const double e = r[k] - y[k];
    iae += std::abs(e);
    ise += e * e;
    itae += (t[k] - ta) * std::abs(e);
    if (k > a) jump = std::max(jump, std::abs(r[k] - r[k - 1]));
    if constexpr (kControl) {
      iac += std::abs(c[k]);
      if (k + 1 < b) tv += std::abs(c[k + 1] - c[k]);
      u_max = std::max(u_max, std::abs(u[k]));
      u_sat_max = std::max(u_sat_max, std::abs(us[k]));
      const double ds = std::abs(us[k] - u[k]);
      saturated += ds > sat_tol ? 1 : 0;
      dsum += ds;  // non-finite if u or us is (c covers the other)
    }
  };
  one(a);  // then r[k − 1] is in the window for every k of the two-lane loop
  std::size_t k = a + 1;
  // Lanes {iae, ise} and {itae, iac}: each lane one sum, fed sample k, then sample k + 1.
  V s1{iae, ise}, s2{itae, iac};
  V jumpv = splat(0.0), umaxv = splat(0.0), usmaxv = splat(0.0), dsumv = splat(0.0);
  M satv{0, 0};
  const V tav = splat(ta), tol = splat(sat_tol);
  // With control, sample k + 1 needs c[k + 2] for its TV term.
  const std::size_t end = kControl ? b - 1 : b;
  for (; k + 2 <= end; k += 2) {
    const V rv = load(r + k), e = rv - load(y + k), ae = vabs(e), e2 = e * e;
    const V it = (load(t + k) - tav) * ae;
    jumpv = vmax(jumpv, vabs(rv - load(r + k - 1)));
    s1 += low(ae, e2);
    s1 += high(ae, e2);
    if constexpr (kControl) {
      const V cv = load(c + k), ac = vabs(cv), dc = vabs(load(c + k + 1) - cv);
      s2 += low(it, ac);
      s2 += high(it, ac);
      tv += dc[0];
      tv += dc[1];
      const V uv = load(u + k), usv = load(us + k), ds = vabs(usv - uv);
      umaxv = vmax(umaxv, vabs(uv));
      usmaxv = vmax(usmaxv, vabs(usv));
      satv -= (M)(ds > tol);
      dsumv += ds;
    } else {
      s2[0] += it[0];
      s2[0] += it[1];
    }
  }
  iae = s1[0], ise = s1[1], itae = s2[0], iac = s2[1];
  for (; k < b; ++k) one(k);

  Integrals s;
  s.iae = iae, s.ise = ise, s.itae = itae;
  s.jump_max = std::max({jump, jumpv[0], jumpv[1]});
  s.maybe_nonfinite = !std::isfinite(iae);  // |r − y| summed: non-finite if r or y is
  if constexpr (kControl) {
    s.iac = iac, s.tv = tv;
    s.u_max = std::max({u_max, umaxv[0], umaxv[1]});
    s.u_sat_max = std::max({u_sat_max, usmaxv[0], usmaxv[1]});
    s.saturated = saturated + static_cast<std::size_t>(satv[0] + satv[1]);
    dsum += dsumv[0] + dsumv[1];
    s.maybe_nonfinite = s.maybe_nonfinite || !std::isfinite(iac) || !std::isfinite(dsum);
  }
  return s;
}

/// integralsPair's pass: lane j is plane j, each sum one lane in sample order.
template <int kC>
std::array<Integrals, 2> pairImpl(const double* t, const double* r, const double* y,
                                  const double* u, const double* us, std::size_t n,
                                  double sat_tol) {
  constexpr bool kControl = kC != 0;
  const double* const c = kC == 1 ? us : u;
  const double ta = t[0];
  V iae = splat(0.0), ise = iae, itae = iae, iac = iae, tv = iae;
  V jump = iae, u_max = iae, u_sat_max = iae, dsum = iae;
  M saturated{0, 0};
  const V tol = splat(sat_tol);
  const auto sample = [&](std::size_t k, bool first, bool last) {
    const V rv = load(r + 2 * k), e = rv - load(y + 2 * k), ae = vabs(e);
    iae += ae;
    ise += e * e;
    itae += splat(t[k] - ta) * ae;
    if (!first) jump = vmax(jump, vabs(rv - load(r + 2 * k - 2)));
    if constexpr (kControl) {
      const V cv = load(c + 2 * k);
      iac += vabs(cv);
      if (!last) tv += vabs(load(c + 2 * k + 2) - cv);
      const V uv = load(u + 2 * k), usv = load(us + 2 * k), ds = vabs(usv - uv);
      u_max = vmax(u_max, vabs(uv));
      u_sat_max = vmax(u_sat_max, vabs(usv));
      saturated -= (M)(ds > tol);
      dsum += ds;  // non-finite if u or us is (c covers the other)
    }
  };
  sample(0, true, n == 1);
  for (std::size_t k = 1; k + 1 < n; ++k) sample(k, false, false);
  if (n > 1) sample(n - 1, false, true);
  std::array<Integrals, 2> out;
  for (int j = 0; j < 2; ++j) {
    Integrals& s = out[j];
    s.iae = iae[j], s.ise = ise[j], s.itae = itae[j], s.jump_max = jump[j];
    s.maybe_nonfinite = !std::isfinite(s.iae);
    if constexpr (kControl) {
      s.iac = iac[j], s.tv = tv[j], s.u_max = u_max[j], s.u_sat_max = u_sat_max[j];
      s.saturated = static_cast<std::size_t>(saturated[j]);
      s.maybe_nonfinite = s.maybe_nonfinite || !std::isfinite(s.iac) || !std::isfinite(dsum[j]);
    }
  }
  return out;
}

}  // namespace

bool uniform(const double* t, std::size_t n, double ts, double tol) {
  const V tsv = splat(ts), tolv = splat(tol);
  Mask ok = le(tolv, tolv);  // all set unless tol is NaN (then t failed anyway)
  std::size_t k = 1;
  for (; k + 2 <= n; k += 2) ok = both(ok, le(vabs(load(t + k) - load(t + k - 1) - tsv), tolv));
  bool all_ok = all(ok);
  for (; k < n; ++k) all_ok &= std::abs(t[k] - t[k - 1] - ts) <= tol;
  return all_ok;
}

Integrals integrals(const double* t, const double* r, const double* y, const double* u,
                    const double* us, const double* c, std::size_t a, std::size_t b,
                    double sat_tol) {
  if (!c) return integralsImpl<0>(t, r, y, u, us, a, b, sat_tol);
  return c == us ? integralsImpl<1>(t, r, y, u, us, a, b, sat_tol)
                 : integralsImpl<2>(t, r, y, u, us, a, b, sat_tol);
}

std::array<Integrals, 2> integralsPair(const double* t, const double* r, const double* y,
                                       const double* u, const double* us, const double* c,
                                       std::size_t n, double sat_tol) {
  if (!c) return pairImpl<0>(t, r, y, u, us, n, sat_tol);
  return c == us ? pairImpl<1>(t, r, y, u, us, n, sat_tol)
                 : pairImpl<2>(t, r, y, u, us, n, sat_tol);
}

void minMax(const double* x, std::size_t a, std::size_t b, double& lo, double& hi) {
  lo = hi = x[a];
  std::size_t k = a;
  V lov = splat(x[a]), hiv = lov;
  for (; k + 2 <= b; k += 2) {
    const V v = load(x + k);
    lov = vmin(lov, v);
    hiv = vmax(hiv, v);
  }
  lo = std::min({lo, lov[0], lov[1]});
  hi = std::max({hi, hiv[0], hiv[1]});
  for (; k < b; ++k) lo = std::min(lo, x[k]), hi = std::max(hi, x[k]);
}

std::size_t firstDifference(const double* x, std::size_t a, std::size_t b, double c, double v) {
  const V cv = splat(c), vv = splat(v);
  std::size_t k = a;
  while (k + 4 <= b && !any(either(eq(load(x + k) - cv, vv), eq(load(x + k + 2) - cv, vv)))) {
    k += 4;
  }
  for (; k < b; ++k) {
    if (x[k] - c == v) return k;
  }
  return b;
}

std::size_t bandStart(const double* x, std::size_t a, std::size_t b, double c, double band) {
  const V cv = splat(c), bv = splat(band);
  std::size_t k = b;
  while (k >= a + 4 &&
         all(both(le(vabs(load(x + k - 4) - cv), bv), le(vabs(load(x + k - 2) - cv), bv)))) {
    k -= 4;
  }
  while (k > a && std::abs(x[k - 1] - c) <= band) --k;
  return k;
}

}  // namespace tras::metrics::scan
