// Data input: CSV with a column mapping, .mat structure-with-time fixtures (v5 and v7.3,
// written by make_mat_fixtures.cpp), and one test per data check.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>

#include "identify/series.hpp"
#include "tests/identify/mat_fixture_values.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;
using namespace tras::identify;

namespace {

const std::string kFix = std::string(TRAS_SOURCE_DIR) + "/tests/identify/fixtures/";

using tras::test::fixtureValue;  // the fixture generator's formulas

SignalSource matVar(const std::string& var, double scale) {
  SignalSource s;
  s.var = var;
  s.scale = scale;
  return s;
}

Mapping structMapping() {
  Mapping m;  // time from rig.time (the first structure mapped)
  for (int s = 0; s < kSignals; ++s) {
    SignalSource src;
    src.var = "rig";
    src.signal = s / 2 + 1;
    src.col = s % 2 + 1;
    m.signals[s] = src;
  }
  return m;
}

std::string writeCsv(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("tras_identify_" + name);
  std::ofstream(p) << text;
  return p.string();
}

std::string goodCsv(int n, const std::function<std::string(int)>& row) {
  std::string s = "time_s,uh,uv,azimuth,pitch,tail_rpm,main_rpm\n";
  for (int k = 0; k < n; ++k) s += row(k) + "\n";
  return s;
}

std::string row(double t, double ah, double av) {
  char b[200];
  std::snprintf(b, sizeof b, "%.6f,0.1,0.3,%.6f,%.6f,100,1500", t, ah, av);
  return b;
}

Mapping csvMapping() {
  Mapping m;
  m.time = csvColumn("time_s");
  const char* cols[] = {"uh", "uv", "azimuth", "pitch", "tail_rpm", "main_rpm"};
  for (int i = 0; i < kSignals; ++i) m.signals[i] = csvColumn(cols[i]);
  return m;
}

// Expects an InputError whose message contains every one of `parts`.
void expectError(const std::function<void()>& f, std::initializer_list<std::string> parts) {
  try {
    f();
    FAIL() << "expected an InputError";
  } catch (const tras::InputError& e) {
    const std::string msg = e.what();
    for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << msg << " lacks " << p;
  }
}

}  // namespace

TEST(IdentifySeries, ReadsSimulinkStructureWithTimeV5AndV73) {
  for (const char* f : {"rig_struct_v5.mat", "rig_struct_v73.mat"}) {
    std::vector<std::string> w;
    const Series s = readSeries(kFix + f, structMapping(), {}, w);
    ASSERT_EQ(s.size(), 50u) << f;
    EXPECT_NEAR(s.Ts, 0.01, 1e-12);
    EXPECT_TRUE(w.empty());
    for (int sig = 0; sig < kSignals; ++sig)
      for (int k : {0, 1, 17, 49})
        EXPECT_DOUBLE_EQ(s.s[sig][k], fixtureValue(sig, k)) << f << " " << sig;
    EXPECT_DOUBLE_EQ(s.t[49], 0.49);
  }
}

TEST(IdentifySeries, MatPlainVariableWithScale) {
  Mapping m = structMapping();
  m.signals[kAlphaV] = matVar("pitch_deg", std::numbers::pi / 180);
  std::vector<std::string> w;
  const Series s = readSeries(kFix + "rig_struct_v73.mat", m, {}, w);
  EXPECT_NEAR(s.s[kAlphaV][10], fixtureValue(3, 10), 1e-12);
}

TEST(IdentifySeries, CsvWithColumnMapping) {
  const std::string f =
      writeCsv("map.csv", goodCsv(20, [](int k) { return row(0.01 * k, 0.001 * k, -0.4); }));
  std::vector<std::string> w;
  const Series s = readSeries(f, csvMapping(), {}, w);
  ASSERT_EQ(s.size(), 20u);
  EXPECT_DOUBLE_EQ(s.s[kAlphaH][7], 0.007);
  EXPECT_DOUBLE_EQ(s.s[kWv][3], 1500);
}

TEST(IdentifySeries, RefusesNonIncreasingTime) {
  const std::string f =
      writeCsv("time.csv", goodCsv(20, [](int k) { return row(k == 9 ? 0.07 : 0.01 * k, 0, 0); }));
  std::vector<std::string> w;
  expectError([&] { readSeries(f, csvMapping(), {}, w); },
              {f, "time, sample 9", "strictly increasing"});
}

TEST(IdentifySeries, RefusesNonUniformSamplingUnlessResampled) {
  const std::string f = writeCsv("uniform.csv", goodCsv(20, [](int k) {
                                   return row(0.01 * k + (k >= 12 ? 0.005 : 0), 0.01 * k, 0);
                                 }));
  std::vector<std::string> w;
  expectError([&] { readSeries(f, csvMapping(), {}, w); },
              {f, "time, sample 12", "uniform sampling"});
  ReadOptions o;
  o.resample = true;
  o.Ts = 0.01;
  const Series s = readSeries(f, csvMapping(), o, w);
  EXPECT_EQ(w.size(), 1u);
  EXPECT_NEAR(s.t[15] - s.t[0], 0.15, 1e-12);
  // alpha_h = 0.01 k at t = 0.01 k (+0.005 from k = 12): linear interpolation at t = 0.15.
  EXPECT_NEAR(s.s[kAlphaH][15], 0.13 + (0.15 - 0.135) / 0.01 * 0.01, 1e-9);
}

TEST(IdentifySeries, RefusesNanInCsvAndMat) {
  const std::string f =
      writeCsv("nan.csv", goodCsv(20, [](int k) {
                 return k == 5 ? std::string("0.05,0.1,0.3,nan,0,100,1500") : row(0.01 * k, 0, 0);
               }));
  std::vector<std::string> w;
  expectError([&] { readSeries(f, csvMapping(), {}, w); }, {f, "azimuth"});
  expectError([&] { readSeries(kFix + "bad_nan_v73.mat", structMapping(), {}, w); },
              {"bad_nan_v73.mat", "signal 'alpha_v', sample 7", "finite"});
}

TEST(IdentifySeries, RefusesLengthMismatch) {
  std::vector<std::string> w;
  expectError([&] { readSeries(kFix + "bad_length_v5.mat", structMapping(), {}, w); },
              {"bad_length_v5.mat", "signal 'w_h'", "length mismatch: 49"});
}

TEST(IdentifySeries, RefusesDegreesWhereRadiansExpected) {
  const std::string f =
      writeCsv("deg.csv", goodCsv(20, [](int k) { return row(0.01 * k, 0, -28.0 + k); }));
  std::vector<std::string> w;
  expectError([&] { readSeries(f, csvMapping(), {}, w); },
              {f, "signal 'alpha_v', sample 0", "degrees"});
  Mapping m = structMapping();
  m.signals[kAlphaV] = matVar("pitch_deg", 1.0);
  expectError([&] { readSeries(kFix + "rig_struct_v5.mat", m, {}, w); },
              {"signal 'alpha_v'", "degrees"});
}

TEST(IdentifySeries, WarnsOnRotorSpeedInRadPerSecond) {
  std::string s = "t,u_h,u_v,w_h_rpm\n";
  for (int k = 0; k < 20; ++k)
    s += std::to_string(0.01 * k) + ",0.5,0.3," + std::to_string(60.0 + k) + "\n";
  const std::string f = writeCsv("rads.csv", s);
  std::vector<std::string> w;
  const Series ser = readSeries(f, defaultCsvMapping(), {}, w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("rad/s"), std::string::npos);
  EXPECT_FALSE(ser.has(kAlphaH));  // default mapping: absent columns are allowed
}
