// libFuzzer harness for the MAT v5 reader (src/config/mat_v5.cpp): any input must end in a
// value tree or a tras::InputError, never a crash, a sanitizer report or a huge allocation.
// Build (clang only) and run, from the project root:
//   CXX=clang++ cmake -S . -B build-fuzz -DTRAS_BUILD_FUZZERS=ON -DTRAS_BUILD_TESTS=OFF \
//     -DTRAS_BUILD_BENCHMARKS=OFF && cmake --build build-fuzz --target fuzz_mat_v5
//   mkdir -p /tmp/mat_corpus && cp tests/identify/fixtures/*v5*.mat \
//     tests/identify/fixtures/rig_*.mat /tmp/mat_corpus/
//   ./build-fuzz/tests/fuzz/fuzz_mat_v5 /tmp/mat_corpus -max_total_time=300 -rss_limit_mb=1024
// Crashes found become cases of tests/identify/test_mat_v5_bad.cpp.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "config/mat_v5.hpp"
#include "util/error.hpp"

namespace {

// Walks the tree through the public accessors (what the mapping code does).
std::size_t touch(const tras::config::mat::Array& a, int depth) {
  std::size_t n = a.describe().size() + a.fieldList().size() + a.text.size();
  if (a.isNumeric() && !a.real.empty()) n += a.real.front() == 0.0 ? 1 : 0;
  if (a.isStruct()) n += a.field("signals") ? 1 : 0;
  if (depth < 80)
    for (const auto& it : a.items) n += touch(it, depth + 1);
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tras::config::mat::Limits lim;
  lim.max_inflated = std::size_t{64} << 20;  // stay well inside -rss_limit_mb
  try {
    const auto f = tras::config::mat::MatV5File::fromBytes(
        std::vector<std::uint8_t>(data, data + size), "fuzz.mat", lim);
    volatile std::size_t sink = f.variableList().size();
    for (const auto& v : f.variables()) sink = sink + touch(f.read(v.name), 0);
  } catch (const tras::InputError&) {
  }
  return 0;
}
