#pragma once
// Fixed-step integrators over one sample with the input held (zero-order hold): classic RK4
// and Dormand-Prince 5 (the 5th-order solution of the Dormand-Prince pair, as Simulink's
// fixed-step `ode5`), templated on the scalar (double for simulation, ceres::Jet for
// identification). What follows each (sub)step is an explicit policy: ProjectLimits (the
// model's end stops and rotor bounds, the plant's semantics) or NoProjection (gates only).
#include <string>

#include "model/scalar.hpp"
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

// The steps are plain element loops over the state: each entry is computed with the same
// operations in the same order as the vector formulas in the comments (bit for bit), without
// Eigen temporaries, and the derivative is inlined into each stage.

/// One RK4 step of length h with input u held:
/// x += h/6 (k1 + 2 k2 + 2 k3 + k4), k1 = f(x), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x +
/// h k3). The sum ((k1 + 2 k2) + 2 k3) + k4 is accumulated stage by stage, the same operations
/// in the same order as the formula, so only one stage's k is alive at a time (the four k's kept
/// to the end cost the flattened closed loop spills and packing: kernel ratio 1.34 -> 1.28).
template <class Model, class T>
TRAS_ALWAYS_INLINE void rk4Step(const Model& m, model::State<T>& x, const model::Input<T>& u,
                                double h) {
  using S = model::State<T>;
  constexpr int n = model::kStates;
  const double hh = 0.5 * h;
  S xs, sum;
  S k = m.derivative(x, u);
  for (int i = 0; i < n; ++i) sum[i] = k[i], xs[i] = x[i] + hh * k[i];
  k = m.derivative(xs, u);
  for (int i = 0; i < n; ++i) sum[i] = sum[i] + 2.0 * k[i], xs[i] = x[i] + hh * k[i];
  k = m.derivative(xs, u);
  for (int i = 0; i < n; ++i) sum[i] = sum[i] + 2.0 * k[i], xs[i] = x[i] + h * k[i];
  k = m.derivative(xs, u);
  const double h6 = h / 6.0;
  for (int i = 0; i < n; ++i) x[i] += h6 * (sum[i] + k[i]);
}

/// One Dormand-Prince 5th-order step of length h with input u held (Simulink ode5); the stage
/// coefficients are the Butcher tableau's, each stage x + h (a_i1 k1 + ... ) as written below.
template <class Model, class T>
TRAS_ALWAYS_INLINE void dp5Step(const Model& m, model::State<T>& x, const model::Input<T>& u,
                                double h) {
  using S = model::State<T>;
  constexpr int n = model::kStates;
  S xs;
  const S k1 = m.derivative(x, u);
  const double h5 = h * (1.0 / 5.0);
  for (int i = 0; i < n; ++i) xs[i] = x[i] + h5 * k1[i];
  const S k2 = m.derivative(xs, u);
  for (int i = 0; i < n; ++i) xs[i] = x[i] + h * ((3.0 / 40.0) * k1[i] + (9.0 / 40.0) * k2[i]);
  const S k3 = m.derivative(xs, u);
  for (int i = 0; i < n; ++i)
    xs[i] = x[i] + h * ((44.0 / 45.0) * k1[i] - (56.0 / 15.0) * k2[i] + (32.0 / 9.0) * k3[i]);
  const S k4 = m.derivative(xs, u);
  for (int i = 0; i < n; ++i)
    xs[i] = x[i] + h * ((19372.0 / 6561.0) * k1[i] - (25360.0 / 2187.0) * k2[i] +
                        (64448.0 / 6561.0) * k3[i] - (212.0 / 729.0) * k4[i]);
  const S k5 = m.derivative(xs, u);
  for (int i = 0; i < n; ++i)
    xs[i] = x[i] +
            h * ((9017.0 / 3168.0) * k1[i] - (355.0 / 33.0) * k2[i] + (46732.0 / 5247.0) * k3[i] +
                 (49.0 / 176.0) * k4[i] - (5103.0 / 18656.0) * k5[i]);
  const S k6 = m.derivative(xs, u);
  for (int i = 0; i < n; ++i)
    x[i] += h * ((35.0 / 384.0) * k1[i] + (500.0 / 1113.0) * k3[i] + (125.0 / 192.0) * k4[i] -
                 (2187.0 / 6784.0) * k5[i] + (11.0 / 84.0) * k6[i]);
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

  /// Flattened: the steps, the model's derivative and projection are inlined into one body.
  TRAS_FLATTEN unsigned advance(model::State<double>& x, const model::Input<double>& u, double Ts) {
    return fixedSteps(method_, *m_, x, u, Ts / substeps_, substeps_, ProjectLimits{});
  }

 private:
  const Model* m_;
  Method method_;
  int substeps_;
};

}  // namespace tras::sim
