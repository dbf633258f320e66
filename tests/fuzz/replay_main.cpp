// Runs a libFuzzer harness's LLVMFuzzerTestOneInput over files and folders given on the
// command line (the seed corpus and the crash regressions), with any compiler: the suite's
// bounded replay of each harness. Exit 0 when every input returned (a crash aborts the test).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::size_t n = 0;
  auto one = [&n](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    const std::vector<char> b((std::istreambuf_iterator<char>(f)),
                              std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(b.data()), b.size());
    // Every truncation of a seed too (a torn file must be refused, never crash).
    if (b.size() < 20000)
      for (std::size_t k = 0; k < b.size(); k += 1 + b.size() / 64)
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(b.data()), k);
    ++n;
  };
  for (int i = 1; i < argc; ++i) {
    const fs::path p(argv[i]);
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file()) one(e.path());
    } else if (fs::is_regular_file(p)) {
      one(p);
    }
  }
  std::printf("replayed %zu inputs (and their truncations)\n", n);
  return n > 0 ? 0 : 1;
}
