#pragma once
// Parallel evaluation of a batch of candidates × scenarios (TBB).
//
// Two stages, each a tbb::parallel_for over flat indices inside a tbb::task_arena with the
// requested thread count: the designs (one per candidate; a plane every candidate shares, the
// fixed plane of a decoupled phase, once per batch: engine/shared_designs.hpp), then the runs
// (candidate i, scenario j at index i·S + j). Every result is written to its own slot and every
// evaluation is a pure function of its inputs, so the outcome is bit-identical for any thread count
// and equal to a serial scoreCandidate() loop.
#include <vector>

#include "engine/campaign_candidate.hpp"
#include "engine/controller_spec.hpp"

namespace tras::engine {

/// threads ≤ 0: TBB's default concurrency (all cores); more than the cores is capped to them.
std::vector<CandidateScore> evaluateBatch(const std::vector<ControllerSpec>& candidates,
                                          const CampaignContext& ctx, Phase phase, int threads);

}  // namespace tras::engine
