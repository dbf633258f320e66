// The identify section: identification.json rendered (static fits, dynamic estimates, fit
// percentages), measured vs simulated outputs with residuals (fit_*.csv), the k-step-ahead
// predictions (kstep_*.csv) and the static characteristics (static_fit.csv).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "report/context.hpp"
#include "report/table.hpp"
#include "results/identification.hpp"
#include "results/names.hpp"

namespace tras::report {
namespace {
namespace rf = results::file;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kPredSuffix = "_pred";  ///< kstep_*.csv: <y>_meas, <y>_pred

std::string outputUnit(const std::string& y) {
  if (y.find("rpm") != std::string::npos || y.rfind("w_", 0) == 0) return "rpm";
  if (y.rfind("alpha", 0) == 0) return "rad";
  return "";
}

std::string outputLabel(const std::string& y) {
  if (y == "alpha_h") return "α_h";
  if (y == "alpha_v") return "α_v";
  if (y == "w_h_rpm") return "ω_h";
  if (y == "w_v_rpm") return "ω_v";
  return y;
}

std::string g(double v, const char* f = "%.6g") {
  return std::isfinite(v) ? fmt(v, f) : "—";
}

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt(v[i], "%.17g");
  return s + "]";
}

void staticTables(Ctx& c, const results::IdentificationRecord& r) {
  c.doc.heading(3, "Static identification (rotor characteristics)");
  c.doc.paragraph("Polynomials of degree " + std::to_string(r.static_degree) +
                  " fitted with Ceres" + (r.static_monotone ? ", monotone (slope penalty)" : "") +
                  ", loss `" + r.static_loss +
                  "`. Coefficients highest power first (speed in rpm). The paper's Eqs. 4, 5, 9, "
                  "10 (`scenarios/models/paper.yaml`) evaluated on the same measured points.");
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> coeffs;
  for (const auto& f : r.static_fits) {
    const bool paper = !f.paper_equation.empty();
    rows.push_back({f.name, g(f.rms, "%.4g"), g(f.max_error, "%.4g"), f.monotone ? "yes" : "no",
                    paper ? f.paper_equation : "—", paper ? g(f.paper_rms, "%.4g") : "—",
                    paper ? g(f.paper_max_error, "%.4g") : "—"});
    coeffs.push_back(
        f.name + ": `" + list(f.coefficients) + "`" +
        (paper ? "; paper " + f.paper_equation + ": `" + list(f.paper_coefficients) + "`" : ""));
  }
  c.doc.table(
      {"characteristic", "RMS error", "max error", "monotone", "paper", "paper RMS", "paper max"},
      rows);
  c.doc.paragraph(
      "Units: control_to_speed in rpm, speed_to_thrust in N, speed_to_control in normalised u. "
      "The paper's polynomials belong to the paper's unit, not to this measured one (spec D8).");
  c.doc.bullets(coeffs);
  if (r.static_in_model)
    c.doc.paragraph(
        "The written model uses the fitted speed_to_control / speed_to_thrust polynomials, "
        "clamped to the tables' speed range.");
}

void dynamicTables(Ctx& c, const results::DynamicRecord& d) {
  c.doc.heading(3, "Dynamic identification");
  std::string delays;
  for (const auto& t : d.delay_search)
    delays += " (" + std::to_string(t.h) + ", " + std::to_string(t.v) + ") → " + g(t.cost);
  c.doc.paragraph(
      std::to_string(d.samples_estimation) + " samples at Ts = " + g(d.Ts) + " s (" +
      g(d.samples_estimation * d.Ts, "%.4g") + " s) from `" + d.estimation_file + "`; " +
      std::to_string(d.segments) + " shooting segments of " + g(d.segment_s) + " s; " +
      std::to_string(d.iterations) + " iterations in all solves (last: " + d.termination +
      "); cost " + g(d.cost_initial) + " → " + g(d.cost_final) + "; wall time " +
      g(d.wall_s, "%.3g") + " s (delay search " + g(d.delay_search_s, "%.3g") + " s, final solve " +
      g(d.final_s, "%.3g") + " s, covariance " + g(d.covariance_s, "%.3g") + " s, bootstrap " +
      g(d.bootstrap_s, "%.3g") + " s). Transport delays: **u_h " + std::to_string(d.delay_h) +
      ", u_v " + std::to_string(d.delay_v) +
      " samples** (integer search per input, final cost per pair tried:" + delays + ").");
  std::vector<std::vector<std::string>> rows;
  for (const auto& e : d.estimates)
    rows.push_back(
        {e.key, e.unit, g(e.initial), g(e.value) + (e.at_bound ? " (at bound)" : ""),
         g(e.std_error, "%.3g"),
         std::isfinite(e.std_error) ? g(100 * e.std_error / std::abs(e.value), "%.3g") + " %" : "—",
         std::isfinite(e.spread) ? g(100 * e.spread / std::abs(e.value), "%.3g") + " %" : "—"});
  c.doc.table(
      {"parameter", "unit", "initial", "estimate", "std. error", "rel. s.e.", "bootstrap spread"},
      rows,
      "Estimates. std. error: linearised (J^T J at the optimum); bootstrap spread: std of " +
          std::to_string(d.bootstrap_refits) +
          " re-fits on block-resampled segments, the honest uncertainty" +
          (d.uncertainty_file.empty() ? std::string()
                                      : " (written to `" + d.uncertainty_file + "`)") +
          ".");
  std::vector<std::string> w;
  for (const auto& x : d.warnings) w.push_back("**warning:** " + x);
  for (const auto& x : d.data_warnings) w.push_back("data: " + x);
  for (const auto& x : d.data_alignment) w.push_back("data: " + x);
  if (!w.empty()) c.doc.bullets(w);
  rows.clear();
  std::vector<std::string> head = {"output", "estimation (shooting)", "estimation (free run)",
                                   "validation (free run)"};
  for (double h : d.horizons_s) head.push_back(g(h) + " s ahead");
  for (const auto& f : d.fit) {
    std::vector<std::string> row = {f.output, g(f.estimation_pct, "%.4g"),
                                    g(f.estimation_free_pct, "%.4g"), g(f.validation_pct, "%.4g")};
    for (std::size_t h = 0; h < d.horizons_s.size(); ++h)
      row.push_back(h < f.horizon_pct.size() ? g(f.horizon_pct[h], "%.4g") : "—");
    rows.push_back(std::move(row));
  }
  c.doc.table(head, rows,
              "Fit % = 100 (1 − ‖y − ŷ‖ / ‖y − ȳ‖). Shooting: each segment from its own "
              "estimated state (flatters the model); free runs start from a state fitted to the "
              "first " +
                  g(d.lead_in_s) +
                  " s (the lead-in, not scored); k-step: predictions from causal data-derived "
                  "states on the " +
                  (d.horizons_data.empty() ? std::string("validation") : d.horizons_data) +
                  " data (kstep_*.csv).");
}

struct FitStats {
  double rms = kNaN, fit = kNaN, n = 0;
};
FitStats fitStats(const std::vector<double>& m, const std::vector<double>& s) {
  double se = 0, sm = 0, n = 0;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (std::isfinite(m[i]) && std::isfinite(s[i])) sm += m[i], n += 1;
  const double mean = n > 0 ? sm / n : kNaN;
  double sv = 0;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (std::isfinite(m[i]) && std::isfinite(s[i]))
      se += (m[i] - s[i]) * (m[i] - s[i]), sv += (m[i] - mean) * (m[i] - mean);
  return {n > 0 ? std::sqrt(se / n) : kNaN, sv > 0 ? 100 * (1 - std::sqrt(se / sv)) : kNaN, n};
}

void fitSection(Ctx& c, const fs::path& file, const std::string& which) {
  std::string err;
  const auto t = readTable(file.string(), &err);
  if (!t) {
    c.note(err);
    return;
  }
  std::vector<std::string> outs;
  for (const char* y : results::kOutputNames)
    if (t->has(y + std::string(results::kMeasSuffix))) outs.push_back(y);
  if (outs.empty()) {
    c.note(codeSpan(rel(file, c.dir)) + " has no y_meas/y_sim column pairs");
    return;
  }
  const auto tt = t->numbers(std::string(results::kFitTime));
  std::vector<std::vector<std::string>> rows;
  FigureSpec f;
  f.name = "fit_" + which;
  f.title = "Identification, " + which + " data: measured vs simulated outputs";
  f.rows = static_cast<int>(outs.size()), f.cols = 2;
  f.width = 1200, f.height = 300 * static_cast<int>(outs.size()) + 60;
  for (const auto& y : outs) {
    const auto m = t->numbers(y + std::string(results::kMeasSuffix));
    const auto s = t->numbers(y + std::string(results::kSimSuffix));
    const auto res = t->numbers(y + std::string(results::kResSuffix));
    const FitStats st = fitStats(m, s);
    const std::string unit = outputUnit(y);
    rows.push_back({outputLabel(y), unit, fmt(st.rms, "%.4g"), fmt(st.fit, "%.1f"),
                    std::to_string(static_cast<long>(st.n))});
    Panel ps = makePanel(outputLabel(y) + ": measured and simulated", kTime,
                         outputLabel(y) + " [" + unit + "]");
    ps.series = {{"measured", tt, m, "lines lw 1 lc rgb \"#7f7f7f\""},
                 {"simulated (identified model)", tt, s, lineStyle(0, 1.6)}};
    Panel pr = makePanel(outputLabel(y) + ": residual (measured - simulated)", kTime,
                         "residual [" + unit + "]");
    pr.series = {{"residual", tt, res, lineStyle(1, 1.0)}};
    f.panels.push_back(ps);
    f.panels.push_back(pr);
  }
  c.doc.table({"output", "unit", "RMS residual", "fit [%]", "samples"}, rows,
              "Fit on the " + which + " data (fit = 100 (1 - |y - y_sim| / |y - mean y|))");
  c.figure(f, "Measured and simulated outputs (left) and residuals (right) on the " + which +
                  " data (`" + rel(file, c.dir) + "`).");
}

/// kstep_<which>.csv: per output the measurement and the k-step predictions of each horizon,
/// with the fit % of each horizon recomputed from the file.
void kStepSection(Ctx& c, const fs::path& file, const std::string& which) {
  std::string err;
  const auto t = readTable(file.string(), &err);
  if (!t) {
    c.note(err);
    return;
  }
  const std::string hcol = "horizon_s", tcol(results::kFitTime);  // identify/run.cpp writes them
  std::vector<std::string> outs;
  for (const char* y : results::kOutputNames)
    if (t->has(y + std::string(results::kMeasSuffix)) && t->has(y + std::string(kPredSuffix)))
      outs.push_back(y);
  if (!t->has(hcol) || !t->has(tcol) || outs.empty()) {
    c.note(codeSpan(rel(file, c.dir)) + ": expected the columns " + hcol + ", " + tcol +
           " and <y>_meas/<y>_pred pairs");
    return;
  }
  const auto hs = t->numbers(hcol), tt = t->numbers(tcol);
  std::vector<double> horizons;
  for (double h : hs)
    if (std::isfinite(h) && std::find(horizons.begin(), horizons.end(), h) == horizons.end())
      horizons.push_back(h);
  FigureSpec f;
  f.name = "kstep_" + which;
  f.title = "Identification, " + which + " data: k-step-ahead predictions";
  f.rows = static_cast<int>(outs.size()), f.cols = 1;
  f.width = 1200, f.height = 280 * static_cast<int>(outs.size()) + 60;
  std::vector<std::vector<std::string>> rows;
  for (const auto& y : outs) {
    const auto m = t->numbers(y + std::string(results::kMeasSuffix));
    const auto p = t->numbers(y + std::string(kPredSuffix));
    const std::string unit = outputUnit(y);
    Panel pn = makePanel(outputLabel(y) + ": measured and predicted k steps ahead", kTime,
                         outputLabel(y) + " [" + unit + "]");
    std::vector<std::string> row = {outputLabel(y), unit};
    for (std::size_t h = 0; h < horizons.size(); ++h) {
      std::vector<double> th, mh, ph;
      for (std::size_t i = 0; i < hs.size(); ++i)
        if (hs[i] == horizons[h]) th.push_back(tt[i]), mh.push_back(m[i]), ph.push_back(p[i]);
      if (h == 0) pn.series.push_back({"measured", th, mh, "lines lw 1 lc rgb \"#7f7f7f\""});
      pn.series.push_back(
          {g(horizons[h]) + " s ahead", th, ph, lineStyle(static_cast<int>(h), 1.3)});
      row.push_back(fmt(fitStats(mh, ph).fit, "%.1f"));
    }
    rows.push_back(std::move(row));
    f.panels.push_back(std::move(pn));
  }
  std::vector<std::string> head = {"output", "unit"};
  for (double h : horizons) head.push_back(g(h) + " s ahead [%]");
  c.doc.table(head, rows,
              "k-step-ahead fit on the " + which +
                  " data (from each start, the model runs the horizon from a state derived "
                  "causally from the data; fit = 100 (1 - |y - y_pred| / |y - mean y|))");
  c.figure(f, "Measured outputs and their k-step-ahead predictions on the " + which + " data (`" +
                  rel(file, c.dir) + "`).");
}

struct Characteristic {
  std::string name;
  std::vector<double> x, m, f, paper;
};

std::vector<Characteristic> characteristics(const Table& t) {
  std::vector<Characteristic> chs;
  const auto g = t.strings("characteristic");
  const auto x = t.numbers("x"), m = t.numbers("measured"), fi = t.numbers("fitted");
  const auto pa = t.numbers("paper");  // the paper's polynomial on the same points, if any
  std::map<std::string, std::size_t> at;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!at.count(g[i])) at[g[i]] = chs.size(), chs.push_back({g[i], {}, {}, {}, {}});
    Characteristic& ch = chs[at[g[i]]];
    ch.x.push_back(x[i]), ch.m.push_back(m[i]), ch.f.push_back(fi[i]);
    if (std::isfinite(pa[i])) ch.paper.push_back(pa[i]);
  }
  for (auto& ch : chs)
    if (ch.paper.size() != ch.x.size()) ch.paper.clear();
  return chs;
}

