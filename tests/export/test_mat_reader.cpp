// The .mat reader refuses mutated gain files with an InputError that says what is wrong, and
// never crashes or allocates past the file (issue 18: a char array longer than its data read
// out of bounds; a 2 KB file declaring 1 x 1.9e9 grew `verify` to 15.8 GB).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "export/formats.hpp"
#include "tests/export/export_test_util.hpp"
#include "util/error.hpp"

namespace {

namespace fs = std::filesystem;

std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);  // the files are little-endian, as is the test machine
  return v;
}
void put32(std::string& b, std::size_t at, std::uint32_t v) {
  std::memcpy(b.data() + at, &v, 4);
}

/// Byte offsets of the top-level variables (each a miMATRIX: 8-byte tag + payload).
std::vector<std::size_t> variableOffsets(const std::string& b) {
  std::vector<std::size_t> o;
  for (std::size_t p = 128; p + 8 <= b.size(); p += 8 + u32(b, p + 4)) o.push_back(p);
  return o;
}

/// The offset of the variable called `name` (its name element follows the flags and dims).
std::size_t variableNamed(const std::string& b, const std::string& name) {
  for (std::size_t p : variableOffsets(b)) {
    const std::size_t tag = p + 40;  // matrix tag 8, flags 8 + 8, dims 8 + 8
    const std::uint32_t w = u32(b, tag);
    const std::size_t n = w >> 16 ? w >> 16 : u32(b, tag + 4);
    const std::size_t at = w >> 16 ? tag + 4 : tag + 8;
    if (b.compare(at, n, name) == 0 && n == name.size()) return p;
  }
  ADD_FAILURE() << name << " not found";
  return 0;
}
/// Where the data element of the variable at p starts (after a name of `name_len` bytes).
std::size_t dataTag(std::size_t p, std::size_t name_len) {
  return p + 40 + (name_len <= 4 ? 8 : 8 + (name_len + 7) / 8 * 8);
}

struct Case {
  const char* what;
  std::function<void(std::string&)> mutate;
  const char* fragment;  ///< expected in the InputError's message
};

class MatReader : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = tras::test::tempDir("mat_reader");
    tras::exporter::writeMat(tras::test::gainSetOf("dilqrc_paper", true),
                             (dir_ / "g.mat").string());
    good_ = tras::test::readFile(dir_ / "g.mat");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  /// readVariables on `bytes` written to a file: the InputError's message, or "" if accepted.
  static std::string refusal(const std::string& bytes, bool* other = nullptr) {
    const fs::path p = dir_ / "m.mat";
    tras::test::writeFile(p, bytes);
    try {
      tras::exporter::readVariables(p.string());
    } catch (const tras::InputError& e) {
      return e.what();
    } catch (const std::exception& e) {
      if (other) *other = true;
      return std::string("other exception: ") + e.what();
    }
    return "";
  }
  static inline fs::path dir_;
  static inline std::string good_;
};

TEST_F(MatReader, TheExportedFileReadsBack) {
  EXPECT_EQ(refusal(good_), "");
  EXPECT_GT(variableOffsets(good_).size(), 20u);
}

