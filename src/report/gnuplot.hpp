#pragma once
// Figures drawn by gnuplot: a figure spec (panels of x-y series) is written as a data file
// (one block per series, selected with `index`) and an editable script that draws PNG and SVG;
// gnuplot runs as a subprocess in the figures folder.
#include <string>
#include <vector>

#include "report/report.hpp"

namespace tras::report {

/// The gnuplot found on this machine.
struct Gnuplot {
  bool found = false;
  std::string exe;
  bool pngcairo = false;  ///< else the libgd `png` terminal
  std::string version;    ///< e.g. "gnuplot 5.4 patchlevel 4"
  std::string problem;    ///< why it is unusable
};
/// Probes `exe` (runs `exe --version` and `set terminal pngcairo`).
Gnuplot findGnuplot(const std::string& exe);

/// One curve: x, y (NaN = gap), a gnuplot style ("lines lw 2 lc rgb '#1f77b4'").
struct Series {
  std::string title;
  std::vector<double> x, y;
  std::string style;
};

struct Panel {
  std::string title, xlabel, ylabel;  ///< labels use gnuplot enhanced text (α_h); title is literal
  bool logx = false, logy = false;
  std::string key = "top right";
  std::vector<Series> series;
  std::vector<std::string> commands;  ///< extra gnuplot commands before `plot` (arrows, labels)
};

struct FigureSpec {
  std::string name;   ///< file stem, [a-z0-9_]
  std::string title;  ///< literal text
  int width = 1000, height = 560;
  int rows = 1, cols = 1;  ///< multiplot layout when there are several panels
  std::vector<Panel> panels;
};

/// Line styles: a colour from a fixed palette, a width and a dash type.
std::string lineStyle(int colour, double width = 1.6, int dash = 1);
/// Escapes `s` for a double-quoted gnuplot string.
std::string gpQuote(const std::string& s);

/// Writes dir/<name>.dat (series longer than 20000 points thinned to every k-th) and
/// dir/<name>.gp; runs gnuplot if `gp.found`. `error` gets gnuplot's
/// complaint when it fails (the images that exist are still listed).
FigureFile drawFigure(const Gnuplot& gp, const std::string& dir, const FigureSpec& spec, bool png,
                      bool svg, std::string* error);

}  // namespace tras::report
