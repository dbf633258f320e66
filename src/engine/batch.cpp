#include "engine/batch.hpp"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <optional>
#include <string>

#include "engine/shared_designs.hpp"

namespace tras::engine {

std::vector<CandidateScore> evaluateBatch(const std::vector<ControllerSpec>& candidates,
                                          const CampaignContext& ctx, Phase phase, int threads) {
  const std::size_t n = candidates.size(), s = ctx.scenarios.size();
  std::vector<std::optional<AnyController>> ctrl(n);
  std::vector<std::string> failure(n);
  std::vector<RequirementScore> loops(n);
  std::vector<ScenarioScore> runs(n * s);
  // More threads than cores only makes TBB warn; the result is the same for any count.
  const int cores = tbb::info::default_concurrency();
  tbb::task_arena arena(threads > 0 && threads < cores ? threads : cores);
  arena.execute([&] {
    // The plane every candidate shares (the fixed plane of a decoupled phase): designed once.
    const SharedDesigns shared(candidates);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i)
        ctrl[i] = designCandidate(candidates[i], ctx, phase, &failure[i], &loops[i], &shared);
    });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n * s), [&](const auto& r) {
      for (std::size_t k = r.begin(); k != r.end(); ++k) {
        const std::size_t i = k / s, j = k % s;
        runs[k] = ctrl[i] ? scoreScenario(ctx.scenarios[j], *ctrl[i], ctx.objective, phase,
                                          &ctx.requirements)
                          : designFailureScore(ctx.objective, phase, failure[i]);
      }
    });
  });
  std::vector<CandidateScore> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<ScenarioScore> mine(runs.begin() + static_cast<std::ptrdiff_t>(i * s),
                                    runs.begin() + static_cast<std::ptrdiff_t>((i + 1) * s));
    out.push_back(combine(std::move(mine), ctx, loops[i]));
  }
  return out;
}

}  // namespace tras::engine
