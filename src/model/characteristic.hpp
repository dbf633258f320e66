#pragma once
// Static rotor characteristic: the control that holds a rotor speed in steady state (H^-1(w))
// and the thrust at that speed (F(w)), speed w in rpm. Either a measured lookup table with
// linear interpolation and linear extrapolation (as Simulink's 1-D lookup) or a pair of
// polynomials whose argument is clamped to a speed range.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "model/scalar.hpp"

namespace tras::model {

namespace detail {
/// The clamp of a polynomial's argument on double: x = w; if (w < lo) x = lo; if (w > hi) x = hi;
/// as max_sd(lo, w) = lo > w ? lo : w, then min_sd(hi, .) = hi < . ? hi : . -- the same value for
/// every w (NaN stays NaN, -0 stays -0; NaN bounds leave w alone), given lo <= hi. One
/// instruction each on the rotor state's dependency chain, where GCC's if-conversion of the two
/// ifs made a compare-and-blend of ~7 cycles per derivative.
TRAS_ALWAYS_INLINE double clampOrdered(double w, double lo, double hi) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(hi), _mm_max_sd(_mm_set_sd(lo), _mm_set_sd(w))));
#else
  double x = w;
  if (w < lo) x = lo;
  if (w > hi) x = hi;
  return x;
#endif
}
}  // namespace detail

template <class T>
class Characteristic {
 public:
  enum class Kind { Table, Polynomial };

  Characteristic() = default;

  /// Lookup table over strictly increasing speeds (rpm); control and thrust at each speed.
  /// Validity (sizes, monotonicity) is checked by the model-file loader.
  static Characteristic table(std::vector<double> speed_rpm, std::vector<T> control,
                              std::vector<T> thrust) {
    Characteristic c;
    c.kind_ = Kind::Table;
    c.speed_ = std::move(speed_rpm);
    c.control_ = std::move(control);
    c.thrust_ = std::move(thrust);
    c.speed_min_ = -std::numeric_limits<double>::infinity();
    c.speed_max_ = std::numeric_limits<double>::infinity();
    c.computeSlopes();
    return c;
  }

  /// Polynomials in speed (rpm), coefficients highest power first (MATLAB polyval order);
  /// the argument is clamped to [speed_min, speed_max], which also bounds the rotor speed.
  static Characteristic polynomial(std::vector<T> control_coeffs, std::vector<T> thrust_coeffs,
                                   double speed_min, double speed_max) {
    if (speed_min > speed_max)  // the clamp (detail::clampOrdered) relies on the order
      throw std::invalid_argument("Characteristic::polynomial: speed_min > speed_max");
    Characteristic c;
    c.kind_ = Kind::Polynomial;
    c.control_ = std::move(control_coeffs);
    c.thrust_ = std::move(thrust_coeffs);
    c.speed_min_ = speed_min;
    c.speed_max_ = speed_max;
    c.fillFixed();
    return c;
  }

  /// Control and thrust at one speed.
  struct Values {
    T control, thrust;
  };

  /// H^-1(w): the control that holds speed w in steady state.
  T control(const T& w) const { return both(w).control; }
  /// F(w): thrust in N at speed w.
  T thrust(const T& w) const { return both(w).thrust; }
  /// Both at once (the models' hot path): the table segment, or the polynomial's clamped
  /// argument, is found once for the two; the same values as control() and thrust().
  TRAS_ALWAYS_INLINE Values both(const T& w) const {
    if constexpr (LaneScalar<T>) {
      return bothLanes(w);
    } else {
      return bothScalar(w);
    }
  }

 private:
  /// double, Jet, AutoDiff: the branches on the value part.
  TRAS_ALWAYS_INLINE Values bothScalar(const T& w) const {
    const double wv = valueOf(w);
    if (kind_ == Kind::Table) {
      // Segment containing w; the first/last segment extends beyond the ends (linear
      // extrapolation). At a breakpoint the right-hand segment (and slope) is used.
      const auto i = static_cast<std::size_t>(segment(wv));
      const T dw = w - speed_[i];
      return {control_[i] + dw * control_slope_[i], thrust_[i] + dw * thrust_slope_[i]};
    }
    // Clamped polynomials. Outside the range the value is held (zero slope).
    T x = w;
    if constexpr (std::is_same_v<T, double>) {
      x = detail::clampOrdered(w, speed_min_, speed_max_);
    } else {
      if (wv < speed_min_) x = T(speed_min_);
      if (wv > speed_max_) x = T(speed_max_);
    }
    return polynomials(x);
  }

