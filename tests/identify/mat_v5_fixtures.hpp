#pragma once
// The byte-by-byte MAT v5 fixtures (tests/identify/fixtures/*.mat and their .csv twins): built
// here from fixtureValue(), written by make_mat_v5_fixtures.cpp, re-built and compared byte for
// byte by test_mat_v5.cpp. Sample j is at t = 0.01 j and holds fixtureValue(s, j).
#include <cstdio>
#include <string>
#include <vector>

#include "tests/identify/mat_fixture_values.hpp"
#include "tests/identify/mat_v5_writer.hpp"

namespace tras::test::matfix {

using namespace tras::test::matw;

inline double timeOf(int j) {
  return 0.01 * j;
}

/// Samples j0..j1 (inclusive) of signal s as a column, optionally rounded to single.
inline std::vector<double> col(int s, int j0, int j1, bool single = false) {
  std::vector<double> v;
  for (int j = j0; j <= j1; ++j)
    v.push_back(single ? static_cast<double>(static_cast<float>(fixtureValue(s, j)))
                       : fixtureValue(s, j));
  return v;
}
inline std::vector<double> times(int j0, int j1) {
  std::vector<double> v;
  for (int j = j0; j <= j1; ++j) v.push_back(timeOf(j));
  return v;
}
inline std::vector<double> cat(std::vector<double> a, const std::vector<double>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// One .signals(k) element: the six fields of a Simulink "structure with time" log.
inline std::vector<Val> signalFields(Val values, int width, const std::string& label,
                                     std::uint32_t text) {
  return {std::move(values),    matrix(1, 1, {static_cast<double>(width)}),
          chars(label, text),   chars("", text),
          matrix(1, 2, {0, 0}), chars("rig/To Workspace " + label, text)};
}
inline const std::vector<std::string> kSignalFields = {"values", "dimensions", "label",
                                                       "title",  "plotStyle",  "blockName"};

inline Val structureWithTime(std::vector<double> t, std::vector<std::vector<Val>> sigs,
                             const std::string& block, std::uint32_t text) {
  std::vector<Val> items;
  for (auto& f : sigs)
    for (auto& v : f) items.push_back(std::move(v));
  const std::size_t n = t.size();
  Val signals = structure(1, sigs.size(), kSignalFields, std::move(items));
  return structure(1, 1, {"time", "signals", "blockName"},
                   {matrix(n, 1, std::move(t)), std::move(signals), chars(block, text)});
}

/// The real rig log's layout: blank header text, uncompressed, 64-char field names, every field
/// element named after its field, `rt_*` structures with time (1x1 and 1x2 signals), single and
/// int16/int32 classes, and rt_angles starting one sample earlier (t = 0, the others 0.01).
inline Bytes realLayout() {
  Layout l;
  l.header_text = "MATLAB 5.0 MAT-file";
  l.field_name_length = 64;
  l.name_field_elements = true;
  Writer w(l);
  const int n = 50;  // samples 1..50 (rt_angles: 0..50)
  Val inputs = structureWithTime(
      times(1, n), {signalFields(matrix(n, 2, cat(col(0, 1, n), col(1, 1, n))), 2, "u", miUINT16)},
      "rt_inputs", miUINT16);
  Val angles =
      structureWithTime(times(0, n),
                        {signalFields(matrix(n + 1, 1, col(2, 0, n, true), kSingle, miSINGLE), 1,
                                      "azimuth", miUINT16),
                         signalFields(matrix(n + 1, 1, col(3, 0, n)), 1, "pitch", miUINT16)},
                        "rt_angles", miUINT16);
  Val speeds = structureWithTime(
      times(1, n),
      {signalFields(matrix(n, 1, col(4, 1, n), kInt16, miINT16), 1, "tail rpm", miUINT16),
       signalFields(matrix(n, 1, col(5, 1, n), kInt32, miINT32), 1, "main rpm", miUINT16)},
      "rt_speeds", miUINT16);
  return w.file({{"rt_inputs", inputs}, {"rt_angles", angles}, {"rt_speeds", speeds}});
}

/// One `rig` structure with time (samples 0..49, signals 1x3 of two columns each) and a plain
/// `pitch_deg` vector: the layout of the matio fixtures, written big-endian or MATLAB-style.
inline std::vector<std::pair<std::string, Val>> rigVariables(std::uint32_t text, bool compact) {
  const int n = 49;
  std::vector<std::vector<Val>> sigs;
  const char* labels[] = {"u", "angles", "speeds"};
  for (int g = 0; g < 3; ++g) {
    Val v = matrix(n + 1, 2, cat(col(2 * g, 0, n), col(2 * g + 1, 0, n)));
    if (compact && g == 2) v.type = miUINT16;  // MATLAB stores integral doubles compactly
    sigs.push_back(signalFields(std::move(v), 2, labels[g], text));
  }
  std::vector<double> deg = col(3, 0, n);
  for (double& d : deg) d *= 180.0 / 3.14159265358979323846;
  return {{"rig", structureWithTime(times(0, n), std::move(sigs), "log", text)},
          {"pitch_deg", matrix(n + 1, 1, deg)}};
}

inline Bytes bigEndian() {
  Layout l;
  l.big_endian = true;
  l.header_text = "MATLAB 5.0 MAT-file, Platform: SOL2, Created on: Mon Dec 14 10:00:00 2026";
  return Writer(l).file(rigVariables(miUINT16, false));
}

/// MATLAB-style: platform/date header, miCOMPRESSED variables, 32-char field names, empty
/// element names, UTF-8 text, compact storage, an MCOS Dataset and the unnamed subsystem element.
inline Bytes matlabStyle() {
  Layout l;
  l.header_text = "MATLAB 5.0 MAT-file, Platform: GLNXA64, Created on: Mon Dec 14 10:00:00 2026";
  l.compress = true;
  Writer w(l);
  auto vars = rigVariables(miUTF8, true);
  Val ds;
  ds.cls = kOpaque;
  ds.text = "Simulink.SimulationData.Dataset";
  vars.push_back({"logsout", ds});
  vars.push_back({"", matrix(1, 8, {0, 1, 73, 77, 0, 0, 0, 0}, kUInt8, miUINT8)});
  return w.file(vars);
}

/// The CSV twin of a fixture: t and the six signals for samples j0..j1 (alpha_h as single if
/// the .mat stores it so), every number with 17 digits.
inline std::string csvTwin(int j0, int j1, bool single_alpha_h) {
  std::string s = "t,u_h,u_v,alpha_h,alpha_v,w_h_rpm,w_v_rpm\n";
  char b[64];
  for (int j = j0; j <= j1; ++j) {
    std::snprintf(b, sizeof b, "%.17g", timeOf(j));
    s += b;
    for (int sig = 0; sig < 6; ++sig) {
      double v = fixtureValue(sig, j);
      if (sig == 2 && single_alpha_h) v = static_cast<float>(v);
      std::snprintf(b, sizeof b, ",%.17g", v);
      s += b;
    }
    s += "\n";
  }
  return s;
}

}  // namespace tras::test::matfix
