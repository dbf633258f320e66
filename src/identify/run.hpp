#pragma once
// One identification run from a config: read and check the data, static and dynamic fits,
// and the outputs (model.yaml, identification.json, fit/residual CSVs, replay files, inputs/,
// manifest.json); the report renders identification.json.
#include <ostream>
#include <string>

#include "identify/identify_config.hpp"
#include "model/inteco.hpp"

namespace tras::identify {

/// Runs the identification and writes results to `out_dir`; progress lines go to `log`.
/// Returns the path of the written model file.
std::string runIdentify(const IdentifyConfig& c, const std::string& out_dir, std::ostream& log);

}  // namespace tras::identify
