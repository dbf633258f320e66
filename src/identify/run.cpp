#include "identify/run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "config/csv.hpp"
#include "config/uncertainty_file.hpp"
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

/// The unit of parameter i (model-file units; speed maps: scale 1, offset rpm).
std::string thetaUnit(int i) {
  if (i < kParams) return config::parameterInfo("inteco")[static_cast<std::size_t>(i)].unit;
  return (i == kTailScale || i == kMainScale) ? "1" : "rpm";
}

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
void writeReplay(const IdentifyConfig& c, const fs::path& dir, const Data& data, Delays delay,
                 const model::IntecoParams<double>& params, const model::State<double>& x0) {
  const Series& rep = data.have_val ? data.val : data.est;
  std::ostringstream f;
  f << results::csvHeader(results::kReplayColumns);
  for (std::size_t k = 0; k < rep.size(); ++k) {
    const auto u = inputAt(rep, static_cast<long>(k), delay);
    f << g(k * rep.Ts, 12) << "," << g17(u[0]) << "," << g17(u[1]) << "\n";
  }
  util::writeFileAtomic(dir / results::file::kReplayInputs, f.view());
  const double ca = std::cos(x0[3]);
  const char* which = data.have_val ? "validation" : "estimation";
  std::ostringstream s;
  s << "# Replays the " << which
    << " input (each delayed by its identified transport delay) through the identified model\n"
    << "# from the state fitted to the lead-in:\n"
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
    results::ParameterEstimate pe{
        e.key,       thetaUnit(paramIndex(e.key)), e.initial,          e.value,
        e.std_error, c.fit.free[a].lower,          c.fit.free[a].upper};
    pe.spread = e.spread;
    pe.at_bound = e.at_bound;
    d.estimates.push_back(pe);
  }
  d.delay_h = r.delay.h, d.delay_v = r.delay.v;
  for (const auto& [dl, cost] : r.delay_costs) d.delay_search.push_back({dl.h, dl.v, cost});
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
  d.delay_search_s = r.delay_search_s, d.final_s = r.final_s, d.bootstrap_s = r.bootstrap_s;
  d.lead_in_s = c.lead_in_s;
  d.horizons_s = c.horizons_s;
  d.horizons_data = data.have_val ? "validation" : "estimation";
  d.bootstrap_refits = static_cast<int>(r.bootstrap_samples.size());
  return d;
}

/// fit % of output j over samples from..end.
double fitFrom(const Series& d, const std::vector<std::array<double, 4>>& y, int j,
               std::size_t from) {
  std::vector<double> a, b;
  for (std::size_t k = from; k < d.size(); ++k)
    a.push_back(d.s[kOutputSignals[j]][k]), b.push_back(y[k][j]);
  return fitPercent(a, b);
}

/// kstep_<which>.csv: one row per prediction: horizon_s, t (of the predicted sample), and per
/// fitted output the measurement and the prediction.
void writeKStepCsv(const std::string& path, const Series& d, const std::array<double, 4>& w,
                   const KStep& ks) {
  std::ostringstream f;
  f << "horizon_s," << results::kFitTime;
  for (int j = 0; j < 4; ++j)
    if (w[j] > 0)
      f << "," << kOutNames[j] << results::kMeasSuffix << "," << kOutNames[j] << "_pred";
  f << "\n";
  for (std::size_t h = 0; h < ks.k.size(); ++h)
    for (std::size_t i = 0; i < ks.target[h].size(); ++i) {
      const std::size_t k = ks.target[h][i];
      f << g(ks.k[h] * d.Ts, 10) << "," << g(d.t[k], 10);
      for (int j = 0; j < 4; ++j)
        if (w[j] > 0)
          f << "," << g(d.s[kOutputSignals[j]][k], 10) << "," << g(ks.pred[h][i][j], 10);
      f << "\n";
    }
  util::writeFileAtomic(path, f.view());
}

