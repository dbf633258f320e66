#pragma once
// Fixed-step integrators over one sample with the input held (zero-order hold): classic RK4
// and Dormand-Prince 5 (the 5th-order solution of the Dormand-Prince pair, as Simulink's
// fixed-step `ode5`), templated on the scalar (double for simulation, ceres::Jet for
// identification). What follows each (sub)step is an explicit policy: ProjectLimits (the
// model's end stops and rotor bounds, the plant's semantics) or NoProjection (gates only).
#include <string>

#include "model/types.hpp"

namespace tras::sim {

enum class Method { Rk4, Dp5, Cvode };

/// "rk4" | "dp5" | "ode5" | "cvode" -> Method (InputError otherwise).
Method methodFromName(const std::string& name);
const char* methodName(Method m);

/// After-step policy: the model's project() clamps end stops and rotor bounds and returns the
/// active LimitFlag bits. On a Jet the clamp sets the value and zeroes the derivative part (a
/// state held at a stop does not depend on the parameters): continuous, with a kink.
struct ProjectLimits {
  template <class Model, class T>
  unsigned operator()(const Model& m, model::State<T>& x) const {
    return m.project(x);
  }
};
/// After-step policy: nothing (only the gates inside the model's derivative apply).
struct NoProjection {
  template <class Model, class T>
  unsigned operator()(const Model&, model::State<T>&) const {
    return 0;
  }
};

/// One RK4 step of length h with input u held.
template <class Model, class T>
inline void rk4Step(const Model& m, model::State<T>& x, const model::Input<T>& u, double h) {
  using S = model::State<T>;
  const S k1 = m.derivative(x, u);
  const S k2 = m.derivative(x + (0.5 * h) * k1, u);
  const S k3 = m.derivative(x + (0.5 * h) * k2, u);
  const S k4 = m.derivative(x + h * k3, u);
  x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

/// One Dormand-Prince 5th-order step of length h with input u held (Simulink ode5).
template <class Model, class T>
inline void dp5Step(const Model& m, model::State<T>& x, const model::Input<T>& u, double h) {
  using S = model::State<T>;
  const S k1 = m.derivative(x, u);
  const S k2 = m.derivative(x + h * (1.0 / 5.0) * k1, u);
  const S k3 = m.derivative(x + h * ((3.0 / 40.0) * k1 + (9.0 / 40.0) * k2), u);
  const S k4 =
      m.derivative(x + h * ((44.0 / 45.0) * k1 - (56.0 / 15.0) * k2 + (32.0 / 9.0) * k3), u);
  const S k5 = m.derivative(x + h * ((19372.0 / 6561.0) * k1 - (25360.0 / 2187.0) * k2 +
                                     (64448.0 / 6561.0) * k3 - (212.0 / 729.0) * k4),
                            u);
  const S k6 =
      m.derivative(x + h * ((9017.0 / 3168.0) * k1 - (355.0 / 33.0) * k2 + (46732.0 / 5247.0) * k3 +
                            (49.0 / 176.0) * k4 - (5103.0 / 18656.0) * k5),
                   u);
  x += h * ((35.0 / 384.0) * k1 + (500.0 / 1113.0) * k3 + (125.0 / 192.0) * k4 -
            (2187.0 / 6784.0) * k5 + (11.0 / 84.0) * k6);
}

/// `steps` fixed steps of length h (Rk4 or Dp5) with u held, `after` applied after each step;
/// returns what the last `after` returned (the LimitFlag bits for ProjectLimits).
template <class Model, class T, class After>
inline unsigned fixedSteps(Method method, const Model& m, model::State<T>& x,
                           const model::Input<T>& u, double h, int steps, After after) {
  unsigned flags = 0;
  for (int i = 0; i < steps; ++i) {
    if (method == Method::Rk4)
      rk4Step(m, x, u, h);
    else
      dp5Step(m, x, u, h);
    flags = after(m, x);
  }
  return flags;
}

/// Advances a plant over one sample Ts with a fixed-step method and `substeps` steps per
/// sample, projecting the limits after each step. Returns the LimitFlag bits after the sample.
template <class Model>
class FixedStepper {
 public:
  FixedStepper(const Model& m, Method method, int substeps)
      : m_(&m), method_(method), substeps_(substeps) {}

  unsigned advance(model::State<double>& x, const model::Input<double>& u, double Ts) {
    return fixedSteps(method_, *m_, x, u, Ts / substeps_, substeps_, ProjectLimits{});
  }

 private:
  const Model* m_;
  Method method_;
  int substeps_;
};

}  // namespace tras::sim
