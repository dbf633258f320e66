// The .mat reader refuses mutated gain files with an InputError that says what is wrong, and
// never crashes or allocates past the file (issue 18: a char array longer than its data read
// out of bounds; a 2 KB file declaring 1 x 1.9e9 grew `verify` to 15.8 GB).
#include <gtest/gtest.h>
#include <matio.h>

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
  const char* fragment;  ///< expected in the InputError's message; nullptr: the file reads back
  const char* key = "";  ///< also expected in the message (the variable it names)
};

/// The variables compare equal (names, shapes, values bit for bit, texts).
void expectSameVariables(const std::vector<tras::exporter::Variable>& a,
                         const std::vector<tras::exporter::Variable>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name) << what;
    EXPECT_EQ(a[i].rows, b[i].rows) << what << ": " << a[i].name;
    EXPECT_EQ(a[i].cols, b[i].cols) << what << ": " << a[i].name;
    EXPECT_EQ(a[i].is_text, b[i].is_text) << what << ": " << a[i].name;
    EXPECT_EQ(a[i].text, b[i].text) << what << ": " << a[i].name;
    EXPECT_EQ(a[i].values, b[i].values) << what << ": " << a[i].name;
  }
}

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
      {"empty file", [](std::string& b) { b.clear(); }, "not a MAT v5 file: 0 bytes"},
      {"cut inside the header", [](std::string& b) { b.resize(100); },
       "not a MAT v5 file: 100 bytes, shorter than the 128-byte header"},
      {"wrong version", [](std::string& b) { b[124] = 2; }, "unknown MAT version 0x0102"},
      {"big-endian marker on a little-endian file",
       [](std::string& b) { b[126] = 'M', b[127] = 'I'; }, "unknown MAT version 0x0001"},
      {"cut inside a tag", [&](std::string& b) { b.resize(first + 4); },
       "truncated: 4 bytes left, less than an element tag"},
      {"cut inside the first variable", [&](std::string& b) { b.resize(first + 60); },
       "the variable element declares 80 bytes, but only 52 are left"},
      {"cut inside the last variable", [](std::string& b) { b.resize(b.size() - 9); },
       "the variable element declares"},
      {"variable longer than the file", [&](std::string& b) { put32(b, first + 4, 0x7fffffff); },
       "the variable element declares 2147483647 bytes"},
      {"char array 1 x 1.9e9 (issue 18)", [&](std::string& b) { put32(b, first + 36, 1900000000); },
       "the character data holds 12 bytes of miUTF8, but the dimensions 1x1900000000 need",
       "variable 'gain_format'"},
      {"double 1 x 1.9e9 (issue 18)", [&](std::string& b) { put32(b, ts + 36, 1900000000); },
       "the data holds 8 bytes of miDOUBLE, but the dimensions 1x1900000000 need 1900000000",
       "variable 'Ts'"},
      {"char data shorter than its dims (issue 18 overflow)",
       [&](std::string& b) { put32(b, first + 36, 14); }, "the dimensions 1x14 need 14 characters",
       "variable 'gain_format'"},
      {"double data shorter than its dims", [&](std::string& b) { put32(b, k + 36, 4); },
       "the data holds 24 bytes of miDOUBLE, but the dimensions 1x4 need 4 elements",
       "variable 'K_h'"},
      {"data tag shorter than the dims say",
       [&](std::string& b) { put32(b, dataTag(k, 3) + 4, 16); },
       "the data holds 16 bytes of miDOUBLE, but the dimensions 1x3 need 3 elements",
       "variable 'K_h'"},
      {"data tag longer than the variable",
       [&](std::string& b) { put32(b, dataTag(k, 3) + 4, 4096); },
       "the real part declares 4096 bytes, but only 24 are left", "variable 'K_h'"},
      {"negative dimension", [&](std::string& b) { put32(b, k + 32, 0xffffffffu); },
       "negative dimension -1"},
      {"dimensions tag of 12 bytes (runs into the name)",
       [&](std::string& b) { put32(b, k + 28, 12); },
       "expected the array name (miINT8), got miDOUBLE"},
      {"wrong class (struct)", [&](std::string& b) { b[k + 16] = 2; },
       "expected a real double matrix or a char array, got class struct", "variable 'K_h'"},
      {"wrong class (cell)", [&](std::string& b) { b[k + 16] = 1; }, "got class cell",
       "variable 'K_h'"},
      {"wrong class (single)", [&](std::string& b) { b[k + 16] = 7; }, "got class single",
       "variable 'K_h'"},
      {"complex", [&](std::string& b) { b[k + 17] |= 0x08; },
       "expected a real variable, got 1x3 complex double", "variable 'K_h'"},
      {"compressed element (not zlib data)", [&](std::string& b) { put32(b, k, 15); },
       "corrupt compressed data"},
      {"not a matrix element", [&](std::string& b) { put32(b, k, 9); },
       "expected a variable (miMATRIX or miCOMPRESSED element), got miDOUBLE"},
      {"flags of the wrong type", [&](std::string& b) { put32(b, k + 8, 5); },
       "expected the array flags (miUINT32, 8 bytes), got miINT32"},
      {"name of the wrong type", [&](std::string& b) { put32(b, k + 40, 0x00030009); },
       "expected the array name (miINT8), got miDOUBLE"},
      {"name stored as miUINT8 (valid MAT v5)",
       [&](std::string& b) { put32(b, k + 40, 0x00030002); }, nullptr},
      {"empty name", [&](std::string& b) { put32(b, k + 40, 1), put32(b, k + 44, 0); },
       "expected a named variable, the name is empty"},
      {"a name given twice", [&](std::string& b) { b.replace(k + 44, 3, std::string("Ts\0", 3)); },
       "appears twice", "variable 'Ts'"},
      {"double stored as UTF-8", [&](std::string& b) { put32(b, dataTag(k, 3), 16); },
       "expected numeric data, got miUTF8", "variable 'K_h'"},
      {"char stored as doubles", [&](std::string& b) { put32(b, dataTag(first, 11), 9); },
       "expected character data, got miDOUBLE", "variable 'gain_format'"},
      {"small element of 5 bytes", [&](std::string& b) { put32(b, k + 40, 0x00050001); },
       "small data element declares 5 bytes"},
  };
  const auto good_vars = tras::exporter::readVariables((dir_ / "g.mat").string());
  for (const Case& c : cases) {
    std::string b = good_;
    c.mutate(b);
    bool other = false;
    const std::string msg = refusal(b, &other);
    EXPECT_FALSE(other) << c.what << ": " << msg;
    const auto v = tras::exporter::verify((dir_ / "m.mat").string());
    if (!c.fragment) {  // a valid variant of the file: the same variables, and it verifies
      EXPECT_EQ(msg, "") << c.what;
      expectSameVariables(tras::exporter::readVariables((dir_ / "m.mat").string()), good_vars,
                          c.what);
      EXPECT_TRUE(v.ok) << c.what << ": " << v.error;
      continue;
    }
    EXPECT_NE(msg.find(c.fragment), std::string::npos)
        << c.what << ": expected '" << c.fragment << "', got '" << msg << "'";
    EXPECT_NE(msg.find(c.key), std::string::npos)
        << c.what << ": expected '" << c.key << "', got '" << msg << "'";
    EXPECT_NE(msg.find("m.mat"), std::string::npos) << c.what << ": the error names the file";
    // verify() reports the same refusal (what `tras verify` prints) and never passes it.
    EXPECT_FALSE(v.ok) << c.what;
    EXPECT_NE(v.error.find(c.fragment), std::string::npos) << c.what << ": " << v.error;
  }
}

