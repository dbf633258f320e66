#pragma once
// The `paper` model: the decoupled planes of Al-Haddad & Wahid (Eqs. 1-10, Table 1) with the
// typos corrected as in docs/model-spec.md section 3 (D1-D9). State [x1..x6] =
// [a_h, S_h, I_h w_h, a_v, S_v, I_v w_v]: the rotor state is scaled, z = I w (w in rpm), which
// is what makes the paper's B = [0 0 1]' and A(2,3) = 0.195 right. No coupling between planes.
#include <cmath>

#include "model/characteristic.hpp"
#include "model/limits.hpp"
#include "model/trig.hpp"
#include "model/types.hpp"

namespace tras::model {

/// Table 1 constants (SI units; I_h, I_v are scalings in u s/rpm, not inertias: D9).
template <class T>
struct PaperParams {
  T A1{0.0947}, B1{0.04465}, C1{9.54136e-3}, g{9.81};
  T I_h{2.7027e-5}, I_v{1.64e-4};
  T J_h{0.02683}, J_v{0.0300571};
  T k_h{0.00589}, k_v{0.01271};
  T l_m{0.202}, l_t{0.216};
  T a1{3.3e-6}, a2{9.28e-6};
  Characteristic<T> tail, main;  ///< the paper's polynomials (Eqs. 4, 5 and 9, 10)
  Limits limits;

  template <class U>
  PaperParams<U> cast() const {
    PaperParams<U> p;
    p.A1 = U(A1), p.B1 = U(B1), p.C1 = U(C1), p.g = U(g), p.I_h = U(I_h), p.I_v = U(I_v);
    p.J_h = U(J_h), p.J_v = U(J_v), p.k_h = U(k_h), p.k_v = U(k_v), p.l_m = U(l_m);
    p.l_t = U(l_t), p.a1 = U(a1), p.a2 = U(a2);
    p.tail = tail.template cast<U>(), p.main = main.template cast<U>();
    p.limits = limits;
    return p;
  }
};

template <class T>
class PaperModel {
 public:
  using Scalar = T;
  static constexpr const char* kName = "paper";

  PaperModel() : PaperModel(PaperParams<T>{}) {}
  explicit PaperModel(PaperParams<T> p) : p_(std::move(p)) {
    kh_Jh_ = p_.k_h / p_.J_h, a1_Jh_ = p_.a1 / p_.J_h;
    kv_Jv_ = p_.k_v / p_.J_v, a2_Jv_ = p_.a2 / p_.J_v;
    A1_B1_ = p_.A1 - p_.B1, gC1_ = p_.g * p_.C1;
    const double Ih = firstValue(p_.I_h), Iv = firstValue(p_.I_v);
    bounds_ = {Ih * p_.tail.speedMin(), Ih * p_.tail.speedMax(), Iv * p_.main.speedMin(),
               Iv * p_.main.speedMax()};
  }

  /// dx/dt at (x, u) (corrections D1-D5 applied), with end-stop and rotor-bound gates.
  /// The constant ratios (k_h / J_h, ...) are computed once in the constructor, the same values.
  State<T> derivative(const State<T>& x, const Input<T>& u) const {
    using std::abs;
    const T w_h = x[kRotorH] / p_.I_h;  // D1/D2: the polynomials take the speed x/I
    const T w_v = x[kRotorV] / p_.I_v;
    const auto ch = p_.tail.both(w_h), cv = p_.main.both(w_v);
    State<T> dx;
    dx[kAlphaH] = x[kMomentumH] / p_.J_h;
    // D3: the a1 term damps (sign corrected).
    dx[kMomentumH] =
        p_.l_t * ch.thrust - kh_Jh_ * x[kMomentumH] - a1_Jh_ * x[kMomentumH] * abs(w_h);
    dx[kRotorH] = u[0] - ch.control;
    dx[kAlphaV] = x[kMomentumV] / p_.J_v;
    // D4/D4b: restoring gravity -(A1-B1) cos x4 - g C1 sin x4; D5: no spurious k_v on a2.
    T sa, ca;
    sinCos(x[kAlphaV], sa, ca);
    dx[kMomentumV] = p_.l_m * cv.thrust - kv_Jv_ * x[kMomentumV] -
                     a2_Jv_ * x[kMomentumV] * abs(w_v) - A1_B1_ * ca - gC1_ * sa;
    dx[kRotorV] = u[1] - cv.control;
    gate(x, dx);
    return dx;
  }

  /// Measured outputs y = [a_h, a_v, w_h, w_v] (speeds in rpm).
  Output<T> output(const State<T>& x) const {
    return Output<T>(x[kAlphaH], x[kAlphaV], x[kRotorH] / p_.I_h, x[kRotorV] / p_.I_v);
  }

  /// State from physical quantities: angles (rad), angular rates (rad/s), rotor speeds (rpm).
  State<T> stateFrom(double a_h, double Om_h, double w_h, double a_v, double Om_v,
                     double w_v) const {
    State<T> x;
    x << T(a_h), p_.J_h * Om_h, p_.I_h * w_h, T(a_v), p_.J_v * Om_v, p_.I_v * w_v;
    return x;
  }

  T rotorSpeedH(const State<T>& x) const { return x[kRotorH] / p_.I_h; }
  T rotorSpeedV(const State<T>& x) const { return x[kRotorV] / p_.I_v; }

  /// Enforces end stops and the rotor bounds (the monotone range of the paper's u(w), D8).
  auto project(State<T>& x) const { return projectPlanes(x, p_.limits, rotorBounds()); }

  /// The parameters (read-only: the model keeps values derived from them).
  const PaperParams<T>& params() const { return p_; }

  template <class U>
  PaperModel<U> cast() const {
    return PaperModel<U>(p_.template cast<U>());
  }

 private:
  // The rotor state is I w, so the speed bounds scale by I (bounds_).
  RotorBounds rotorBounds() const { return bounds_; }
  void gate(const State<T>& x, State<T>& dx) const { gatePlanes(x, dx, p_.limits, bounds_); }

  PaperParams<T> p_;
  T kh_Jh_, a1_Jh_, kv_Jv_, a2_Jv_, A1_B1_, gC1_;  ///< derived from p_ once
  RotorBounds bounds_;
};

}  // namespace tras::model
