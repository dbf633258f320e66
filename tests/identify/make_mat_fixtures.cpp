// Writes the .mat fixtures of tests/identify/fixtures/ with matio (Octave 7 cannot write
// v7.3): a Simulink "structure with time" log in v5 and v7.3, and two defective files.
// Run from the project root: ./build/tests/identify/identify_make_mat_fixtures
// tests/identify/fixtures The values follow fixtureValue() (mat_fixture_values.hpp), which
// test_series.cpp checks sample by sample.
#include <matio.h>

#include "tests/identify/mat_fixture_values.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

constexpr int kN = 50;  // samples, Ts = 0.01 s

using tras::test::fixtureValue;

matvar_t* matrix(int rows, int cols, const std::vector<double>& colmajor) {
  size_t dims[2] = {static_cast<size_t>(rows), static_cast<size_t>(cols)};
  return Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                       const_cast<double*>(colmajor.data()), 0);
}

// rig.time (n x 1), rig.signals(1..3).values: [u_h u_v], [alpha_h alpha_v], [w_h w_v].
void write(const std::string& path, mat_ft version, int short_signal, int nan_sample) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, version);
  if (!mat) {
    std::fprintf(stderr, "cannot create %s\n", path.c_str());
    std::exit(1);
  }
  const char* top_fields[] = {"time", "signals", "blockName"};
  size_t one[2] = {1, 1};
  matvar_t* rig = Mat_VarCreateStruct("rig", 2, one, top_fields, 3);
  std::vector<double> t(kN);
  for (int k = 0; k < kN; ++k) t[k] = 0.01 * k;
  Mat_VarSetStructFieldByName(rig, "time", 0, matrix(kN, 1, t));
  const char* sig_fields[] = {"values", "dimensions", "label"};
  size_t three[2] = {1, 3};
  matvar_t* sigs = Mat_VarCreateStruct(nullptr, 2, three, sig_fields, 3);
  const char* labels[] = {"u", "angles", "speeds"};
  for (int g = 0; g < 3; ++g) {
    const int n = g == short_signal ? kN - 1 : kN;
    std::vector<double> v(2 * n);
    for (int c = 0; c < 2; ++c)
      for (int k = 0; k < n; ++k) v[k + c * n] = fixtureValue(2 * g + c, k);
    if (g == 1 && nan_sample >= 0) v[nan_sample + n] = std::nan("");  // alpha_v
    Mat_VarSetStructFieldByName(sigs, "values", g, matrix(n, 2, v));
    Mat_VarSetStructFieldByName(sigs, "dimensions", g, matrix(1, 1, {2.0}));
    size_t ld[2] = {1, std::string(labels[g]).size()};
    Mat_VarSetStructFieldByName(
        sigs, "label", g,
        Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, ld, const_cast<char*>(labels[g]), 0));
  }
  Mat_VarSetStructFieldByName(rig, "signals", 0, sigs);
  size_t bd[2] = {1, 3};
  Mat_VarSetStructFieldByName(
      rig, "blockName", 0,
      Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, bd, const_cast<char*>("log"), 0));
  Mat_VarWrite(mat, rig, MAT_COMPRESSION_NONE);
  Mat_VarFree(rig);
  // A plain column vector too: pitch in degrees (for the units check).
  std::vector<double> deg(kN);
  for (int k = 0; k < kN; ++k) deg[k] = fixtureValue(3, k) * 180.0 / M_PI;
  size_t dd[2] = {kN, 1};
  matvar_t* pd = Mat_VarCreate("pitch_deg", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dd, deg.data(), 0);
  Mat_VarWrite(mat, pd, MAT_COMPRESSION_NONE);
  Mat_VarFree(pd);
  Mat_Close(mat);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  write(dir + "/rig_struct_v5.mat", MAT_FT_MAT5, -1, -1);
  write(dir + "/rig_struct_v73.mat", MAT_FT_MAT73, -1, -1);
  write(dir + "/bad_length_v5.mat", MAT_FT_MAT5, 2, -1);
  write(dir + "/bad_nan_v73.mat", MAT_FT_MAT73, -1, 7);
  std::printf("wrote 4 fixtures to %s\n", dir.c_str());
  return 0;
}
