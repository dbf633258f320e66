// The own MAT v5 reader (config/mat_v5) and the MAT mapping on top of it: the byte-by-byte
// fixtures (real rig-log layout, big-endian, MATLAB-style compressed) against their CSV twins,
// per-signal time alignment, messages that say what is there, and a table of bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "config/mat_v5.hpp"
#include "identify/series.hpp"
#include "tests/identify/mat_v5_fixtures.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;
using namespace tras::identify;
namespace mat = tras::config::mat;
namespace fx = tras::test::matfix;
using tras::test::matw::Bytes;
using tras::test::matw::Layout;
using tras::test::matw::Val;
using tras::test::matw::Writer;

namespace {

const std::string kFix = std::string(TRAS_SOURCE_DIR) + "/tests/identify/fixtures/";

Bytes readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(f), {});
}
std::string writeTemp(const std::string& name, const Bytes& b) {
  const fs::path p = fs::temp_directory_path() / ("tras_matv5_" + name);
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  return p.string();
}

SignalSource sig(const std::string& var, int k, int col = 1) {
  SignalSource s;
  s.var = var, s.signal = k, s.col = col;
  return s;
}
Mapping realMapping() {
  Mapping m;
  m.signals[kUh] = sig("rt_inputs", 1, 1);
  m.signals[kUv] = sig("rt_inputs", 1, 2);
  m.signals[kAlphaH] = sig("rt_angles", 1);
  m.signals[kAlphaV] = sig("rt_angles", 2);
  m.signals[kWh] = sig("rt_speeds", 1);
  m.signals[kWv] = sig("rt_speeds", 2);
  return m;
}
Mapping rigMapping() {
  Mapping m;
  for (int s = 0; s < kSignals; ++s) m.signals[s] = sig("rig", s / 2 + 1, s % 2 + 1);
  return m;
}

void expectSameSeries(const Series& a, const Series& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.Ts, b.Ts);
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a.t[k], b.t[k]) << k;
  for (int s = 0; s < kSignals; ++s) {
    ASSERT_EQ(a.s[s].size(), b.s[s].size()) << signalName(s);
    for (std::size_t k = 0; k < a.s[s].size(); ++k)
      ASSERT_EQ(a.s[s][k], b.s[s][k]) << signalName(s) << " sample " << k;
  }
}

// The InputError message of f(), or "" when f() succeeds.
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const tras::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MatV5Fixtures, CommittedFilesAreTheGeneratorsBytes) {
  EXPECT_EQ(readBytes(kFix + "rig_real_layout.mat"), fx::realLayout());
  EXPECT_EQ(readBytes(kFix + "rig_big_endian.mat"), fx::bigEndian());
  // The compressed file depends on zlib's output: decoded equality is checked below.
  const Bytes real = fx::realLayout();
  ASSERT_EQ(real.size(), 8128u);
  EXPECT_EQ(std::string(real.begin() + 116, real.begin() + 128),
            std::string("\0\0\0\0\0\0\0\0\0\x01IM", 12));
}

TEST(MatV5Reader, RealLayoutTree) {
  const auto f = mat::MatV5File::open(kFix + "rig_real_layout.mat");
  EXPECT_EQ(f.headerText(), "MATLAB 5.0 MAT-file");
  EXPECT_FALSE(f.bigEndian());
  EXPECT_EQ(f.variableList(), "rt_inputs, rt_angles, rt_speeds");
  EXPECT_EQ(f.variables()[0].offset, 128u);
  const mat::Array a = f.read("rt_angles");
  EXPECT_EQ(a.fieldList(), "time, signals, blockName");
  const mat::Array* sigs = a.field("signals");
  ASSERT_NE(sigs, nullptr);
  EXPECT_EQ(sigs->describe(), "1x2 struct");
  EXPECT_EQ(sigs->fieldList(), "values, dimensions, label, title, plotStyle, blockName");
  const mat::Array* az = sigs->field("values", 0);
  ASSERT_NE(az, nullptr);
  EXPECT_EQ(az->describe(), "51x1 single");
  EXPECT_EQ(az->real[10], static_cast<double>(0.1f));
  EXPECT_EQ(sigs->field("label", 1)->text, "pitch");
  EXPECT_EQ(sigs->field("title", 1)->describe(), "0x0 char");
  EXPECT_EQ(a.field("time")->real.front(), 0.0);
  const mat::Array sp = f.read("rt_speeds");
  EXPECT_EQ(sp.field("signals")->field("values", 0)->describe(), "50x1 int16");
  EXPECT_EQ(sp.field("signals")->field("values", 1)->real[49], 1250.0);  // int32, 1000 + 5 j
}

