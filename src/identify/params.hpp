#pragma once
// The identifiable scalar parameters of the `inteco` model, in model-file order (the same keys
// and units as config::parameterInfo("inteco")), with a templated accessor so the same list
// drives the double and the ceres::Jet copies of the model.
#include <array>
#include <string>

#include "model/inteco.hpp"

namespace tras::identify {

inline constexpr int kParams = 17;
/// Keys, as in the model file.
inline constexpr std::array<const char*, kParams> kParamKeys = {
    "inv_I_h", "inv_I_v", "l_t", "l_m",  "D_h",  "E_h", "J_v", "k_fh",    "k_fv",
    "g_c",     "g_s",     "k_c", "k_hv", "c_vh", "a_h", "a_v", "k_spring"};

/// Parameter i of a (double or Jet) parameter set.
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
  for (int i = 0; i < kParams; ++i)
    if (key == kParamKeys[i]) return i;
  return -1;
}

}  // namespace tras::identify
