#pragma once
// Uncertainty files (tras-uncertainty/1): the spread of an identified model's parameters, written
// by `tras identify` next to model.yaml; the file a campaign samples plant models from.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "config/model_file.hpp"

namespace tras::config {

/// The file's values. A parameter is a model-file key of the nominal model (e.g. J_v) or a map of
/// a rotor characteristic's speed axis relative to the nominal one, w' = scale w + offset:
/// `tail.speed_scale`, `tail.speed_offset`, `main.speed_scale`, `main.speed_offset` (rpm),
/// nominal 1 and 0 (model::Characteristic::mappedSpeed).
struct UncertaintyFile {
  std::string model;        ///< nominal model file as written (relative to this file)
  std::string model_path;   ///< `model` resolved against this file's folder (set by the reader)
  std::string method;       ///< how the spread was estimated, e.g. "block-bootstrap"
  std::string description;  ///< free text (optional)
  std::vector<std::string> parameters;
  std::vector<double> nominal;               ///< the nominal model's values, in parameter order
  Eigen::MatrixXd covariance;                ///< symmetric positive semi-definite, parameter order
  std::vector<std::vector<double>> samples;  ///< one row per re-fit (optional)
};

/// Reads and validates an uncertainty file and checks it against its nominal model file (names,
/// nominal values); every defect is an InputError naming file, key and line.
UncertaintyFile loadUncertaintyFile(const std::string& file);
/// Same, from YAML text; `file` names it in messages and anchors the relative model path.
UncertaintyFile loadUncertaintyString(const std::string& text, const std::string& file);

/// True for a rotor speed-map parameter name (tail/main.speed_scale/offset), not a model key.
bool isSpeedMap(const std::string& name);

/// The YAML text of `u` (numbers with 17 significant digits: it loads back to the same values).
std::string uncertaintyFileYaml(const UncertaintyFile& u);

/// `nominal` with the parameters of `u` set to `values` (parameter order): model keys set,
/// characteristic maps applied (scale before offset). InputError for a scale <= 0.
AnyModel sampledModel(const AnyModel& nominal, const UncertaintyFile& u,
                      const std::vector<double>& values);

}  // namespace tras::config
