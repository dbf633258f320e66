#pragma once
// Model files (YAML, with units): which plant (`paper` or `inteco`), its constants, rotor
// characteristics and limits. The commented examples are scenarios/models/*.yaml.
#include <string>
#include <variant>
#include <vector>

#include "model/inteco.hpp"
#include "model/paper.hpp"

namespace tras::config {

using AnyModel = std::variant<model::PaperModel<double>, model::IntecoModel<double>>;

struct LoadedModel {
  std::string file;         ///< path it was read from
  std::string description;  ///< free text from the file
  AnyModel model;
  std::vector<std::string> notes;  ///< how each characteristic was built (for `model show`)
  const char* kind() const;        ///< "paper" or "inteco"
};

/// One scalar parameter of a model file: key, unit, description.
struct ParamInfo {
  const char* key;
  const char* unit;
  const char* description;
  bool optional = false;  ///< may be absent from a file (then the model's default, 0)
};
/// The parameters a model kind expects, in file order.
const std::vector<ParamInfo>& parameterInfo(const std::string& kind);
/// Current value of a named parameter.
double parameterValue(const AnyModel& m, const std::string& key);
/// Sets a named parameter (an InputError for a key the model kind does not have).
void setParameterValue(AnyModel& m, const std::string& key, double value);

/// Reads and validates a model file; every defect is an InputError naming file and key.
LoadedModel loadModelFile(const std::string& file);
/// Same, from YAML text (`file` names it in messages and anchors relative table paths).
LoadedModel loadModelString(const std::string& text, const std::string& file);

/// An `inteco` model file (tras-model/1) holding `p`: every parameter with its unit, the
/// characteristics inline (tables or polynomials), the limits; loads back to the same values.
std::string modelFileYaml(const model::IntecoParams<double>& p, const std::string& description);

}  // namespace tras::config
