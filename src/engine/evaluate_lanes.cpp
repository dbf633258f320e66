// STUB in branch `batch` (helper `lanes` owns this file; its version replaces this one at the
// merge): one by one through evaluate(), the widths named as the lane engine names them.
#include "engine/evaluate_lanes.hpp"

#include <cstdlib>

namespace tras::engine {

void evaluateLanes(const PreparedScenario& p, std::span<const AnyController* const> c,
                   std::span<Evaluation> ev, int /*width*/) {
  for (std::size_t i = 0; i < c.size(); ++i) evaluate(p, *c[i], ev[i]);
}

void evaluateLanes(const PreparedScenario& p, std::span<const AnyController* const> c,
                   std::span<Evaluation> ev) {
  evaluateLanes(p, c, ev, laneWidth());
}

bool laneWidthRuns(int w) {
  return w == 1 || w == 2 || w == 4 || w == 8;
}

int laneWidth() {
  static const int w = [] {
    const char* e = std::getenv("TRAS_LANES");
    const int v = e ? std::atoi(e) : 1;
    return laneWidthRuns(v) ? v : 1;
  }();
  return w;
}

}  // namespace tras::engine
