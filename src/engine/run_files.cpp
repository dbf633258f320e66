#include "engine/run_files.hpp"

#include "engine/design_plant.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "util/error.hpp"

namespace tras::engine {
namespace fs = std::filesystem;
using control::PlaneAnalysis;
using control::PlaneDesign;

nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json matrixJson(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < M.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < M.cols(); ++c) row.push_back(M(r, c));
    rows.push_back(row);
  }
  return rows;
}

namespace {
void copyInput(const std::string& file, const fs::path& dir) {
  fs::copy_file(file, dir / "inputs" / fs::path(file).filename(),
                fs::copy_options::overwrite_existing);
}

}  // namespace

nlohmann::json metricsJson(const metrics::PlaneMetrics& m) {
  return {{"valid", m.valid},
          {"failure", m.failure},
          {"risen", m.risen},
          {"settled", m.settled},
          {"rise_time_s", m.rise_time},
          {"settling_time_s", m.settling_time},
          {"overshoot_pct", m.overshoot},
          {"undershoot_pct", m.undershoot},
          {"peak", m.peak},
          {"peak_time_s", m.peak_time},
          {"steady_state_error", m.steady_state_error},
          {"iae", m.iae},
          {"ise", m.ise},
          {"itae", m.itae},
          {"iac", m.iac},
          {"tv", m.tv},
          {"u_max", m.u_max},
          {"sat_fraction", m.sat_fraction},
          {"cost_st_plus_ov", metrics::cost(m)}};
}

void writeClosedLoopRun(const fs::path& dir, const config::Scenario& s,
                        const config::ControllerFile& cf, const Evaluation& ev, double wall_s) {
  const sim::ClosedLoopTrace& tr = ev.trace;
  fs::create_directories(dir / "inputs");
  {
    std::ofstream f(dir / "traces.csv");
    if (!f) throw InputError((dir / "traces.csv").string(), "", "cannot write file");
    f << "t,r_h,r_v,alpha_h,alpha_v,alpha_h_meas,alpha_v_meas,w_h_rpm,w_v_rpm,x1,x2,x3,x4,x5,x6,"
         "u_h,u_v,u_h_sat,u_v_sat,u_h_plant,u_v_plant,xhat1,xhat2,xhat3,xhat4,xhat5,xhat6,"
         "xa_h,xa_v,limits\n";
    char buf[1024];
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
      const auto& x = tr.x[k];
      const auto& e = tr.est[k];
      const auto& ym = tr.y_meas[k];
      std::snprintf(buf, sizeof buf,
                    "%.6f,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                    "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                    "%.10g,%.10g,%.10g,%.10g,%u\n",
                    tr.t[k], tr.r[k][0], tr.r[k][1], tr.y_seen[k][0], tr.y_seen[k][1], ym[0], ym[1],
                    ym[2], ym[3], x[0], x[1], x[2], x[3], x[4], x[5], tr.u[k][0], tr.u[k][1],
                    tr.u_sat[k][0], tr.u_sat[k][1], tr.u_plant[k][0], tr.u_plant[k][1], e.x_hat[0],
                    e.x_hat[1], e.x_hat[2], e.x_hat[3], e.x_hat[4], e.x_hat[5], e.x_a[0], e.x_a[1],
                    tr.flags[k]);
      f << buf;
    }
  }
  nlohmann::json j;
  j["scenario"] = s.name;
  j["controller"] = cf.name;
  j["model"] = s.model.kind();
  j["failed"] = ev.failed;
  j["failure"] = ev.failure;
  j["penalty"] = ev.penalty;
  j["settling_band"] = s.closed.settling_band;
  j["settling_convention"] = s.closed.settling_measured_final ? "measured_final" : "reference";
  j["horizontal"] = metricsJson(ev.horizontal);
  j["vertical"] = metricsJson(ev.vertical);
  j["wall_time_s"] = wall_s;
  std::ofstream(dir / "metrics.json") << j.dump(2) << "\n";
  {
    std::ofstream f(dir / "metrics.csv");
    f << "plane,rise_time_s,settling_time_s,overshoot_pct,iae,ise,itae,iac,tv,u_max,"
         "sat_fraction,settled\n";
    for (int p = 0; p < 2; ++p) {
      const auto& m = p == 0 ? ev.horizontal : ev.vertical;
      f << (p == 0 ? "horizontal" : "vertical") << ',' << m.rise_time << ',' << m.settling_time
        << ',' << m.overshoot << ',' << m.iae << ',' << m.ise << ',' << m.itae << ',' << m.iac
        << ',' << m.tv << ',' << m.u_max << ',' << m.sat_fraction << ',' << m.settled << "\n";
    }
  }
  copyInput(s.file, dir);
  copyInput(s.model_file, dir);
  copyInput(cf.file, dir);
  if (cf.kind == config::ControllerFile::Kind::Dilqrc) copyInput(cf.dilqrc.design_file, dir);
}

nlohmann::json marginsJson(const control::Margins& m) {
  return {{"gain_margin_db", num(m.gain_margin_db)},
          {"gm_frequency", num(m.gm_frequency)},
          {"phase_margin_deg", num(m.phase_margin_deg)},
          {"pm_frequency", num(m.pm_frequency)}};
}

nlohmann::json dampJson(const std::vector<control::DampInfo>& d) {
  nlohmann::json a = nlohmann::json::array();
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

PaperSection7 paperSection7(model::Plane p) {
  return p == model::Plane::Horizontal ? PaperSection7{1.43, 14.0, 175.0}
                                       : PaperSection7{1.35, 15.0, 151.0};
}

void writeFrequencyResponse(const fs::path& path, const PlaneDesign& d) {
  const int n = 401;
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i) w[i] = std::pow(10.0, -2.0 + 4.0 * i / (n - 1));
  const auto l = control::bode(d.loop.A, d.loop.B, d.loop.C, d.loop.D, w);
  const auto& c = d.closed_loop;
  const auto t = control::bode(c.A, c.B, c.C, c.D, w);
  std::ofstream f(path);
  if (!f) throw InputError(path.string(), "", "cannot write the frequency response");
  f << "w_rad_s,loop_mag_db,loop_phase_deg,closed_loop_mag_db,closed_loop_phase_deg\n";
  f.precision(10);
  for (int i = 0; i < n; ++i)
    f << w[i] << "," << l.mag_db[i] << "," << l.phase_deg[i] << "," << t.mag_db[i] << ","
      << t.phase_deg[i] << "\n";
}

nlohmann::json analyzeDesign(const config::DesignFile& df, const fs::path& dir, bool write_json) {
  const std::vector<PlaneDesign> designs = designPlanes(df);
  fs::create_directories(dir);
  nlohmann::json j;
  j["design_file"] = df.file;
  j["name"] = df.name;
  j["output_dir"] = dir.string();
  j["paper_values_note"] =
      "paper section 7: estimates from MATLAB/Simulink linear analysis of their loops";
  for (std::size_t i = 0; i < designs.size(); ++i) {
    const config::PlaneDesignEntry& e = df.planes[i];
    const PlaneDesign& d = designs[i];
    const PlaneAnalysis a = control::analyzePlane(d);
    const PaperSection7 pv = paperSection7(e.plane);
    const fs::path csv = dir / (e.key + "_freqresp.csv");
    writeFrequencyResponse(csv, d);
    nlohmann::json p;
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
    j["planes"][e.key] = p;
  }
  if (write_json) std::ofstream(dir / "analysis.json") << j.dump(2) << "\n";
  return j;
}

}  // namespace tras::engine