/// The re-fits as an uncertainty file of the written model: free parameters at their fitted
/// values, speed maps relative to the fitted (baked) characteristic (nominal 1 and 0).
config::UncertaintyFile uncertaintyOf(const IdentifyConfig& c, const DynamicFitResult& r) {
  config::UncertaintyFile u;
  u.model = results::file::kModel;
  u.method = util::format(
      "block-bootstrap: %zu re-fits on shooting segments drawn with replacement (blocks of %s s, "
      "%d iterations max each, seed %llu), delays held at u_h %d, u_v %d samples",
      r.bootstrap_samples.size(),
      g(c.fit.bootstrap.block_s > 0 ? c.fit.bootstrap.block_s : c.fit.segment_s).c_str(),
      c.fit.bootstrap.max_iterations, static_cast<unsigned long long>(c.fit.bootstrap.seed),
      r.delay.h, r.delay.v);
  u.description = "identified by tras identify from " + c.file;
  const std::size_t nf = r.estimates.size();
  for (const auto& e : r.estimates) u.parameters.push_back(e.key);
  // Samples on the model file's terms.
  for (const auto& row : r.bootstrap_samples) {
    std::array<double, kTheta> th = r.theta;
    for (std::size_t a = 0; a < nf; ++a) th[paramIndex(r.estimates[a].key)] = row[a];
    std::vector<double> out(nf);
    for (std::size_t a = 0; a < nf; ++a) {
      const int i = paramIndex(r.estimates[a].key);
      const int sc = (i == kTailScale || i == kTailOffset) ? kTailScale : kMainScale;
      if (i == kTailScale || i == kMainScale)
        out[a] = th[i] / r.theta[i];
      else if (i == kTailOffset || i == kMainOffset)
        out[a] = th[i] - th[sc] / r.theta[sc] * r.theta[i];
      else
        out[a] = th[i];
    }
    u.samples.push_back(std::move(out));
  }
  for (std::size_t a = 0; a < nf; ++a) {
    const int i = paramIndex(r.estimates[a].key);
    u.nominal.push_back(isSpeedMap(i) ? thetaBase(r.params, i) : r.theta[i]);
  }
  const auto B = static_cast<Eigen::Index>(u.samples.size());
  Eigen::MatrixXd X(B, static_cast<Eigen::Index>(nf));
  for (Eigen::Index b = 0; b < B; ++b)
    for (std::size_t a = 0; a < nf; ++a) X(b, static_cast<Eigen::Index>(a)) = u.samples[b][a];
  const Eigen::MatrixXd Xc = X.rowwise() - X.colwise().mean();
  u.covariance = Xc.transpose() * Xc / static_cast<double>(B - 1);
  u.covariance = 0.5 * (u.covariance + u.covariance.transpose()).eval();
  return u;
}

