#include "engine/batch.hpp"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "engine/shared_designs.hpp"

namespace tras::engine {
namespace {

BatchDispatch& dispatcher() {
  static BatchDispatch d;
  return d;
}

}  // namespace

void setBatchDispatch(BatchDispatch d) {
  dispatcher() = std::move(d);
}

std::pair<std::size_t, std::size_t> slicePart(std::size_t total, std::size_t parts, std::size_t r) {
  const std::size_t q = total / parts, rem = total % parts;
  const std::size_t begin = r * q + std::min(r, rem);
  return {begin, begin + q + (r < rem ? 1 : 0)};
}

BatchSlice evaluateSlice(const std::vector<ControllerSpec>& candidates, const CampaignContext& ctx,
                         Phase phase, int threads, std::size_t begin, std::size_t end) {
  const std::size_t s = ctx.scenarios.size();
  BatchSlice out;
  out.begin = begin, out.end = end;
  if (begin >= end || s == 0) return out;
  // Candidates the slice touches: [first, last); it owns those from ceil(begin / s).
  const std::size_t first = begin / s, last = (end - 1) / s + 1, owned = (begin + s - 1) / s;
  const std::size_t m = last - first;
  std::vector<std::optional<AnyController>> ctrl(m);
  std::vector<std::string> failure(m);
  std::vector<RequirementScore> loops(m);
  out.runs.resize(end - begin);
  // More threads than cores only makes TBB warn; the result is the same for any count.
  const int cores = tbb::info::default_concurrency();
  tbb::task_arena arena(threads > 0 && threads < cores ? threads : cores);
  arena.execute([&] {
    // The plane every candidate shares (the fixed plane of a decoupled phase): designed once.
    const SharedDesigns shared(candidates);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i)
        ctrl[i] =
            designCandidate(candidates[first + i], ctx, phase, &failure[i], &loops[i], &shared);
    });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end), [&](const auto& r) {
      for (std::size_t k = r.begin(); k != r.end(); ++k) {
        const std::size_t i = k / s - first, j = k % s;
        out.runs[k - begin] = ctrl[i] ? scoreScenario(ctx.scenarios[j], *ctrl[i], ctx.objective,
                                                      phase, &ctx.requirements)
                                      : designFailureScore(ctx.objective, phase, failure[i]);
      }
    });
  });
  out.loops.assign(loops.begin() + static_cast<std::ptrdiff_t>(owned - first), loops.end());
  return out;
}

std::vector<CandidateScore> assembleBatch(std::vector<BatchSlice> slices, std::size_t n,
                                          const CampaignContext& ctx) {
  const std::size_t s = ctx.scenarios.size();
  std::vector<ScenarioScore> runs;
  std::vector<RequirementScore> loops;
  runs.reserve(n * s), loops.reserve(n);
  for (BatchSlice& sl : slices) {
    if (sl.begin != runs.size() || sl.runs.size() != sl.end - sl.begin)
      throw std::logic_error("assembleBatch: slices do not cover the batch in order");
    for (ScenarioScore& r : sl.runs) runs.push_back(std::move(r));
    for (RequirementScore& l : sl.loops) loops.push_back(l);
  }
  if (runs.size() != n * s || (s > 0 && loops.size() != n))
    throw std::logic_error("assembleBatch: slices do not cover the batch");
  std::vector<CandidateScore> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<ScenarioScore> mine(std::make_move_iterator(runs.begin() + i * s),
                                    std::make_move_iterator(runs.begin() + (i + 1) * s));
    out.push_back(combine(std::move(mine), ctx, s > 0 ? loops[i] : RequirementScore{}));
  }
  return out;
}

std::vector<CandidateScore> evaluateBatch(const std::vector<ControllerSpec>& candidates,
                                          const CampaignContext& ctx, Phase phase, int threads) {
  if (dispatcher()) return dispatcher()(candidates, ctx, phase, threads);
  std::vector<BatchSlice> one;
  one.push_back(
      evaluateSlice(candidates, ctx, phase, threads, 0, candidates.size() * ctx.scenarios.size()));
  return assembleBatch(std::move(one), candidates.size(), ctx);
}

}  // namespace tras::engine
