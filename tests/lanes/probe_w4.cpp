// The model code on 4 lanes for tests/lanes/test_model_lanes.cpp.
#include "tests/lanes/probe.hpp"

#if defined(TRAS_LANES_X86) && defined(__AVX2__)
#include "tests/lanes/probe_impl.hpp"
namespace tras::lanes::test {
void probe4(const Probe& p) {
  probe<4>(p);
}
}  // namespace tras::lanes::test
#else
namespace tras::lanes::test {
void probe4(const Probe&) {}
}  // namespace tras::lanes::test
#endif
