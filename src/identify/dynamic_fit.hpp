#pragma once
// Dynamic identification of `inteco` parameters by simulation-error minimisation with
// multiple shooting (Ceres, automatic differentiation through RK4 on the templated model):
// the free constants and rotor speed maps, one transport delay per input (integer search), the
// linearised standard errors, warnings (bounds, unidentifiable combinations) and the spread of
// re-fits on block-resampled segments (the honest uncertainty).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "identify/params.hpp"
#include "identify/series.hpp"
#include "identify/simulate.hpp"

namespace tras::identify {

/// A parameter to estimate (index into kParamKeys) with physical bounds.
struct FreeParam {
  int index = 0;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

/// Integer search range of one input's delay (samples).
struct DelayRange {
  int initial = 0, min = 0, max = 0;
};

/// Block bootstrap: `refits` re-fits, each on segments drawn with replacement in blocks of
/// about `block_s` (whole segments), warm-started at the optimum with the delays held.
struct BootstrapOptions {
  int refits = 0;      ///< 0: none
  double block_s = 0;  ///< 0: one segment per block
  int max_iterations = 30;
  std::uint64_t seed = 1;
};

/// What the fit reports while it runs (stage: "delay search", "fit", "bootstrap").
struct Progress {
  std::string stage;
  int iteration = 0;     ///< within the current solve
  double cost = 0;       ///< current cost
  double elapsed_s = 0;  ///< since fitDynamic started
  double eta_s = -1;     ///< expected remaining time, < 0 when unknown
};

struct DynamicFitOptions {
  std::vector<FreeParam> free;
  std::array<double, 4> weights{1, 1, 1, 1};  ///< per output (a_h, a_v, w_h, w_v); 0 = not fitted
  double segment_s = 5;                       ///< multiple-shooting segment length
  int substeps = 1;                           ///< RK4 steps per sample
  std::array<DelayRange, 2> delay{};          ///< u_h, u_v
  double continuity_weight = 10;
  int max_iterations = 100;
  int threads = 1;
  bool covariance = true;
  double correlation_warn = 0.95;  ///< |correlation| above this is reported
  /// Normalised information eigenvalue ratio below which a combination is unidentifiable.
  double identifiability_warn = 1e-8;
  BootstrapOptions bootstrap;
  std::function<void(const Progress&)> progress;  ///< optional, called at most every ~0.5 s
};

/// One estimate; std_error (linearised at the optimum: J^T J with each output's own residual
/// variance, as Ceres' covariance with per-output sigma) is NaN when unavailable;
/// spread is the standard deviation of the bootstrap re-fits (NaN without them).
struct Estimate {
  std::string key;
  double initial = 0, value = 0, std_error = 0, spread = 0;
  bool at_bound = false;
};

struct DynamicFitResult {
  model::IntecoParams<double> params;  ///< base parameters with the estimates applied (maps baked)
  std::array<double, kTheta> theta{};  ///< all parameters (maps as scale/offset of the base)
  Delays delay;
  std::vector<Estimate> estimates;  ///< free parameters, in options order
  Eigen::MatrixXd correlation;      ///< between the free parameters (linearised)
  std::vector<std::string> warnings;
  std::vector<std::size_t> segment_start;
  std::vector<model::State<double>> segment_x0;        ///< estimated initial states (measured axes)
  std::vector<std::array<double, 4>> y_sim;            ///< multiple-shooting simulated outputs
  std::array<double, 4> output_scale{};                ///< std of each measured output
  std::vector<std::pair<Delays, double>> delay_costs;  ///< final cost for each delay pair tried
  double initial_cost = 0, cost = 0, sigma2 = 0;
  int iterations = 0, residuals = 0;  ///< iterations summed over the delay search and final solve
  double wall_s = 0, covariance_s = 0, delay_search_s = 0, final_s = 0, bootstrap_s = 0;
  std::string termination;
  /// Bootstrap: one row per re-fit (free parameters, physical), its covariance, iterations.
  std::vector<std::vector<double>> bootstrap_samples;
  Eigen::MatrixXd bootstrap_covariance;
  int bootstrap_iterations = 0;
};

/// Fits the free parameters of `base` to `data` (inputs u_h, u_v and the measured outputs).
DynamicFitResult fitDynamic(const model::IntecoParams<double>& base, const Series& data,
                            const DynamicFitOptions& o);

/// The initial state at sample `start` that best explains the outputs of samples
/// start .. start + n (parameters fixed): least squares on the weighted outputs, started from
/// stateFromData. Used for the free runs (a short lead-in of the record).
model::State<double> estimateInitialState(const model::IntecoParams<double>& p, const Series& d,
                                          std::size_t start, std::size_t n, Delays delay,
                                          int substeps, const std::array<double, 4>& weights);

}  // namespace tras::identify
