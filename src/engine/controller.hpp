#pragma once
// The one controller builder: a controller spec → the designs of each plane or of the coupled
// loop (control/), the runtime gains (engine/gains), the loop controller the engine simulates
// (sim/controllers, wrapping the runtime step) and, on request, the same gains as the runtime's
// gain-file blocks (what export writes). simulate, tune, assessment and export all call it, so
// what is exported is what the engine simulates by construction.
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "config/controller_file.hpp"
#include "control/closed_loop.hpp"
#include "control/coupled.hpp"
#include "engine/controller_spec.hpp"
#include "runtime/gain_file.hpp"
#include "sim/controllers.hpp"

namespace tras::engine {

using AnyController =
    std::variant<sim::DecoupledDilqrc<1, 1>, sim::DecoupledDilqrc<1, 2>, sim::DecoupledDilqrc<2, 1>,
                 sim::DecoupledDilqrc<2, 2>, sim::CoupledDilqrc<2>, sim::CoupledDilqrc<4>,
                 sim::CcpidcController>;

class SharedDesigns;

struct BuiltController {
  AnyController controller;
  std::vector<control::PlaneDesign> designs;      ///< DILQRC: horizontal, vertical; else empty
  std::optional<control::CoupledDesign> coupled;  ///< coupled DILQRC only
  std::vector<runtime::DilqrcBlock> blocks;       ///< with_blocks: the gains `controller` runs
};

/// A spec that cannot be built: `key` is the plane ("horizontal", "vertical", "coupled") whose
/// design has no solution, or "design" for a spec of unsupported shape.
class BuildError : public std::runtime_error {
 public:
  BuildError(std::string key, const std::string& what)
      : std::runtime_error(what), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// Designs and builds; throws BuildError. The CCPIDC gains are taken as they are. A plane
/// `shared` holds (engine/shared_designs.hpp) is copied from there instead of designed again.
/// parts = Gains (a tuning run: the controller only): the planes designed without their loops
/// (control::DesignParts), a shared plane not copied into `designs`; the controller is the same.
BuiltController buildController(const ControllerSpec& s, bool with_blocks = false,
                                const SharedDesigns* shared = nullptr,
                                control::DesignParts parts = control::DesignParts::All);
/// Same for a controller file; a BuildError becomes an InputError naming the design file and
/// the plane (or the controller file for an unsupported shape).
BuiltController buildController(const config::ControllerFile& c, bool with_blocks = false);

}  // namespace tras::engine