/// The dynamic fit: estimates into `params`, fit_*.csv, kstep_*.csv, replay files, the record
/// and (with bootstrap re-fits) the uncertainty of the model written next to it.
void dynamicFit(const IdentifyConfig& c, const fs::path& dir, const CopyIn& copyIn,
                results::IdentificationRecord& rec, model::IntecoParams<double>& params,
                std::vector<std::string>& warnings, std::ostream& log,
                std::optional<config::UncertaintyFile>& uncertainty) {
  const Data data = readData(c, copyIn, warnings);
  const Series &est = data.est, &val = data.val;
  for (const auto& w : warnings) log << "warning: " << w << "\n";
  for (const auto& a : data.aligned) log << "data: " << a << "\n";
  log << "estimation data: " << est.size() << " samples at Ts = " << est.Ts << " s ("
      << est.size() * est.Ts << " s), " << c.fit.free.size() << " free parameters"
      << (c.fit.bootstrap.refits > 0
              ? ", " + std::to_string(c.fit.bootstrap.refits) + " bootstrap re-fits"
              : std::string())
      << "\n";
  DynamicFitOptions fo = c.fit;
  fo.progress = [&log](const Progress& p) {
    log << util::format("  %-36s iteration %3d  cost %-11.5g %6.1f s", p.stage.c_str(), p.iteration,
                        p.cost, p.elapsed_s);
    if (p.eta_s >= 0) log << util::format("  ETA %.0f s", p.eta_s);
    log << "\n" << std::flush;
  };
  DynamicFitResult r = fitDynamic(params, est, fo);
  log << "dynamic fit: " << r.iterations << " iterations, cost " << r.initial_cost << " -> "
      << r.cost << ", delays u_h " << r.delay.h << ", u_v " << r.delay.v << " samples, "
      << g(r.wall_s, 3) << " s (delay search " << g(r.delay_search_s, 3) << " s, final "
      << g(r.final_s, 3) << " s, covariance " << g(r.covariance_s, 3) << " s, bootstrap "
      << g(r.bootstrap_s, 3) << " s)\n";
  params = r.params;
  std::array<double, 4> w{};
  for (int j = 0; j < 4; ++j) w[j] = est.has(kOutputSignals[j]) && c.fit.weights[j] > 0 ? 1.0 : 0.0;
  writeFitCsv((dir / results::file::kFitEstimation).string(), est, w, r.y_sim);
  // Free runs from a state fitted to the lead-in (its samples are not scored).
  const std::size_t lead = static_cast<std::size_t>(std::lround(c.lead_in_s / est.Ts));
  auto x0Of = [&](const Series& d) {
    return lead > 0 ? estimateInitialState(params, d, 0, lead, r.delay, c.fit.substeps, w)
                    : stateFromData(params, d, 0);
  };
  const auto ye = freeRun(params, est, x0Of(est), r.delay, c.fit.substeps);
  writeFitCsv((dir / results::file::kFitEstimationFree).string(), est, w, ye);
  std::vector<std::array<double, 4>> yv;
  model::State<double> xv0 = x0Of(data.have_val ? val : est);
  if (data.have_val) {
    yv = freeRun(params, val, xv0, r.delay, c.fit.substeps);
    writeFitCsv((dir / results::file::kFitValidation).string(), val, w, yv);
  }
  // k-step predictions: the configured k_step (identification.json's columns) and the horizons.
  const Series& kd = data.have_val ? val : est;
  std::vector<int> hk;
  for (double h : c.horizons_s)
    hk.push_back(std::max(1, static_cast<int>(std::lround(h / est.Ts))));
  const KStep ks = kStepAhead(params, kd, hk, r.delay, c.fit.substeps, c.k_step_stride);
  writeKStepCsv(
      (dir / (data.have_val ? results::file::kKStepValidation : results::file::kKStepEstimation))
          .string(),
      kd, w, ks);
  const KStep k_est = kStepAhead(params, est, {c.k_step}, r.delay, c.fit.substeps, c.k_step_stride);
  const KStep k_val =
      data.have_val ? kStepAhead(params, val, {c.k_step}, r.delay, c.fit.substeps, c.k_step_stride)
                    : KStep{};
  results::DynamicRecord d = dynamicRecord(c, r, data, warnings);
  const double nan = std::nan("");
  for (int j = 0; j < 4; ++j) {
    if (!(w[j] > 0)) continue;
    results::OutputFit f{kOutNames[j], fitFrom(est, r.y_sim, j, 0), kStepFit(k_est, est, 0, j),
                         data.have_val ? fitFrom(val, yv, j, lead) : nan,
                         data.have_val ? kStepFit(k_val, val, 0, j) : nan, nan, {}};
    f.estimation_free_pct = fitFrom(est, ye, j, lead);
    for (std::size_t h = 0; h < hk.size(); ++h) f.horizon_pct.push_back(kStepFit(ks, kd, h, j));
    d.fit.push_back(std::move(f));
  }
  // The tables a user reads: estimates with both uncertainties, then the fit.
  log << util::format("\n%-18s %13s %13s %10s %10s\n", "parameter", "initial", "estimate", "s.e. %",
                      "spread %");
  for (const auto& e : r.estimates)
    log << util::format("%-18s %13.6g %13.6g %10.3g %10.3g%s\n", e.key.c_str(), e.initial, e.value,
                        100 * e.std_error / std::abs(e.value), 100 * e.spread / std::abs(e.value),
                        e.at_bound ? "  at bound" : "");
  log << util::format("\n%-9s %9s %9s %9s", "fit %", "shooting", "free est", "free val");
  for (double h : c.horizons_s) log << util::format(" %8ss", g(h).c_str());
  log << "   (free runs after a " << g(c.lead_in_s) << " s lead-in; k-step on the "
      << d.horizons_data << " data)\n";
  for (const auto& f : d.fit) {
    log << util::format("%-9s %9.2f %9.2f %9.2f", f.output.c_str(), f.estimation_pct,
                        f.estimation_free_pct, f.validation_pct);
    for (double v : f.horizon_pct) log << util::format(" %9.2f", v);
    log << "\n";
  }
  for (const auto& x : r.warnings) log << "warning: " << x << "\n";
  log << "\n";
  if (r.bootstrap_samples.size() >= 2) {
    uncertainty = uncertaintyOf(c, r);
    d.uncertainty_file = results::file::kUncertainty;
  }
  rec.dynamic = std::move(d);
  writeReplay(c, dir, data, r.delay, params, xv0);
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
  std::optional<config::UncertaintyFile> uncertainty;
  if (c.has_static) staticFits(c, dir, copyIn, rec, params);
  if (c.dynamic) dynamicFit(c, dir, copyIn, rec, params, warnings, log, uncertainty);
  rec.warnings = warnings;
  const std::string model_path = (dir / results::file::kModel).string();
  util::writeFileAtomic(
      model_path, config::modelFileYaml(params, "identified by tras identify from " + c.file));
  // The written file must load with the project's loader (round trip).
  config::loadModelFile(model_path);
  rec.model_file = model_path;
  if (uncertainty) {
    const fs::path up = dir / results::file::kUncertainty;
    util::writeFileAtomic(up, config::uncertaintyFileYaml(*uncertainty));
    config::loadUncertaintyFile(up.string());  // loads against the model just written
  }
  rec.total_s = std::chrono::duration<double>(Clock::now() - t_all).count();
  results::writeIdentification(dir, rec);
  results::writeManifest(dir, results::newManifest(results::RunKind::Identify, c.name, inputs));
  return model_path;
}

}  // namespace tras::identify
