#pragma once
// The lane scalar: W doubles in one SIMD register (xsimd), a scalar type for the model code
// (Eigen matrices of it, + - * /, comparisons giving Mask<W>, select, abs, min/max, sinCos) so
// W candidates run in lockstep through the same templates as double. Every operation is the
// IEEE operation of the double code on each lane (no FMA: compile lane TUs with
// -ffp-contract=off), so lane i gives the bits of the one-lane double run. W = 2 is SSE2 (the
// x86-64 baseline); W = 4 needs a TU compiled with -mavx2, W = 8 one with -mavx512f.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <xsimd/xsimd.hpp>

#include "model/scalar.hpp"
#include "model/trig.hpp"

namespace tras::lanes {

template <int W>
struct ArchFor;
template <>
struct ArchFor<2> {
  using type = xsimd::sse2;
};
#if defined(__AVX2__)
template <>
struct ArchFor<4> {
  using type = xsimd::avx2;
};
#endif
#if defined(__AVX512F__)
template <>
struct ArchFor<8> {
  using type = xsimd::avx512f;
};
#endif

/// Per-lane booleans (the result of a lane comparison).
template <int W>
class Mask {
 public:
  using Bits = xsimd::batch_bool<double, typename ArchFor<W>::type>;
  Mask() = default;
  TRAS_ALWAYS_INLINE Mask(const Bits& b) : b_(b) {}  // NOLINT: from xsimd
  TRAS_ALWAYS_INLINE explicit Mask(bool v) : b_(v) {}
  const Bits& bits() const { return b_; }

  TRAS_ALWAYS_INLINE friend Mask operator&(const Mask& a, const Mask& b) { return a.b_ & b.b_; }
  TRAS_ALWAYS_INLINE friend Mask operator|(const Mask& a, const Mask& b) { return a.b_ | b.b_; }
  TRAS_ALWAYS_INLINE friend Mask operator!(const Mask& a) { return ~a.b_; }
  TRAS_ALWAYS_INLINE Mask& operator&=(const Mask& o) { return *this = *this & o; }
  TRAS_ALWAYS_INLINE Mask& operator|=(const Mask& o) { return *this = *this | o; }
  /// Some lane / every lane true.
  TRAS_ALWAYS_INLINE friend bool any(const Mask& a) { return xsimd::any(a.b_); }
  TRAS_ALWAYS_INLINE friend bool all(const Mask& a) { return xsimd::all(a.b_); }
  /// Lane l (0 <= l < W).
  bool test(int l) const {
    alignas(64) bool v[W];
    b_.store_unaligned(v);
    return v[l];
  }
  /// Bit l set for each true lane l.
  unsigned toBits() const {
    alignas(64) bool v[W];
    b_.store_unaligned(v);
    unsigned r = 0;
    for (int l = 0; l < W; ++l) r |= v[l] ? 1u << l : 0u;
    return r;
  }
  /// The mask with lane l = bit l of `bits`.
  static Mask fromBits(unsigned bits) {
    alignas(64) bool v[W];
    for (int l = 0; l < W; ++l) v[l] = ((bits >> l) & 1u) != 0;
    return Bits::load_unaligned(v);
  }

 private:
  Bits b_;
};

/// W doubles in lockstep.
template <int W>
class Lanes {
 public:
  using Batch = xsimd::batch<double, typename ArchFor<W>::type>;
  using MaskType = Mask<W>;
  static constexpr int kLaneWidth = W;
  static_assert(static_cast<int>(Batch::size) == W, "one register of W doubles");

  Lanes() = default;
  /// Every lane = v (implicit: constants in the model code broadcast).
  TRAS_ALWAYS_INLINE Lanes(double v) : b_(v) {}        // NOLINT
  TRAS_ALWAYS_INLINE Lanes(const Batch& b) : b_(b) {}  // NOLINT: from xsimd
  const Batch& batch() const { return b_; }

