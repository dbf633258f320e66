#pragma once
// Plant-facing adapters around the runtime controller steps (src/runtime): they map the
// plant's measured outputs y = [a_h, a_v, w_h, w_v] to each controller's inputs and return the
// command. The step itself is the runtime's: the engine simulates exactly the rig's code.
#include <array>

#include "model/types.hpp"
#include "runtime/ccpidc.hpp"
#include "runtime/dilqrc.hpp"

namespace tras::sim {

/// A controller's command: unsaturated u and saturated u_sat (what goes to the actuator).
struct Command {
  model::Input<double> u, u_sat;
};

/// Estimates for traces: observer states (up to 6) and integrator states (up to 2).
struct Estimates {
  std::array<double, 6> x_hat{};
  std::array<double, 2> x_a{};
};

/// Decoupled DILQRC (the paper): one controller per plane; NYH/NYV = 1 measures the plane's
/// angle only, 2 also its rotor speed (rpm).
template <int NYH, int NYV>
class DecoupledDilqrc {
 public:
  static constexpr int kNyH = NYH, kNyV = NYV;
  DecoupledDilqrc(const runtime::DilqrcGains<3, 1, NYH>& h,
                  const runtime::DilqrcGains<3, 1, NYV>& v)
      : h_(h), v_(v) {}
  Command step(const model::Output<double>& y, double r_h, double r_v) {
    runtime::Vec<NYH> yh{};
    runtime::Vec<NYV> yv{};
    yh[0] = y[0], yv[0] = y[1];
    if constexpr (NYH == 2) yh[1] = y[2];
    if constexpr (NYV == 2) yv[1] = y[3];
    const auto oh = h_.step(yh, {r_h});
    const auto ov = v_.step(yv, {r_v});
    return {model::Input<double>(oh.u[0], ov.u[0]), model::Input<double>(oh.u_sat[0], ov.u_sat[0])};
  }
  Estimates estimates() const {
    Estimates e;
    const auto xh = h_.x_hat_absolute(), xv = v_.x_hat_absolute();
    for (int i = 0; i < 3; ++i) e.x_hat[i] = xh[i], e.x_hat[3 + i] = xv[i];
    e.x_a = {h_.x_a()[0], v_.x_a()[0]};
    return e;
  }
  /// The planes' runtime steps (gains, tables and state; for the lane closed loop).
  const runtime::Dilqrc<3, 1, NYH>& horizontal() const { return h_; }
  const runtime::Dilqrc<3, 1, NYV>& vertical() const { return v_; }

 private:
  runtime::Dilqrc<3, 1, NYH> h_;
  runtime::Dilqrc<3, 1, NYV> v_;
};

/// Coupled DILQRC: one LQI on the 6-state linearised `inteco` model; NY = 2 (angles) or 4.
template <int NY>
class CoupledDilqrc {
 public:
  using Gains = runtime::DilqrcGains<6, 2, NY>;
  explicit CoupledDilqrc(const Gains& g) : c_(g) {}
  Command step(const model::Output<double>& y, double r_h, double r_v) {
    runtime::Vec<NY> ym{};
    for (int i = 0; i < NY; ++i) ym[i] = y[i];
    const auto o = c_.step(ym, {r_h, r_v});
    return {model::Input<double>(o.u[0], o.u[1]), model::Input<double>(o.u_sat[0], o.u_sat[1])};
  }
  Estimates estimates() const {
    Estimates e;
    const auto x = c_.x_hat_absolute();
    for (int i = 0; i < 6; ++i) e.x_hat[i] = x[i];
    e.x_a = {c_.x_a()[0], c_.x_a()[1]};
    return e;
  }

 private:
  runtime::Dilqrc<6, 2, NY> c_;
};

/// The manufacturer's cross-coupled PID (CCPIDC) on the two angles.
class CcpidcController {
 public:
  explicit CcpidcController(const runtime::CcpidcGains& g) : c_(g) {}
  Command step(const model::Output<double>& y, double r_h, double r_v) {
    const auto o = c_.step({y[0], y[1]}, {r_h, r_v});
    return {model::Input<double>(o.u[0], o.u[1]), model::Input<double>(o.u_sat[0], o.u_sat[1])};
  }
  Estimates estimates() const {
    Estimates e;
    e.x_a = c_.integrator();
    return e;
  }

 private:
  runtime::Ccpidc c_;
};

}  // namespace tras::sim
