#pragma once
// The identifiable parameters of the `inteco` model: the scalar constants in model-file order
// (the same keys and units as config::parameterInfo("inteco")), then the rotor characteristics'
// speed maps w' = scale w + offset (model::Characteristic::mappedSpeed), which absorb a steady
// rotor-speed bias. A templated accessor drives the double and the ceres::Jet copies alike.
#include <array>
#include <string>

#include "model/inteco.hpp"

namespace tras::identify {

inline constexpr int kParams = 17;          ///< scalar model constants
inline constexpr int kTheta = kParams + 4;  ///< and the four speed maps
/// Keys, as in the model file (and the uncertainty file for the maps).
inline constexpr std::array<const char*, kTheta> kParamKeys = {"inv_I_h",
                                                               "inv_I_v",
                                                               "l_t",
                                                               "l_m",
                                                               "D_h",
                                                               "E_h",
                                                               "J_v",
                                                               "k_fh",
                                                               "k_fv",
                                                               "g_c",
                                                               "g_s",
                                                               "k_c",
                                                               "k_hv",
                                                               "c_vh",
                                                               "a_h",
                                                               "a_v",
                                                               "k_spring",
                                                               "tail.speed_scale",
                                                               "tail.speed_offset",
                                                               "main.speed_scale",
                                                               "main.speed_offset"};
inline constexpr int kTailScale = kParams, kTailOffset = kParams + 1, kMainScale = kParams + 2,
                     kMainOffset = kParams + 3;
/// True for the four speed-map parameters.
inline constexpr bool isSpeedMap(int i) {
  return i >= kParams;
}

/// Parameter i < kParams of a (double or Jet) parameter set.
template <class T>
T& param(model::IntecoParams<T>& p, int i) {
  T* const ptrs[kParams] = {&p.inv_I_h, &p.inv_I_v, &p.l_t,  &p.l_m, &p.D_h,     &p.E_h,
                            &p.J_v,     &p.k_fh,    &p.k_fv, &p.g_c, &p.g_s,     &p.k_c,
                            &p.k_hv,    &p.c_vh,    &p.a_h,  &p.a_v, &p.k_spring};
  return *ptrs[i];
}
template <class T>
const T& param(const model::IntecoParams<T>& p, int i) {
  return param(const_cast<model::IntecoParams<T>&>(p), i);
}
/// Index of a key, or -1.
inline int paramIndex(const std::string& key) {
  for (int i = 0; i < kTheta; ++i)
    if (key == kParamKeys[i]) return i;
  return -1;
}
/// The value of parameter i in a model's own terms: constants as they are, maps 1 and 0.
inline double thetaBase(const model::IntecoParams<double>& p, int i) {
  if (!isSpeedMap(i)) return param(p, i);
  return (i == kTailScale || i == kMainScale) ? 1.0 : 0.0;
}

/// `base` with all parameters set from theta (physical values): constants assigned, the speed
/// maps baked into the characteristics (the model file then holds the mapped tables).
inline model::IntecoParams<double> withTheta(const model::IntecoParams<double>& base,
                                             const std::array<double, kTheta>& theta) {
  model::IntecoParams<double> p = base;
  for (int i = 0; i < kParams; ++i) param(p, i) = theta[i];
  if (theta[kTailScale] != 1.0 || theta[kTailOffset] != 0.0)
    p.tail = p.tail.mappedSpeed(theta[kTailScale], theta[kTailOffset]);
  if (theta[kMainScale] != 1.0 || theta[kMainOffset] != 0.0)
    p.main = p.main.mappedSpeed(theta[kMainScale], theta[kMainOffset]);
  return p;
}

}  // namespace tras::identify
