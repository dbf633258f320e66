// Step, tracking and control-effort metrics of one plane, on uniformly sampled signals.
//
// Every definition lives here, in one place. Notation: samples k with time t_k, uniform sample
// time Ts = t_1 − t_0; reference r, output y, error e = r − y, unsaturated control u, saturated
// (applied) control ū. A window [t_a, t_b) holds the samples with t_a ≤ t_k < t_b (up to 1e-9·Ts).
//
// STEP. A step starts at t0 from the initial value y_init towards the reference value y_ref =
// y_init + A. It is given (StepSpec) or detected: the first sample k of the window with
// |r_k − r_{k−1}| > edge_tol gives t0 = t_k, y_init = r_{k−1}, A = r_k − r_{k−1} (the tracking
// view: the output is assumed to sit on the previous reference; Options::y_init_from_output takes
// y(t0) instead). With no jump in the window but r ≠ y at its first sample, the window opens on a
// pending step: t0 = t_a, y_init = y(t_a), y_ref = r(t_a). The step range runs from t0 to the next
// jump of r (a given step: to the window's end); all step times are measured from t0. D = t of the
// range's last sample + Ts − t0 is the penalty value of a time that never happens. If |Δ| (below)
// is ~0 there is nothing to measure: RT = ST = D, OV = undershoot = 0, risen = settled = false.
//
// FINAL VALUE y_final, by Settling convention (the band, rise levels and percentages use
// Δ = y_final − y_init):
//  - Reference: y_final = y_ref. The tracking view (what the paper's hardware metrics most likely
//    use: settling into 5 % around the set point).
//  - MeasuredFinal: y_final = the measured final value of y (last sample of the step range, or
//    with FinalValue::TailMean the mean over the tail). This is the data view of both
//    python-control's step_info and MATLAB's stepinfo(y, t, yfinal, yinit). The two coincide in
//    definition for y_init = 0, which is why they are not two conventions here; the differences:
//    python-control's band is SettlingTimeThreshold·|y_final| (it assumes y_init = 0), MATLAB's
//    current documentation uses SettlingTimeThreshold·|y_final − y_init| (as here; MATLAB's older
//    pages, and tras::control::stepinfo, use the fraction of the peak error instead), and
//    python-control reports the sample after the last out-of-band sample, where this code
//    interpolates (differences ≤ Ts).
//
// RISE TIME RT = t_hi − t_lo, the first times y crosses y_init + rise_low·Δ and then
// y_init + rise_high·Δ (defaults 10 % / 90 %), linear interpolation between samples. Never
// reaches rise_high: risen = false, RT = D.
// SETTLING TIME ST: the band is settling_band·|Δ| (paper 5 %, MATLAB 2 %); ST is the time after
// which |y − y_final| ≤ band holds up to the end of the step range, interpolated where y crosses
// the band's edge. settled = false, ST = D if the last sample is out of band or the band was
// entered less than settle_hold·D before the end (a response that only touches the band at the
// end has not shown that it stays there); ST = 0 if y never leaves the band.
// OVERSHOOT OV = 100·max(0, max_k s·(y_k − y_final))/|Δ| %, s = sign Δ (0 if never exceeded).
// UNDERSHOOT = 100·max(0, max_k −s·(y_k − y_init))/|Δ| % (motion against the step direction).
// PEAK = y_k at the largest s·(y_k − y_init), PEAK TIME its first sample time (no refinement).
// STEADY-STATE ERROR = mean of r − y over the tail: the last tail_fraction of the step range.
//
// INTEGRALS over the whole window, by the rectangle rule on the samples (what a discrete
// Simulink integrator at Ts accumulates): IAE = Ts·Σ|e_k|, ISE = Ts·Σe_k², ITAE =
// Ts·Σ(t_k − t_a)|e_k|, IAC = Ts·Σ|c_k|, TV = Σ|c_{k+1} − c_k| over consecutive samples both in
// the window (paper Eq. 37; a sum, no Ts), where c = ū by default (the signal the plant receives;
// Options::control = Unsaturated uses u). u_max = max|u|, u_sat_max = max|ū|, sat_fraction =
// share of window samples with |ū_k − u_k| > sat_tol. Without control signals these are 0.
//
// VALIDITY. valid = false with a reason in `failure` for: sizes that differ, fewer than two
// samples in the window, a non-uniform or non-increasing t, a non-finite sample in the window, or
// options out of range. Every numeric field is then 0 (never NaN); cost() scores it finitely.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tras::metrics {

/// The sampled signals of one plane. u and u_sat may both be empty (no control metrics); if only
/// one is given, it stands for both.
struct Signals {
  std::span<const double> t, r, y, u, u_sat;
};

/// [t_begin, t_end); the default is the whole record.
struct Window {
  double t_begin = -std::numeric_limits<double>::infinity();
  double t_end = std::numeric_limits<double>::infinity();
};

/// A step given explicitly: from y_init at t0 by amplitude (y_ref = y_init + amplitude).
struct StepSpec {
  double t0 = 0.0;
  double y_init = 0.0;
  double amplitude = 0.0;
};

enum class Settling { Reference, MeasuredFinal };
enum class FinalValue { LastSample, TailMean };
enum class Control { Saturated, Unsaturated };

