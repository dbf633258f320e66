#include "identify/run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "config/csv.hpp"
#include "identify/simulate.hpp"
#include "util/error.hpp"
#include "util/format.hpp"

namespace tras::identify {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string g17(double v) {
  return util::format("%.17g", v);
}
std::string g(double v, int p = 6) {
  return util::format("%.*g", p, v);
}
std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + g17(v[i]);
  return s + "]";
}

void writeCharacteristic(std::ostream& f, const char* name,
                         const model::Characteristic<double>& c) {
  if (c.kind() == model::Characteristic<double>::Kind::Table) {
    f << "  " << name << ":\n    kind: table\n    speed_rpm: " << list(c.speeds())
      << "\n    control: " << list(c.controlData()) << "\n    thrust_N: " << list(c.thrustData())
      << "\n";
  } else {
    f << "  " << name << ":\n    kind: polynomial\n    speed_to_control: " << list(c.controlData())
      << "\n    speed_to_thrust: " << list(c.thrustData()) << "\n    speed_range_rpm: {value: ["
      << g17(c.speedMin()) << ", " << g17(c.speedMax()) << "], unit: rpm}\n";
  }
}

const char* kOutNames[4] = {"alpha_h", "alpha_v", "w_h_rpm", "w_v_rpm"};

void writeFitCsv(const std::string& path, const Series& d, const std::array<double, 4>& w,
                 const std::vector<std::array<double, 4>>& y) {
  std::ofstream f(path);
  if (!f) throw InputError(path, "", "cannot write file");
  f << "t";
  for (int j = 0; j < 4; ++j)
    if (w[j] > 0)
      f << "," << kOutNames[j] << "_meas," << kOutNames[j] << "_sim," << kOutNames[j] << "_res";
  f << "\n";
  for (std::size_t k = 0; k < d.size(); ++k) {
    f << g(d.t[k], 10);
    for (int j = 0; j < 4; ++j) {
      if (!(w[j] > 0)) continue;
      const double m = d.s[kOutputSignals[j]][k];
      f << "," << g(m, 10) << "," << g(y[k][j], 10) << "," << g(m - y[k][j], 10);
    }
    f << "\n";
  }
}

Series window(const Series& s, double from, double to) {
  std::size_t a = 0, b = s.size();
  while (a < s.size() && s.t[a] < from - 1e-9) ++a;
  while (b > a && s.t[b - 1] > to + 1e-9) --b;
  return s.slice(a, b);
}

/// A window or split of the data must keep enough samples to fit or simulate.
void requireSamples(const Series& s, const std::string& file, const char* key, const char* what) {
  if (s.size() < 3)
    throw InputError(file, key,
                     std::string("expected at least 3 samples in the ") + what + ", got " +
                         std::to_string(s.size()) + " (is the time window inside the data?)");
}

struct Fits {
  std::array<double, 4> est{}, val{}, kstep_val{}, kstep_est{};
};

}  // namespace

std::string modelFileYaml(const model::IntecoParams<double>& p, const std::string& description) {
  std::ostringstream f;
  f << "# TRAS model file written by `tras identify` (identified parameters; see report.md).\n"
    << "format: tras-model/1\nmodel: inteco\ndescription: " << nlohmann::json(description).dump()
    << "\nparameters:\n";
  const auto& info = config::parameterInfo("inteco");
  for (const auto& pi : info) {
    const int i = paramIndex(pi.key);
    f << "  " << pi.key << ": {value: " << g17(param(p, i)) << ", unit: " << pi.unit << "}\n";
  }
  f << "characteristics:\n";
  writeCharacteristic(f, "tail", p.tail);
  writeCharacteristic(f, "main", p.main);
  f << "limits:\n  alpha_h: {value: [" << g17(p.limits.alpha_h_min) << ", "
    << g17(p.limits.alpha_h_max) << "], unit: rad}\n  alpha_v: {value: ["
    << g17(p.limits.alpha_v_min) << ", " << g17(p.limits.alpha_v_max)
    << "], unit: rad}\n  end_stop: "
    << (p.limits.end_stop == model::EndStop::Book ? "book" : "inelastic") << "\n";
  return f.str();
}

