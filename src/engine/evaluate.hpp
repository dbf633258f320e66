#pragma once
// One evaluation: a closed-loop scenario run under a controller, measured per plane.
// A failed run (non-finite state, end stop, rotor overspeed) is a result with a finite penalty:
//   penalty = kFailurePenalty * (2 - t_fail / duration)   (in [1000, 2000]; earlier = worse)
#include <array>
#include <string>
#include <vector>

#include "config/scenario.hpp"
#include "engine/controller.hpp"
#include "metrics/metrics.hpp"
#include "sim/closed_loop.hpp"

namespace tras::engine {

inline constexpr double kFailurePenalty = 1000.0;

struct Evaluation {
  sim::ClosedLoopTrace trace;
  metrics::PlaneMetrics horizontal, vertical;  ///< on the run (truncated when failed)
  bool failed = false;
  std::string failure;
  double penalty = 0;            ///< 0 when the run completed
  metrics::PairScratch scratch;  ///< the metrics' buffers, reused
};

/// Runs the scenario's closed loop with a fresh copy of `controller` (its state starts reset).
/// What a scenario contributes to every evaluation, computed once: the sampled references,
/// disturbances and noise, the run options and the metric options.
struct PreparedScenario {
  const config::Scenario* scenario = nullptr;  ///< must outlive this
  sim::ClosedLoopInputs inputs;
  sim::ClosedLoopOptions options;
  metrics::Options metric_options;
};
/// record_full = false keeps only the traces metrics need (tuning campaigns).
PreparedScenario prepare(const config::Scenario& s, bool record_full = true);

/// Runs the prepared scenario with a fresh copy of `controller` (its state starts reset).
Evaluation evaluate(const PreparedScenario& p, const AnyController& controller);
/// As above into `ev`, reusing its buffers: a campaign keeps one Evaluation per thread, so
/// evaluations after a thread's first allocate (almost) nothing. Same values as above.
void evaluate(const PreparedScenario& p, const AnyController& controller, Evaluation& ev);
/// The part of evaluate() after the run: ev's metrics, failed, failure and penalty from
/// ev.trace (for evaluators that fill the trace themselves, engine/evaluate_lanes).
void measure(const PreparedScenario& p, Evaluation& ev);
/// Convenience: prepare + evaluate.
Evaluation evaluate(const config::Scenario& s, const AnyController& controller,
                    bool record_full = true);

/// The sampled references, disturbances and noise of a closed-loop scenario (N + 1 samples).
sim::ClosedLoopInputs closedLoopInputs(const config::Scenario& s);
/// Run options (Ts, delay, quantisation, limits) of a closed-loop scenario.
sim::ClosedLoopOptions closedLoopOptions(const config::Scenario& s);

/// Where a scenario meets a controller: their sample times must agree (relative 1e-12), else an
/// InputError at the controller file's key Ts naming both.
void checkSampleTime(const config::Scenario& s, double controller_Ts,
                     const std::string& controller_file);

/// Metric options of a scenario (settling band and convention).
metrics::Options metricOptions(const config::Scenario& s);

}  // namespace tras::engine
