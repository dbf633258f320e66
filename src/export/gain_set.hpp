// The in-memory gain set every export format is generated from: the runtime's gain-file content
// (runtime::GainFile — exactly what the rig loads), the closed-loop analysis on the design model,
// the safety verdict and the provenance (content hashes of the files it came from).
// Schema and variable names: src/export/SCHEMA.md.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "config/controller_file.hpp"
#include "engine/loop_analysis.hpp"
#include "engine/requirements.hpp"
#include "runtime/gain_file.hpp"

namespace tras::exporter {

/// Safety thresholds on the sampled loop on the design model (the engine's, shared with tuning
/// requirements).
using SafetyThresholds = engine::SafetyThresholds;

/// Linear analysis of one loop at export time (the engine's, on the design model).
using LoopAnalysis = engine::LoopAnalysis;

/// A file the gains came from, with its SHA-256.
struct SourceFile {
  std::string role;  ///< "controller", "design", "model", "campaign", "scenario"
  std::string path, sha256;
};

struct Provenance {
  std::string tool = "tras-workbench 0.1.0";
  std::string created_utc;  ///< ISO 8601
  std::vector<SourceFile> files;
  std::vector<std::string> plant_sources;          ///< per design block, how the plant was obtained
  std::string campaign, run_id, campaign_fnv1a64;  ///< when exported from a campaign run
};

/// The design behind one DILQRC block as the engine's builder made it (the .m / .mat write it;
/// the JSON gain file does not hold it). Plant coordinates are deviations from the block's
/// operating point (x0, u0, y0 of runtime::DilqrcBlock, absolute).
struct PlaneDesign {
  std::string name;            ///< the block's: "horizontal", "vertical" or "coupled"
  std::string plant_source;    ///< how the design plant was obtained (design file)
  Eigen::MatrixXd A, B, C, D;  ///< continuous design model (nx×nx, nx×nu, ny×nx, ny×nu)
  Eigen::MatrixXd Q, R;        ///< LQI weights on the plant state (nx×nx) and input (nu×nu)
  Eigen::MatrixXd Qi;          ///< integral weight used (nu×nu: the last block of blkdiag(Q, Qi))
  std::string integral;        ///< "paper" (Qi from Q's angle entries) | "explicit"
  Eigen::MatrixXd L;           ///< observer gain (nx×ny)
  std::string observer;        ///< "factor" | "poles" | "kalman"
  double observer_factor = 0;  ///< factor only: poles = factor × eig(A − B K)
  Eigen::VectorXcd observer_poles;  ///< poles only: the requested poles
  Eigen::MatrixXd Qn, Rn;           ///< kalman only: lqe(A, I, C, Qn, Rn)
  Eigen::MatrixXd Ad, Bd, Cd, Dd;   ///< the design model sampled by ZOH at Ts (what the engine's
                                    ///< sampled loop analysis uses)
  /// The runtime's integrator gain Γ_S (nu×nu) per saturation pattern p = 1 .. 2^nu − 1 (bit i =
  /// input i saturated), as runtime::Dilqrc tabulates it; pattern 0 is Ts·I.
  std::vector<Eigen::MatrixXd> Gamma_S;
};

struct GainSet {
  runtime::GainFile gains;          ///< controller, structure, Ts, blocks / ccpidc (schema fields)
  std::vector<PlaneDesign> design;  ///< DILQRC: per block (same order), from the builder
  std::vector<LoopAnalysis> analysis;
  SafetyThresholds thresholds;
  bool safety_passed = false;
  std::vector<std::string> violations;  ///< why it failed (empty when passed)
  Provenance provenance;
};

struct ExportOptions {
  SafetyThresholds thresholds;
  bool force = false;       ///< export despite violations (recorded in the file)
  std::string created_utc;  ///< empty: now
  /// CCPIDC only (its controller file has no design model): the model file whose hover
  /// linearisation (trim at 0, 0; ZOH at Ts) closes the loop for the stability check. Empty: from
  /// a campaign run, the first scenario's model; otherwise not checked (a violation).
  std::string ccpidc_model;
};

using engine::ccpidcClosedLoop;

/// Gains, analysis and safety verdict of a controller file (the engine's own design and
/// discretisation). Violations without `force` are an InputError listing them.
GainSet fromControllerFile(const config::ControllerFile& c, const ExportOptions& o);

/// From a controller file (.yaml) or a campaign run directory (its best_controller.yaml; the
/// campaign file copy there is hashed and the run named).
GainSet fromSource(const std::string& run_dir_or_controller, const ExportOptions& o);

}  // namespace tras::exporter
