#pragma once
// Shared by the SIL tests (C++ and C runtime): a scenario's closed loop run with a rig
// controller in place of the engine's, exactly as engine::evaluate closes it.
#include <type_traits>
#include <variant>

#include "config/scenario.hpp"
#include "engine/evaluate.hpp"
#include "sim/closed_loop.hpp"
#include "sim/integrators.hpp"

namespace tras::test {

/// The scenario's closed-loop trace with `rig` as the controller (inputs, options, initial
/// state and integrator from the scenario).
template <class Rig>
sim::ClosedLoopTrace runRig(const config::Scenario& s, Rig& rig) {
  const engine::PreparedScenario p = engine::prepare(s, true);
  sim::ClosedLoopTrace tr;
  std::visit(
      [&](const auto& m) {
        const auto& i = s.initial;
        const auto x0 = m.stateFrom(i.alpha_h, i.omega_h, i.w_h, i.alpha_v, i.omega_v, i.w_v);
        sim::FixedStepper<std::decay_t<decltype(m)>> st(m, s.integrator.method,
                                                        s.integrator.substeps);
        tr = sim::runClosedLoop(m, st, rig, p.inputs, p.options, x0);
      },
      s.model.model);
  return tr;
}

}  // namespace tras::test
