#pragma once
// Evaluations of several controllers on one prepared scenario in SIMD lanes (src/lanes): W
// decoupled-DILQRC candidates in lockstep, lane i bit for bit the one-lane evaluate().
// Falls back to evaluate() one by one for full traces, CVODE, coupled DILQRC, CCPIDC, an
// invalid controller and where the CPU runs no lane width.
#include <span>

#include "engine/evaluate.hpp"

namespace tras::engine {

/// Evaluates controllers c[0..n) on one prepared scenario: ev[i] ends as
/// evaluate(p, *c[i], ev[i]) would leave it (trace in record_full = false form, metrics,
/// failed/failure/penalty), bit for bit; SIMD lanes where supported, else one by one.
void evaluateLanes(const PreparedScenario& p, std::span<const AnyController* const> c,
                   std::span<Evaluation> ev);
/// The same with a given lane width (1, 2, 4 or 8; one that does not run here: one by one).
void evaluateLanes(const PreparedScenario& p, std::span<const AnyController* const> c,
                   std::span<Evaluation> ev, int width);

/// The lane width evaluateLanes uses in this process (1, 2, 4 or 8; TRAS_LANES=N in the
/// environment overrides the run-time choice, for tests and benchmarks; a width this CPU does
/// not run is replaced by the widest that does).
int laneWidth();
/// Whether width w (1, 2, 4, 8) runs in lanes on this CPU and build (1: always).
bool laneWidthRuns(int w);

}  // namespace tras::engine
