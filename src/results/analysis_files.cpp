#include "results/analysis_files.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "results/json_util.hpp"
#include "results/names.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::results {
namespace fs = std::filesystem;
using nlohmann::json;

bool isPaperPlant(const std::string& plant_source) {
  return plant_source.rfind("printed", 0) == 0;
}

PaperSection7 paperSection7(model::Plane p) {
  return p == model::Plane::Horizontal ? PaperSection7{1.43, 14.0, 175.0}
                                       : PaperSection7{1.35, 15.0, 151.0};
}

json marginsJson(const control::Margins& m) {
  return {{"gain_margin_db", num(m.gain_margin_db)},
          {"gm_frequency", num(m.gm_frequency)},
          {"phase_margin_deg", num(m.phase_margin_deg)},
          {"pm_frequency", num(m.pm_frequency)}};
}

json dampJson(const std::vector<control::DampInfo>& d) {
  json a = json::array();
  for (const auto& e : d)
    a.push_back({{"re", e.pole.real()}, {"im", e.pole.imag()}, {"wn", e.wn}, {"zeta", e.zeta}});
  return a;
}

std::string integralConvention(const control::PlaneDesignSpec& s) {
  char b[96];
  if (s.integral == control::IntegralWeight::Paper)
    std::snprintf(b, sizeof b, "paper (q_i = Q11 = %g)", s.Q(0, 0));
  else
    std::snprintf(b, sizeof b, "explicit (q_i = %g)", s.q_i);
  return b;
}

std::string observerText(const control::ObserverSpec& o) {
  switch (o.kind) {
    case control::ObserverSpec::Kind::Factor: {
      char b[80];
      std::snprintf(b, sizeof b, "factor %g x eig(A - B K)", o.factor);
      return b;
    }
    case control::ObserverSpec::Kind::Poles:
      return "explicit poles";
    case control::ObserverSpec::Kind::Kalman:
      return "Kalman (lqe)";
  }
  return "";
}

void writeFrequencyResponse(const fs::path& path, const control::PlaneDesign& d) {
  const int n = 401;
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i) w[i] = std::pow(10.0, -2.0 + 4.0 * i / (n - 1));
  const auto l = control::bode(d.loop.A, d.loop.B, d.loop.C, d.loop.D, w);
  const auto& c = d.closed_loop;
  const auto t = control::bode(c.A, c.B, c.C, c.D, w);
  std::ostringstream f;
  f << csvHeader(kFreqRespColumns);
  f.precision(10);
  for (int i = 0; i < n; ++i)
    f << w[i] << "," << l.mag_db[i] << "," << l.phase_deg[i] << "," << t.mag_db[i] << ","
      << t.phase_deg[i] << "\n";
  util::writeFileAtomic(path, f.view());
}

namespace {
json planeJson(const DesignedPlane& e, const fs::path& csv) {
  const control::PlaneDesign& d = *e.design;
  const control::PlaneAnalysis a = control::analyzePlane(d);
  const PaperSection7 pv = paperSection7(e.plane);
  json p;
  p["plant"] = e.plant_source;
  p["integral"] = integralConvention(d.spec);
  p["observer"] = observerText(d.spec.observer);
  p["Ts"] = d.spec.Ts;
  p["K"] = matrixJson(d.K);
  p["Ke"] = d.Ke;
  p["L"] = matrixJson(d.L);
  p["closed_loop_eigenvalues"] = dampJson(a.damp);
  p["stable"] = a.stable;
  p["sampled"] = {{"spectral_radius", a.spectral_radius},
                  {"stable", a.sampled_stable},
                  {"eigenvalues", dampJson(a.damp_sampled)},
                  {"margins", marginsJson(a.margins_sampled)}};
  p["margins"] = marginsJson(a.margins);
  p["margins_state_feedback"] = marginsJson(a.margins_state_feedback);
  p["bandwidth"] = num(a.bandwidth);
  p["step"] = {{"rise_time", num(a.step.rise_time)}, {"settling_time", num(a.step.settling_time)},
               {"overshoot", num(a.step.overshoot)}, {"peak", num(a.step.peak)},
               {"peak_time", num(a.step.peak_time)}, {"final_value", num(a.step.final_value)}};
  p["paper"] = {
      {"bandwidth", pv.bw}, {"gain_margin_db", pv.gm_db}, {"phase_margin_deg", pv.pm_deg}};
  p["frequency_response_csv"] = csv.string();
  return p;
}
}  // namespace

json writeAnalysis(const fs::path& dir, const std::string& name, const std::string& design_file,
                   const std::vector<DesignedPlane>& planes, bool write_json) {
  fs::create_directories(dir);
  json j;
  j["design_file"] = design_file;
  j["name"] = name;
  j["output_dir"] = dir.string();
  j["paper_values_note"] =
      "paper section 7: estimates from MATLAB/Simulink linear analysis of their loops";
  for (const DesignedPlane& e : planes) {
    const fs::path csv = dir / (e.key + file::kFreqRespSuffix);
    writeFrequencyResponse(csv, *e.design);
    j["planes"][e.key] = planeJson(e, csv);
  }
  if (write_json) writeJsonFile(dir / file::kAnalysis, j);
  return j;
}

std::optional<AnalysisRecord> readAnalysis(const fs::path& dir) {
  const fs::path p = dir / file::kAnalysis;
  if (!fs::is_regular_file(p)) return std::nullopt;
  const json j = readJsonFile(p);
  const std::string f = p.string();
  AnalysisRecord r;
  r.design_file = j.value("design_file", "");
  r.name = j.value("name", "");
  if (!j.contains("planes") || !j["planes"].is_object())
    throw InputError(f, "planes", "expected an object of planes");
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [key, pj] : j["planes"].items()) {
    if (!pj.contains("margins") || !pj.contains("paper"))
      throw InputError(f, "planes." + key, "expected margins and paper");
    const json& m = pj["margins"];
    const json& pp = pj["paper"];
    // Files written before the sampled margins were recorded: NaN.
    const bool old_file = !pj.contains("sampled") || !pj["sampled"].contains("margins");
    const json& sm = old_file ? pj : pj["sampled"]["margins"];
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // JSON null stands for an infinite margin (no crossing)
    r.planes.push_back(
        {key,
         {number(pj, "bandwidth"),
          numberOr(m, "gain_margin_db", inf),
          number(m, "gm_frequency"),
          numberOr(m, "phase_margin_deg", inf),
          number(m, "pm_frequency"),
          {number(pp, "bandwidth"), number(pp, "gain_margin_db"), number(pp, "phase_margin_deg")},
          pj.value("plant", ""),
          old_file ? nan : numberOr(sm, "gain_margin_db", inf),
          numberOr(sm, "gm_frequency", nan),
          old_file ? nan : numberOr(sm, "phase_margin_deg", inf),
          numberOr(sm, "pm_frequency", nan)}});
  }
  return r;
}

}  // namespace tras::results
