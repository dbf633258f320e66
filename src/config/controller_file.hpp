#pragma once
// Controller files (YAML, format tras-controller/1): which controller runs in the loop and its
// settings. `dilqrc` points to a design file (per-plane or coupled plant, Q, R, integral
// convention, observer, Ts) and adds the runtime settings (back-calculation gain, saturation);
// `ccpidc` holds the four PID gains of the cross-coupled PID. Commented examples:
// scenarios/controllers/.
#include <string>

#include "config/design_file.hpp"
#include "runtime/ccpidc.hpp"

namespace tras::config {

struct DilqrcSettings {
  std::string design_file;  ///< resolved path
  DesignFile design;
  double Kb_h = 1.0, Kb_v = 1.0;  ///< back-calculation gains (paper: 1; coupled: equal)
  double u_min[2] = {-1, -1}, u_max[2] = {1, 1};  ///< saturation (paper +-1; book harness
                                                  ///< u_h +-0.8, u_v [-0.5, 1])
};

struct ControllerFile {
  std::string file, name, description;
  enum class Kind { Dilqrc, Ccpidc } kind = Kind::Dilqrc;
  double Ts = 0.01;
  DilqrcSettings dilqrc;
  runtime::CcpidcGains ccpidc;
};

/// Reads and validates a controller file; defects are InputErrors naming file and key.
ControllerFile loadControllerFile(const std::string& file);

/// The controller file's YAML (tras-controller/1) for `c`, its design referred to as
/// `design_ref` (DILQRC); loads back to the same values.
std::string controllerFileYaml(const ControllerFile& c, const std::string& design_ref,
                               const std::string& comment);
/// Writes `c` at `path` and, for a DILQRC, its design next to it as `design_name`
/// (designFileYaml). A failed write is an InputError naming the file.
void writeControllerFile(const ControllerFile& c, const std::string& path,
                         const std::string& design_name = "best_design.yaml");

}  // namespace tras::config
