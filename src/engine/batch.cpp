#include "engine/batch.hpp"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "engine/evaluate_lanes.hpp"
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

namespace {

/// Candidates (local indices) run together on one scenario j: up to laneWidth() of them.
struct LaneGroup {
  std::size_t j = 0, first = 0, count = 0;  ///< members: order[first, first + count)
};

/// The run stage's groups: for each scenario j, the candidates whose run i·S + j lies in
/// [begin, end), in order, cut into `parts` contiguous parts (sizes differing by at most one) and
/// each part every `width`. More parts than one balance the threads when the groups are few
/// (50 candidates at width 8 on 2 threads: 8 8 8 1 | 8 8 8 1 instead of 8 8 8 8 8 8 2).
std::vector<LaneGroup> laneGroups(std::size_t s, std::size_t m, std::size_t first,
                                  std::size_t begin, std::size_t end, std::size_t width,
                                  std::size_t parts, std::vector<std::size_t>& order) {
  std::vector<LaneGroup> groups;
  order.clear();
  for (std::size_t j = 0; j < s; ++j) {
    const std::size_t o = order.size();
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t k = (first + i) * s + j;
      if (k >= begin && k < end) order.push_back(i);
    }
    const std::size_t n = order.size() - o, p = std::min(parts, n);
    for (std::size_t r = 0; r < p; ++r) {
      const auto [a, b] = slicePart(n, p, r);
      for (std::size_t q = a; q < b; q += width)
        groups.push_back({j, o + q, std::min(width, b - q)});
    }
  }
  return groups;
}

/// The lane width for a group of n of the process's `widest`: the narrowest width that runs here
/// and holds n (a short last group of a scenario does not pay for empty lanes); 1 for one.
int groupWidth(std::size_t n, int widest) {
  if (n <= 1) return 1;
  for (int w : {2, 4, 8})
    if (w < widest && static_cast<std::size_t>(w) >= n && laneWidthRuns(w)) return w;
  return widest;
}

/// The design stage of the slice's candidates, each designed once, on first need, by the thread
/// whose group needs it first (a candidate's runs on several scenarios share its design).
struct SliceDesigns {
  SliceDesigns(const std::vector<ControllerSpec>& candidates, const CampaignContext& ctx,
               Phase phase, std::size_t first, std::size_t m)
      : candidates(candidates),
        ctx(ctx),
        phase(phase),
        first(first),
        ctrl(m),
        failure(m),
        loops(m),
        once(m),
        shared(candidates) {}
  /// Candidate i (local) designed: its controller, or nullopt (the reason in failure[i]).
  const std::optional<AnyController>& get(std::size_t i) {
    std::call_once(once[i], [&] {
      ctrl[i] = designCandidate(candidates[first + i], ctx, phase, &failure[i], &loops[i], &shared);
    });
    return ctrl[i];
  }

  const std::vector<ControllerSpec>& candidates;
  const CampaignContext& ctx;
  Phase phase;
  std::size_t first;
  std::vector<std::optional<AnyController>> ctrl;
  std::vector<std::string> failure;
  std::vector<RequirementScore> loops;
  std::vector<std::once_flag> once;
  /// The plane every candidate shares (the fixed plane of a decoupled phase): designed once.
  const SharedDesigns shared;
};

/// Designs one group's members, scores those without a design, runs the others through
/// evaluateLanes and scores each; a group whose lane run throws is run again one by one
/// (scoreScenario's rules: the thrown run is that candidate's failure).
void runGroup(const LaneGroup& g, SliceDesigns& d, const std::vector<std::size_t>& order,
              std::size_t begin, int widest, BatchSlice& out) {
  constexpr std::size_t kMaxLanes = 8;
  // One set of reusable evaluations per thread (their buffers are allocated once).
  thread_local std::array<Evaluation, kMaxLanes> ev;
  std::array<const AnyController*, kMaxLanes> c{};
  std::array<std::size_t, kMaxLanes> slot{};
  const CampaignContext& ctx = d.ctx;
  const std::size_t s = ctx.scenarios.size();
  std::size_t n = 0;
  for (std::size_t q = 0; q < g.count; ++q) {
    const std::size_t i = order[g.first + q], k = (d.first + i) * s + g.j - begin;
    const std::optional<AnyController>& ctrl = d.get(i);
    if (!ctrl) {
      out.runs[k] = designFailureScore(ctx.objective, d.phase, d.failure[i]);
      continue;
    }
    c[n] = &*ctrl, slot[n++] = k;
  }
  if (n == 0) return;
  const PreparedScenario& p = ctx.scenarios[g.j];
  bool thrown = false;
  try {
    evaluateLanes(p, std::span<const AnyController* const>(c.data(), n),
                  std::span<Evaluation>(ev.data(), n), groupWidth(n, widest));
  } catch (const std::exception&) {
    thrown = true;
  }
  for (std::size_t q = 0; q < n; ++q)
    out.runs[slot[q]] = thrown ? scoreScenario(p, *c[q], ctx.objective, d.phase, &ctx.requirements)
                               : scoreEvaluation(ev[q], ctx.objective, d.phase, &ctx.requirements);
}

}  // namespace

BatchSlice evaluateSlice(const std::vector<ControllerSpec>& candidates, const CampaignContext& ctx,
                         Phase phase, int threads, std::size_t begin, std::size_t end) {
  const std::size_t s = ctx.scenarios.size();
  BatchSlice out;
  out.begin = begin, out.end = end;
  if (begin >= end || s == 0) return out;
  // Candidates the slice touches: [first, last); it owns those from ceil(begin / s).
  const std::size_t first = begin / s, last = (end - 1) / s + 1, owned = (begin + s - 1) / s;
  const std::size_t m = last - first;
  out.runs.resize(end - begin);
  const std::size_t width = static_cast<std::size_t>(std::clamp(laneWidth(), 1, 8));
  std::vector<std::size_t> order;
  // More threads than cores only makes TBB warn; the result is the same for any count.
  const int cores = tbb::info::default_concurrency();
  tbb::task_arena arena(threads > 0 && threads < cores ? threads : cores);
  std::optional<SliceDesigns> designs;
  arena.execute([&] {
    designs.emplace(candidates, ctx, phase, first, m);
    // Groups of candidates on one scenario through the lanes, each group designing its members
    // first (one pass over the threads, no wait between a design and a run stage). Each run's
    // result goes to its own slot and equals its one-by-one evaluation, so neither the grouping
    // nor the threads change a bit. Few groups: cut per thread count, to balance the threads.
    const auto t = static_cast<std::size_t>(std::max(1, arena.max_concurrency()));
    std::vector<LaneGroup> groups = laneGroups(s, m, first, begin, end, width, 1, order);
    if (t > 1 && groups.size() < 4 * t)
      groups = laneGroups(s, m, first, begin, end, width, t, order);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, groups.size(), 1), [&](const auto& r) {
      for (std::size_t g = r.begin(); g != r.end(); ++g)
        runGroup(groups[g], *designs, order, begin, static_cast<int>(width), out);
    });
  });
  const std::vector<RequirementScore>& loops = designs->loops;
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
