// The analyze section: bandwidth and margins per plane (analysis.json, else read off the
// sampled frequency response) next to the paper's section 7, and the Bode figures (Fig. 5).
#include <cmath>
#include <cstdio>
#include <limits>

#include "report/context.hpp"
#include "report/freqresp.hpp"
#include "report/table.hpp"
#include "results/analysis_files.hpp"
#include "results/names.hpp"

namespace tras::report {
namespace {

/// The marks of a plane: analysis.json's values if it has the plane, else read off `t`.
Marks planeMarks(const Table& t, const std::optional<results::AnalysisRecord>& a,
                 const std::string& plane, results::PaperSection7& paper) {
  Marks m = marksFromResponse(t);
  paper = results::paperSection7(plane == "horizontal" ? model::Plane::Horizontal
                                                       : model::Plane::Vertical);
  if (!a) return m;
  for (const auto& [key, p] : a->planes)
    if (key == plane) {
      m.bw = p.bandwidth, m.gm_db = p.gm_db, m.gm_w = p.gm_w, m.pm_deg = p.pm_deg, m.pm_w = p.pm_w;
      paper = p.paper;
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
  pp.series = {{"closed loop r → α", w, t.numbers("closed_loop_phase_deg"), lineStyle(0, 2)},
               {"loop L", w, t.numbers("loop_phase_deg"), lineStyle(1, 1.4)}};
  markPanels(m, w, t.numbers("closed_loop_mag_db"), pm, pp);
  double plo = 1e300, phi = -1e300;
  for (const char* col : {"loop_phase_deg", "closed_loop_phase_deg"})
    for (double v : t.numbers(col))
      if (std::isfinite(v)) plo = std::min(plo, v), phi = std::max(phi, v);
  for (const char* deg : {"-180", "180"})
    if (std::atof(deg) > plo && std::atof(deg) < phi)
      pp.commands.push_back(std::string("set arrow from graph 0, first ") + deg +
                            " to graph 1, first " + deg + " nohead dt 3 lc rgb \"#7f7f7f\"");
  f.panels = {pm, pp};
  c.figure(f, "Frequency response of the " + p +
                  " closed loop (r → α, Eq. 28) and of the loop broken at the plant input, "
                  "0.01–100 rad/s (cf. the paper's Fig. 5), with the bandwidth, the gain "
                  "crossover (PM) and the phase crossover (GM) marked.");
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
  std::vector<std::vector<std::string>> rows;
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
    results::PaperSection7 paper{};
    const Marks m = planeMarks(*t, aj, p, paper);
    rows.push_back(
        {p, fmt(m.bw, "%.3f"), fmt(paper.bw),
         fmt(m.gm_db) + " at " + fmt(m.gm_w, "%.3g") + " rad/s", fmt(paper.gm_db, "%.0f"),
         fmt(m.pm_deg) + " at " + fmt(m.pm_w, "%.3g") + " rad/s", fmt(paper.pm_deg, "%.0f")});
    bodeFigure(c, p, *t, m);
  }
  if (!rows.empty())
    c.doc.table({"plane", "bandwidth [rad/s]", "paper", "gain margin [dB]", "paper",
                 "phase margin [deg]", "paper"},
                rows, "Bandwidth and stability margins (the paper's section 7 estimates beside)");
}

}  // namespace tras::report
