// The 2-lane kernel: SSE2, the x86-64 baseline (no extra instruction-set flags).
#include "lanes/kernel.hpp"

#if defined(TRAS_LANES_X86)
#include "lanes/closed_loop.hpp"
#endif

namespace tras::lanes {

#if defined(TRAS_LANES_X86)
void runLanes2(const LaneJob& job) {
  detail::run<2>(job);
}
#else
void runLanes2(const LaneJob&) {}  // never called: widthRuns(2) is false here
#endif

}  // namespace tras::lanes
