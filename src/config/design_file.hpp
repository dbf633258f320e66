#pragma once
// Design files (YAML, format tras-design/1): per plane (horizontal and/or vertical) the plant
// (the paper's printed model, a model file to be linearised at a trim point, or explicit
// A, B, C, D), the weights Q, R, the integral convention, the observer and the sample time. The
// commented examples are scenarios/designs/*.yaml. Instead of the planes, a `coupled:` section
// designs both planes at once on the full 6-state model at a trim point (control/coupled.hpp).
// Every defect is an InputError naming file and key.
//
// Files ⇄ values only: a model plant is read (the model file parsed) but not trimmed or
// linearised here; engine::resolveDesign does that numerics and fills A, B, C, D and the
// operating point. Printed and explicit plants are complete after loading.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/model_file.hpp"

#include "control/closed_loop.hpp"
#include "control/coupled.hpp"
#include "model/types.hpp"

namespace tras::config {

/// Where a design model comes from, as the file says it.
struct PlantSource {
  enum class Kind { Printed, Model, Explicit } kind = Kind::Explicit;
  std::string printed;                       ///< Printed: "eq11" | "eq12"
  std::string model_ref;                     ///< Model: the path as written (relative to the file)
  std::string model_file;                    ///< Model: resolved path
  std::shared_ptr<const LoadedModel> model;  ///< Model: the parsed model file
  std::array<double, 2> trim{0, 0};          ///< Model: trim angles [alpha_h, alpha_v] (rad)
  bool speed = false;                        ///< Model: rotor speed(s) measured too
  std::string file, trim_key;                ///< Model: where `trim` stands (for messages)
  int trim_line = 0;
};

struct PlaneDesignEntry {
  model::Plane plane = model::Plane::Horizontal;
  std::string key;           ///< "horizontal" or "vertical" (the key in the file)
  std::string plant_source;  ///< e.g. "printed eq11", "model inteco.yaml trim [0, 0]", "explicit"
  PlantSource plant;
  /// Q, R, integral, observer, Ts as read; A, B, C, D set for printed and explicit plants and by
  /// engine::resolveDesign for model plants (empty until then).
  control::PlaneDesignSpec spec;
  // The operating point of the design model (zeros for printed and explicit plants): the
  // plane's state, the input that holds it and the outputs there, for the runtime offsets.
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(3);
  double u0 = 0;
  Eigen::VectorXd y0;  ///< empty = zeros
};

/// The `coupled:` section: the whole plant at a trim point, for the runtime offsets.
struct CoupledDesignEntry {
  std::string plant_source;  ///< e.g. "model ../models/inteco.yaml (inteco) trim [0, 0], ..."
  PlantSource plant;         ///< always a model plant
  control::CoupledDesignSpec spec;                ///< A, B, C empty until engine::resolveDesign
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(6);  ///< trim state (absolute)
  Eigen::Vector2d u0 = Eigen::Vector2d::Zero();   ///< trim inputs
  Eigen::VectorXd y0;                             ///< measured outputs at the trim (p)
};

struct DesignFile {
  std::string file;
  std::string name;  ///< `name:` or the file's stem
  std::string description;
  std::vector<PlaneDesignEntry> planes;  ///< horizontal first; empty when coupled
  std::optional<CoupledDesignEntry> coupled;
};

/// Reads and validates a design file (sizes, finiteness, definiteness, conjugate poles, ...).
DesignFile loadDesignFile(const std::string& file);
/// Same from YAML text; `file` names it in messages and anchors relative model paths.
DesignFile loadDesignString(const std::string& text, const std::string& file);

/// The design file's YAML (tras-design/1) for `d`, headed by `comment`: plants as their sources
/// (model paths absolute, or relative to the folder `relative_to` when given: the folder the file
/// is written to, so a run folder moves with its repository), weights and observers from the
/// values; loads back to the same values.
std::string designFileYaml(const DesignFile& d, const std::string& comment,
                           const std::filesystem::path& relative_to = {});

}  // namespace tras::config