TEST_F(MatReader, RefusesEachMutationWithItsReason) {
  const std::string& g = good_;
  const std::size_t first = variableOffsets(g).front();  // gain_format, a char array
  const std::size_t ts = variableNamed(g, "Ts");         // a 1 x 1 double
  const std::size_t k = variableNamed(g, "K_h");         // a 1 x 3 double
  const std::vector<Case> cases = {
      {"empty file", [](std::string& b) { b.clear(); }, "not a MAT 5 file"},
      {"cut inside the header", [](std::string& b) { b.resize(100); }, "not a MAT 5 file"},
      {"wrong version", [](std::string& b) { b[124] = 2; }, "not a MAT 5 file"},
      {"big-endian marker", [](std::string& b) { b[126] = 'M', b[127] = 'I'; }, "little-endian"},
      {"cut inside a tag", [&](std::string& b) { b.resize(first + 4); }, "8-byte element tag"},
      {"cut inside the first variable", [&](std::string& b) { b.resize(first + 60); },
       "truncated: the element declares"},
      {"cut inside the last variable", [](std::string& b) { b.resize(b.size() - 9); },
       "truncated: the element declares"},
      {"variable longer than the file", [&](std::string& b) { put32(b, first + 4, 0x7fffffff); },
       "truncated: the element declares 2147483647 bytes"},
      {"char array 1 x 1.9e9 (issue 18)", [&](std::string& b) { put32(b, first + 36, 1900000000); },
       "declares 1 x 1900000000 elements of 1 bytes but holds 12 bytes"},
      {"double 1 x 1.9e9 (issue 18)", [&](std::string& b) { put32(b, ts + 36, 1900000000); },
       "Ts: declares 1 x 1900000000 elements of 8 bytes but holds 8 bytes"},
      {"char data shorter than its dims (issue 18 overflow)",
       [&](std::string& b) { put32(b, first + 36, 14); }, "declares 1 x 14 elements"},
      {"double data shorter than its dims", [&](std::string& b) { put32(b, k + 36, 4); },
       "K_h: declares 1 x 4 elements of 8 bytes but holds 24 bytes"},
      {"data tag shorter than the dims say",
       [&](std::string& b) { put32(b, dataTag(k, 3) + 4, 16); }, "K_h: declares 1 x 3"},
      {"data tag longer than the variable",
       [&](std::string& b) { put32(b, dataTag(k, 3) + 4, 4096); }, "K_h: data: truncated"},
      {"negative dimension", [&](std::string& b) { put32(b, k + 32, 0xffffffffu); },
       "K_h: negative dimensions"},
      {"three dimensions", [&](std::string& b) { put32(b, k + 28, 12); },
       "expected a 2-D variable"},
      {"wrong class (struct)", [&](std::string& b) { b[k + 16] = 2; }, "array class 2"},
      {"wrong class (cell)", [&](std::string& b) { b[k + 16] = 1; }, "array class 1"},
      {"complex", [&](std::string& b) { b[k + 17] |= 0x08; }, "K_h: expected a real variable"},
      {"compressed element", [&](std::string& b) { put32(b, k, 15); }, "compressed"},
      {"not a matrix element", [&](std::string& b) { put32(b, k, 9); }, "got type 9"},
      {"flags of the wrong type", [&](std::string& b) { put32(b, k + 8, 5); }, "array flags"},
      {"name of the wrong type", [&](std::string& b) { put32(b, k + 40, 0x00030002); },
       "expected the variable name"},
      {"double stored as UTF-8", [&](std::string& b) { put32(b, dataTag(k, 3), 16); },
       "K_h: unexpected stored data type 16"},
      {"char stored as doubles", [&](std::string& b) { put32(b, dataTag(first, 11), 9); },
       "gain_format: unexpected stored data type 9"},
      {"small element of 5 bytes", [&](std::string& b) { put32(b, k + 40, 0x00050001); },
       "small data element declares 5 bytes"},
  };
  for (const Case& c : cases) {
    std::string b = good_;
    c.mutate(b);
    bool other = false;
    const std::string msg = refusal(b, &other);
    EXPECT_FALSE(other) << c.what << ": " << msg;
    EXPECT_NE(msg.find(c.fragment), std::string::npos)
        << c.what << ": expected '" << c.fragment << "', got '" << msg << "'";
    EXPECT_NE(msg.find("m.mat"), std::string::npos) << c.what << ": the error names the file";
    // verify() reports the same refusal (what `tras verify` prints) and never passes it.
    const auto v = tras::exporter::verify((dir_ / "m.mat").string());
    EXPECT_FALSE(v.ok) << c.what;
    EXPECT_NE(v.error.find(c.fragment), std::string::npos) << c.what << ": " << v.error;
  }
}

// Every truncation is refused by the reader or, cut exactly between variables, by verify
// (the variables checksum is then missing).
TEST_F(MatReader, EveryTruncationIsRefused) {
  const auto offsets = variableOffsets(good_);
  int by_reader = 0, at_boundary = 0;
  for (std::size_t n = 0; n < good_.size(); ++n) {
    bool other = false;
    const std::string msg = refusal(good_.substr(0, n), &other);
    ASSERT_FALSE(other) << n << ": " << msg;
    if (!msg.empty()) {
      ++by_reader;
      continue;
    }
    ++at_boundary;
    EXPECT_TRUE(n == 128 || std::find(offsets.begin(), offsets.end(), n) != offsets.end()) << n;
    EXPECT_FALSE(tras::exporter::verify((dir_ / "m.mat").string()).ok) << n;
  }
  EXPECT_EQ(at_boundary, static_cast<int>(offsets.size()));  // the header and every boundary
  EXPECT_EQ(by_reader + at_boundary, static_cast<int>(good_.size()));
}

// Random byte mutations (fixed seed): an InputError or a file that reads; never a crash or an
// exception of another kind.
TEST_F(MatReader, RandomMutationsNeverCrash) {
  std::uint64_t s = 2026;
  const auto next = [&s] {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return s >> 33;
  };
  int refused = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string b = good_;
    const int flips = 1 + static_cast<int>(next() % 4);
    for (int f = 0; f < flips; ++f) b[next() % b.size()] = static_cast<char>(next() & 0xff);
    bool other = false;
    const std::string msg = refusal(b, &other);
    ASSERT_FALSE(other) << i << ": " << msg;
    refused += !msg.empty();
  }
  EXPECT_GT(refused, 300);  // most mutations of a structural byte are refused by the reader
}

TEST_F(MatReader, RefusesAFileLargerThanAnyGainFile) {
  const fs::path p = dir_ / "big.mat";
  tras::test::writeFile(p, good_);
  fs::resize_file(p, (std::uintmax_t{64} << 20) + 1);  // sparse: nothing is written
  try {
    tras::exporter::readVariables(p.string());
    ADD_FAILURE() << "accepted";
  } catch (const tras::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than any gain file"), std::string::npos)
        << e.what();
  }
}

}  // namespace
