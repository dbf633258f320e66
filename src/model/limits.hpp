#pragma once
// End stops and rotor-speed bounds, shared by both plant models: a gate inside the derivative
// (a state at its bound does not move outward) and a projection after each integration step.
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "model/scalar.hpp"
#include "model/types.hpp"

namespace tras::model {

/// Gates the angle (and, for an inelastic stop, the momentum) derivative at an end stop.
template <class T>
TRAS_ALWAYS_INLINE void gateEndStop(const T& angle, const T& momentum, T& d_angle, T& d_momentum,
                                    double lo, double hi, EndStop mode) {
  if constexpr (LaneScalar<T>) {  // the same tests per lane, the assignments by select
    const T zero(0.0);
    const auto at_hi = angle >= T(hi), at_lo = angle <= T(lo);
    d_angle = select((at_hi & (d_angle > zero)) | (at_lo & (d_angle < zero)), zero, d_angle);
    if (mode == EndStop::Inelastic) {
      d_momentum = select(at_hi & (momentum >= zero) & (d_momentum > zero), zero, d_momentum);
      d_momentum = select(at_lo & (momentum <= zero) & (d_momentum < zero), zero, d_momentum);
    }
  } else {
    const double a = valueOf(angle);
    const bool at_hi = a >= hi, at_lo = a <= lo;
    if ((at_hi && valueOf(d_angle) > 0) || (at_lo && valueOf(d_angle) < 0)) d_angle = T(0);
    if (mode == EndStop::Inelastic) {
      if (at_hi && valueOf(momentum) >= 0 && valueOf(d_momentum) > 0) d_momentum = T(0);
      if (at_lo && valueOf(momentum) <= 0 && valueOf(d_momentum) < 0) d_momentum = T(0);
    }
  }
}

/// Clamps the angle to [lo, hi]; an inelastic stop also removes the momentum into the stop.
/// Returns true when the angle is at a stop. Decided on the value part; on a Jet the clamped
/// entries become constants (value set, derivative part zero).
template <class T>
TRAS_ALWAYS_INLINE bool projectEndStop(T& angle, T& momentum, double lo, double hi, EndStop mode) {
  static_assert(!LaneScalar<T>, "lanes: projectEndStopLanes");
  if (valueOf(angle) >= hi) {
    angle = T(hi);
    if (mode == EndStop::Inelastic && valueOf(momentum) > 0) momentum = T(0);
    return true;
  }
  if (valueOf(angle) <= lo) {
    angle = T(lo);
    if (mode == EndStop::Inelastic && valueOf(momentum) < 0) momentum = T(0);
    return true;
  }
  return false;
}

/// Holds a rotor state at its bound: no outward derivative there.
template <class T>
TRAS_ALWAYS_INLINE void gateRotor(const T& state, T& d_state, double lo, double hi) {
  if constexpr (LaneScalar<T>) {
    const T zero(0.0);
    d_state = select(((state >= T(hi)) & (d_state > zero)) | ((state <= T(lo)) & (d_state < zero)),
                     zero, d_state);
  } else {
    const double s = valueOf(state);
    if ((s >= hi && valueOf(d_state) > 0) || (s <= lo && valueOf(d_state) < 0)) d_state = T(0);
  }
}

/// Clamps a rotor state to [lo, hi]; returns true when it is at a bound.
template <class T>
TRAS_ALWAYS_INLINE bool projectRotor(T& state, double lo, double hi) {
  if (valueOf(state) >= hi) {
    state = T(hi);
    return true;
  }
  if (valueOf(state) <= lo) {
    state = T(lo);
    return true;
  }
  return false;
}

/// Lanes: projectEndStop per lane (the first matching branch of the double code); returns the
/// lanes at a stop.
template <LaneScalar T>
TRAS_ALWAYS_INLINE auto projectEndStopLanes(T& angle, T& momentum, double lo, double hi,
                                            EndStop mode) {
  const T zero(0.0);
  const auto at_hi = angle >= T(hi);
  const auto at_lo = (!at_hi) & (angle <= T(lo));
  if (mode == EndStop::Inelastic)
    momentum = select((at_hi & (momentum > zero)) | (at_lo & (momentum < zero)), zero, momentum);
  angle = select(at_hi, T(hi), select(at_lo, T(lo), angle));
  return at_hi | at_lo;
}

/// Lanes: projectRotor per lane; returns the lanes at a bound.
template <LaneScalar T>
TRAS_ALWAYS_INLINE auto projectRotorLanes(T& state, double lo, double hi) {
  const auto at_hi = state >= T(hi);
  const auto at_lo = (!at_hi) & (state <= T(lo));
  state = select(at_hi, T(hi), select(at_lo, T(lo), state));
  return at_hi | at_lo;
}

/// The LimitFlag bits of a lane projection, one mask per flag.
template <class M>
struct LimitMasks {
  M stop_h, stop_v, rotor_h, rotor_v;
};

/// Rotor-state bounds of both planes, in the model's own rotor-state units.
struct RotorBounds {
  double h_lo, h_hi, v_lo, v_hi;
};

/// double: every gated state (both angles, both rotor states) strictly inside its bounds, where
/// no gate and no projection acts (false for NaN). One packed test instead of eight compares and
/// branches in each derivative; the gates and projections below decide the same.
TRAS_ALWAYS_INLINE bool strictlyInside(const State<double>& x, const Limits& L,
                                       const RotorBounds& r) {
#if defined(__SSE2__)
  const __m128d a = _mm_set_pd(x[kAlphaV], x[kAlphaH]), w = _mm_set_pd(x[kRotorV], x[kRotorH]);
  const __m128d in_a = _mm_and_pd(_mm_cmpgt_pd(a, _mm_set_pd(L.alpha_v_min, L.alpha_h_min)),
                                  _mm_cmplt_pd(a, _mm_set_pd(L.alpha_v_max, L.alpha_h_max)));
  const __m128d in_w = _mm_and_pd(_mm_cmpgt_pd(w, _mm_set_pd(r.v_lo, r.h_lo)),
                                  _mm_cmplt_pd(w, _mm_set_pd(r.v_hi, r.h_hi)));
  return _mm_movemask_pd(_mm_and_pd(in_a, in_w)) == 3;
#else
  return (x[kAlphaH] > L.alpha_h_min) & (x[kAlphaH] < L.alpha_h_max) &
         (x[kAlphaV] > L.alpha_v_min) & (x[kAlphaV] < L.alpha_v_max) & (x[kRotorH] > r.h_lo) &
         (x[kRotorH] < r.h_hi) & (x[kRotorV] > r.v_lo) & (x[kRotorV] < r.v_hi);
#endif
}

/// Both planes' gates (end stops and rotor bounds) on a derivative.
template <class T>
TRAS_ALWAYS_INLINE void gatePlanes(const State<T>& x, State<T>& dx, const Limits& L,
                                   const RotorBounds& r) {
  if constexpr (std::is_same_v<T, double>) {
    if (strictlyInside(x, L, r)) [[likely]]
      return;
  }
  gateEndStop(x[kAlphaH], x[kMomentumH], dx[kAlphaH], dx[kMomentumH], L.alpha_h_min, L.alpha_h_max,
              L.end_stop);
  gateEndStop(x[kAlphaV], x[kMomentumV], dx[kAlphaV], dx[kMomentumV], L.alpha_v_min, L.alpha_v_max,
              L.end_stop);
  gateRotor(x[kRotorH], dx[kRotorH], r.h_lo, r.h_hi);
  gateRotor(x[kRotorV], dx[kRotorV], r.v_lo, r.v_hi);
}

/// The double (and Jet, AutoDiff) projection of both planes; returns the LimitFlag bits.
template <class T>
TRAS_ALWAYS_INLINE unsigned projectPlanesScalar(State<T>& x, const Limits& L,
                                                const RotorBounds& r) {
  if constexpr (std::is_same_v<T, double>) {
    if (strictlyInside(x, L, r)) [[likely]]
      return kNoLimit;
  }
  unsigned f = kNoLimit;
  if (projectEndStop(x[kAlphaH], x[kMomentumH], L.alpha_h_min, L.alpha_h_max, L.end_stop))
    f |= kStopH;
  if (projectEndStop(x[kAlphaV], x[kMomentumV], L.alpha_v_min, L.alpha_v_max, L.end_stop))
    f |= kStopV;
  if (projectRotor(x[kRotorH], r.h_lo, r.h_hi)) f |= kRotorHLimit;
  if (projectRotor(x[kRotorV], r.v_lo, r.v_hi)) f |= kRotorVLimit;
  return f;
}

/// Both planes' projections after a step; returns the active LimitFlag bits (lanes: a
/// LimitMasks of per-lane masks).
template <class T>
TRAS_ALWAYS_INLINE auto projectPlanes(State<T>& x, const Limits& L, const RotorBounds& r) {
  if constexpr (LaneScalar<T>) {
    using M = typename T::MaskType;
    LimitMasks<M> f;
    f.stop_h =
        projectEndStopLanes(x[kAlphaH], x[kMomentumH], L.alpha_h_min, L.alpha_h_max, L.end_stop);
    f.stop_v =
        projectEndStopLanes(x[kAlphaV], x[kMomentumV], L.alpha_v_min, L.alpha_v_max, L.end_stop);
    f.rotor_h = projectRotorLanes(x[kRotorH], r.h_lo, r.h_hi);
    f.rotor_v = projectRotorLanes(x[kRotorV], r.v_lo, r.v_hi);
    return f;
  } else {
    return projectPlanesScalar(x, L, r);
  }
}

}  // namespace tras::model