  /// Lanes from W consecutive doubles / into them.
  TRAS_ALWAYS_INLINE static Lanes load(const double* p) { return Batch::load_unaligned(p); }
  TRAS_ALWAYS_INLINE void store(double* p) const { b_.store_unaligned(p); }
  /// Lane l = base[index lane l]; the index lanes hold integers 0 <= i < 2^31 (as doubles).
  /// AVX2/AVX-512F: one gather instruction (xsimd 8.1 emulates it); SSE2: two loads.
  TRAS_ALWAYS_INLINE static Lanes gather(const double* base, const Lanes& index) {
#if defined(__AVX512F__)
    if constexpr (W == 8)
      return Batch(_mm512_i32gather_pd(_mm512_cvttpd_epi32(index.b_), base, sizeof(double)));
#endif
#if defined(__AVX2__)
    if constexpr (W == 4)
      return Batch(_mm256_i32gather_pd(base, _mm256_cvttpd_epi32(index.b_), sizeof(double)));
#endif
    alignas(64) double v[W];
    index.store(v);
    for (double& x : v) x = base[static_cast<std::size_t>(x)];
    return load(v);
  }
  /// Lane l of out[k] = rows[l][k] for k < 5: five columns of W records (each 64-byte aligned,
  /// 8 doubles) by W plain loads and a transposition in registers (no gather instructions).
  TRAS_ALWAYS_INLINE static void fromRecords(const double* const* rows, Lanes (&out)[5]) {
#if defined(__AVX512F__)
    if constexpr (W == 8) {
      __m512d r[8];
      for (int l = 0; l < 8; ++l) r[l] = _mm512_load_pd(rows[l]);
      // Pairs of records: [w w cs cs ts ts . .] and [c c t t . . . .].
      __m512d e[4], o[4];
      for (int p = 0; p < 4; ++p)
        e[p] = _mm512_unpacklo_pd(r[2 * p], r[2 * p + 1]),
        o[p] = _mm512_unpackhi_pd(r[2 * p], r[2 * p + 1]);
      const __m512i lo = _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0);
      const __m512i hi = _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4);
      // Quads: [w x4 cs x4], [ts x4 . x4], [c x4 t x4] of records 0-3 and 4-7.
      const __m512d wcs0 = _mm512_permutex2var_pd(e[0], lo, e[1]);
      const __m512d wcs1 = _mm512_permutex2var_pd(e[2], lo, e[3]);
      const __m512d ts0 = _mm512_permutex2var_pd(e[0], hi, e[1]);
      const __m512d ts1 = _mm512_permutex2var_pd(e[2], hi, e[3]);
      const __m512d ct0 = _mm512_permutex2var_pd(o[0], lo, o[1]);
      const __m512d ct1 = _mm512_permutex2var_pd(o[2], lo, o[3]);
      out[0] = Batch(_mm512_shuffle_f64x2(wcs0, wcs1, 0x44));
      out[1] = Batch(_mm512_shuffle_f64x2(ct0, ct1, 0x44));
      out[2] = Batch(_mm512_shuffle_f64x2(wcs0, wcs1, 0xEE));
      out[3] = Batch(_mm512_shuffle_f64x2(ct0, ct1, 0xEE));
      out[4] = Batch(_mm512_shuffle_f64x2(ts0, ts1, 0x44));
      return;
    }
#endif
#if defined(__AVX2__)
    if constexpr (W == 4) {
      __m256d e[2], o[2];
      __m128d t[2];
      for (int p = 0; p < 2; ++p) {
        const __m256d a = _mm256_load_pd(rows[2 * p]), b = _mm256_load_pd(rows[2 * p + 1]);
        e[p] = _mm256_unpacklo_pd(a, b);  // [w w cs cs]
        o[p] = _mm256_unpackhi_pd(a, b);  // [c c t t]
        t[p] = _mm_unpacklo_pd(_mm_load_pd(rows[2 * p] + 4), _mm_load_pd(rows[2 * p + 1] + 4));
      }
      out[0] = Batch(_mm256_permute2f128_pd(e[0], e[1], 0x20));
      out[1] = Batch(_mm256_permute2f128_pd(o[0], o[1], 0x20));
      out[2] = Batch(_mm256_permute2f128_pd(e[0], e[1], 0x31));
      out[3] = Batch(_mm256_permute2f128_pd(o[0], o[1], 0x31));
      out[4] = Batch(_mm256_insertf128_pd(_mm256_castpd128_pd256(t[0]), t[1], 1));
      return;
    }
#endif
#if defined(__SSE2__)
    if constexpr (W == 2) {
      for (int k = 0; k < 6; k += 2) {
        const __m128d a = _mm_load_pd(rows[0] + k), b = _mm_load_pd(rows[1] + k);
        out[k] = Batch(_mm_unpacklo_pd(a, b));
        if (k + 1 < 5) out[k + 1] = Batch(_mm_unpackhi_pd(a, b));
      }
      return;
    }
#endif
    alignas(64) double v[W];
    for (int k = 0; k < 5; ++k) {
      for (int l = 0; l < W; ++l) v[l] = rows[l][k];
      out[k] = load(v);
    }
  }
  /// 0, 1, ..., W - 1.
  TRAS_ALWAYS_INLINE static Lanes iota() {
    alignas(64) double v[W];
    for (int l = 0; l < W; ++l) v[l] = l;
    return load(v);
  }
  /// Lane l (0 <= l < W), read from memory (one load).
  TRAS_ALWAYS_INLINE double lane(int l) const {
    double v;
    std::memcpy(&v, reinterpret_cast<const char*>(&b_) + sizeof(double) * l, sizeof v);
    return v;
  }
  double get(int l) const {
    return lane(l);
  }
  void set(int l, double x) {
    alignas(64) double v[W];
    b_.store_unaligned(v);
    v[l] = x;
    b_ = Batch::load_unaligned(v);
  }

  TRAS_ALWAYS_INLINE friend Lanes operator+(const Lanes& a, const Lanes& b) {
    return a.b_ + b.b_;
  }
  TRAS_ALWAYS_INLINE friend Lanes operator-(const Lanes& a, const Lanes& b) {
    return a.b_ - b.b_;
  }
  TRAS_ALWAYS_INLINE friend Lanes operator*(const Lanes& a, const Lanes& b) {
    return a.b_ * b.b_;
  }
  TRAS_ALWAYS_INLINE friend Lanes operator/(const Lanes& a, const Lanes& b) {
    return a.b_ / b.b_;
  }
  TRAS_ALWAYS_INLINE friend Lanes operator-(const Lanes& a) {
    return -a.b_;
  }
  TRAS_ALWAYS_INLINE friend Lanes operator+(const Lanes& a) {
    return a;
  }
  TRAS_ALWAYS_INLINE Lanes& operator+=(const Lanes& o) {
    return *this = *this + o;
  }
  TRAS_ALWAYS_INLINE Lanes& operator-=(const Lanes& o) {
    return *this = *this - o;
  }
  TRAS_ALWAYS_INLINE Lanes& operator*=(const Lanes& o) {
    return *this = *this * o;
  }
  TRAS_ALWAYS_INLINE Lanes& operator/=(const Lanes& o) {
    return *this = *this / o;
  }

  // Comparisons as C++'s on double: false on NaN, except != (true on NaN; xsimd's AVX neq is
  // ordered, hence !(a == b)).
  TRAS_ALWAYS_INLINE friend Mask<W> operator==(const Lanes& a, const Lanes& b) {
    return a.b_ == b.b_;
  }
  TRAS_ALWAYS_INLINE friend Mask<W> operator!=(const Lanes& a, const Lanes& b) {
    return !Mask<W>(a.b_ == b.b_);
  }
  TRAS_ALWAYS_INLINE friend Mask<W> operator<(const Lanes& a, const Lanes& b) {
    return a.b_ < b.b_;
  }
  TRAS_ALWAYS_INLINE friend Mask<W> operator<=(const Lanes& a, const Lanes& b) {
    return a.b_ <= b.b_;
  }
  TRAS_ALWAYS_INLINE friend Mask<W> operator>(const Lanes& a, const Lanes& b) {
    return a.b_ > b.b_;
  }
  TRAS_ALWAYS_INLINE friend Mask<W> operator>=(const Lanes& a, const Lanes& b) {
    return a.b_ >= b.b_;
  }

  /// m ? a : b per lane.
  TRAS_ALWAYS_INLINE friend Lanes select(const Mask<W>& m, const Lanes& a, const Lanes& b) {
    return xsimd::select(m.bits(), a.b_, b.b_);
  }
  /// |a| (the sign bit cleared, as std::abs).
  TRAS_ALWAYS_INLINE friend Lanes abs(const Lanes& a) {
    return xsimd::abs(a.b_);
  }
  /// a < b ? a : b and a > b ? a : b per lane (std::min/std::max of the lane values; b on NaN).
  TRAS_ALWAYS_INLINE friend Lanes min(const Lanes& a, const Lanes& b) {
    return select(b < a, b, a);
  }
  TRAS_ALWAYS_INLINE friend Lanes max(const Lanes& a, const Lanes& b) {
    return select(a < b, b, a);
  }
  /// floor per lane (std::floor).
  TRAS_ALWAYS_INLINE friend Lanes floor(const Lanes& a) {
    return xsimd::floor(a.b_);
  }
  /// Every lane finite.
  TRAS_ALWAYS_INLINE friend Mask<W> isFinite(const Lanes& a) {
    return (a - a) == Lanes(0.0);
  }

 private:
  Batch b_;
};

