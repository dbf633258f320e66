#include "engine/controller_spec.hpp"

#include <cmath>
#include <complex>

#include "engine/design_plant.hpp"

namespace tras::engine {
namespace {

using config::Setting;

PlaneTrim trimOf(const config::PlaneDesignEntry& e) {
  PlaneTrim t;
  if (e.x0.size() == 3) t.x0 = e.x0;
  t.u0 = e.u0;
  t.y0 = e.y0;
  return t;
}

runtime::PidTerm& pidOf(runtime::CcpidcGains& g, int pid) {
  runtime::PidTerm* terms[4] = {&g.h_to_uh, &g.v_to_uv, &g.h_to_uv, &g.v_to_uh};
  return *terms[pid];
}

/// Pass in which a setting is applied: ratios after the settings they multiply.
int passOf(Setting s) {
  return s == Setting::Log10Q11OverR ? 1 : s == Setting::QiOverQ11 ? 2 : 0;
}

void apply(ControllerSpec& c, const config::SearchParameter& p, double v) {
  if (c.kind == ControllerSpec::Kind::Ccpidc) {
    runtime::PidTerm& t = pidOf(c.ccpidc, p.pid);
    switch (p.setting) {
      case Setting::Kp:
        t.kp = v;
        return;
      case Setting::Ki:
        t.ki = v;
        return;
      case Setting::Kd:
        t.kd = v;
        return;
      default:
        t.tf = v;
        return;
    }
  }
  PlaneSpec& plane = c.planes[static_cast<int>(p.plane)];
  control::PlaneDesignSpec& s = plane.design;
  switch (p.setting) {
    case Setting::Q11:
      s.Q(0, 0) = v;
      break;
    case Setting::Q22:
      s.Q(1, 1) = v;
      break;
    case Setting::Q33:
      s.Q(2, 2) = v;
      break;
    case Setting::R:
      s.R = v;
      break;
    case Setting::QI:
      s.integral = control::IntegralWeight::Explicit, s.q_i = v;
      break;
    case Setting::ObserverFactor:
      s.observer.kind = control::ObserverSpec::Kind::Factor, s.observer.factor = v;
      break;
    case Setting::Kb:
      plane.runtime.Kb = v;
      break;
    case Setting::Log10Q11OverR:
      s.Q(0, 0) = std::pow(10.0, v) * s.R;
      break;
    case Setting::QiOverQ11:
      s.integral = control::IntegralWeight::Explicit, s.q_i = v * s.Q(0, 0);
      break;
    case Setting::ObserverPoleFactor: {
      // Pole index and its conjugate partner by the same factor (the pair stays conjugate).
      Eigen::VectorXcd& poles = s.observer.poles;
      const std::complex<double> z = poles[p.index];
      poles[p.index] = v * z;
      if (z.imag() != 0)
        for (Eigen::Index j = 0; j < poles.size(); ++j)
          if (j != p.index && poles[j] == std::conj(z)) {
            poles[j] = v * poles[j];
            break;
          }
      break;
    }
    case Setting::KalmanQn:
      s.observer.Qn(p.index, p.index) = v;
      break;
    case Setting::KalmanRn:
      s.observer.Rn(p.index, p.index) = v;
      break;
    default:
      break;  // PID settings never reach a DILQRC (refused at load)
  }
}

}  // namespace

ControllerSpec controllerSpec(const config::ControllerFile& c) {
  ControllerSpec s;
  s.kind = c.kind;
  s.Ts = c.Ts;
  s.ccpidc = c.ccpidc;
  if (c.kind == ControllerSpec::Kind::Ccpidc) return s;
  const config::DilqrcSettings& d = c.dilqrc;
  const config::DesignFile design = resolvedDesign(d.design);  // trim + linearise model plants
  if (design.coupled) {
    const config::CoupledDesignEntry& e = *design.coupled;
    s.coupled = CoupledSpec{
        e.spec, {e.x0, e.u0, e.y0}, {d.Kb_h, {d.u_min[0], d.u_min[1]}, {d.u_max[0], d.u_max[1]}}};
    return s;
  }
  for (std::size_t p = 0; p < design.planes.size(); ++p) {
    const config::PlaneDesignEntry& e = design.planes[p];
    s.planes.push_back(
        {e.key, e.spec, trimOf(e), PlaneRuntime{p == 0 ? d.Kb_h : d.Kb_v, d.u_min[p], d.u_max[p]}});
  }
  return s;
}

ControllerSpec applyParameters(const ControllerSpec& base,
                               std::span<const config::SearchParameter> params,
                               std::span<const double> values) {
  ControllerSpec out = base;
  for (int pass = 0; pass < 3; ++pass)
    for (std::size_t k = 0; k < params.size(); ++k)
      if (passOf(params[k].setting) == pass) apply(out, params[k], values[k]);
  return out;
}

config::ControllerFile withSettings(config::ControllerFile file, const ControllerSpec& spec) {
  file.ccpidc = spec.ccpidc;
  config::DilqrcSettings& d = file.dilqrc;
  for (std::size_t p = 0; p < spec.planes.size() && p < d.design.planes.size(); ++p) {
    control::PlaneDesignSpec& f = d.design.planes[p].spec;
    const control::PlaneDesignSpec& v = spec.planes[p].design;
    f.Q = v.Q, f.R = v.R, f.integral = v.integral, f.q_i = v.q_i, f.observer = v.observer;
    (p == 0 ? d.Kb_h : d.Kb_v) = spec.planes[p].runtime.Kb;
  }
  return file;
}

}  // namespace tras::engine