std::string runIdentify(const IdentifyConfig& c, const std::string& out_dir, std::ostream& log) {
  const auto t_all = Clock::now();
  const fs::path dir(out_dir);
  fs::create_directories(dir / "inputs");
  auto copyIn = [&](const std::string& file) {
    fs::copy_file(file, dir / "inputs" / fs::path(file).filename(),
                  fs::copy_options::overwrite_existing);
  };
  copyIn(c.file);
  copyIn(c.model_file);
  model::IntecoParams<double> params = std::get<model::IntecoModel<double>>(c.model.model).params();
  nlohmann::json J;
  J["config"] = c.file;
  J["name"] = c.name;
  J["base_model"] = c.model_file;
  std::ostringstream md;
  md << "# Identification report: " << c.name << "\n\n"
     << c.description << "\n\nConfig `" << c.file << "`, base model `" << c.model_file << "`.\n\n";
  std::vector<std::string> warnings;

  // ---- Static fits -------------------------------------------------------------------
  if (c.has_static) {
    const auto t0 = Clock::now();
    // The paper's Eqs. 4, 5, 9, 10 are the characteristics of the `paper` model file.
    const config::LoadedModel paper = config::loadModelFile(c.static_paper);
    if (std::string(paper.kind()) != "paper")
      throw InputError(c.static_paper, "model", "expected the paper's model file (model: paper)");
    const auto& pp = std::get<model::PaperModel<double>>(paper.model).params();
    copyIn(c.static_paper);
    std::ofstream sc(dir / "static_fit.csv");
    sc << "characteristic,x,measured,fitted,paper\n";
    md << "## Static identification (rotor characteristics)\n\n"
       << "Polynomials of degree " << c.static_opt.degree << " fitted with Ceres"
       << (c.static_opt.monotone ? ", monotone (slope penalty)" : "") << ", loss `"
       << c.static_opt.loss
       << "`. Coefficients highest power first (speed in rpm). The paper's Eqs. 4, 5, 9, 10 "
          "(`scenarios/models/paper.yaml`) evaluated on the same measured points.\n\n"
       << "| characteristic | RMS error | max error | monotone | paper | paper RMS | paper max |\n"
       << "|---|---|---|---|---|---|---|\n";
    nlohmann::json js = nlohmann::json::array();
    model::Characteristic<double> fitted[2];
    std::ostringstream coeffs;
    for (int r = 0; r < 2; ++r) {
      copyIn(r == 0 ? c.static_tail : c.static_main);
      const config::CsvTable t = config::readCsv(r == 0 ? c.static_tail : c.static_main);
      const auto& u = t.column("control");
      const auto& w = t.column("speed_rpm");
      const auto& F = t.column("thrust_N");
      const std::string rotor = r == 0 ? "tail" : "main";
      const auto& pc = r == 0 ? pp.tail : pp.main;
      StaticFitOptions so = c.static_opt;
      const PolyFit fits[3] = {fitPolynomial(u, w, so, rotor + " control_to_speed"),
                               fitPolynomial(w, F, so, rotor + " speed_to_thrust"),
                               fitPolynomial(w, u, so, rotor + " speed_to_control")};
      const char* eq[3] = {"—", r == 0 ? "Eq. 4" : "Eq. 9", r == 0 ? "Eq. 5" : "Eq. 10"};
      for (int k = 0; k < 3; ++k) {
        const PolyFit& f = fits[k];
        double prms = 0, pmax = 0;
        const std::vector<double>* pcoef = k == 1   ? &pc.thrustData()
                                           : k == 2 ? &pc.controlData()
                                                    : nullptr;
        for (std::size_t i = 0; i < f.x.size(); ++i) {
          const double pv = pcoef ? polyval(*pcoef, f.x[i]) : std::nan("");
          sc << f.name << "," << g17(f.x[i]) << "," << g17(f.y[i]) << "," << g17(f.yfit[i]) << ","
             << (pcoef ? g17(pv) : "") << "\n";
          if (pcoef)
            prms += (pv - f.y[i]) * (pv - f.y[i]), pmax = std::max(pmax, std::abs(pv - f.y[i]));
        }
        prms = std::sqrt(prms / static_cast<double>(f.x.size()));
        md << "| " << f.name << " | " << g(f.rms, 4) << " | " << g(f.max_err, 4) << " | "
           << (f.monotone ? "yes" : "no") << " | " << eq[k] << " | " << (pcoef ? g(prms, 4) : "—")
           << " | " << (pcoef ? g(pmax, 4) : "—") << " |\n";
        coeffs << "- " << f.name << ": `" << list(f.coeffs) << "`";
        if (pcoef) coeffs << "; paper " << eq[k] << ": `" << list(*pcoef) << "`";
        coeffs << "\n";
        nlohmann::json e{{"name", f.name}, {"degree", so.degree},    {"coefficients", f.coeffs},
                         {"rms", f.rms},   {"max_error", f.max_err}, {"monotone", f.monotone}};
        if (pcoef)
          e["paper"] = {
              {"equation", eq[k]}, {"coefficients", *pcoef}, {"rms", prms}, {"max_error", pmax}};
        js.push_back(e);
      }
      if (c.static_in_model) {
        if (!fits[2].monotone)
          throw InputError(
              c.file, "static.use_in_model",
              "the " + rotor + " speed_to_control fit is not monotone; set 'monotone: true'");
        fitted[r] = model::Characteristic<double>::polynomial(fits[2].coeffs, fits[1].coeffs,
                                                              w.front(), w.back());
      }
    }
    md << "\nUnits: control_to_speed in rpm, speed_to_thrust in N, speed_to_control in normalised "
          "u. "
          "The paper's polynomials belong to the paper's unit, not to this measured one (spec "
          "D8).\n\n"
       << coeffs.str() << "\n";
    if (c.static_in_model) {
      params.tail = fitted[0], params.main = fitted[1];
      md << "The written model uses the fitted speed_to_control / speed_to_thrust polynomials, "
            "clamped "
            "to the tables' speed range.\n\n";
    }
    J["static"] = js;
    J["timings"]["static_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  }

  // ---- Dynamic fit ----------------------------------------------------------------------
  if (c.dynamic) {
    Series all = readSeries(c.estimation.file, c.estimation.mapping, c.read, warnings);
    copyIn(c.estimation.file);
    all = window(all, c.estimation.from_s, c.estimation.to_s);
    Series est = all, val;
    bool have_val = false;
    if (c.validation_split > 0) {
      const std::size_t n = all.size(),
                        cut = static_cast<std::size_t>(std::lround(n * (1 - c.validation_split)));
      est = all.slice(0, cut), val = all.slice(cut, n), have_val = true;
      requireSamples(val, c.estimation.file, "validation_split", "validation part");
    } else if (c.validation) {
      val = readSeries(c.validation->file, c.validation->mapping, c.read, warnings);
      val = window(val, c.validation->from_s, c.validation->to_s);
      requireSamples(val, c.validation->file, "validation.range_s", "validation window");
      if (c.validation->file != c.estimation.file) copyIn(c.validation->file);
      if (std::abs(val.Ts - est.Ts) > 1e-9 * est.Ts)
        throw InputError(c.validation->file, "time",
                         "expected the estimation data's sample time " + g(est.Ts) + " s, got " +
                             g(val.Ts) + " s");
      have_val = true;
    }
    requireSamples(est, c.estimation.file, "estimation.range_s", "estimation data");
    for (const auto& w : warnings) log << "warning: " << w << "\n";
    log << "estimation data: " << est.size() << " samples at Ts = " << est.Ts << " s ("
        << est.size() * est.Ts << " s), " << c.fit.free.size() << " free parameters\n";
    DynamicFitResult r = fitDynamic(params, est, c.fit);
    log << "dynamic fit: " << r.iterations << " iterations, cost " << r.initial_cost << " -> "
        << r.cost << ", delay " << r.delay << (r.delay == 1 ? " sample, " : " samples, ")
        << g(r.wall_s, 3) << " s\n";
    params = r.params;
    std::array<double, 4> w{};
    for (int j = 0; j < 4; ++j)
      w[j] = est.has(kOutputSignals[j]) && c.fit.weights[j] > 0 ? 1.0 : 0.0;
    writeFitCsv((dir / "fit_estimation.csv").string(), est, w, r.y_sim);
    Fits fits;
    std::vector<std::array<double, 4>> yv;
    auto fitOf = [&](const Series& d, const std::vector<std::array<double, 4>>& y, int j) {
      std::vector<double> a, b;
      for (std::size_t k = 0; k < d.size(); ++k)
        a.push_back(d.s[kOutputSignals[j]][k]), b.push_back(y[k][j]);
      return fitPercent(a, b);
    };
    auto kstep = [&](const Series& d, int j) {
      std::vector<double> a, b;
      kStepAhead(params, d, j, c.k_step, r.delay, c.fit.substeps, c.k_step_stride, a, b);
      return fitPercent(a, b);
    };
    if (have_val) {
      yv = freeRun(params, val, stateFromData(params, val, 0), r.delay, c.fit.substeps);
      writeFitCsv((dir / "fit_validation.csv").string(), val, w, yv);
    }
    for (int j = 0; j < 4; ++j) {
      if (!(w[j] > 0)) continue;
      fits.est[j] = fitOf(est, r.y_sim, j);
      fits.kstep_est[j] = kstep(est, j);
      if (have_val) fits.val[j] = fitOf(val, yv, j), fits.kstep_val[j] = kstep(val, j);
    }
    // JSON
    nlohmann::json je = nlohmann::json::array();
    for (std::size_t a = 0; a < r.estimates.size(); ++a) {
      const auto& e = r.estimates[a];
      je.push_back(
          {{"key", e.key},
           {"unit", config::parameterInfo("inteco")[paramIndex(e.key)].unit},
           {"initial", e.initial},
           {"value", e.value},
           {"std_error",
            std::isfinite(e.std_error) ? nlohmann::json(e.std_error) : nlohmann::json()},
           {"lower", std::isfinite(c.fit.free[a].lower) ? nlohmann::json(c.fit.free[a].lower)
                                                        : nlohmann::json()},
           {"upper", std::isfinite(c.fit.free[a].upper) ? nlohmann::json(c.fit.free[a].upper)
                                                        : nlohmann::json()}});
    }
    nlohmann::json jd;
    jd["estimates"] = je;
    jd["delay_samples"] = r.delay;
    jd["delay_search"] = nlohmann::json::array();
    for (auto [d, cost] : r.delay_costs)
      jd["delay_search"].push_back({{"delay", d}, {"cost", cost}});
    std::vector<std::vector<double>> corr;
    for (int a = 0; a < r.correlation.rows(); ++a) {
      corr.emplace_back();
      for (int b = 0; b < r.correlation.cols(); ++b) corr.back().push_back(r.correlation(a, b));
    }
    jd["correlation"] = corr;
    jd["warnings"] = r.warnings;
    jd["data_warnings"] = warnings;
    jd["cost"] = {{"initial", r.initial_cost},
                  {"final", r.cost},
                  {"sigma2", r.sigma2},
                  {"residuals", r.residuals}};
    jd["iterations"] = r.iterations;
    jd["termination"] = r.termination;
    jd["segments"] = r.segment_start.size();
    jd["samples"] = {
        {"estimation", est.size()}, {"validation", have_val ? val.size() : 0}, {"Ts", est.Ts}};
    nlohmann::json jf;
    for (int j = 0; j < 4; ++j) {
      if (!(w[j] > 0)) continue;
      jf[kOutNames[j]] = {{"estimation_pct", fits.est[j]},
                          {"k_step_estimation_pct", fits.kstep_est[j]}};
      if (have_val)
        jf[kOutNames[j]]["validation_pct"] = fits.val[j],
        jf[kOutNames[j]]["k_step_validation_pct"] = fits.kstep_val[j];
    }
    jd["fit"] = jf;
    jd["k_step"] = c.k_step;
    J["dynamic"] = jd;
    J["timings"]["dynamic_fit_s"] = r.wall_s;
    J["timings"]["covariance_s"] = r.covariance_s;
    // Report
    md << "## Dynamic identification\n\n"
       << est.size() << " samples at Ts = " << g(est.Ts) << " s (" << g(est.size() * est.Ts, 4)
       << " s) from `" << c.estimation.file << "`; " << r.segment_start.size()
       << " shooting segments of " << g(c.fit.segment_s) << " s; " << r.iterations
       << " iterations in all solves (last: " << r.termination << "); cost " << g(r.initial_cost)
       << " → " << g(r.cost) << "; wall time " << g(r.wall_s, 3) << " s (covariance "
       << g(r.covariance_s, 3) << " s).\n\n"
       << "Transport delay: **" << r.delay << " sample" << (r.delay == 1 ? "" : "s")
       << "** (integer search, final cost per delay tried:";
    for (auto [d, cost] : r.delay_costs) md << " " << d << " → " << g(cost);
    md << ").\n\n| parameter | unit | initial | estimate | std. error | rel. s.e. "
          "|\n|---|---|---|---|---|---|\n";
    for (const auto& e : r.estimates)
      md << "| " << e.key << " | " << config::parameterInfo("inteco")[paramIndex(e.key)].unit
         << " | " << g(e.initial) << " | " << g(e.value) << " | "
         << (std::isfinite(e.std_error) ? g(e.std_error, 3) : "—") << " | "
         << (std::isfinite(e.std_error) ? g(100 * e.std_error / std::abs(e.value), 3) + " %" : "—")
         << " |\n";
    md << "\n";
    for (const auto& x : r.warnings) md << "- **warning:** " << x << "\n";
    for (const auto& x : warnings) md << "- data: " << x << "\n";
    md << "\nFit % = 100 (1 − ‖y − ŷ‖ / ‖y − ȳ‖). Estimation: multiple-shooting simulation (each "
          "segment "
          "from its estimated initial state); validation: free run from a data-derived initial "
          "state; "
          "k-step: "
       << c.k_step << "-sample-ahead predictions (" << g(c.k_step * est.Ts)
       << " s) from data-derived states.\n\n"
       << "| output | estimation | validation | k-step estimation | k-step validation "
          "|\n|---|---|---|---|---|\n";
    for (int j = 0; j < 4; ++j) {
      if (!(w[j] > 0)) continue;
      md << "| " << kOutNames[j] << " | " << g(fits.est[j], 4) << " | "
         << (have_val ? g(fits.val[j], 4) : "—") << " | " << g(fits.kstep_est[j], 4) << " | "
         << (have_val ? g(fits.kstep_val[j], 4) : "—") << " |\n";
    }
    md << "\nResidual traces: `fit_estimation.csv`" << (have_val ? ", `fit_validation.csv`" : "")
       << ".\n\n";
    // A scenario that replays the validation (or estimation) input through the identified model.
    const Series& rep = have_val ? val : est;
    {
      std::ofstream f(dir / "replay_inputs.csv");
      f << "t,u_h,u_v\n";
      for (std::size_t k = 0; k < rep.size(); ++k) {
        const auto u = inputAt(rep, static_cast<long>(k), r.delay);
        f << g(k * rep.Ts, 12) << "," << g17(u[0]) << "," << g17(u[1]) << "\n";
      }
      const auto x0 = stateFromData(params, rep, 0);
      const double ca = std::cos(x0[3]);
      std::ofstream s(dir / "replay.yaml");
      s << "# Replays the " << (have_val ? "validation" : "estimation")
        << " input (delayed by the identified transport delay) through the identified model:\n"
        << "# tras simulate replay.yaml  (traces match fit_"
        << (have_val ? "validation" : "estimation") << ".csv's free run up to the integrator)\n"
        << "format: tras-scenario/1\nname: " << c.name
        << "-replay\nplant: {model: model.yaml, integrator: rk4, substeps: " << c.fit.substeps
        << "}\nTs: " << g17(rep.Ts) << "\nduration: " << g17((rep.size() - 1) * rep.Ts)
        << "\ninitial_state: {alpha_h: " << g17(x0[0]) << ", alpha_v: " << g17(x0[3])
        << ", omega_h: " << g17(x0[1] / params.azimuthInertia(ca))
        << ", omega_v: " << g17(x0[4] / params.J_v) << ", w_h: " << g17(x0[2])
        << ", w_v: " << g17(x0[5]) << "}\ninput:\n"
        << "  u_h: {type: csv, file: replay_inputs.csv, time: t, column: u_h}\n"
        << "  u_v: {type: csv, file: replay_inputs.csv, time: t, column: u_v}\n";
    }
  }
  J["warnings"] = warnings;
  const std::string model_path = (dir / "model.yaml").string();
  {
    std::ofstream f(model_path);
    if (!f) throw InputError(model_path, "", "cannot write file");
    f << modelFileYaml(params, "identified by tras identify from " + c.file);
  }
  // The written file must load with the project's loader (round trip).
  config::loadModelFile(model_path);
  J["model_file"] = model_path;
  J["timings"]["total_s"] = std::chrono::duration<double>(Clock::now() - t_all).count();
  std::ofstream(dir / "identification.json") << J.dump(2) << "\n";
  md << "Identified model: `model.yaml` (tras-model/1; use it as `plant.model` of a scenario"
     << (c.dynamic ? ", e.g. `tras simulate " + (dir / "replay.yaml").string() + "`" : "")
     << ").\n";
  std::ofstream(dir / "report.md") << md.str();
  return model_path;
}

}  // namespace tras::identify
