#pragma once
// Several candidates on one prepared scenario at once (SIMD lanes where supported).
// STUB in branch `batch` (contract 3 of issue 15): one by one through evaluate(); helper `lanes`
// owns this file and replaces it with the lane engine (same signatures, same results).
#include <span>

#include "engine/evaluate.hpp"

namespace tras::engine {

/// Evaluates controllers c[0..n) on one prepared scenario: ev[i] ends as
/// evaluate(p, *c[i], ev[i]) would leave it (trace in record_full = false form, metrics,
/// failed/failure/penalty), bit for bit; SIMD lanes where supported, else one by one.
void evaluateLanes(const PreparedScenario& p, std::span<const AnyController* const> c,
                   std::span<Evaluation> ev);
/// The lane width evaluateLanes uses in this process (1, 2, 4 or 8; TRAS_LANES=N in the
/// environment overrides the run-time choice, for tests and benchmarks).
int laneWidth();

}  // namespace tras::engine
