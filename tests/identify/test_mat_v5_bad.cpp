// Bad MAT v5 input, table-driven: every case its bytes and the fragment its InputError must
// carry (file layer: the reader; identification layer: the mapping on top). Then sweeps:
// every truncation of the three fixtures is refused, and byte mutations never crash. Crashes
// found by tests/fuzz/fuzz_mat_v5.cpp are kept here as regression cases.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "config/mat_v5.hpp"
#include "identify/series.hpp"
#include "tests/identify/mat_v5_fixtures.hpp"
#include "util/error.hpp"

namespace mat = tras::config::mat;
namespace fx = tras::test::matfix;
namespace w = tras::test::matw;
using w::Bytes;
using namespace tras::identify;

namespace {

const w::Writer W{w::Layout{}};

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}
Bytes u32s(std::initializer_list<std::uint32_t> v) {
  Bytes b;
  for (auto x : v) W.put32(b, x);
  return b;
}
Bytes flags(std::uint32_t cls, std::uint32_t bits = 0) {
  return W.element(w::miUINT32, u32s({cls | (bits << 8), 0}));
}
Bytes dims(std::initializer_list<std::int32_t> d) {
  Bytes b;
  for (auto x : d) W.put32(b, static_cast<std::uint32_t>(x));
  return W.element(w::miINT32, b);
}
Bytes name(const std::string& s) {
  return W.element(w::miINT8, Bytes(s.begin(), s.end()));
}
Bytes dbl(std::vector<double> v) {
  return W.element(w::miDOUBLE, W.encode(w::miDOUBLE, v));
}
Bytes mm(std::initializer_list<Bytes> parts) {
  return W.element(w::miMATRIX, cat(parts), false);
}
Bytes file(std::initializer_list<Bytes> vars) {
  Bytes b = W.header();
  for (const auto& v : vars) b.insert(b.end(), v.begin(), v.end());
  return b;
}
Bytes scalar(const std::string& n = "x") {
  return mm({flags(6), dims({1, 1}), name(n), dbl({1})});
}
Bytes fieldLen(std::int32_t n) {
  return W.element(w::miINT32, u32s({static_cast<std::uint32_t>(n)}));
}
Bytes fieldNames(std::initializer_list<std::string> names, std::size_t len) {
  Bytes b;
  for (const auto& n : names) {
    Bytes f(len, 0);
    std::copy(n.begin(), n.end(), f.begin());
    b.insert(b.end(), f.begin(), f.end());
  }
  return W.element(w::miINT8, b, false);
}
Bytes compressed(const Bytes& element) {
  uLongf n = compressBound(static_cast<uLong>(element.size()));
  Bytes z(n);
  compress2(z.data(), &n, element.data(), static_cast<uLong>(element.size()), 6);
  z.resize(n);
  return cat({u32s({w::miCOMPRESSED, static_cast<std::uint32_t>(z.size())}), z});
}
Bytes nestedCells(int depth) {
  Bytes v = scalar("");
  for (int k = 0; k < depth; ++k) v = mm({flags(1), dims({1, 1}), name(""), v});
  return v;
}
// A structure with time `x` (3 samples) whose signals(1).values is `values`.
Bytes withValues(const Bytes& values, std::int32_t len = 32) {
  const Bytes sigs = mm({flags(2), dims({1, 1}), name(""), fieldLen(len),
                         fieldNames({"values"}, static_cast<std::size_t>(len)), values});
  return mm({flags(2), dims({1, 1}), name("x"), fieldLen(len),
             fieldNames({"time", "signals"}, static_cast<std::size_t>(len)),
             mm({flags(6), dims({3, 1}), name(""), dbl({0, 0.01, 0.02})}), sigs});
}

enum class Op { Reader, Series };
struct Case {
  const char* what;
  Bytes bytes;
  std::string fragment;
  Op op = Op::Reader;
  std::size_t max_inflated = std::size_t{1} << 31;
};

// Opens the image and reads every named variable (or "x" when there is none).
void readAll(const Bytes& b, const mat::Limits& lim) {
  const auto f = mat::MatV5File::fromBytes(b, "case.mat", lim);
  for (const auto& v : f.variables()) (void)f.read(v.name);
  if (f.variables().empty()) (void)f.read("x");
}

std::string tempFile(const Bytes& b) {
  const auto p = std::filesystem::temp_directory_path() / "tras_matv5_bad_case.mat";
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  return p.string();
}

