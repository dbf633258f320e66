#pragma once
// Test helpers: synthetic run directories in the layouts `tras report` reads, with values known
// in closed form, and a reader for the figures' data files.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "results/manifest.hpp"

namespace tras::report::test {
namespace fs = std::filesystem;

/// A fresh empty directory under the system temp dir (per process: builds may test at once).
inline fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("tras-report-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline void writeFile(const fs::path& f, const std::string& text) {
  fs::create_directories(f.parent_path());
  std::ofstream(f) << text;
}

/// The manifest of a synthetic run: `inputs` are files under d (role, relative path), listed
/// as their own copies.
inline void writeManifest(const fs::path& d, results::RunKind kind, const std::string& name,
                          const std::vector<std::pair<std::string, std::string>>& inputs = {},
                          const std::string& controller_kind = "") {
  std::vector<results::InputFile> in;
  for (const auto& [role, rel] : inputs) {
    in.push_back(results::hashInput(role, (d / rel).string()));
    in.back().copy = rel;
  }
  results::Manifest m = results::newManifest(kind, name, in);
  m.controller_kind = controller_kind;
  if (kind == results::RunKind::Tune) m.campaign_copy = name + ".yaml";
  results::writeManifest(d, m);
}

/// Closed-loop traces: alpha_h = 0.8 (1 - e^-t/tau), alpha_v = 0.3 (1 - e^-2t/tau),
/// u_h = 1.5 e^-t (saturated at 1), u_v = 0.3 + 0.9 e^-2t; t = 0 .. 10 s, Ts = 0.01.
inline double alphaH(double t, double tau) {
  return 0.8 * (1 - std::exp(-t / tau));
}
inline double alphaV(double t, double tau) {
  return 0.3 * (1 - std::exp(-2 * t / tau));
}
inline double uH(double t) {
  return 1.5 * std::exp(-t);
}
inline double uV(double t) {
  return 0.3 + 0.9 * std::exp(-2 * t);
}

inline void writeClosedRun(const fs::path& d, const std::string& scenario,
                           const std::string& controller, const std::string& kind, double tau,
                           bool inputs = true, double noise = 0.0) {
  fs::create_directories(d);
  std::ofstream f(d / "traces.csv");
  f << "t,r_h,r_v,alpha_h,alpha_v,alpha_h_meas,alpha_v_meas,w_h_rpm,w_v_rpm,x1,x2,x3,x4,x5,x6,"
       "u_h,u_v,u_h_sat,u_v_sat,u_h_plant,u_v_plant,xhat1,xhat2,xhat3,xhat4,xhat5,xhat6,xa_h,"
       "xa_v,limits\n";
  char b[1024];
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    const double ah = alphaH(t, tau), av = alphaV(t, tau), uh = uH(t), uv = uV(t);
    const double n = noise * std::sin(37.0 * t);
    std::snprintf(b, sizeof b,
                  "%.6f,0.8,0.3,%.10g,%.10g,%.10g,%.10g,-1000,1900,%.10g,0,0,%.10g,0,0,%.10g,%.10g,"
                  "%.10g,%.10g,%.10g,%.10g,0,0,0,0,0,0,0,0,0\n",
                  t, ah, av, ah + n, av + n, ah, av, uh, uv, std::min(uh, 1.0), std::min(uv, 1.0),
                  std::min(uh, 1.0), std::min(uv, 1.0));
    f << b;
  }
  // metrics with tau-dependent, recognisable values
  std::ofstream(d / "metrics.json")
      << "{\"scenario\": \"" << scenario << "\", \"controller\": \"" << controller
      << "\", \"controller_kind\": \"" << kind
      << "\", \"model\": \"inteco\", \"failed\": false, \"failure\": \"\", \"penalty\": 0,"
      << " \"settling_band\": 0.05, \"settling_convention\": \"reference\","
      << " \"horizontal\": {\"rise_time_s\": " << 2.197 * tau
      << ", \"settling_time_s\": " << 2.996 * tau
      << ", \"overshoot_pct\": 0, \"undershoot_pct\": 0, \"peak\": 0.8, \"peak_time_s\": 10,"
      << " \"steady_state_error\": 0, \"iae\": " << 0.8 * tau
      << ", \"ise\": 0.32, \"itae\": 0.8, \"iac\": 6.5, \"tv\": 1.5, \"u_max\": 1.5,"
      << " \"sat_fraction\": 0.04, \"settled\": true},"
      << " \"vertical\": {\"rise_time_s\": " << 1.0985 * tau
      << ", \"settling_time_s\": " << 1.498 * tau
      << ", \"overshoot_pct\": 0, \"undershoot_pct\": 0, \"peak\": 0.3, \"peak_time_s\": 10,"
      << " \"steady_state_error\": 0, \"iae\": " << 0.15 * tau
      << ", \"ise\": 0.02, \"itae\": 0.04, \"iac\": 3.5, \"tv\": 0.9, \"u_max\": 1.2,"
      << " \"sat_fraction\": 0.01, \"settled\": true}, \"wall_time_s\": 0.01}\n";
  std::ofstream(d / "metrics.csv")
      << "plane,rise_time_s,settling_time_s,overshoot_pct,iae,ise,itae,iac,tv,u_max,sat_fraction,"
         "settled\nhorizontal,"
      << 2.197 * tau << "," << 2.996 * tau << ",0," << 0.8 * tau
      << ",0.32,0.8,6.5,1.5,1.5,0.04,1\nvertical," << 1.0985 * tau << "," << 1.498 * tau << ",0,"
      << 0.15 * tau << ",0.02,0.04,3.5,0.9,1.2,0.01,1\n";
  std::vector<std::pair<std::string, std::string>> in;
  if (inputs) {
    writeFile(d / "inputs" / (controller + ".yaml"),
              "format: tras-controller/1\nname: " + controller + "\ncontroller: " + kind + "\n");
    writeFile(d / "inputs" / "scenario.yaml", "format: tras-scenario/1\nname: " + scenario + "\n");
    in = {{"controller", "inputs/" + controller + ".yaml"}, {"scenario", "inputs/scenario.yaml"}};
  }
  writeManifest(d, results::RunKind::SimulateClosedLoop, scenario, in, kind);
}

