// libFuzzer harness for the MAT v5 reader (src/config/mat_v5.cpp): any input must end in a
// value tree or a tras::InputError, never a crash, a sanitizer report or a huge allocation.
// Build (clang only) and run, from the project root:
//   CXX=clang++ cmake -S . -B build-fuzz -DTRAS_BUILD_FUZZERS=ON -DTRAS_BUILD_TESTS=OFF \
//     -DTRAS_BUILD_BENCHMARKS=OFF && cmake --build build-fuzz --target fuzz_mat_v5
//   mkdir -p /tmp/mat_corpus && cp tests/identify/fixtures/*v5*.mat \
//     tests/identify/fixtures/rig_*.mat /tmp/mat_corpus/
//   ./build-fuzz/tests/fuzz/fuzz_mat_v5 /tmp/mat_corpus -max_total_time=300 -rss_limit_mb=1024
// Crashes found become cases of tests/identify/test_mat_v5_bad.cpp.
#include <zlib.h>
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

void parse(std::vector<std::uint8_t> bytes) {
  tras::config::mat::Limits lim;
  lim.max_inflated = std::size_t{64} << 20;  // stay well inside -rss_limit_mb
  try {
    const auto f = tras::config::mat::MatV5File::fromBytes(std::move(bytes), "fuzz.mat", lim);
    volatile std::size_t sink = f.variableList().size();
    for (const auto& v : f.variables()) sink = sink + touch(f.read(v.name), 0);
  } catch (const tras::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  parse(std::vector<std::uint8_t>(data, data + size));
  // The same elements behind one miCOMPRESSED tag: the inflate path and decompressed offsets.
  if (size > 136 && size < (1u << 20)) {
    std::vector<std::uint8_t> b(data, data + 128);
    uLongf n = compressBound(static_cast<uLong>(size - 128));
    std::vector<std::uint8_t> z(n);
    if (compress2(z.data(), &n, data + 128, static_cast<uLong>(size - 128), 1) == Z_OK) {
      const bool be = b[126] == 'M';
      const std::uint32_t tag[2] = {15, static_cast<std::uint32_t>(n)};
      for (std::uint32_t t : tag) {
        const std::uint32_t v = be ? __builtin_bswap32(t) : t;
        const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
        b.insert(b.end(), p, p + 4);
      }
      b.insert(b.end(), z.begin(), z.begin() + static_cast<std::ptrdiff_t>(n));
      parse(std::move(b));
    }
  }
  return 0;
}