TEST(MatV5Reader, RealLayoutGivesTheCsvSeriesWithTheExtraSampleCut) {
  std::vector<std::string> w;
  const Series m = readSeries(kFix + "rig_real_layout.mat", realMapping(), {}, w);
  const Series c = readSeries(kFix + "rig_real_layout.csv", defaultCsvMapping(), {}, w);
  EXPECT_TRUE(w.empty());
  expectSameSeries(m, c);
  EXPECT_EQ(m.size(), 50u);
  EXPECT_NEAR(m.t.front(), 0.01, 1e-15);
  EXPECT_NEAR(m.Ts, 0.01, 1e-15);
  ASSERT_EQ(m.cuts.size(), 1u);
  EXPECT_EQ(m.cuts[0].source, "rt_angles.time");
  EXPECT_EQ(m.cuts[0].start, 1u);
  EXPECT_EQ(m.cuts[0].end, 0u);
  EXPECT_EQ(m.cuts[0].first, 0.0);
  EXPECT_NEAR(m.cuts[0].last, 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(m.s[kAlphaH][0], static_cast<float>(0.01));  // sample j = 1, single
}

TEST(MatV5Reader, BigEndianAndMatlabStyleGiveTheCsvSeries) {
  std::vector<std::string> w;
  const Series c = readSeries(kFix + "rig_struct_twin.csv", defaultCsvMapping(), {}, w);
  for (const char* f : {"rig_big_endian.mat", "rig_matlab_style.mat", "rig_struct_v5.mat"}) {
    SCOPED_TRACE(f);
    const Series m = readSeries(kFix + f, rigMapping(), {}, w);
    expectSameSeries(m, c);
    EXPECT_TRUE(m.cuts.empty());
  }
  const auto be = mat::MatV5File::open(kFix + "rig_big_endian.mat");
  EXPECT_TRUE(be.bigEndian());
  EXPECT_EQ(be.headerText().substr(0, 36), "MATLAB 5.0 MAT-file, Platform: SOL2,");
  const auto ml = mat::MatV5File::open(kFix + "rig_matlab_style.mat");
  EXPECT_EQ(ml.variableList(), "rig, pitch_deg, logsout");  // the subsystem element is unnamed
  EXPECT_TRUE(ml.variables()[0].compressed);
  EXPECT_EQ(ml.read("logsout").describe(),
            "MCOS object of class 'Simulink.SimulationData.Dataset'");
  EXPECT_EQ(ml.read("rig").field("signals")->field("label", 1)->text, "angles");
  EXPECT_EQ(ml.read("rig").field("signals")->field("values", 2)->real[2 * 50 - 1],
            tras::test::fixtureValue(5, 49));  // stored as miUINT16
}

TEST(MatV5Reader, MessagesSayWhatIsThere) {
  std::vector<std::string> w;
  // An MCOS log: how to save it instead.
  Mapping m = rigMapping();
  m.signals[kUh] = sig("logsout", 1);
  std::string e = errorOf([&] { readSeries(kFix + "rig_matlab_style.mat", m, {}, w); });
  EXPECT_NE(e.find("MCOS object of class 'Simulink.SimulationData.Dataset'"), std::string::npos)
      << e;
  EXPECT_NE(e.find("'Structure with time'"), std::string::npos) << e;
  EXPECT_NE(e.find("To Workspace / To File"), std::string::npos) << e;
  // signals(k) without 'values': the fields that are there.
  Writer wr{Layout{}};
  Val sigs = tras::test::matw::structure(
      1, 1, {"data", "label"},
      {tras::test::matw::matrix(3, 1, {1, 2, 3}), tras::test::matw::chars("x")});
  Val v = tras::test::matw::structure(1, 1, {"time", "signals"},
                                      {tras::test::matw::matrix(3, 1, {0, 0.01, 0.02}), sigs});
  const std::string f = writeTemp("novalues.mat", wr.file({{"log", v}}));
  Mapping m2;
  m2.signals[kAlphaH] = sig("log", 1);
  e = errorOf([&] { readSeries(f, m2, {}, w); });
  EXPECT_NE(e.find("signals(1) has no field 'values'; its fields: data, label"), std::string::npos)
      << e;
  // A variable that is not there: the list of those that are.
  m2.signals[kAlphaH] = sig("rt_nope", 1);
  e = errorOf([&] { readSeries(kFix + "rig_real_layout.mat", m2, {}, w); });
  EXPECT_NE(e.find("not found in the file (variables: rt_inputs, rt_angles, rt_speeds)"),
            std::string::npos)
      << e;
  // A signal index beyond the struct array.
  m2.signals[kAlphaH] = sig("rt_angles", 3);
  e = errorOf([&] { readSeries(kFix + "rig_real_layout.mat", m2, {}, w); });
  EXPECT_NE(e.find("expected signal 1..2, got 3 (signals is 1x2 struct)"), std::string::npos) << e;
}

namespace {
// Two structures with time: a (samples ja0..ja1, step 0.01) and b (times tb).
std::string twoClocks(const std::string& name, int ja0, int ja1, std::vector<double> tb) {
  Writer w{Layout{}};
  const std::size_t nb = tb.size();
  std::vector<double> vb(nb, -0.4);
  Val a = fx::structureWithTime(
      fx::times(ja0, ja1),
      {fx::signalFields(tras::test::matw::matrix(static_cast<std::size_t>(ja1 - ja0 + 1), 1,
                                                 fx::col(2, ja0, ja1)),
                        1, "a", tras::test::matw::miUINT16)},
      "a", tras::test::matw::miUINT16);
  Val b = fx::structureWithTime(
      std::move(tb),
      {fx::signalFields(tras::test::matw::matrix(nb, 1, vb), 1, "b", tras::test::matw::miUINT16)},
      "b", tras::test::matw::miUINT16);
  return writeTemp(name, w.file({{"a", a}, {"b", b}}));
}
Mapping twoMapping() {
  Mapping m;
  m.signals[kAlphaH] = sig("a", 1);
  m.signals[kAlphaV] = sig("b", 1);
  return m;
}
}  // namespace

TEST(MatV5Alignment, CutsBothEndsToTheCommonRange) {
  std::vector<double> tb;
  for (int j = 5; j <= 60; ++j) tb.push_back(fx::timeOf(j));
  const std::string f = twoClocks("ends.mat", 0, 40, tb);
  std::vector<std::string> w;
  const Series s = readSeries(f, twoMapping(), {}, w);
  ASSERT_EQ(s.size(), 36u);  // samples 5..40
  EXPECT_NEAR(s.t.front(), 0.05, 1e-15);
  EXPECT_NEAR(s.t.back(), 0.40, 1e-15);
  EXPECT_EQ(s.s[kAlphaH][0], tras::test::fixtureValue(2, 5));
  ASSERT_EQ(s.cuts.size(), 2u);
  EXPECT_EQ(s.cuts[0].source, "a.time");
  EXPECT_EQ(s.cuts[0].start, 5u);
  EXPECT_EQ(s.cuts[0].end, 0u);
  EXPECT_EQ(s.cuts[1].source, "b.time");
  EXPECT_EQ(s.cuts[1].start, 0u);
  EXPECT_EQ(s.cuts[1].end, 20u);
  // Both structures on one explicit time (t: a): the same result.
  Mapping m = twoMapping();
  SignalSource t;
  t.var = "a";
  m.time = t;
  expectSameSeries(readSeries(f, m, {}, w), s);
}

TEST(MatV5Alignment, MatchesWithinTolerance) {
  std::vector<double> tb;
  for (int j = 0; j <= 40; ++j) tb.push_back(fx::timeOf(j) + 5e-12);  // < 1e-9 Ts = 1e-11
  std::vector<std::string> w;
  const Series s = readSeries(twoClocks("tol.mat", 0, 40, tb), twoMapping(), {}, w);
  EXPECT_EQ(s.size(), 41u);
  EXPECT_TRUE(s.cuts.empty());
}

TEST(MatV5Alignment, RefusesGridsThatDiffer) {
  std::vector<std::string> w;
  std::vector<double> half, slow, late;
  for (int j = 0; j <= 40; ++j) half.push_back(fx::timeOf(j) + 0.005);
  for (int j = 0; j <= 20; ++j) slow.push_back(0.02 * j);
  for (int j = 0; j <= 40; ++j) late.push_back(fx::timeOf(j) + 3e-11);
  std::string e =
      errorOf([&] { readSeries(twoClocks("half.mat", 0, 40, half), twoMapping(), {}, w); });
  EXPECT_NE(e.find("time 'a.time' vs 'b.time'"), std::string::npos) << e;
  EXPECT_NE(e.find("an offset that is not a whole number of samples"), std::string::npos) << e;
  e = errorOf([&] { readSeries(twoClocks("slow.mat", 0, 40, slow), twoMapping(), {}, w); });
  EXPECT_NE(e.find("a different sample time (0.02 s vs 0.01 s)"), std::string::npos) << e;
  e = errorOf([&] { readSeries(twoClocks("late.mat", 0, 40, late), twoMapping(), {}, w); });
  EXPECT_NE(e.find("tolerance 1e-9 Ts"), std::string::npos) << e;
  std::vector<double> apart;
  for (int j = 100; j <= 140; ++j) apart.push_back(fx::timeOf(j));
  e = errorOf([&] { readSeries(twoClocks("apart.mat", 0, 40, apart), twoMapping(), {}, w); });
  EXPECT_NE(e.find("the time vectors do not overlap"), std::string::npos) << e;
  // A signal whose length differs from its own time vector's.
  Writer wr{Layout{}};
  Val a = fx::structureWithTime(fx::times(0, 9),
                                {fx::signalFields(tras::test::matw::matrix(9, 1, fx::col(2, 0, 8)),
                                                  1, "a", tras::test::matw::miUINT16)},
                                "a", tras::test::matw::miUINT16);
  Mapping m;
  m.signals[kAlphaH] = sig("a", 1);
  e = errorOf([&] { readSeries(writeTemp("len.mat", wr.file({{"a", a}})), m, {}, w); });
  EXPECT_NE(e.find("signal 'alpha_h': length mismatch: 9 samples, but its time 'a.time' has 10"),
            std::string::npos)
      << e;
}

TEST(MatV5Reader, EveryNumericClassAndStorageTypeBothEndians) {
  namespace mw = tras::test::matw;
  struct C {
    int cls;
    std::uint32_t type;
    const char* name;
  };
  const C classes[] = {
      {6, mw::miDOUBLE, "double"},  {7, mw::miSINGLE, "single"},  {8, mw::miINT8, "int8"},
      {9, mw::miUINT8, "uint8"},    {10, mw::miINT16, "int16"},   {11, mw::miUINT16, "uint16"},
      {12, mw::miINT32, "int32"},   {13, mw::miUINT32, "uint32"}, {14, mw::miINT64, "int64"},
      {15, mw::miUINT64, "uint64"}, {6, mw::miUINT8, "double"},   {6, mw::miINT16, "double"}};
  for (bool be : {false, true}) {
    Layout l;
    l.big_endian = be;
    Writer wr(l);
    std::vector<std::pair<std::string, Val>> vars;
    for (std::size_t i = 0; i < std::size(classes); ++i) {
      const bool sign = classes[i].type == mw::miINT8 || classes[i].type == mw::miINT16 ||
                        classes[i].type == mw::miINT32 || classes[i].type == mw::miINT64;
      vars.push_back(
          {std::string(1, 'a' + static_cast<char>(i)),
           mw::matrix(1, 3, {sign ? -7.0 : 7.0, 0, 100}, classes[i].cls, classes[i].type)});
    }
    const auto f = mat::MatV5File::fromBytes(wr.file(vars), "classes.mat");
    for (std::size_t i = 0; i < std::size(classes); ++i) {
      SCOPED_TRACE(std::string(classes[i].name) + (be ? " big-endian" : " little-endian"));
      const mat::Array a = f.read(std::string(1, 'a' + static_cast<char>(i)));
      EXPECT_EQ(a.describe(), std::string("1x3 ") + classes[i].name);
      ASSERT_TRUE(a.isNumeric());
      EXPECT_EQ(std::abs(a.real[0]), 7.0);
      EXPECT_EQ(a.real[2], 100.0);
    }
  }
  // Logical: uint8 data with the logical flag.
  Writer wr{Layout{}};
  Bytes b =
      wr.file({{"flag", tras::test::matw::matrix(2, 1, {1, 0}, 9, tras::test::matw::miUINT8)}});
  b[128 + 8 + 8 + 1] = 0x02;  // array flags byte 1: logical
  const mat::Array lg = mat::MatV5File::fromBytes(b, "logical.mat").read("flag");
  EXPECT_EQ(lg.describe(), "2x1 logical");
  EXPECT_TRUE(lg.isNumeric());
  EXPECT_EQ(lg.real[0], 1.0);
}

TEST(MatV5Alignment, RigSizedRecordOneSampleEarlier) {
  // The real log's shape: 12001 samples from t = 0 against 12000 from t = 0.01 (120 s, 100 Hz).
  std::vector<double> tb;
  for (int j = 1; j <= 12000; ++j) tb.push_back(fx::timeOf(j));
  const Series s = readMatRaw(twoClocks("rig_sized.mat", 0, 12000, tb), twoMapping());
  ASSERT_EQ(s.size(), 12000u);
  EXPECT_EQ(s.t.front(), 0.01);
  EXPECT_EQ(s.t.back(), fx::timeOf(12000));
  EXPECT_EQ(s.s[kAlphaH][0], tras::test::fixtureValue(2, 1));
  EXPECT_EQ(s.s[kAlphaH][11999], tras::test::fixtureValue(2, 12000));
  ASSERT_EQ(s.cuts.size(), 1u);
  EXPECT_EQ(s.cuts[0].source, "a.time");
  EXPECT_EQ(s.cuts[0].start, 1u);
  EXPECT_EQ(s.cuts[0].end, 0u);
}