  /// Lanes: the same operations per lane; a table's segment is found per lane and its values
  /// gathered, a polynomial's clamp is a select.
  TRAS_ALWAYS_INLINE Values bothLanes(const T& w) const {
    constexpr int W = T::kLaneWidth;
    if (kind_ == Kind::Table) {
      if (!direct_.empty()) [[likely]]
        return bothDirect(w);
      if constexpr (W <= 2) {  // without gather instructions: lane by lane
        alignas(64) double wl[W], s0[W], c0[W], cs[W], t0[W], ts[W];
        w.store(wl);
        for (int l = 0; l < W; ++l) {
          const auto i = static_cast<std::size_t>(segment(wl[l]));
          s0[l] = speed_[i];
          c0[l] = control_[i].lane(l), cs[l] = control_slope_[i].lane(l);
          t0[l] = thrust_[i].lane(l), ts[l] = thrust_slope_[i].lane(l);
        }
        const T dw = w - T::load(s0);
        return {T::load(c0) + dw * T::load(cs), T::load(t0) + dw * T::load(ts)};
      } else {
        T s_i;
        const T i = segmentLanes(w, s_i);
        const T il = i * T(static_cast<double>(W)) + T::iota();  // lane l of entry i
        const T dw = w - s_i;
        const auto at = [&](const std::vector<T>& v) {
          return T::gather(reinterpret_cast<const double*>(v.data()), il);
        };
        return {at(control_) + dw * at(control_slope_), at(thrust_) + dw * at(thrust_slope_)};
      }
    }
    T x = select(w < T(speed_min_), T(speed_min_), w);
    x = select(w > T(speed_max_), T(speed_max_), x);
    return polynomials(x);
  }

  /// Both polynomials at the clamped argument x. Degree 5 (six coefficients: the paper's, the
  /// manufacturer's and identify's default) has its own unrolled path: without the count switch
  /// and its indirect jumps on the rotor state's dependency chain; the same operations as any path.
  TRAS_ALWAYS_INLINE Values polynomials(const T& x) const {
    if (n_control_ == 6 && n_thrust_ == 6) [[likely]]
      return {hornerFixed<6>(fixed_control_.data(), x), hornerFixed<6>(fixed_thrust_.data(), x)};
    if (n_control_ > 0 && n_thrust_ > 0)  // both held in the object (up to kFixed each)
      return {hornerN(fixed_control_.data(), n_control_, x),
              hornerN(fixed_thrust_.data(), n_thrust_, x)};
    return {horner(control_, x), horner(thrust_, x)};
  }

 public:
  Kind kind() const { return kind_; }
  /// Rotor speed bounds (rpm): +-inf for tables (they extrapolate), the clamp range otherwise.
  double speedMin() const { return speed_min_; }
  double speedMax() const { return speed_max_; }
  const std::vector<double>& speeds() const { return speed_; }
  /// Table values or polynomial coefficients, depending on kind().
  const std::vector<T>& controlData() const { return control_; }
  const std::vector<T>& thrustData() const { return thrust_; }

  /// The same characteristic on a mapped speed axis: w' = scale w + offset (scale > 0), i.e.
  /// c'(w') = c((w' - offset) / scale) for control and thrust; a steady rotor-speed bias of a
  /// rig whose tachometer or motor differs from the measured table. Table breakpoints move,
  /// polynomials are recomposed and their clamp range maps with them.
  Characteristic mappedSpeed(double scale, double offset) const {
    if (kind_ == Kind::Table) {
      std::vector<double> w = speed_;
      for (double& x : w) x = scale * x + offset;
      return table(std::move(w), control_, thrust_);
    }
    const double a = 1.0 / scale, b = -offset / scale;  // x = a w' + b
    auto compose = [&](const std::vector<T>& c) {
      std::vector<T> q;  // highest power first, q(w') = c(a w' + b) by Horner on polynomials
      for (const T& ck : c) {
        std::vector<T> r(q.size() + 1, T(0));
        for (std::size_t i = 0; i < q.size(); ++i) {
          r[i] += q[i] * a;
          r[i + 1] += q[i] * b;
        }
        r.back() += ck;
        q = std::move(r);
      }
      return q;
    };
    return polynomial(compose(control_), compose(thrust_), scale * speed_min_ + offset,
                      scale * speed_max_ + offset);
  }