std::string run(const Case& c) {
  try {
    if (c.op == Op::Reader) {
      mat::Limits lim;
      lim.max_inflated = c.max_inflated;
      readAll(c.bytes, lim);
    } else {
      Mapping m;
      SignalSource s;
      s.var = "x", s.signal = 1;
      m.signals[kAlphaH] = s;
      std::vector<std::string> warn;
      readSeries(tempFile(c.bytes), m, {}, warn);
    }
  } catch (const tras::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::vector<Case> cases() {
  Bytes noEndian = W.header(), v73 = W.header(), v3 = W.header();
  noEndian[126] = 'X', noEndian[127] = 'X';
  v73[124] = 0x00, v73[125] = 0x02;
  v3[124] = 0x00, v3[125] = 0x03;
  const Bytes good = compressed(scalar());
  // The declared size matches what is there; the deflate stream itself ends early.
  const Bytes cut = cat({u32s({w::miCOMPRESSED, static_cast<std::uint32_t>(good.size() - 14)}),
                         Bytes(good.begin() + 8, good.end() - 6)});
  Bytes smallBad = cat({u32s({(7u << 16) | w::miINT8}), Bytes(4, 'x')});
  Bytes fnZeroNames = Bytes(8, 0);
  return {
      // ---- header -----------------------------------------------------------------------------
      {"empty file", {}, "shorter than the 128-byte header"},
      {"short header", Bytes(100, ' '), "100 bytes, shorter than the 128-byte header"},
      {"no endian indicator", noEndian, "no endian indicator 'IM'/'MI'"},
      {"v7.3 header", v73, "a MAT v7.3 (HDF5) file"},
      {"unknown version", v3, "unknown MAT version 0x0300"},
      {"header only (zero variables)", W.header(), "not found in the file (variables: none)"},
      // ---- top-level elements -----------------------------------------------------------------
      {"top-level wrong tag", file({dbl({1})}), "expected a variable (miMATRIX or miCOMPRESSED"},
      {"trailing bytes", cat({file({scalar()}), Bytes{1, 2, 3}}), "truncated: 3 bytes left"},
      {"declared size beyond the file", file({u32s({14, 1000000}), Bytes(8, 0)}),
       "declares 1000000 bytes, but only 8 are left"},
      {"small data element of 7 bytes", file({smallBad}), "declares 7 bytes (at most 4)"},
      // ---- array header -----------------------------------------------------------------------
      {"flags wrong tag", file({mm({dbl({6}), dims({1, 1}), name("x")})}),
       "expected the array flags (miUINT32, 8 bytes), got miDOUBLE"},
      {"unknown class 42", file({mm({flags(42), dims({1, 1}), name("x")})}),
       "unknown array class 42 (expected 1..17)"},
      {"unknown class 0", file({mm({flags(0), dims({1, 1}), name("x")})}), "unknown array class 0"},
      {"dimensions wrong tag", file({mm({flags(6), dbl({1}), name("x")})}),
       "expected the dimensions (miINT32, at least 2), got miDOUBLE"},
      {"one dimension", file({mm({flags(6), dims({1}), name("x")})}),
       "expected the dimensions (miINT32, at least 2), got miINT32 with 4 bytes"},
      {"negative dimension", file({mm({flags(6), dims({-1, 1}), name("x"), dbl({})})}),
       "negative dimension -1"},
      {"dimensions overflow",
       file({mm({flags(6), dims({2147483647, 2147483647, 2147483647, 2147483647}), name("x")})}),
       "overflow the element count"},
      {"name wrong tag", file({mm({flags(6), dims({1, 1}), dbl({1}), dbl({1})})}),
       "expected the array name (miINT8), got miDOUBLE"},
      // ---- numeric data -----------------------------------------------------------------------
      {"huge declared dims (1e10 doubles in 16 bytes)",
       file({mm({flags(6), dims({100000, 100000}), name("x"), dbl({1, 2})})}),
       "need 10000000000 elements"},
      {"data count mismatch", file({mm({flags(6), dims({3, 1}), name("x"), dbl({1, 2})})}),
       "the data holds 16 bytes of miDOUBLE, but the dimensions 3x1 need 3 elements"},
      {"data not a multiple of the type",
       file({mm({flags(6), dims({1, 1}), name("x"), W.element(w::miDOUBLE, Bytes(12, 0))})}),
       "the data holds 12 bytes of miDOUBLE"},
      {"data wrong tag", file({mm({flags(6), dims({1, 1}), name("x"), scalar("")})}),
       "expected numeric data, got miMATRIX (wrong tag)"},
      {"data missing", file({mm({flags(6), dims({1, 1}), name("x")})}),
       "truncated: expected the real part"},
      // ---- char -------------------------------------------------------------------------------
      {"char bomb (2e9 characters in 2 bytes)",
       file({mm(
           {flags(4), dims({1, 2000000000}), name("x"), W.element(w::miUINT16, Bytes{'a', 0})})}),
       "need 2000000000 characters"},
      {"char wrong tag", file({mm({flags(4), dims({1, 1}), name("x"), dbl({1})})}),
       "expected character data, got miDOUBLE"},
      // ---- struct -----------------------------------------------------------------------------
      {"field name length 0 with names",
       file({mm({flags(2), dims({1, 1}), name("x"), fieldLen(0), fieldNames({"a"}, 8)})}),
       "field name length 0 does not divide the 8 bytes of field names"},
      {"field name length huge",
       file({mm({flags(2), dims({1, 1}), name("x"), fieldLen(2147483647), fieldNames({"a"}, 8)})}),
       "field name length 2147483647 does not divide"},
      {"field name length negative",
       file({mm({flags(2), dims({1, 1}), name("x"), fieldLen(-5), fieldNames({"a"}, 8)})}),
       "field name length -5 does not divide"},
      {"field name length wrong tag", file({mm({flags(2), dims({1, 1}), name("x"), dbl({32})})}),
       "expected the field name length (miINT32, 4 bytes), got miDOUBLE"},
      {"empty field name",
       file({mm({flags(2), dims({1, 1}), name("x"), fieldLen(8),
                 W.element(w::miINT8, fnZeroNames, false), scalar("")})}),
       "field 1 has no name"},
      {"duplicate field",
       file({mm({flags(2), dims({1, 1}), name("x"), fieldLen(8), fieldNames({"a", "a"}, 8),
                 scalar(""), scalar("")})}),
       "field 'a' appears twice"},
      {"field element wrong tag",
       file({mm({flags(2), dims({1, 1}), name("x"), fieldLen(8), fieldNames({"a"}, 8), dbl({1})})}),
       "x(1).a, byte 200: expected a miMATRIX element, got miDOUBLE"},
      {"field element missing",
       file({mm({flags(2), dims({1, 1}), name("x"), fieldLen(8), fieldNames({"a", "b"}, 8),
                 scalar("")})}),
       "x(1).b, byte 272: truncated: expected the element"},
      {"struct bomb (2e9 elements)",
       file({mm({flags(2), dims({2000000000, 1}), name("x"), fieldLen(8), fieldNames({"a"}, 8)})}),
       "declares 2000000000x1 elements, more than the 0 bytes left can hold"},
      {"cell bomb (1e9 elements)",
       file({mm({flags(1), dims({1000000000, 1}), name("x"), scalar("")})}),
       "declares 1000000000x1 elements, more than the 64 bytes left can hold"},
      {"nesting depth bomb (100 cells)", file({[] {
         Bytes v = nestedCells(100);
         // name the outermost "x"
         return mm({flags(1), dims({1, 1}), name("x"), v});
       }()}),
       "nested deeper than 64 levels"},
      // ---- compressed -------------------------------------------------------------------------
      {"corrupt compressed data", file({u32s({15, 16}), Bytes(16, 0x55)}),
       "corrupt compressed data (zlib:"},
      {"compressed stream ends early", file({cut}), "the compressed data ends after"},
      {"compressed non-matrix", file({compressed(dbl({1, 2}))}),
       "the compressed element holds miDOUBLE, expected a miMATRIX"},
      {"compressed 4 GB declared in 30 bytes", file({compressed(u32s({14, 0xfffffff0u}))}),
       "declares 4294967280 bytes uncompressed, more than the limit of 2147483648"},
      {"compressed beyond a small limit", file({good}),
       "declares 56 bytes uncompressed, more than the limit of 40", Op::Reader, 40},
      // ---- the mapping on top (identification) -------------------------------------------------
      {"MCOS timeseries",
       file({mm({flags(17), name("x"), name("MCOS"), name("timeseries"),
                 mm({flags(13), dims({1, 2}), name(""), W.element(w::miUINT32, u32s({1, 2}))})})}),
       "is a MCOS object of class 'timeseries', which cannot be read; save the log as 'Structure "
       "with time'",
       Op::Series},
      {"complex values",
       file({withValues(
           mm({flags(6, 0x08), dims({3, 1}), name(""), dbl({1, 2, 3}), dbl({0, 0, 0})}))}),
       "is complex (3x1 complex double), expected real values", Op::Series},
      {"sparse values", file({withValues(mm({flags(5), dims({3, 1}), name("")}))}),
       "expected a real numeric vector or matrix, got 3x1 sparse", Op::Series},
      {"char values",
       file({withValues(
           mm({flags(4), dims({1, 3}), name(""), W.element(w::miUINT8, Bytes{'a', 'b', 'c'})}))}),
       "expected a real numeric vector or matrix, got 1x3 char", Op::Series},
      {"empty miMATRIX as values", file({withValues(W.element(w::miMATRIX, {}, false))}),
       "expected column 1..0, got 1 (0x0 double)", Op::Series},
      {"zero-size values", file({withValues(mm({flags(6), dims({0, 1}), name(""), dbl({})}))}),
       "length mismatch: 0 samples, but its time 'x.time' has 3", Op::Series},
      {"64-char field names, named elements: fine",
       file({withValues(mm({flags(6), dims({3, 1}), name("values"), dbl({0.1, 0.2, 0.3})}), 64)}),
       "(no error)", Op::Series},
      {"struct without fields (length 0)",
       file(
           {mm({flags(2), dims({1, 1}), name("x"), fieldLen(0), W.element(w::miINT8, {}, false)})}),
       "expected a field 'signals'; the struct has fields: none", Op::Series},
      {"no time field", file({[] {
         return mm({flags(2), dims({1, 1}), name("x"), fieldLen(8), fieldNames({"signals"}, 8),
                    mm({flags(2), dims({1, 1}), name(""), fieldLen(8), fieldNames({"values"}, 8),
                        mm({flags(6), dims({3, 1}), name(""), dbl({1, 2, 3})})})});
       }()}),
       "the structure has no field 'time' (its fields: signals)", Op::Series},
      {"signals not a struct",
       file({mm({flags(2), dims({1, 1}), name("x"), fieldLen(8), fieldNames({"time", "signals"}, 8),
                 scalar(""), scalar("")})}),
       "x').signals: expected a struct array, got 1x1 double", Op::Series},
      {"structure 1x2",
       file({mm({flags(2), dims({1, 2}), name("x"), fieldLen(8), fieldNames({"a"}, 8), scalar(""),
                 scalar("")})}),
       "expected a 1x1 structure with time, got 1x2 struct", Op::Series},
      {"plain variable", file({scalar()}), "expected a Simulink structure with time", Op::Series},
  };
}

}  // namespace

TEST(MatV5BadInput, EveryCaseItsMessage) {
  int n = 0;
  for (const Case& c : cases()) {
    const std::string e = run(c);
    EXPECT_NE(e.find(c.fragment), std::string::npos)
        << c.what << ":\n  got " << e << "\n  want " << c.fragment;
    if (c.fragment != "(no error)" && c.op == Op::Reader) {
      EXPECT_NE(e.find("case.mat: "), std::string::npos) << c.what << ": " << e;
    }
    ++n;
  }
  EXPECT_GE(n, 50);
}

TEST(MatV5BadInput, EveryTruncationIsRefused) {
  int refused = 0;
  for (const Bytes& full : {fx::realLayout(), fx::bigEndian(), fx::matlabStyle()}) {
    const auto names = mat::MatV5File::fromBytes(full, "full.mat").variables();
    for (std::size_t len = 0; len < full.size(); ++len) {
      const Bytes b(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(len));
      std::string e;
      try {
        const auto f = mat::MatV5File::fromBytes(b, "cut.mat");
        for (const auto& v : names) (void)f.read(v.name);
      } catch (const tras::InputError& x) {
        e = x.what();
      }
      const bool ok = e.find("truncated") != std::string::npos ||
                      e.find("shorter than the 128-byte header") != std::string::npos ||
                      e.find("compressed data ends") != std::string::npos ||
                      e.find("not found in the file") != std::string::npos;
      ASSERT_TRUE(ok) << "cut at " << len << " of " << full.size() << ": '" << e << "'";
      ++refused;
    }
  }
  EXPECT_EQ(refused, 8128 + 5160 + 2609);
}

TEST(MatV5BadInput, MutatedBytesNeverCrash) {
  // Every byte of the real layout set to 0x00, 0xff and 0x80 in turn: InputError or a tree.
  const Bytes full = fx::realLayout();
  int refused = 0, read = 0;
  for (std::size_t k = 0; k < full.size(); ++k)
    for (std::uint8_t v : {std::uint8_t{0x00}, std::uint8_t{0xff}, std::uint8_t{0x80}}) {
      Bytes b = full;
      b[k] = v;
      try {
        const auto f = mat::MatV5File::fromBytes(b, "m.mat");
        for (const auto& x : f.variables()) (void)f.read(x.name);
        ++read;
      } catch (const tras::InputError&) {
        ++refused;
      }
    }
  EXPECT_EQ(refused + read, 3 * 8128);
  std::printf("mutations: %d refused, %d read\n", refused, read);
  EXPECT_GT(refused, 1000);
}
