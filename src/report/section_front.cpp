// The front section of a multi-objective tuning run (front.json): the Pareto front's size,
// extremes and picked point, a table of its points and the front figure.
#include <algorithm>
#include <cmath>

#include "report/context.hpp"
#include "results/front.hpp"
#include "results/names.hpp"

namespace tras::report {
namespace {

/// The rows shown: every point up to 40, else 40 evenly spread plus the picked one.
std::vector<std::size_t> shownRows(const results::FrontRecord& f) {
  std::vector<std::size_t> idx;
  const std::size_t n = f.points.size();
  const std::size_t step = n <= 40 ? 1 : (n + 39) / 40;
  for (std::size_t i = 0; i < n; i += step) idx.push_back(i);
  if (n > 0 && idx.back() != n - 1) idx.push_back(n - 1);
  if (n > 0 && std::find(idx.begin(), idx.end(), f.picked) == idx.end()) idx.push_back(f.picked);
  std::sort(idx.begin(), idx.end());
  return idx;
}

/// An axis label for an objective name (gnuplot enhanced text: no bare underscores).
std::string axisLabel(const std::string& name) {
  const auto colon = name.find(':');
  const std::string metric = name.substr(0, colon);
  const std::string models = colon == std::string::npos ? "" : name.substr(colon + 1);
  std::string l = metric == "st_ov" ? "ST + OV (s + %)"
                  : metric == "st"  ? "ST [s]"
                  : metric == "ov"  ? "OV [%]"
                  : metric == "iae" ? "IAE"
                  : metric == "tv"  ? "TV"
                  : metric == "iac" ? "IAC"
                                    : metric;
  std::string out;
  for (char ch : l) out += ch == '_' ? std::string("\\_") : std::string(1, ch);
  if (models == "worst") out += ", worst model";
  if (models == "mean") out += ", mean over the models";
  return out + " (both planes)";
}

void frontFigure(Ctx& c, const results::FrontRecord& f) {
  const std::size_t m = f.objectives.size();
  std::vector<std::pair<std::size_t, std::size_t>> pairs = {{0, 1}};
  if (m == 3) pairs = {{0, 1}, {0, 2}, {1, 2}};
  FigureSpec fig;
  fig.name = "front";
  fig.title = "Pareto front: " + f.objectives[0] + " vs " + f.objectives[1] +
              (m == 3 ? " vs " + f.objectives[2] : "");
  fig.cols = static_cast<int>(pairs.size());
  fig.width = 520 * static_cast<int>(pairs.size()) + 200;
  for (const auto& [a, b] : pairs) {
    Panel p;
    p.title = f.objectives[a] + " vs " + f.objectives[b];
    p.xlabel = axisLabel(f.objectives[a]);
    p.ylabel = axisLabel(f.objectives[b]);
    Series pts{"front (" + std::to_string(f.points.size()) + " points)",
               {},
               {},
               "linespoints pt 7 ps 0.9 lw 1 lc rgb '#1f77b4'"};
    for (const auto& q : f.points) pts.x.push_back(q.f[a]), pts.y.push_back(q.f[b]);
    p.series.push_back(pts);
    if (f.picked < f.points.size())
      p.series.push_back({"picked (" + f.pick_rule + ")",
                          {f.points[f.picked].f[a]},
                          {f.points[f.picked].f[b]},
                          "points pt 9 ps 2.2 lc rgb '#d62728'"});
    fig.panels.push_back(p);
  }
  c.figure(fig,
           "The Pareto front over every evaluation of the run (non-dominated feasible "
           "candidates, front.json) with the picked point, which is the run's best.");
}

}  // namespace

void frontSection(Ctx& c, int level) {
  const fs::path file = c.dir / results::file::kFront;
  if (!fs::exists(file)) return;
  results::FrontRecord f;
  try {
    f = results::readFront(file);
  } catch (const std::exception& e) {
    c.note(e.what());
    return;
  }
  c.doc.heading(level, "Pareto front");
  if (f.points.empty() || f.objectives.size() < 2) {
    c.note("front.json has no points");
    return;
  }
  std::string rule = f.pick_rule == "knee"
                         ? "the knee (nearest the utopia point, objectives normalised over the "
                           "front)"
                         : "the weighted pick (minimum of Σ w·normalised objective, w = ";
  if (f.pick_rule != "knee") {
    for (std::size_t k = 0; k < f.weights.size(); ++k)
      rule += (k ? ", " : "") + fmt(f.weights[k], "%.3g");
    rule += ")";
  }
  c.doc.paragraph(std::to_string(f.points.size()) + " non-dominated points over " +
                  std::to_string(f.objectives.size()) + " objectives; picked: point " +
                  std::to_string(f.picked) + ", " + rule + ".");
  std::vector<std::vector<std::string>> ext;
  for (std::size_t k = 0; k < f.objectives.size(); ++k) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : f.points) lo = std::min(lo, p.f[k]), hi = std::max(hi, p.f[k]);
    ext.push_back(
        {f.objectives[k], fmt(lo, "%.4g"), fmt(hi, "%.4g"), fmt(f.points[f.picked].f[k], "%.4g")});
  }
  c.doc.table({"objective", "front min", "front max", "picked"}, ext, "Extremes of the front");
  std::vector<std::string> header = {"#"};
  for (const auto& n : f.parameters) header.push_back(n);
  for (const auto& n : f.objectives) header.push_back(n);
  header.push_back("picked");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i : shownRows(f)) {
    std::vector<std::string> r = {std::to_string(i)};
    for (double v : f.points[i].x) r.push_back(fmt(v, "%.5g"));
    for (double v : f.points[i].f) r.push_back(fmt(v, "%.4g"));
    r.push_back(i == f.picked ? "**picked**" : "");
    rows.push_back(std::move(r));
  }
  c.doc.table(header, rows,
              f.points.size() > 40 ? "Points of the front (a spread of 40, and the picked one; "
                                     "all in front.csv)"
                                   : "Points of the front (front.csv)");
  frontFigure(c, f);
}

}  // namespace tras::report