Panel characteristicPanel(const Characteristic& ch) {
  std::string xl = "x", yl = "value";
  if (ch.name.find("control_to_speed") != std::string::npos)
    xl = "control u [normalised]", yl = "rotor speed ω [rpm]";
  else if (ch.name.find("speed_to_thrust") != std::string::npos)
    xl = "rotor speed ω [rpm]", yl = "thrust F [N]";
  else if (ch.name.find("speed_to_control") != std::string::npos)
    xl = "rotor speed ω [rpm]", yl = "holding control H^{-1}(ω) [normalised]";
  Panel p = makePanel(ch.name, xl, yl);
  p.key = "top left";
  p.series = {{"measured", ch.x, ch.m, "points pt 7 ps 0.7 lc rgb \"#7f7f7f\""},
              {"fitted", ch.x, ch.f, lineStyle(0, 1.8)}};
  if (!ch.paper.empty())
    p.series.push_back({"paper (Eqs. 4, 5, 9, 10)", ch.x, ch.paper, lineStyle(1, 1.4, 2)});
  return p;
}

void staticFitSection(Ctx& c, const fs::path& file) {
  std::string err;
  const auto t = readTable(file.string(), &err);
  if (!t) {
    c.note(err);
    return;
  }
  for (const auto& col : results::kStaticFitColumns)
    if (!t->has(std::string(col))) {
      c.note(codeSpan(rel(file, c.dir)) +
             ": expected the columns characteristic, x, measured, "
             "fitted, paper");
      return;
    }
  const std::vector<Characteristic> chs = characteristics(*t);
  FigureSpec f;
  f.name = "static_fit";
  f.title = "Identification: static characteristics, measured and fitted";
  f.cols = chs.size() > 1 ? 2 : 1;
  f.rows = static_cast<int>((chs.size() + f.cols - 1) / f.cols);
  f.width = chs.size() > 1 ? 1200 : 1000;
  f.height = 380 * f.rows + 40;
  std::vector<std::vector<std::string>> rows;
  for (const auto& ch : chs) {
    f.panels.push_back(characteristicPanel(ch));
    const FitStats st = fitStats(ch.m, ch.f);
    rows.push_back({ch.name, std::to_string(static_cast<long>(st.n)), fmt(st.rms, "%.4g")});
  }
  c.doc.table({"characteristic", "points", "RMS (measured - fitted)"}, rows, "Static fits");
  c.figure(f, "Static characteristics: measured points and the fitted curves (`" +
                  rel(file, c.dir) + "`).");
}

}  // namespace

