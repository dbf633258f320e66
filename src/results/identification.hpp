#pragma once
// identification.json (tras-identification/1): what `tras identify` found — static fits of the
// rotor characteristics (with the paper's polynomials beside), the dynamic fit's estimates,
// delay search, costs and fit percentages. The report renders it; fit_*.csv, static_fit.csv
// and replay_inputs.csv hold the samples (names.hpp).
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tras::results {

struct StaticFitRecord {
  std::string name;  ///< "<rotor> control_to_speed" ...
  int degree = 0;
  std::vector<double> coefficients;  ///< highest power first
  double rms = 0, max_error = 0;
  bool monotone = false;
  std::string paper_equation;  ///< "" when the paper has no such polynomial
  std::vector<double> paper_coefficients;
  double paper_rms = 0, paper_max_error = 0;
};

struct ParameterEstimate {
  std::string key, unit;
  double initial = 0, value = 0, std_error = 0, lower = 0, upper = 0;  ///< NaN: none
  double spread = std::nan("");  ///< std of the bootstrap re-fits (NaN: none)
  bool at_bound = false;
};

struct OutputFit {
  std::string output;                                    ///< one of kOutputNames
  double estimation_pct = 0, k_step_estimation_pct = 0;  ///< multiple shooting; k_step samples
  double validation_pct = 0, k_step_validation_pct = 0;  ///< NaN without validation data
  double estimation_free_pct = std::nan("");             ///< free run from the lead-in state
  std::vector<double> horizon_pct;  ///< k-step fit per DynamicRecord::horizons_s
};

/// One delay pair tried by the search, with its final cost.
struct DelayTrial {
  int h = 0, v = 0;
  double cost = 0;
  bool operator==(const DelayTrial&) const = default;
};

struct DynamicRecord {
  std::vector<ParameterEstimate> estimates;
  int delay_h = 0, delay_v = 0;  ///< transport delay of u_h and u_v (samples)
  std::vector<DelayTrial> delay_search;
  std::vector<std::vector<double>> correlation;
  std::vector<std::string> warnings, data_warnings;
  std::vector<std::string> data_alignment;  ///< what aligning per-signal time vectors cut
  double cost_initial = 0, cost_final = 0, sigma2 = 0;
  std::size_t residuals = 0, segments = 0, samples_estimation = 0, samples_validation = 0;
  int iterations = 0, k_step = 0;
  std::string termination, estimation_file;
  double Ts = 0, segment_s = 0, wall_s = 0, covariance_s = 0;
  double delay_search_s = 0, final_s = 0, bootstrap_s = 0;
  double lead_in_s = 0;            ///< free runs start from a state fitted to this lead-in
  std::vector<double> horizons_s;  ///< k-step horizons of OutputFit::horizon_pct
  std::string horizons_data;       ///< "validation" or "estimation"
  int bootstrap_refits = 0;
  std::string uncertainty_file;  ///< "" when none was written
  std::vector<OutputFit> fit;
};

struct IdentificationRecord {
  std::string config, name, description, base_model, model_file;
  bool has_static = false;
  int static_degree = 0;
  bool static_monotone = false, static_in_model = false;
  std::string static_loss;
  std::vector<StaticFitRecord> static_fits;
  std::optional<DynamicRecord> dynamic;
  std::vector<std::string> warnings;
  double static_s = 0, total_s = 0;  ///< wall times
};

/// dir/identification.json.
void writeIdentification(const std::filesystem::path& dir, const IdentificationRecord& r);
/// InputError naming the file and key on a defect.
IdentificationRecord readIdentification(const std::filesystem::path& dir);

}  // namespace tras::results
