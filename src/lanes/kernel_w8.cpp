// The 8-lane kernel: AVX-512F (this translation unit only is compiled with -mavx512f; called
// only where the CPU has it, lanes/dispatch.cpp).
#include "lanes/kernel.hpp"

#if defined(TRAS_LANES_X86) && defined(__AVX512F__)
#include "lanes/closed_loop.hpp"
#endif

namespace tras::lanes {

#if defined(TRAS_LANES_X86) && defined(__AVX512F__)
void runLanes8(const LaneJob& job) {
  detail::run<8>(job);
}
#else
void runLanes8(const LaneJob&) {}  // never called: widthRuns(8) is false here
#endif

}  // namespace tras::lanes