  /// The same characteristic on another scalar type (e.g. for automatic differentiation).
  template <class U>
  Characteristic<U> cast() const {
    auto conv = [](const std::vector<T>& v) {
      std::vector<U> r;
      r.reserve(v.size());
      for (const T& x : v) r.push_back(U(x));
      return r;
    };
    if (kind_ == Kind::Table)
      return Characteristic<U>::table(speed_, conv(control_), conv(thrust_));
    return Characteristic<U>::polynomial(conv(control_), conv(thrust_), speed_min_, speed_max_);
  }

 private:
  void computeSlopes() {
    const std::size_t n = speed_.size();
    control_slope_.assign(n > 1 ? n - 1 : 0, T(0));
    thrust_slope_.assign(n > 1 ? n - 1 : 0, T(0));
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double dw = speed_[i + 1] - speed_[i];
      control_slope_[i] = (control_[i + 1] - control_[i]) / dw;
      thrust_slope_[i] = (thrust_[i + 1] - thrust_[i]) / dw;
    }
    // Bucket index over the speed range for the segment search (see segment()): bucket b
    // covers [w0 + b h, w0 + (b + 1) h) and holds the segment of its left end.
    bucket_.clear();
    bucket_d_.clear();
    if (n < 2) return;
    const std::size_t nb = 4 * (n - 1);
    bucket_w0_ = speed_.front();
    bucket_inv_h_ = static_cast<double>(nb) / (speed_.back() - speed_.front());
    bucket_.resize(nb);
    for (std::size_t b = 0; b < nb; ++b) {
      const double lo = bucket_w0_ + static_cast<double>(b) / bucket_inv_h_;
      const auto it = std::upper_bound(speed_.begin(), speed_.end(), lo);
      bucket_[b] = static_cast<int>(std::max<std::ptrdiff_t>((it - speed_.begin()) - 1, 0));
    }
    if constexpr (LaneScalar<T>) {
      bucket_d_.assign(bucket_.begin(), bucket_.end());
      fillDirect();
    }
  }

  /// The table segment i with speed_[i] <= wv < speed_[i + 1], clamped to [0, n - 2] (the
  /// first/last segment extend beyond the ends; at a breakpoint the right-hand one): the same
  /// index as std::upper_bound - 1, found from a bucket guess and a short walk, without the
  /// binary search's unpredictable branches (the hot path of every simulation step).
  TRAS_ALWAYS_INLINE std::ptrdiff_t segment(double wv) const {
    const std::ptrdiff_t last = static_cast<std::ptrdiff_t>(speed_.size()) - 2;
    if (std::isnan(wv)) return last;        // as upper_bound (the value is NaN anyway)
    if (!(wv >= speed_.front())) return 0;  // below the table
    if (wv >= speed_.back()) return last;
    const double f = (wv - bucket_w0_) * bucket_inv_h_;
    const std::ptrdiff_t nb = static_cast<std::ptrdiff_t>(bucket_.size());
    const std::ptrdiff_t b = std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(f), 0, nb - 1);
    std::ptrdiff_t i = bucket_[static_cast<std::size_t>(b)];
    while (i > 0 && speed_[static_cast<std::size_t>(i)] > wv) --i;  // rounding guard
    while (i < last && speed_[static_cast<std::size_t>(i + 1)] <= wv) ++i;
    return i;
  }

  /// segment() on every lane (the index as a double in each lane): the bucket guess and the
  /// same walk, all lanes at once; NaN, below-table and above-table lanes as segment().
  TRAS_ALWAYS_INLINE T segmentLanes(const T& w, T& speed_i) const {
    const T last(static_cast<double>(speed_.size()) - 2.0);
    const T zero(0.0), one(1.0);
    const auto inside = (w >= T(speed_.front())) & (w < T(speed_.back()));
    const T f = select(inside, (w - T(bucket_w0_)) * T(bucket_inv_h_), zero);
    const T b = min(max(floor(f), zero), T(static_cast<double>(bucket_.size()) - 1.0));
    T i = T::gather(bucket_d_.data(), b);
    speed_i = T::gather(speed_.data(), i);
    const auto down = inside & (i > zero) & (speed_i > w);
    const auto up = inside & (i < last) & (T::gather(speed_.data(), i + one) <= w);
    const bool guessed = !any(down | up);  // the bucket's segment (almost always)
    if (!guessed) [[unlikely]] {
      for (auto m = down; any(m); m = m & (i > zero) & (T::gather(speed_.data(), i) > w))
        i = select(m, i - one, i);
      for (auto m = inside & (i < last) & (T::gather(speed_.data(), i + one) <= w); any(m);
           m = m & (i < last) & (T::gather(speed_.data(), i + one) <= w))
        i = select(m, i + one, i);
    }
    if (guessed && all(inside)) [[likely]]
      return i;
    // Outside the table (NaN: not >= front, and segment() gives the last segment for it).
    i = select(inside, i, select((w >= T(speed_.front())) | (w != w), last, zero));
    speed_i = T::gather(speed_.data(), i);
    return i;
  }

  /// Polynomials of up to kFixed coefficients are also kept in the object (fixed_*), so the
  /// hot path reads them without following a pointer; n_* = 0 when a polynomial is longer.
  void fillFixed() {
    const auto fill = [](const std::vector<T>& c, std::array<T, kFixed>& f, int& n) {
      n = 0;
      if (c.empty() || c.size() > kFixed) return;
      std::copy(c.begin(), c.end(), f.begin());
      n = static_cast<int>(c.size());
    };
    fill(control_, fixed_control_, n_control_);
    fill(thrust_, fixed_thrust_, n_thrust_);
  }

  /// Horner's scheme on n (1..kFixed) coefficients, highest power first.
  TRAS_ALWAYS_INLINE static T hornerN(const T* c, int n, const T& x) {
    switch (n) {
      case 1:
        return c[0];
      case 2:
        return hornerFixed<2>(c, x);
      case 3:
        return hornerFixed<3>(c, x);
      case 4:
        return hornerFixed<4>(c, x);
      case 5:
        return hornerFixed<5>(c, x);
      case 6:
        return hornerFixed<6>(c, x);
      case 7:
        return hornerFixed<7>(c, x);
      default:
        return hornerFixed<8>(c, x);
    }
  }

  /// Horner's scheme, coefficients highest power first; unrolled for up to 8 coefficients.
  template <std::size_t N>
  TRAS_ALWAYS_INLINE static T hornerFixed(const T* c, const T& x) {
    T acc = c[0];
    for (std::size_t k = 1; k < N; ++k) acc = acc * x + c[k];  // a constant trip count: unrolled
    return acc;
  }
  TRAS_ALWAYS_INLINE static T horner(const std::vector<T>& c, const T& x) {
    switch (c.size()) {
      case 0:
        return T(0);
      case 1:
        return c[0];
      case 2:
        return hornerFixed<2>(c.data(), x);
      case 3:
        return hornerFixed<3>(c.data(), x);
      case 4:
        return hornerFixed<4>(c.data(), x);
      case 5:
        return hornerFixed<5>(c.data(), x);
      case 6:
        return hornerFixed<6>(c.data(), x);
      case 7:
        return hornerFixed<7>(c.data(), x);
      case 8:
        return hornerFixed<8>(c.data(), x);
      default: {
        T acc = c.front();
        for (std::size_t k = 1; k < c.size(); ++k) acc = acc * x + c[k];
        return acc;
      }
    }
  }

  // ---- Lanes only: the direct table lookup (bothDirect) --------------------------------------
  // Buckets fine enough that each holds at most one interior breakpoint: a lane's segment is
  // the bucket's base + (w >= the bucket's breakpoint), with no walk; the segment's speed and
  // values sit in one 64-byte record, loaded per lane and transposed (no gathers).

  /// One table segment i: speed_[i], control, control slope, thrust, thrust slope (lane 0's:
  /// used only when every lane holds the same table).
  struct alignas(64) SegmentRecord {
    double w, c, cs, t, ts, pad[3];
  };
  /// A bucket: the segments of interior breakpoints in the buckets below it (base) and its own
  /// interior breakpoint (split; NaN when it has none).
  struct BucketSplit {
    double split;
    std::int32_t base, pad;
  };
  static constexpr std::size_t kMaxDirectBuckets = 4096;

 public:
  /// Lanes: whether bothLanes finds a table's segments by the direct lookup (else the walk).
  bool directLookup() const { return !direct_.empty(); }

 private:
  /// The bucket of speed w as bothDirect finds it: clamp((w - w0) * inv_h, 0, top) truncated
  /// (NaN: the top bucket); monotone in w.
  static double directBucket(double w, double w0, double inv_h, double top) {
    const double f = (w - w0) * inv_h;
    const double g = f < top ? f : top;
    return 0.0 < g ? g : 0.0;
  }

  /// Builds direct_ and records_ (left empty: a table too fine for kMaxDirectBuckets, or lanes
  /// holding different tables; bothLanes then walks). Segment i = the number of interior
  /// breakpoints s_k <= w; a breakpoint in a bucket below w's is below w (the bucket is
  /// monotone in w), one in a bucket above is above, and one in w's bucket is its split.
  void fillDirect() {
    direct_.clear();
    records_.clear();
    const std::size_t n = speed_.size();
    if (n < 2) return;
    for (std::size_t i = 0; i < n; ++i)
      for (int l = 1; l < T::kLaneWidth; ++l)
        if (!(control_[i].lane(l) == control_[i].lane(0)) ||
            !(thrust_[i].lane(l) == thrust_[i].lane(0)))
          return;
    for (std::size_t nb = 4 * (n - 1); nb <= kMaxDirectBuckets; nb *= 2) {
      const double w0 = speed_.front(), inv_h = static_cast<double>(nb) / (speed_.back() - w0);
      const double top = static_cast<double>(nb);
      std::vector<BucketSplit> d(nb + 1,
                                 BucketSplit{std::numeric_limits<double>::quiet_NaN(), 0, 0});
      bool fits = true;
      for (std::size_t k = 1; k + 1 < n && fits; ++k) {
        BucketSplit& b = d[static_cast<std::size_t>(directBucket(speed_[k], w0, inv_h, top))];
        fits = std::isnan(b.split);
        b.split = speed_[k];
      }
      if (!fits) continue;
      std::int32_t below = 0;
      for (BucketSplit& b : d) {
        b.base = below;
        if (!std::isnan(b.split)) ++below;
      }
      direct_ = std::move(d);
      direct_w0_ = w0, direct_inv_h_ = inv_h, direct_top_ = top;
      records_.resize(n - 1);
      for (std::size_t i = 0; i + 1 < n; ++i)
        records_[i] = {speed_[i],          control_[i].lane(0),      control_slope_[i].lane(0),
                       thrust_[i].lane(0), thrust_slope_[i].lane(0), {0, 0, 0}};
      return;
    }
  }

  /// bothScalar's table branch on every lane through direct_ and records_: the same segment
  /// as segment() for every w but NaN (whose values are NaN in any segment, with w's bits).
  TRAS_ALWAYS_INLINE Values bothDirect(const T& w) const {
    constexpr int W = T::kLaneWidth;
    const T top(direct_top_), zero(0.0);
    const T f = (w - T(direct_w0_)) * T(direct_inv_h_);
    const T g = select(f < top, f, top);
    const T b = select(zero < g, g, zero);
    alignas(64) double wl[W], bl[W];
    w.store(wl), b.store(bl);
    const double* rows[W];
    for (int l = 0; l < W; ++l) {
      const BucketSplit& s = direct_[static_cast<std::size_t>(bl[l])];
      const std::int32_t i = s.base + (wl[l] >= s.split ? 1 : 0);
      rows[l] = &records_[static_cast<std::size_t>(i)].w;
    }
    T r[5];
    T::fromRecords(rows, r);
    const T dw = w - r[0];
    return {r[1] + dw * r[2], r[3] + dw * r[4]};
  }

  std::vector<BucketSplit> direct_;
  std::vector<SegmentRecord> records_;
  double direct_w0_ = 0.0, direct_inv_h_ = 0.0, direct_top_ = 0.0;
  // ---- end of the lanes-only block ------------------------------------------------------------

  static constexpr std::size_t kFixed = 8;

  Kind kind_ = Kind::Table;
  std::vector<double> speed_;
  std::vector<T> control_, thrust_;
  std::vector<T> control_slope_, thrust_slope_;
  double speed_min_ = 0.0, speed_max_ = 0.0;
  std::vector<int> bucket_;       ///< tables: segment at the left end of each bucket
  std::vector<double> bucket_d_;  ///< the same as doubles (lane scalars only: gathered)
  double bucket_w0_ = 0.0, bucket_inv_h_ = 0.0;
  std::array<T, kFixed> fixed_control_{}, fixed_thrust_{};  ///< polynomials: coefficients
  int n_control_ = 0, n_thrust_ = 0;                        ///< their counts (0: see fillFixed)
};

}  // namespace tras::model
