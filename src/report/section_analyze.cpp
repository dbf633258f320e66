// The analyze section: bandwidth and margins per plane (analysis.json, else read off the
// sampled frequency response) next to the paper's section 7, and the Bode figures (Fig. 5).
#include <cmath>
#include <cstdio>
#include <limits>

#include "report/axes.hpp"
#include "report/context.hpp"
#include "report/freqresp.hpp"
#include "report/table.hpp"
#include "results/analysis_files.hpp"
#include "results/names.hpp"

namespace tras::report {
namespace {

/// The marks of a plane: analysis.json's values if it has the plane, else read off `t`;
/// `rec` points at the plane's record (null without one).
Marks planeMarks(const Table& t, const std::optional<results::AnalysisRecord>& a,
                 const std::string& plane, const results::PlaneAnalysisRecord** rec) {
  Marks m = marksFromResponse(t);
  *rec = nullptr;
  if (!a) return m;
  for (const auto& [key, p] : a->planes)
    if (key == plane) {
      m.bw = p.bandwidth, m.gm_db = p.gm_db, m.gm_w = p.gm_w, m.pm_deg = p.pm_deg, m.pm_w = p.pm_w;
      *rec = &p;
    }
  return m;
}

/// Lines and labels marking the bandwidth, the gain crossover (PM) and the phase crossover.
void markPanels(const Marks& m, const std::vector<double>& w, const std::vector<double>& cm,
                Panel& pm, Panel& pp) {
  // labels right of their line in the left half of the (log) axis, left of it in the right half
  const double wmid = w.empty() ? 1.0 : std::sqrt(w.front() * w.back());
  auto side = [&](double x) {
    return std::string(x < wmid ? "left offset 0.5,0" : "right offset -0.5,0");
  };
  char b[256];
  if (std::isfinite(m.bw) && !cm.empty()) {
    std::snprintf(
        b, sizeof b,
        "set arrow from %.6g, graph 0 to %.6g, graph 1 nohead dt 2 lw 1.2 lc rgb \"#2ca02c\"", m.bw,
        m.bw);
    pm.commands.push_back(b);
    std::snprintf(b, sizeof b,
                  "set arrow from graph 0, first %.6g to graph 1, first %.6g nohead dt 3 lc rgb "
                  "\"#2ca02c\"",
                  cm[0] - 3, cm[0] - 3);
    pm.commands.push_back(b);
    std::snprintf(b, sizeof b,
                  "set label \"bandwidth ω_b = %.3g rad/s (-3 dB)\" at %.6g, graph 0.92 %s tc "
                  "rgb \"#2ca02c\"",
                  m.bw, m.bw, side(m.bw).c_str());
    pm.commands.push_back(b);
  }
  if (std::isfinite(m.pm_w)) {
    std::snprintf(b, sizeof b,
                  "set arrow from %.6g, graph 0 to %.6g, graph 1 nohead dt 4 lc rgb \"#9467bd\"",
                  m.pm_w, m.pm_w);
    pm.commands.push_back(b);
    pp.commands.push_back(b);
    std::snprintf(
        b, sizeof b,
        "set label \"PM = %.1f° at %.3g rad/s\" at %.6g, graph 0.08 %s tc rgb \"#9467bd\"",
        m.pm_deg, m.pm_w, m.pm_w, side(m.pm_w).c_str());
    pp.commands.push_back(b);
  }
  if (std::isfinite(m.gm_w)) {
    std::snprintf(b, sizeof b,
                  "set arrow from %.6g, graph 0 to %.6g, graph 1 nohead dt 5 lc rgb \"#d62728\"",
                  m.gm_w, m.gm_w);
    pm.commands.push_back(b);
    pp.commands.push_back(b);
    std::snprintf(
        b, sizeof b,
        "set label \"GM = %.1f dB at %.3g rad/s\" at %.6g, graph 0.80 %s tc rgb \"#d62728\"",
        m.gm_db, m.gm_w, m.gm_w, side(m.gm_w).c_str());
    pm.commands.push_back(b);
  }
}

void bodeFigure(Ctx& c, const std::string& p, const Table& t, const Marks& m) {
  const auto w = t.numbers("w_rad_s");
  FigureSpec f;
  f.name = "bode_" + p;
  f.title = "Bode diagram, " + p + " plane";
  f.rows = 2, f.height = 780;
  Panel pm = makePanel("(a) magnitude", "frequency ω [rad/s]", "magnitude [dB]");
  pm.logx = true;
  pm.key = "bottom left";
  pm.series = {{"closed loop r → α (Eq. 28)", w, t.numbers("closed_loop_mag_db"), lineStyle(0, 2)},
               {"loop L at the plant input", w, t.numbers("loop_mag_db"), lineStyle(1, 1.4)}};
  Panel pp = makePanel("(b) phase", "frequency ω [rad/s]", "phase [deg]");
  pp.logx = true;
  pp.key = "bottom left";
  // The phase as MATLAB draws it: unwrapped from the low-frequency end.
  const auto cl_phase = unwrapPhase(t.numbers("closed_loop_phase_deg"));
  const auto l_phase = unwrapPhase(t.numbers("loop_phase_deg"));
  pp.series = {{"closed loop r → α", w, cl_phase, lineStyle(0, 2)},
               {"loop L", w, l_phase, lineStyle(1, 1.4)}};
  markPanels(m, w, t.numbers("closed_loop_mag_db"), pm, pp);
  double plo = 1e300, phi = -1e300;
  for (const auto* col : {&l_phase, &cl_phase})
    for (double v : *col)
      if (std::isfinite(v)) plo = std::min(plo, v), phi = std::max(phi, v);
  for (int deg = -900; deg <= 900; deg += 360)  // the odd multiples of 180° in range
    if (deg > plo && deg < phi)
      pp.commands.push_back("set arrow from graph 0, first " + std::to_string(deg) +
                            " to graph 1, first " + std::to_string(deg) +
                            " nohead dt 3 lc rgb \"#7f7f7f\"");
  f.panels = {pm, pp};
  c.figure(f, "Frequency response of the " + p +
                  " closed loop (r → α, Eq. 28) and of the loop broken at the plant input, "
                  "0.01–100 rad/s (cf. the paper's Fig. 5), with the bandwidth, the gain "
                  "crossover (PM) and the phase crossover (GM) of the continuous loop marked; the "
                  "phase unwrapped from the "
                  "low-frequency end, as MATLAB's bode draws it.");
}

std::optional<results::AnalysisRecord> readAnalysisNoted(Ctx& c, const fs::path& adir) {
  try {
    return results::readAnalysis(adir);
  } catch (const std::exception& e) {
    c.note(e.what());
    return std::nullopt;
  }
}

}  // namespace

void bodeSection(Ctx& c, const fs::path& adir, int level) {
  const auto aj = readAnalysisNoted(c, adir);
  c.doc.heading(level, "Frequency response of the closed loops");
  if (!aj)
    c.note(codeSpan(rel(adir / results::file::kAnalysis, c.dir)) +
           " is missing: bandwidth and margins below are read off the sampled frequency "
           "response (first crossings); `tras analyze DESIGN --json > analysis.json` records "
           "the exact values");
  else if (!aj->design_file.empty())
    c.doc.paragraph("Design: `" + aj->design_file + "` (" + aj->name + ").");
  struct Row {
    std::string plane;
    Marks m;
    const results::PlaneAnalysisRecord* rec;
  };
  std::vector<Row> rows;
  for (const char* p : results::kPlaneNames) {
    const fs::path f = adir / (std::string(p) + results::file::kFreqRespSuffix);
    if (!fs::exists(f)) {
      c.note(codeSpan(rel(f, c.dir)) + " is missing");
      continue;
    }
    std::string err;
    const auto t = readTable(f.string(), &err);
    if (!t) {
      c.note(err);
      continue;
    }
    const results::PlaneAnalysisRecord* rec = nullptr;
    const Marks m = planeMarks(*t, aj, p, &rec);
    rows.push_back({p, m, rec});
    bodeFigure(c, p, *t, m);
  }
  if (rows.empty()) return;
  // The paper's section 7 values belong to its own designs (plants as printed).
  bool paper = false;
  for (const auto& r : rows) paper = paper || (r.rec && results::isPaperPlant(r.rec->plant));
  std::vector<std::string> head = {
      "plane",           "bandwidth [rad/s]", "GM continuous [dB]", "PM continuous [deg]",
      "GM sampled [dB]", "PM sampled [deg]"};
  if (paper)
    for (const char* h : {"paper bandwidth", "paper GM [dB]", "paper PM [deg]"}) head.push_back(h);
  std::vector<std::vector<std::string>> cells;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& r : rows) {
    const auto* x = r.rec;
    std::vector<std::string> row = {
        r.plane,
        fmt(r.m.bw, "%.3f"),
        fmt(r.m.gm_db) + " at " + fmt(r.m.gm_w, "%.3g") + " rad/s",
        fmt(r.m.pm_deg) + " at " + fmt(r.m.pm_w, "%.3g") + " rad/s",
        x && !std::isnan(x->sampled_gm_db)
            ? fmt(x->sampled_gm_db) + " at " + fmt(x->sampled_gm_w, "%.3g") + " rad/s"
            : fmt(nan),
        x && !std::isnan(x->sampled_pm_deg)
            ? fmt(x->sampled_pm_deg) + " at " + fmt(x->sampled_pm_w, "%.3g") + " rad/s"
            : fmt(nan)};
    if (paper) {
      const bool pp = x && results::isPaperPlant(x->plant);
      row.push_back(pp ? fmt(x->paper.bw) : "–");
      row.push_back(pp ? fmt(x->paper.gm_db, "%.0f") : "–");
      row.push_back(pp ? fmt(x->paper.pm_deg, "%.0f") : "–");
    }
    cells.push_back(std::move(row));
  }
  c.doc.table(head, cells,
              "Bandwidth and stability margins, loop broken at the plant input: continuous = "
              "the design model's continuous-time loop, sampled = the discrete loop the rig "
              "runs (what export's safety checks read)" +
                  std::string(paper ? "; the paper's section 7 estimates beside (its designs "
                                      "on the printed plants)"
                                    : ""));
  if (!aj)
    c.doc.paragraph(
        "Without analysis.json the sampled margins and the design plant are unknown: no "
        "sampled margins, no paper columns.");
}

}  // namespace tras::report
