#pragma once
// Identification configs (YAML, format tras-identify/1): data files and their mapping, the
// base model, free parameters with bounds, outputs and weights, segments, delay search,
// validation split and the static fits. Commented example: scenarios/identify/*.yaml.
#include <optional>
#include <string>
#include <vector>

#include "config/model_file.hpp"
#include "identify/dynamic_fit.hpp"
#include "identify/series.hpp"
#include "identify/static_fit.hpp"

namespace tras::identify {

struct DataSpec {
  std::string file;  ///< resolved path
  Mapping mapping;
  double from_s = -1e300, to_s = 1e300;  ///< time window (s), inclusive
};

struct IdentifyConfig {
  std::string file, name, description;
  std::string model_file;  ///< the base model (initial values, fixed parameters)
  config::LoadedModel model;
  bool dynamic = false;
  DataSpec estimation;
  std::optional<DataSpec> validation;
  double validation_split = 0;  ///< > 0: the last fraction of the estimation data validates
  ReadOptions read;
  DynamicFitOptions fit;
  int k_step = 100, k_step_stride = 5;            ///< k-step-ahead fit (samples) and start stride
  std::vector<double> horizons_s{0.1, 0.5, 1.0};  ///< k-step CSV and fit table horizons (s)
  double lead_in_s = 1.0;  ///< free runs start from a state fitted to this lead-in (s)
  bool has_static = false;
  std::string static_tail, static_main;  ///< resolved table paths (control, speed_rpm, thrust_N)
  std::string static_paper;  ///< model file with the paper's polynomials (Eqs. 4, 5, 9, 10)
  StaticFitOptions static_opt;
  bool static_in_model = false;  ///< use the fitted polynomials in the written model file
};

/// Reads and validates a config; defects are InputErrors naming file and key.
IdentifyConfig loadIdentifyConfig(const std::string& file);

}  // namespace tras::identify
