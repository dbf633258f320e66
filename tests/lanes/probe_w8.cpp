// The model code on 8 lanes for tests/lanes/test_model_lanes.cpp.
#include "tests/lanes/probe.hpp"

#if defined(TRAS_LANES_X86) && defined(__AVX512F__)
#include "tests/lanes/probe_impl.hpp"
namespace tras::lanes::test {
void probe8(const Probe& p) {
  probe<8>(p);
}
}  // namespace tras::lanes::test
#else
namespace tras::lanes::test {
void probe8(const Probe&) {}
}  // namespace tras::lanes::test
#endif
