#pragma once
// The controller as a value: what the builder (engine/controller.hpp) needs and a tuner changes —
// per plane (or coupled) the design spec, the design model's operating point and the runtime
// settings; or the CCPIDC gains. No file paths, names or descriptions: those stay with the file's
// record (config::ControllerFile), so a candidate is a small copy.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "config/campaign_file.hpp"
#include "config/controller_file.hpp"
#include "control/closed_loop.hpp"
#include "control/coupled.hpp"
#include "engine/gains.hpp"
#include "runtime/ccpidc.hpp"

namespace tras::engine {

struct PlaneSpec {
  std::string key;  ///< "horizontal" or "vertical" (names the plane in messages and gain files)
  control::PlaneDesignSpec design;
  PlaneTrim trim;
  PlaneRuntime runtime;
};

struct CoupledSpec {
  control::CoupledDesignSpec design;
  CoupledTrim trim;
  CoupledRuntime runtime;
};

struct ControllerSpec {
  using Kind = config::ControllerFile::Kind;
  Kind kind = Kind::Dilqrc;
  double Ts = 0.01;
  std::vector<PlaneSpec> planes;       ///< decoupled DILQRC: horizontal, vertical
  std::optional<CoupledSpec> coupled;  ///< coupled DILQRC
  runtime::CcpidcGains ccpidc;         ///< CCPIDC
};

/// The value of a controller file (its paths and texts left behind).
ControllerSpec controllerSpec(const config::ControllerFile& c);

/// A copy of `base` with the physical `values` of the search parameters `params` applied. Direct
/// settings first (Q11..Kb, q_i, PID gains), then log10_Q11_over_R (Q11 = 10^v·R), then
/// qi_over_Q11 (explicit q_i = v·Q11).
ControllerSpec applyParameters(const ControllerSpec& base,
                               std::span<const config::SearchParameter> params,
                               std::span<const double> values);

/// The tuned values written back into the file's record (for best_controller.yaml): every
/// tunable setting of `spec` replaces the one in `file`.
config::ControllerFile withSettings(config::ControllerFile file, const ControllerSpec& spec);

}  // namespace tras::engine
