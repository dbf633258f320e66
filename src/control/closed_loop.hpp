// Per-plane DILQRC design (paper §§3, 5, 7): LQR with integral action on the angle, a full-state
// observer, the Eq. 28 closed loop (continuous and sampled), the loop broken at the plant input,
// and its linear analysis (damping, margins, bandwidth, step metrics).
//
// Conventions (paper): x_a' = r − y_angle, u = −K x̂ + K_e x_a, x̂' = A x̂ + B u + L (y − C x̂).
// Closed-loop state [x; x_a; x̂], input r, output the angle y_1 = C(0, :) x.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "control/analysis.hpp"
#include "control/c2d.hpp"
#include "control/design_error.hpp"
#include "control/lqr.hpp"

namespace tras::control {

/// How the observer gain L is chosen.
struct ObserverSpec {
  enum class Kind {
    Factor,  ///< poles = factor × eig(A − B K): the eigenvalues of the plant part of the
             ///< state-feedback loop (K the state block of the LQI gain), as the paper implies
             ///< ("observer poles ... times faster than the controller poles"; horizontal 5,
             ///< vertical 0.25). The integrator pole of the augmented loop is not scaled.
    Poles,   ///< Explicit poles (n values, complex ones in conjugate pairs).
    Kalman,  ///< Steady-state Kalman gain lqe(A, I, C, Qn, Rn).
  };
  Kind kind = Kind::Factor;
  double factor = 5.0;
  Eigen::VectorXcd poles;
  Eigen::MatrixXd Qn, Rn;
};

/// One plane's design problem. The plant has one input; C's first row is the angle (the
/// integrated output), an optional second row the rotor speed (used by the observer only).
/// D must be zero (the TRAS outputs have no feedthrough).
struct PlaneDesignSpec {
  std::string plane = "plane";  ///< Names the plane in error messages ("horizontal", ...).
  Eigen::MatrixXd A, B, C, D;
  Eigen::MatrixXd Q;  ///< n x n plant-state weight.
  double R = 1.0;     ///< Input weight (> 0).
  IntegralWeight integral = IntegralWeight::Paper;
  double q_i = 0.0;  ///< Integrator weight for IntegralWeight::Explicit.
  ObserverSpec observer;
  double Ts = 0.01;  ///< Sample time of the sampled loop [s].
};

/// A linear model; Ts = 0 continuous, Ts > 0 discrete.
using LinearModel = DiscreteStateSpace;

/// Design result.
struct PlaneDesign {
  PlaneDesignSpec spec;
  Eigen::MatrixXd Q_aug;            ///< blkdiag(Q, q_i).
  Eigen::MatrixXd K;                ///< State gain (1 x n).
  double Ke = 0.0;                  ///< Integral gain, paper sign.
  Eigen::MatrixXd K_aug;            ///< [K, −K_e] (MATLAB lqi convention).
  Eigen::MatrixXd L;                ///< Observer gain (n x p).
  Eigen::VectorXcd lqi_poles;       ///< eig(A_aug − B_aug K_aug).
  Eigen::VectorXcd plant_poles;     ///< eig(A − B K) (what the observer factor scales).
  Eigen::VectorXcd observer_poles;  ///< eig(A − L C).
  LinearModel closed_loop;          ///< Eq. 28, r → y_1, continuous.
  LinearModel sampled;              ///< Eq. 28 sampled at Ts (see sampledClosedLoop).
  LinearModel loop;                 ///< Loop broken at the plant input (continuous).
  LinearModel sampled_loop;         ///< Same for the sampled controller.
};

/// What designPlane computes: everything, or the gains only (K, K_e, L and the poles, what a
/// tuning run simulates; closed_loop, sampled, loop and sampled_loop left empty). The gains, and
/// which spec fails with which message, are the same bits either way.
enum class DesignParts { All, Gains };

/// Designs one plane: K, K_e by lqi on (A, B, C(0,:)) with augmentedQ(Q, integral, q_i), then L,
/// then the loops. Every failure (bad sizes, R ≤ 0, unstabilisable, unobservable, ...) is a
/// DesignError whose message starts with "<plane> plane: ".
PlaneDesign designPlane(const PlaneDesignSpec& spec, DesignParts parts = DesignParts::All);

/// Eq. 28: [[A, B K_e, −B K], [−C1, 0, 0], [L C, B K_e, A − L C − B K]], B = [0; 1; 0],
/// C = [C1, 0, 0] (C1 the angle row).
LinearModel closedLoop(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                       const Eigen::MatrixXd& K, double Ke, const Eigen::MatrixXd& L);

/// The sampled controller on the sampled plant (emulation of the continuous design):
/// plant by ZOH (Ad, Bd); integrator by forward Euler x_a[k+1] = x_a[k] + Ts (r[k] − y1[k]) (as
/// MATLAB lqi documents for discrete plants); observer x̂' = (A − LC) x̂ + B u + L y discretised
/// by ZOH with inputs [u; y] held over the sample (Φ, Γu, Γy); u[k] = −K x̂[k] + K_e x_a[k].
/// State [x; x_a; x̂], input r, output y1.
LinearModel sampledClosedLoop(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                              const Eigen::MatrixXd& C, const Eigen::MatrixXd& K, double Ke,
                              const Eigen::MatrixXd& L, double Ts);

/// Loop transfer at the plant input (for margin, negative feedback): input v injected as the
/// plant input, output −u (the controller output with the loop open; the observer is fed the
/// controller's own u, r = 0). Closing v = −(output) gives Eq. 28.
/// State [x; x_a; x̂]: [[A, 0, 0], [−C1, 0, 0], [L C, B K_e, A − L C − B K]], B = [B; 0; 0],
/// C = [0, −K_e, K]. Ts > 0: the sampled counterpart (plant ZOH, controller as sampledClosedLoop).
LinearModel loopAtPlantInput(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& C, const Eigen::MatrixXd& K, double Ke,
                             const Eigen::MatrixXd& L, double Ts = 0.0);

/// Linear analysis of a design.
struct PlaneAnalysis {
  std::vector<DampInfo> damp;          ///< Closed-loop eigenvalues (continuous).
  std::vector<DampInfo> damp_sampled;  ///< Sampled closed loop (z-plane, wn/zeta via log z/Ts).
  bool stable = false;                 ///< All continuous closed-loop eigenvalues in Re < 0.
  double spectral_radius = 0.0;        ///< max |z| of the sampled closed loop.
  bool sampled_stable = false;         ///< spectral_radius < 1.
  Margins margins;                     ///< Loop at the plant input (continuous).
  Margins margins_sampled;             ///< Sampled loop at the plant input.
  Margins margins_state_feedback;      ///< LQ loop K_aug (sI − A_aug)⁻¹ B_aug (full state).
  double bandwidth = 0.0;              ///< −3 dB bandwidth r → y1 [rad/s].
  StepInfo step;                       ///< stepinfo of r → y1.
};

PlaneAnalysis analyzePlane(const PlaneDesign& d);

}  // namespace tras::control
