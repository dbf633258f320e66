#pragma once
// Linear analysis of a built controller's loops on its design model: closed-loop eigenvalues
// (continuous Eq. 28 and the sampled loop the runtime executes), spectral radius and, per plane,
// the margins with the loop broken at the plant input. Export's safety checks read these.
#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "config/model_file.hpp"
#include "engine/controller.hpp"

namespace tras::engine {

/// Linear analysis of one loop (a plane, or the coupled loop).
struct LoopAnalysis {
  std::string name;
  std::vector<std::complex<double>> eig_continuous;  ///< Eq. 28 closed loop (s-plane)
  std::vector<std::complex<double>> eig_sampled;     ///< the sampled loop (z-plane)
  double spectral_radius = 0;
  bool has_margins = false;  ///< false for the coupled (MIMO) loop
  double gain_margin_db = 0, gm_frequency = 0, phase_margin_deg = 0, pm_frequency = 0;  ///< sampled
  double gain_margin_db_continuous = 0, phase_margin_deg_continuous = 0;
};

/// One entry per plane (horizontal, vertical) or one "coupled"; empty for a CCPIDC.
std::vector<LoopAnalysis> analyzeLoops(const BuiltController& b);
/// Only what the safety check reads (sampled eigenvalues, spectral radius, sampled margins; the
/// same numbers as analyzeLoops), for the plane named `only` ("" = all): tuning's requirements.
std::vector<LoopAnalysis> analyzeSampledLoops(const BuiltController& b,
                                              const std::string& only = "");

/// The sampled CCPIDC loop as runtime::Ccpidc executes it unsaturated, with r = 0, on the
/// discrete plant (Ad, Bd, C the two angle rows): z[k+1] = M z[k], z = [x; I (2); D (4, in the
/// order h_to_uh, v_to_uv, h_to_uv, v_to_uh); x_prev (2)] (deviations from the trim).
Eigen::MatrixXd ccpidcClosedLoop(const runtime::CcpidcGains& g, const Eigen::MatrixXd& Ad,
                                 const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& C);

/// The CCPIDC on the model's hover linearisation (trim at 0, 0; plant ZOH at Ts): eigenvalues
/// and spectral radius of ccpidcClosedLoop ("ccpidc"). No hover trim: tras::ModelError.
LoopAnalysis analyzeCcpidc(const runtime::CcpidcGains& g, const config::AnyModel& m);

}  // namespace tras::engine
