#include "identify/run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "config/csv.hpp"
#include "identify/simulate.hpp"
#include "results/identification.hpp"
#include "results/manifest.hpp"
#include "results/names.hpp"
#include "util/atomic_file.hpp"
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

const auto& kOutNames = results::kOutputNames;

void writeFitCsv(const std::string& path, const Series& d, const std::array<double, 4>& w,
                 const std::vector<std::array<double, 4>>& y) {
  std::ostringstream f;
  f << results::kFitTime;
  for (int j = 0; j < 4; ++j)
    if (w[j] > 0)
      f << "," << kOutNames[j] << results::kMeasSuffix << "," << kOutNames[j] << results::kSimSuffix
        << "," << kOutNames[j] << results::kResSuffix;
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
  util::writeFileAtomic(path, f.view());
}

/// One line per time vector that aligning the signals cut (MAT logs with per-structure time).
std::vector<std::string> alignmentNotes(const Series& s) {
  std::vector<std::string> out;
  for (const auto& c : s.cuts)
    out.push_back(s.file + ": aligned on the common time range [" + g(s.t.front()) + ", " +
                  g(s.t.back()) + "] s: '" + c.source + "' (" + g(c.first) + " to " + g(c.last) +
                  " s) lost " + std::to_string(c.start) + " sample(s) at the start and " +
                  std::to_string(c.end) + " at the end");
  return out;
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

using CopyIn = std::function<void(const std::string&)>;

/// The static fits of both rotors (static_fit.csv); the fitted characteristics go into
/// `params` when the config asks for it.
void staticFits(const IdentifyConfig& c, const fs::path& dir, const CopyIn& copyIn,
                results::IdentificationRecord& rec, model::IntecoParams<double>& params) {
  const auto t0 = Clock::now();
  // The paper's Eqs. 4, 5, 9, 10 are the characteristics of the `paper` model file.
  const config::LoadedModel paper = config::loadModelFile(c.static_paper);
  if (std::string(paper.kind()) != "paper")
    throw InputError(c.static_paper, "model", "expected the paper's model file (model: paper)");
  const auto& pp = std::get<model::PaperModel<double>>(paper.model).params();
  copyIn(c.static_paper);
  std::ostringstream sc;
  sc << results::csvHeader(results::kStaticFitColumns);
  rec.has_static = true;
  rec.static_degree = c.static_opt.degree;
  rec.static_monotone = c.static_opt.monotone;
  rec.static_loss = c.static_opt.loss;
  rec.static_in_model = c.static_in_model;
  model::Characteristic<double> fitted[2];
  for (int r = 0; r < 2; ++r) {
    copyIn(r == 0 ? c.static_tail : c.static_main);
    const config::CsvTable t = config::readCsv(r == 0 ? c.static_tail : c.static_main);
    const auto& u = t.column("control");
    const auto& w = t.column("speed_rpm");
    const auto& F = t.column("thrust_N");
    const std::string rotor = r == 0 ? "tail" : "main";
    const auto& pc = r == 0 ? pp.tail : pp.main;
    const StaticFitOptions so = c.static_opt;
    const PolyFit fits[3] = {fitPolynomial(u, w, so, rotor + " control_to_speed"),
                             fitPolynomial(w, F, so, rotor + " speed_to_thrust"),
                             fitPolynomial(w, u, so, rotor + " speed_to_control")};
    const char* eq[3] = {"", r == 0 ? "Eq. 4" : "Eq. 9", r == 0 ? "Eq. 5" : "Eq. 10"};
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
      results::StaticFitRecord e{f.name,     so.degree, f.coeffs, f.rms, f.max_err,
                                 f.monotone, eq[k],     {},       0,     0};
      if (pcoef) e.paper_coefficients = *pcoef, e.paper_rms = prms, e.paper_max_error = pmax;
      rec.static_fits.push_back(std::move(e));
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
  util::writeFileAtomic(dir / results::file::kStaticFit, sc.view());
  if (c.static_in_model) params.tail = fitted[0], params.main = fitted[1];
  rec.static_s = std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The estimation and validation series of the config (validation empty if none).
struct Data {
  Series est, val;
  bool have_val = false;
  std::vector<std::string> aligned;  ///< what aligning per-signal time vectors cut (alignmentNotes)
};
Data readData(const IdentifyConfig& c, const CopyIn& copyIn, std::vector<std::string>& warnings) {
  Series all = readSeries(c.estimation.file, c.estimation.mapping, c.read, warnings);
  const std::vector<std::string> aligned = alignmentNotes(all);
  copyIn(c.estimation.file);
  all = window(all, c.estimation.from_s, c.estimation.to_s);
  Data d{all, {}, false, aligned};
  if (c.validation_split > 0) {
    const std::size_t n = all.size(),
                      cut = static_cast<std::size_t>(std::lround(n * (1 - c.validation_split)));
    d.est = all.slice(0, cut), d.val = all.slice(cut, n), d.have_val = true;
    requireSamples(d.val, c.estimation.file, "validation_split", "validation part");
  } else if (c.validation) {
    d.val = readSeries(c.validation->file, c.validation->mapping, c.read, warnings);
    for (auto& a : alignmentNotes(d.val)) d.aligned.push_back(a);
    d.val = window(d.val, c.validation->from_s, c.validation->to_s);
    requireSamples(d.val, c.validation->file, "validation.range_s", "validation window");
    if (c.validation->file != c.estimation.file) copyIn(c.validation->file);
    if (std::abs(d.val.Ts - d.est.Ts) > 1e-9 * d.est.Ts)
      throw InputError(c.validation->file, "time",
                       "expected the estimation data's sample time " + g(d.est.Ts) + " s, got " +
                           g(d.val.Ts) + " s");
    d.have_val = true;
  }
  requireSamples(d.est, c.estimation.file, "estimation.range_s", "estimation data");
  return d;
}

/// A scenario that replays the validation (or estimation) input through the identified model.
void writeReplay(const IdentifyConfig& c, const fs::path& dir, const Data& data, int delay,
                 const model::IntecoParams<double>& params) {
  const Series& rep = data.have_val ? data.val : data.est;
  std::ostringstream f;
  f << results::csvHeader(results::kReplayColumns);
  for (std::size_t k = 0; k < rep.size(); ++k) {
    const auto u = inputAt(rep, static_cast<long>(k), delay);
    f << g(k * rep.Ts, 12) << "," << g17(u[0]) << "," << g17(u[1]) << "\n";
  }
  util::writeFileAtomic(dir / results::file::kReplayInputs, f.view());
  const auto x0 = stateFromData(params, rep, 0);
  const double ca = std::cos(x0[3]);
  const char* which = data.have_val ? "validation" : "estimation";
  std::ostringstream s;
  s << "# Replays the " << which
    << " input (delayed by the identified transport delay) through the identified model:\n"
    << "# tras simulate replay.yaml  (traces match fit_" << which
    << ".csv's free run up to the integrator)\n"
    << "format: tras-scenario/1\nname: " << c.name
    << "-replay\nplant: {model: model.yaml, integrator: rk4, substeps: " << c.fit.substeps
    << "}\nTs: " << g17(rep.Ts) << "\nduration: " << g17((rep.size() - 1) * rep.Ts)
    << "\ninitial_state: {alpha_h: " << g17(x0[0]) << ", alpha_v: " << g17(x0[3])
    << ", omega_h: " << g17(x0[1] / params.azimuthInertia(ca))
    << ", omega_v: " << g17(x0[4] / params.J_v) << ", w_h: " << g17(x0[2])
    << ", w_v: " << g17(x0[5]) << "}\ninput:\n"
    << "  u_h: {type: csv, file: replay_inputs.csv, time: t, column: u_h}\n"
    << "  u_v: {type: csv, file: replay_inputs.csv, time: t, column: u_v}\n";
  util::writeFileAtomic(dir / results::file::kReplay, s.view());
}

/// The record of a dynamic fit (estimates, delay search, costs).
results::DynamicRecord dynamicRecord(const IdentifyConfig& c, const DynamicFitResult& r,
                                     const Data& data, const std::vector<std::string>& warnings) {
  results::DynamicRecord d;
  for (std::size_t a = 0; a < r.estimates.size(); ++a) {
    const auto& e = r.estimates[a];
    d.estimates.push_back({e.key, config::parameterInfo("inteco")[paramIndex(e.key)].unit,
                           e.initial, e.value, e.std_error, c.fit.free[a].lower,
                           c.fit.free[a].upper});
  }
  d.delay_samples = r.delay;
  for (auto [delay, cost] : r.delay_costs) d.delay_search.emplace_back(delay, cost);
  for (int a = 0; a < r.correlation.rows(); ++a) {
    d.correlation.emplace_back();
    for (int b = 0; b < r.correlation.cols(); ++b)
      d.correlation.back().push_back(r.correlation(a, b));
  }
  d.warnings = r.warnings;
  d.data_warnings = warnings;
  d.data_alignment = data.aligned;
  d.cost_initial = r.initial_cost, d.cost_final = r.cost, d.sigma2 = r.sigma2;
  d.residuals = r.residuals;
  d.iterations = r.iterations;
  d.termination = r.termination;
  d.segments = r.segment_start.size();
  d.segment_s = c.fit.segment_s;
  d.estimation_file = c.estimation.file;
  d.samples_estimation = data.est.size();
  d.samples_validation = data.have_val ? data.val.size() : 0;
  d.Ts = data.est.Ts;
  d.k_step = c.k_step;
  d.wall_s = r.wall_s, d.covariance_s = r.covariance_s;
  return d;
}

/// The dynamic fit: estimates into `params`, fit_*.csv, replay files and the record.
void dynamicFit(const IdentifyConfig& c, const fs::path& dir, const CopyIn& copyIn,
                results::IdentificationRecord& rec, model::IntecoParams<double>& params,
                std::vector<std::string>& warnings, std::ostream& log) {
  const Data data = readData(c, copyIn, warnings);
  const Series &est = data.est, &val = data.val;
  for (const auto& w : warnings) log << "warning: " << w << "\n";
  for (const auto& a : data.aligned) log << "data: " << a << "\n";
  log << "estimation data: " << est.size() << " samples at Ts = " << est.Ts << " s ("
      << est.size() * est.Ts << " s), " << c.fit.free.size() << " free parameters\n";
  DynamicFitResult r = fitDynamic(params, est, c.fit);
  log << "dynamic fit: " << r.iterations << " iterations, cost " << r.initial_cost << " -> "
      << r.cost << ", delay " << r.delay << (r.delay == 1 ? " sample, " : " samples, ")
      << g(r.wall_s, 3) << " s\n";
  params = r.params;
  std::array<double, 4> w{};
  for (int j = 0; j < 4; ++j) w[j] = est.has(kOutputSignals[j]) && c.fit.weights[j] > 0 ? 1.0 : 0.0;
  writeFitCsv((dir / results::file::kFitEstimation).string(), est, w, r.y_sim);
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
  if (data.have_val) {
    yv = freeRun(params, val, stateFromData(params, val, 0), r.delay, c.fit.substeps);
    writeFitCsv((dir / results::file::kFitValidation).string(), val, w, yv);
  }
  results::DynamicRecord d = dynamicRecord(c, r, data, warnings);
  for (int j = 0; j < 4; ++j) {
    if (!(w[j] > 0)) continue;
    const double nan = std::nan("");
    d.fit.push_back({kOutNames[j], fitOf(est, r.y_sim, j), kstep(est, j),
                     data.have_val ? fitOf(val, yv, j) : nan, data.have_val ? kstep(val, j) : nan});
  }
  rec.dynamic = std::move(d);
  writeReplay(c, dir, data, r.delay, params);
}
}  // namespace

std::string runIdentify(const IdentifyConfig& c, const std::string& out_dir, std::ostream& log) {
  const auto t_all = Clock::now();
  const fs::path dir(out_dir);
  fs::create_directories(dir / results::file::kInputs);
  std::vector<results::InputFile> inputs;
  const CopyIn copyIn = [&](const std::string& file) {
    util::copyFileAtomic(file, dir / results::file::kInputs / fs::path(file).filename());
    inputs.push_back(results::hashInput("identification input", file));
    inputs.back().copy =
        (fs::path(results::file::kInputs) / fs::path(file).filename()).generic_string();
  };
  copyIn(c.file);
  copyIn(c.model_file);
  inputs[0].role = "identification", inputs[1].role = "model";
  model::IntecoParams<double> params = std::get<model::IntecoModel<double>>(c.model.model).params();
  results::IdentificationRecord rec;
  rec.config = c.file;
  rec.name = c.name;
  rec.description = c.description;
  rec.base_model = c.model_file;
  std::vector<std::string> warnings;
  if (c.has_static) staticFits(c, dir, copyIn, rec, params);
  if (c.dynamic) dynamicFit(c, dir, copyIn, rec, params, warnings, log);
  rec.warnings = warnings;
  const std::string model_path = (dir / results::file::kModel).string();
  util::writeFileAtomic(
      model_path, config::modelFileYaml(params, "identified by tras identify from " + c.file));
  // The written file must load with the project's loader (round trip).
  config::loadModelFile(model_path);
  rec.model_file = model_path;
  rec.total_s = std::chrono::duration<double>(Clock::now() - t_all).count();
  results::writeIdentification(dir, rec);
  results::writeManifest(dir, results::newManifest(results::RunKind::Identify, c.name, inputs));
  return model_path;
}

}  // namespace tras::identify
