// The model code on 2 lanes for tests/lanes/test_model_lanes.cpp.
#include "tests/lanes/probe.hpp"

#if defined(TRAS_LANES_X86)
#include "tests/lanes/probe_impl.hpp"
namespace tras::lanes::test {
void probe2(const Probe& p) {
  probe<2>(p);
}
}  // namespace tras::lanes::test
#else
namespace tras::lanes::test {
void probe2(const Probe&) {}
}  // namespace tras::lanes::test
#endif