// Files matio writes in ways `tras export` does not: compressed variables read back the same
// (the doubles: matio declares its compressed uint8 char arrays longer than the data it writes);
// a 3-D double and numeric classes other than double are refused, saying what they are.
TEST_F(MatReader, ReadsCompressedAndRefusesOtherShapesAndClasses) {
  const auto good_vars = tras::exporter::readVariables((dir_ / "g.mat").string());
  const auto write = [&](const std::string& file, auto&& add) {
    mat_t* m = Mat_CreateVer((dir_ / file).string().c_str(), nullptr, MAT_FT_MAT5);
    ASSERT_NE(m, nullptr);
    add(m);
    Mat_Close(m);
  };
  const auto put = [](mat_t* m, const char* name, matio_classes cls, matio_types type,
                      std::vector<std::size_t> dims, void* data, matio_compression z) {
    matvar_t* v = Mat_VarCreate(name, cls, type, static_cast<int>(dims.size()), dims.data(), data,
                                MAT_F_DONT_COPY_DATA);
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(Mat_VarWrite(m, v, z), 0) << name;
    Mat_VarFree(v);
  };
  write("z.mat", [&](mat_t* m) {
    for (const auto& v : good_vars) {
      std::string text = v.text;
      std::vector<double> cm(v.values.size());
      for (int i = 0; i < v.rows && !v.is_text; ++i)
        for (int j = 0; j < v.cols; ++j)
          cm[static_cast<std::size_t>(j * v.rows + i)] =
              v.values[static_cast<std::size_t>(i * v.cols + j)];
      if (v.is_text)
        put(m, v.name.c_str(), MAT_C_CHAR, MAT_T_UINT8, {1, text.size()}, text.data(),
            MAT_COMPRESSION_NONE);
      else
        put(m, v.name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE,
            {static_cast<std::size_t>(v.rows), static_cast<std::size_t>(v.cols)}, cm.data(),
            MAT_COMPRESSION_ZLIB);
    }
  });
  const std::string z = tras::test::readFile(dir_ / "z.mat");
  std::size_t compressed = 0, doubles = 0;
  for (std::size_t p : variableOffsets(z)) compressed += u32(z, p) == 15;  // miCOMPRESSED
  for (const auto& v : good_vars) doubles += !v.is_text;
  EXPECT_GT(doubles, 10u);
  EXPECT_EQ(compressed, doubles);
  expectSameVariables(tras::exporter::readVariables((dir_ / "z.mat").string()), good_vars,
                      "compressed");
  const auto vz = tras::exporter::verify((dir_ / "z.mat").string());
  EXPECT_TRUE(vz.ok) << vz.error;

  double cube[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  float single[3] = {1, 2, 3};
  std::int32_t ints[3] = {1, 2, 3};
  const std::vector<std::pair<std::function<void(mat_t*)>, std::string>> bad = {
      {[&](mat_t* m) {
         put(m, "K_h", MAT_C_DOUBLE, MAT_T_DOUBLE, {2, 2, 2}, cube, MAT_COMPRESSION_NONE);
       },
       "variable 'K_h': expected a 2-D variable, got 2x2x2 double"},
      {[&](mat_t* m) {
         put(m, "K_h", MAT_C_SINGLE, MAT_T_SINGLE, {1, 3}, single, MAT_COMPRESSION_NONE);
       },
       "variable 'K_h': expected a real double matrix or a char array, got class single"},
      {[&](mat_t* m) {
         put(m, "K_h", MAT_C_INT32, MAT_T_INT32, {1, 3}, ints, MAT_COMPRESSION_ZLIB);
       },
       "variable 'K_h': expected a real double matrix or a char array, got class int32"},
  };
  for (const auto& [add, fragment] : bad) {
    write("bad.mat", add);
    std::string msg;
    try {
      tras::exporter::readVariables((dir_ / "bad.mat").string());
    } catch (const tras::InputError& e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find(fragment), std::string::npos) << fragment << ", got '" << msg << "'";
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
