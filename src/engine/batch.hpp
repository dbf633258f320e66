#pragma once
// Parallel evaluation of a batch of candidates × scenarios (TBB), and the hook that spreads it
// over processes (src/cluster installs one under MPI; the engine knows no MPI).
//
// One tbb::parallel_for inside a tbb::task_arena with the requested thread count, over groups of
// up to laneWidth() candidates on one scenario (candidate i, scenario j at flat index i·S + j):
// a group designs its members (each candidate once, on first need; a plane every candidate
// shares, the fixed plane of a decoupled phase, once per batch: engine/shared_designs.hpp) and
// runs them through engine::evaluateLanes (SIMD lanes; a lane equals the one-by-one run bit for
// bit). When the groups are few they are cut per thread (balance). Every result is written to
// its own slot and every evaluation is a pure function of its inputs, so the outcome is
// bit-identical for any thread count and grouping and equal to a serial scoreCandidate() loop.
// A slice [begin, end) of the runs is the same computation on a part of the indices: slices
// evaluated anywhere and assembled in index order give the same scores as one evaluateBatch.
#include <functional>
#include <utility>
#include <vector>

#include "engine/campaign_candidate.hpp"
#include "engine/controller_spec.hpp"

namespace tras::engine {

/// threads ≤ 0: TBB's default concurrency (all cores); more than the cores is capped to them.
/// With a dispatcher installed (setBatchDispatch) the batch is handed to it.
std::vector<CandidateScore> evaluateBatch(const std::vector<ControllerSpec>& candidates,
                                          const CampaignContext& ctx, Phase phase, int threads);

/// Runs [begin, end) of a batch's flat index i·S + j, and the design-loop requirements of the
/// candidates it owns (those whose first run i·S lies in the slice, in order).
struct BatchSlice {
  std::size_t begin = 0, end = 0;
  std::vector<ScenarioScore> runs;      ///< end − begin
  std::vector<RequirementScore> loops;  ///< owned candidates, ascending
};
BatchSlice evaluateSlice(const std::vector<ControllerSpec>& candidates, const CampaignContext& ctx,
                         Phase phase, int threads, std::size_t begin, std::size_t end);
/// The scores of n candidates from slices that cover [0, n·S) in order.
std::vector<CandidateScore> assembleBatch(std::vector<BatchSlice> slices, std::size_t n,
                                          const CampaignContext& ctx);
/// Part r of `parts` of [0, total): contiguous, sizes differing by at most one.
std::pair<std::size_t, std::size_t> slicePart(std::size_t total, std::size_t parts, std::size_t r);

/// Evaluates a whole batch (same contract as evaluateBatch); empty: evaluate here.
using BatchDispatch = std::function<std::vector<CandidateScore>(
    const std::vector<ControllerSpec>&, const CampaignContext&, Phase, int)>;
/// Installs (or, with {}, removes) the process-wide dispatcher; not thread-safe, set it at start.
void setBatchDispatch(BatchDispatch d);

}  // namespace tras::engine
