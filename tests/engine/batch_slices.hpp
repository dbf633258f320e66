#pragma once
// Test helper: a batch evaluated in `parts` slices of its flat run index [0, n·S), each slice on
// its own candidates as an MPI worker gets them, then assembled (engine/batch.hpp).
#include <utility>
#include <vector>

#include "engine/batch.hpp"

namespace tras::test {

inline std::vector<engine::CandidateScore> evaluateBySlices(
    const std::vector<engine::ControllerSpec>& batch, const engine::CampaignContext& ctx,
    engine::Phase phase, std::size_t parts, int threads) {
  const std::size_t s = ctx.scenarios.size();
  std::vector<engine::BatchSlice> slices;
  for (std::size_t r = 0; r < parts; ++r) {
    const auto [b, e] = engine::slicePart(batch.size() * s, parts, r);
    if (b == e) {
      slices.push_back({b, e, {}, {}});
      continue;
    }
    const std::size_t first = b / s, last = (e - 1) / s + 1;
    const std::vector<engine::ControllerSpec> mine(batch.begin() + first, batch.begin() + last);
    engine::BatchSlice sl =
        engine::evaluateSlice(mine, ctx, phase, threads, b - first * s, e - first * s);
    sl.begin = b, sl.end = e;
    slices.push_back(std::move(sl));
  }
  return engine::assembleBatch(std::move(slices), batch.size(), ctx);
}

}  // namespace tras::test
