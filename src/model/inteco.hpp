#pragma once
// The `inteco` model: the coupled nonlinear 2-DOF TRAS as in the Simulink model of Gu, Petkov
// and Konstantinov (Robust Control Design with MATLAB, 2nd ed., TRAS case study); equations in
// docs/model-spec.md section 2. State [a_h, S_h, w_h, a_v, S_v, w_v] (rad, N m s, rpm).
#include <cmath>

#include "model/characteristic.hpp"
#include "model/limits.hpp"
#include "model/trig.hpp"
#include "model/types.hpp"

namespace tras::model {

/// Physical constants of the `inteco` model (units in the model file and README).
template <class T>
struct IntecoParams {
  T inv_I_h{37000}, inv_I_v{6100};               ///< rotor speed gains, rpm/s per unit u
  T l_t{0.216}, l_m{0.202};                      ///< thrust arms, m
  T D_h{0.0237903793335}, E_h{0.0030096206665};  ///< J_h(a_v) = D_h cos^2 a_v + E_h, kg m^2
  T J_v{0.0300580808};                           ///< pitch inertia, kg m^2
  T k_fh{0.00588996198}, k_fv{0.0127095};        ///< viscous friction, N m s/rad
  T g_c{0.05005756}, g_s{0.09360078};            ///< gravity/counterweight torques, N m
  T k_c{0.0212484786};                           ///< centrifugal coupling, kg m^2
  T k_hv{0.00417495398545};                      ///< tail motor reaction on pitch, N m per u_h
  T c_vh{0.0178200378418};                       ///< main motor reaction on azimuth, N m per u_v
  T a_h{0}, a_v{0};                              ///< rotor-speed damping, N m s/(rad rpm)
  T k_spring{0};  ///< cable restoring torque on azimuth, N m/rad (0 = off, as the book)
  Characteristic<T> tail, main;  ///< rotor characteristics (tail: azimuth)
  Limits limits;

  /// Azimuth inertia J_h(a_v) = D_h cos^2 a_v + E_h, kg m^2, from cos_av = cos a_v.
  T azimuthInertia(const T& cos_av) const { return D_h * cos_av * cos_av + E_h; }

  template <class U>
  IntecoParams<U> cast() const {
    IntecoParams<U> p;
    p.inv_I_h = U(inv_I_h), p.inv_I_v = U(inv_I_v), p.l_t = U(l_t), p.l_m = U(l_m);
    p.D_h = U(D_h), p.E_h = U(E_h), p.J_v = U(J_v), p.k_fh = U(k_fh), p.k_fv = U(k_fv);
    p.g_c = U(g_c), p.g_s = U(g_s), p.k_c = U(k_c), p.k_hv = U(k_hv), p.c_vh = U(c_vh);
    p.a_h = U(a_h), p.a_v = U(a_v), p.k_spring = U(k_spring);
    p.tail = tail.template cast<U>(), p.main = main.template cast<U>();
    p.limits = limits;
    return p;
  }
};

template <class T>
class IntecoModel {
 public:
  using Scalar = T;
  static constexpr const char* kName = "inteco";

  IntecoModel() = default;
  explicit IntecoModel(IntecoParams<T> p) : p_(std::move(p)) {}

  /// dx/dt at (x, u), with the end-stop and rotor-bound gates applied.
  State<T> derivative(const State<T>& x, const Input<T>& u) const {
    using std::abs;
    T sa, ca;
    sinCos(x[kAlphaV], sa, ca);
    const T J_h = p_.azimuthInertia(ca);
    const T Om_h = x[kMomentumH] / J_h;
    const T Om_v = x[kMomentumV] / p_.J_v;
    const T w_h = x[kRotorH], w_v = x[kRotorV];
    const auto ch = p_.tail.both(w_h), cv = p_.main.both(w_v);
    State<T> dx;
    dx[kAlphaH] = Om_h;
    dx[kMomentumH] = (p_.l_t * ch.thrust + p_.c_vh * u[1] - p_.a_h * abs(w_h) * Om_h) * ca -
                     p_.k_fh * Om_h - p_.k_spring * x[kAlphaH];
    dx[kRotorH] = (u[0] - ch.control) * p_.inv_I_h;
    dx[kAlphaV] = Om_v;
    dx[kMomentumV] = p_.l_m * cv.thrust + p_.k_hv * u[0] - (p_.g_c * ca + p_.g_s * sa) -
                     p_.k_c * Om_h * Om_h * sa * ca - p_.k_fv * Om_v - p_.a_v * abs(w_v) * Om_v;
    dx[kRotorV] = (u[1] - cv.control) * p_.inv_I_v;
    gate(x, dx);
    return dx;
  }

  /// Measured outputs y = [a_h, a_v, w_h, w_v].
  Output<T> output(const State<T>& x) const {
    return Output<T>(x[kAlphaH], x[kAlphaV], x[kRotorH], x[kRotorV]);
  }

  /// State from physical quantities: angles (rad), angular rates (rad/s), rotor speeds (rpm).
  static State<T> stateFrom(const IntecoParams<T>& p, double a_h, double Om_h, double w_h,
                            double a_v, double Om_v, double w_v) {
    using std::cos;
    const T ca = cos(T(a_v));
    State<T> x;
    x << T(a_h), p.azimuthInertia(ca) * Om_h, T(w_h), T(a_v), p.J_v * Om_v, T(w_v);
    return x;
  }
  State<T> stateFrom(double a_h, double Om_h, double w_h, double a_v, double Om_v,
                     double w_v) const {
    return stateFrom(p_, a_h, Om_h, w_h, a_v, Om_v, w_v);
  }

  /// Rotor speeds in rpm from the state.
  T rotorSpeedH(const State<T>& x) const { return x[kRotorH]; }
  T rotorSpeedV(const State<T>& x) const { return x[kRotorV]; }

  /// Enforces end stops and rotor bounds after a step; returns the active LimitFlag bits
  /// (on lanes: model::LimitMasks).
  auto project(State<T>& x) const { return projectPlanes(x, p_.limits, rotorBounds()); }

  const IntecoParams<T>& params() const { return p_; }
  IntecoParams<T>& params() { return p_; }

  template <class U>
  IntecoModel<U> cast() const {
    return IntecoModel<U>(p_.template cast<U>());
  }

 private:
  RotorBounds rotorBounds() const {
    return {p_.tail.speedMin(), p_.tail.speedMax(), p_.main.speedMin(), p_.main.speedMax()};
  }
  void gate(const State<T>& x, State<T>& dx) const { gatePlanes(x, dx, p_.limits, rotorBounds()); }

  IntecoParams<T> p_;
};

}  // namespace tras::model
