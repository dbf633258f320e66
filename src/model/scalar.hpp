#pragma once
// Scalar helpers that let the model code run on double, Eigen::AutoDiffScalar and ceres::Jet.
// Branches (end stops, table segments, clamps) are decided on the value part only.
#include <cmath>
#include <type_traits>

/// Forces inlining of the small hot-path helpers (characteristics, gates) into the models'
/// derivatives, which the compiler otherwise keeps out of line.
#if defined(__GNUC__) || defined(__clang__)
#define TRAS_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define TRAS_ALWAYS_INLINE inline
#endif

/// Inlines every call inside a function's body (the stepper becomes one straight-line body);
/// off under ASan (evaluate.cpp took ~5 min to compile in the sanitizer leg; same results).
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__SANITIZE_ADDRESS__)
#define TRAS_FLATTEN [[gnu::flatten]]
#else
#define TRAS_FLATTEN
#endif

namespace tras::model {

/// A SIMD lane scalar (tras::lanes::Lanes<W>): comparisons give per-lane masks, so the model
/// code takes its select-based branch for it (decided per lane, the same bits as double).
template <class T>
concept LaneScalar = requires {
  T::kLaneWidth;
  typename T::MaskType;
};

/// The plain value of a scalar: identity for arithmetic types.
template <class T>
requires std::is_arithmetic_v<T>
inline double valueOf(const T& x) {
  return static_cast<double>(x);
}
/// Eigen::AutoDiffScalar and similar types expose value().
template <class T>
requires requires(const T& t) {
  t.value();
}
inline double valueOf(const T& x) {
  return valueOf(x.value());
}
/// ceres::Jet exposes its value as member a.
template <class T>
requires requires(const T& t) {
  t.a;
} &&(!requires(const T& t) { t.value(); }) inline double valueOf(const T& x) {
  return valueOf(x.a);
}

/// The value of lane 0 for a lane scalar (the models' parameters are the same on every lane),
/// valueOf otherwise: for constants derived once, never for per-lane decisions.
template <class T>
inline double firstValue(const T& x) {
  if constexpr (LaneScalar<T>)
    return x.lane(0);
  else
    return valueOf(x);
}

}  // namespace tras::model
