// Writes the byte-by-byte MAT v5 fixtures of tests/identify/fixtures/ (no matio; layouts in
// mat_v5_fixtures.hpp) and their CSV twins. Run from the project root:
//   ./build/tests/identify/identify_make_mat_v5_fixtures tests/identify/fixtures
// test_mat_v5.cpp re-builds the uncompressed ones in memory and compares them byte for byte.
#include <cstdio>
#include <fstream>
#include <string>

#include "tests/identify/mat_v5_fixtures.hpp"

namespace {

void write(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f.flush()) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(1);
  }
}
std::string str(const tras::test::matw::Bytes& b) {
  return std::string(b.begin(), b.end());
}

}  // namespace

int main(int argc, char** argv) {
  namespace fx = tras::test::matfix;
  const std::string dir = argc > 1 ? argv[1] : ".";
  write(dir + "/rig_real_layout.mat", str(fx::realLayout()));
  write(dir + "/rig_real_layout.csv", fx::csvTwin(1, 50, true));
  write(dir + "/rig_big_endian.mat", str(fx::bigEndian()));
  write(dir + "/rig_matlab_style.mat", str(fx::matlabStyle()));
  write(dir + "/rig_struct_twin.csv", fx::csvTwin(0, 49, false));
  std::printf("wrote 3 MAT v5 fixtures and 2 CSV twins to %s\n", dir.c_str());
  return 0;
}
