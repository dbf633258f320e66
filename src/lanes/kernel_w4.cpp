// The 4-lane kernel: AVX2 (this translation unit only is compiled with -mavx2; called only
// where the CPU has it, lanes/dispatch.cpp).
#include "lanes/kernel.hpp"

#if defined(TRAS_LANES_X86) && defined(__AVX2__)
#include "lanes/closed_loop.hpp"
#endif

namespace tras::lanes {

#if defined(TRAS_LANES_X86) && defined(__AVX2__)
void runLanes4(const LaneJob& job) {
  detail::run<4>(job);
}
#else
void runLanes4(const LaneJob&) {}  // never called: widthRuns(4) is false here
#endif

}  // namespace tras::lanes
