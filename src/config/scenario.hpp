#pragma once
// Scenario files (YAML): a plant (model file, integrator), sample time, duration, initial
// state, and either open-loop input signals (`input:`) or a closed-loop experiment
// (`reference:` per plane, disturbances, measurement noise, quantisation, actuator limits,
// transport delay, failure limits, metric settings). Commented examples: scenarios/*.yaml.
#include <string>

#include "config/model_file.hpp"
#include "sim/closed_loop.hpp"
#include "sim/noise.hpp"
#include "sim/open_loop.hpp"
#include "sim/signal.hpp"

namespace tras::config {

/// Initial condition in physical units (converted to each model's states).
struct InitialState {
  double alpha_h = 0, alpha_v = 0;  ///< rad
  double omega_h = 0, omega_v = 0;  ///< angular rates, rad/s
  double w_h = 0, w_v = 0;          ///< rotor speeds, rpm
};

/// A step or pulse added to one plane's actuator command (input) or measured angle (output).
struct Disturbance {
  enum class Kind { Input, Output } kind = Kind::Output;
  model::Plane plane = model::Plane::Horizontal;
  double time = 0, amplitude = 0;
  double width = 0;  ///< 0: a step from `time` on; > 0: a pulse of that width (s)
};

/// The closed-loop part of a scenario.
struct ClosedLoopPart {
  sim::Signal r_h, r_v;  ///< references (rad)
  std::vector<Disturbance> disturbances;
  sim::NoiseSpec noise_h, noise_v;     ///< measurement noise on the angles
  double encoder_counts_per_turn = 0;  ///< 0: no angle quantisation (the rig: 4096)
  double rpm_step = 0;                 ///< 0: no tachometer quantisation
  sim::Pair u_min{-1, -1}, u_max{1, 1};
  int delay_samples = 0;
  bool fail_at_end_stop = true;
  double max_rotor_rpm = 12000;
  double settling_band = 0.05;           ///< the paper: 5 %
  bool settling_measured_final = false;  ///< false: band around the reference (default)
};

struct Scenario {
  std::string file, name, description;
  std::string model_file;  ///< resolved path of the model file
  LoadedModel model;
  sim::IntegratorSpec integrator;
  double Ts = 0.01, duration = 0;
  InitialState initial;
  bool open_loop = true;
  sim::Signal u_h, u_v;   ///< open loop: the inputs
  ClosedLoopPart closed;  ///< closed loop (open_loop == false)
  /// Number of sample steps N = duration / Ts.
  int steps() const;
};
using OpenLoopScenario = Scenario;

/// Reads and validates a scenario; defects are InputErrors naming file and key.
Scenario loadScenario(const std::string& file);
/// Same, and refuses a closed-loop scenario.
Scenario loadOpenLoopScenario(const std::string& file);

}  // namespace tras::config