/// Frequency response of L(s) = k / (s (s + 1) (s + 2)) and T = L / (1 + L) on 0.01 .. 100 rad/s
/// (401 points, as `tras analyze` writes), phases unwrapped from -90 deg.
inline std::complex<double> loopL(double w, double k) {
  const std::complex<double> s(0, w);
  return k / (s * (s + 1.0) * (s + 2.0));
}
inline void writeFreqResp(const fs::path& file, double k) {
  std::ofstream f(file);
  f << "w_rad_s,loop_mag_db,loop_phase_deg,closed_loop_mag_db,closed_loop_phase_deg\n";
  f.precision(12);
  for (int i = 0; i < 401; ++i) {
    const double w = std::pow(10.0, -2.0 + 4.0 * i / 400);
    const auto L = loopL(w, k), T = L / (1.0 + L);
    const double pl = -90.0 - (std::atan(w) + std::atan(w / 2)) * 180 / M_PI;
    double pt = std::arg(T) * 180 / M_PI;
    if (pt > 0) pt -= 360;
    f << w << "," << 20 * std::log10(std::abs(L)) << "," << pl << ","
      << 20 * std::log10(std::abs(T)) << "," << pt << "\n";
  }
}

/// One block of a figure's data file.
struct Block {
  int panel = 0;
  std::string series;
  std::vector<double> x, y;
};

/// Reads figures/<name>.dat (blocks headed "# block N: panel P (...), series "T"; ...").
inline std::vector<Block> readDat(const fs::path& file) {
  std::vector<Block> v;
  std::ifstream f(file);
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("# block ", 0) == 0) {
      Block b;
      const auto p = line.find("panel ");
      b.panel = std::atoi(line.c_str() + p + 6);
      const auto s = line.find("series \"");
      const auto e = line.find("\"; x:");
      b.series = line.substr(s + 8, e - s - 8);
      v.push_back(b);
      continue;
    }
    if (line.empty() || line[0] == '#' || v.empty()) continue;
    double x = 0, y = 0;
    if (std::sscanf(line.c_str(), "%lf %lf", &x, &y) == 2)
      v.back().x.push_back(x), v.back().y.push_back(y);
  }
  return v;
}

inline const Block* findBlock(const std::vector<Block>& v, int panel, const std::string& series) {
  for (const auto& b : v)
    if (b.panel == panel && b.series == series) return &b;
  return nullptr;
}

inline std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace tras::report::test
