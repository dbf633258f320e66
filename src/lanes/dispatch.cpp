// Which lane widths run here: compiled for (the kernels' instruction sets) and supported by
// the CPU (__builtin_cpu_supports), decided at run time.
#include "lanes/kernel.hpp"

namespace tras::lanes {

bool widthRuns(int w) {
#if defined(TRAS_LANES_X86)
  switch (w) {
    case 2:
      return true;
    case 4:
      return __builtin_cpu_supports("avx2");
    case 8:
      return __builtin_cpu_supports("avx512f");
    default:
      return false;
  }
#else
  (void)w;
  return false;
#endif
}

}  // namespace tras::lanes