/// std::round per lane (half away from zero; quantisation). W >= 4: t = trunc a (the sign of
/// zero kept), then t + sign(a) where |a - t| >= 0.5 (a - t is exact); NaN and inf stay as
/// they are. W = 2 (SSE2 has no trunc that keeps -0): libm per lane.
template <int W>
TRAS_ALWAYS_INLINE Lanes<W> round(const Lanes<W>& a) {
  using L = Lanes<W>;
  if constexpr (W >= 4) {
    const L t = xsimd::trunc(a.batch());
    const L one = select(a < L(0.0), L(-1.0), L(1.0));
    return select(abs(a - t) >= L(0.5), t + one, t);
  } else {
    alignas(64) double v[W];
    a.store(v);
    for (double& x : v) x = std::round(x);
    return L::load(v);
  }
}

namespace detail {
/// libm's sin/cos on the lanes not in `ok` (beyond model::kSinCosMax, NaN, inf).
template <int W>
[[gnu::noinline]] void sinCosLibm(const Lanes<W>& x, const Mask<W>& ok, Lanes<W>& s, Lanes<W>& c) {
  alignas(64) double xv[W], sv[W], cv[W];
  x.store(xv), s.store(sv), c.store(cv);
  const unsigned good = ok.toBits();
  for (int l = 0; l < W; ++l)
    if (!((good >> l) & 1u)) sv[l] = std::sin(xv[l]), cv[l] = std::cos(xv[l]);
  s = Lanes<W>::load(sv), c = Lanes<W>::load(cv);
}
}  // namespace detail

/// s = sin x, c = cos x per lane: the bits of model::sinCos(double) on every lane.
template <int W>
TRAS_ALWAYS_INLINE void sinCos(const Lanes<W>& x, Lanes<W>& s, Lanes<W>& c) {
  model::detail::sinCosReduced(x, s, c);
  const Mask<W> ok = abs(x) <= Lanes<W>(model::kSinCosMax);
  if (!all(ok)) [[unlikely]]
    detail::sinCosLibm(x, ok, s, c);
}

}  // namespace tras::lanes

namespace Eigen {
/// Lanes as an Eigen scalar (fixed-size storage and element access; no Eigen arithmetic).
template <int W>
struct NumTraits<tras::lanes::Lanes<W>> : GenericNumTraits<tras::lanes::Lanes<W>> {
  using Real = tras::lanes::Lanes<W>;
  using NonInteger = tras::lanes::Lanes<W>;
  using Nested = tras::lanes::Lanes<W>;
  using Literal = tras::lanes::Lanes<W>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 1
  };
};
}  // namespace Eigen
