#include "engine/evaluate_lanes.hpp"

#include <cstdlib>

namespace tras::engine {

void evaluateLanes(const PreparedScenario& p, std::span<const AnyController* const> c,
                   std::span<Evaluation> ev) {
  for (std::size_t i = 0; i < c.size(); ++i) evaluate(p, *c[i], ev[i]);
}

int laneWidth() {
  const char* e = std::getenv("TRAS_LANES");
  if (!e) return 1;
  const int w = std::atoi(e);
  return w == 1 || w == 2 || w == 4 || w == 8 ? w : 1;
}

}  // namespace tras::engine