void identificationSection(Ctx& c) {
  c.doc.heading(2, "Identification");
  try {
    const results::IdentificationRecord r = results::readIdentification(c.dir);
    c.doc.paragraph(r.description);
    c.doc.table({"item", "value"},
                {{"config", codeSpan(r.config)},
                 {"base model", codeSpan(r.base_model)},
                 {"identified model", codeSpan(r.model_file) + " (tras-model/1)"},
                 {"wall time", g(r.total_s, "%.3g") + " s"}});
    if (r.has_static) staticTables(c, r);
    if (r.dynamic) dynamicTables(c, *r.dynamic);
  } catch (const std::exception& e) {
    c.note(e.what());
  }
  for (const char* f : {rf::kFitEstimation, rf::kFitValidation}) {
    const std::string which = f == rf::kFitEstimation ? "estimation" : "validation";
    if (fs::exists(c.dir / f)) {
      c.doc.heading(3, "Fit, " + which + " data");
      fitSection(c, c.dir / f, which);
    } else if (fs::exists(c.dir / rf::kFitEstimation) || fs::exists(c.dir / rf::kFitValidation)) {
      c.note(codeSpan(std::string(f)) + " is missing");
    }
  }
  for (const char* f : {rf::kKStepEstimation, rf::kKStepValidation})
    if (fs::exists(c.dir / f)) {
      const std::string which = f == rf::kKStepEstimation ? "estimation" : "validation";
      c.doc.heading(3, "k-step-ahead predictions, " + which + " data");
      kStepSection(c, c.dir / f, which);
    }
  if (fs::exists(c.dir / rf::kStaticFit)) {
    c.doc.heading(3, "Static characteristics");
    staticFitSection(c, c.dir / rf::kStaticFit);
  }
  inputsSection(c, c.dir, 3);
  if (fs::exists(c.dir / rf::kModel)) c.appendix.push_back(c.dir / rf::kModel);
}

}  // namespace tras::report