struct Options {
  Settling settling = Settling::Reference;
  FinalValue final_value = FinalValue::LastSample;  ///< For Settling::MeasuredFinal.
  double settling_band = 0.05;  ///< Fraction of |Δ| (paper 5 %; MATLAB default 0.02).
  double rise_low = 0.1;        ///< Rise-time levels, fractions of Δ.
  double rise_high = 0.9;
  double tail_fraction = 0.1;            ///< Tail of the step range: steady-state error, TailMean.
  double settle_hold = 0.05;             ///< Minimal time in band before the end, fraction of D.
  double edge_tol = 1e-9;                ///< Jump of r that counts as a step (absolute).
  double sat_tol = 1e-12;                ///< |ū − u| above this counts as saturated.
  bool y_init_from_output = false;       ///< Detected steps: y_init = y(t0), not r before the jump.
  Control control = Control::Saturated;  ///< Signal of IAC and TV.
};

/// Metrics of one plane over one window (definitions above). Times in s from t0, percentages in %.
struct PlaneMetrics {
  bool valid = false;
  std::string failure;    ///< Why not valid; empty when valid.
  bool has_step = false;  ///< A step was given or found (step fields are 0 otherwise).
  bool risen = false;
  bool settled = false;
  // The step.
  double t0 = 0.0, y_init = 0.0, y_ref = 0.0, y_final = 0.0, duration = 0.0;  ///< duration = D.
  // Step response.
  double rise_time = 0.0, settling_time = 0.0, overshoot = 0.0, undershoot = 0.0;
  double peak = 0.0, peak_time = 0.0, steady_state_error = 0.0;
  // Integrals and control effort over the window.
  double iae = 0.0, ise = 0.0, itae = 0.0, iac = 0.0, tv = 0.0;
  double u_max = 0.0, u_sat_max = 0.0, sat_fraction = 0.0;
  std::size_t samples = 0;  ///< Samples in the window.
};

/// Step and integral metrics over a window; the step is detected from r unless given.
PlaneMetrics compute(const Signals& s, const Options& o = {}, const Window& w = {},
                     const std::optional<StepSpec>& step = std::nullopt);

/// Both planes of a closed-loop trace: t (n samples) and each signal interleaved per sample as
/// (plane 0, plane 1), 2·n doubles; u and u_sat as in Signals.
struct PairSignals {
  std::span<const double> t, r, y, u, u_sat;
};
/// computePair's buffers, reused from call to call (no allocation once grown).
struct PairScratch {
  std::vector<double> r, y;
};

/// {compute(plane 0, o), compute(plane 1, o)} bit for bit (whole record, step detected), in one
/// pass over the interleaved signals for the checks and integrals of both planes.
std::array<PlaneMetrics, 2> computePair(const PairSignals& s, const Options& o,
                                        PairScratch& scratch);

/// One jump of a piecewise-constant reference: sample index, time, levels before and after.
struct Edge {
  std::size_t index = 0;
  double t = 0.0, r_before = 0.0, r_after = 0.0;
};

/// The jumps |r_k − r_{k−1}| > tol, k ≥ 1, in order (a square wave: one per half period).
std::vector<Edge> splitEdges(std::span<const double> t, std::span<const double> r,
                             double tol = 1e-9);

/// A square (piecewise-constant) reference cut into its edges, each a step of its own over
/// [edge, next edge) ∩ window (plus, first, the window's start if it opens on a pending step,
/// r ≠ y with no jump, e.g. a run from rest). mean = field-wise mean, worst =
/// field-wise max (steady-state error: the largest in magnitude, sign kept); in both,
/// risen/settled/valid are the AND over the edges and the step's description (t0, y_init, y_ref,
/// y_final, duration) is 0. total = the whole window (its integrals are those of the paper's
/// square-wave tables). No edges: valid = false in mean and worst.
struct EdgeMetrics {
  std::vector<PlaneMetrics> edges;
  PlaneMetrics mean, worst, total;
};
EdgeMetrics edgeMetrics(const Signals& s, const Options& o = {}, const Window& w = {});

/// Recovery from a disturbance injected at t_d, over [t_d, w.t_end). The band is
/// settling_band·|band_reference| (e.g. the disturbance size in output units; ≤ 0: the peak
/// deviation). peak_deviation = max|r − y|, peak_time from t_d; recovery_time = time from t_d
/// after which |r − y| ≤ band holds to the window's end (same interpolation, hold rule and
/// penalty as the settling time: recovered = false, recovery_time = window duration).
/// integrals = compute() over the same window (its step fields are not meaningful here).
struct DisturbanceMetrics {
  bool valid = false;
  std::string failure;
  bool recovered = false;
  double peak_deviation = 0.0, peak_time = 0.0, recovery_time = 0.0, band = 0.0;
  double duration = 0.0;
  PlaneMetrics integrals;
};
DisturbanceMetrics disturbanceMetrics(const Signals& s, double t_d, double band_reference,
                                      const Options& o = {}, const Window& w = {});

/// The paper's cost F = ST + OV (Eq. 23; seconds plus percent). Never NaN: the not-settled
/// penalty is already in ST (= D); an invalid window or one without a step costs invalid_cost.
double cost(const PlaneMetrics& m, double invalid_cost = 1e6);

}  // namespace tras::metrics
