#pragma once
// Dynamic identification of `inteco` parameters by simulation-error minimisation with
// multiple shooting (Ceres, automatic differentiation through RK4 on the templated model).
#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "identify/params.hpp"
#include "identify/series.hpp"

namespace tras::identify {

/// A parameter to estimate (index into kParamKeys) with physical bounds.
struct FreeParam {
  int index = 0;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

struct DynamicFitOptions {
  std::vector<FreeParam> free;
  std::array<double, 4> weights{1, 1, 1, 1};    ///< per output (a_h, a_v, w_h, w_v); 0 = not fitted
  double segment_s = 5;                         ///< multiple-shooting segment length
  int substeps = 1;                             ///< RK4 steps per sample
  int delay = 0, delay_min = 0, delay_max = 0;  ///< start value and integer search range
  double continuity_weight = 10;
  int max_iterations = 100;
  int threads = 1;
  bool covariance = true;
  double correlation_warn = 0.95;  ///< |correlation| above this is reported
};

/// One estimate; std_error is NaN when the covariance is unavailable.
struct Estimate {
  std::string key;
  double initial = 0, value = 0, std_error = 0;
};

struct DynamicFitResult {
  model::IntecoParams<double> params;  ///< base parameters with the estimates applied
  int delay = 0;
  std::vector<Estimate> estimates;  ///< free parameters, in options order
  Eigen::MatrixXd correlation;      ///< between the free parameters
  std::vector<std::string> warnings;
  std::vector<std::size_t> segment_start;
  std::vector<model::State<double>> segment_x0;     ///< estimated initial states
  std::vector<std::array<double, 4>> y_sim;         ///< multiple-shooting simulated outputs
  std::array<double, 4> output_scale{};             ///< std of each measured output
  std::vector<std::pair<int, double>> delay_costs;  ///< final cost for each delay tried
  double initial_cost = 0, cost = 0, sigma2 = 0;
  int iterations = 0, residuals = 0;  ///< iterations summed over the delay search and final solve
  double wall_s = 0, covariance_s = 0;
  std::string termination;
};

/// Fits the free parameters of `base` to `data` (inputs u_h, u_v and the measured outputs).
DynamicFitResult fitDynamic(const model::IntecoParams<double>& base, const Series& data,
                            const DynamicFitOptions& o);

}  // namespace tras::identify
