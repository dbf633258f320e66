#include "report/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "util/atomic_file.hpp"
#include "util/file.hpp"

extern char** environ;

namespace tras::report {
namespace {
namespace fs = std::filesystem;

/// Runs argv in `cwd` with stdout and stderr to `log`; returns the exit status (-1: not run).
int run(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  // File actions run in order: open the log (a path relative to our cwd) before the chdir.
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& file) {
  return util::tryReadFile(file).value_or("");
}

std::string firstLine(const std::string& s) {
  const auto n = s.find('\n');
  return n == std::string::npos ? s : s.substr(0, n);
}

constexpr std::size_t kMaxPoints = 20000;  ///< per series in a figure's data file

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

}  // namespace

Gnuplot findGnuplot(const std::string& exe_in) {
  Gnuplot g;
  std::string exe = exe_in;
  if (exe.empty()) {
    const char* e = std::getenv("TRAS_GNUPLOT");
    exe = e && *e ? e : "gnuplot";
  }
  g.exe = exe;
  const fs::path log =
      fs::temp_directory_path() / ("tras-report-gnuplot-" + std::to_string(getpid()) + ".txt");
  const int rc = run({exe, "--version"}, "", log.string());
  const std::string out = slurp(log.string());
  if (rc != 0 || out.find("gnuplot") == std::string::npos) {
    g.problem = "gnuplot (" + exe + ") was not found or does not run";
    std::error_code ec;
    fs::remove(log, ec);
    return g;
  }
  g.version = firstLine(out);
  g.found = true;
  g.pngcairo = run({exe, "-e", "set terminal pngcairo"}, "", log.string()) == 0;
  std::error_code ec;
  fs::remove(log, ec);
  return g;
}

std::string lineStyle(int colour, double width, int dash) {
  char b[96];
  const int n = static_cast<int>(sizeof kPalette / sizeof kPalette[0]);
  std::snprintf(b, sizeof b, "lines lw %.2g lc rgb \"%s\" dt %d", width,
                kPalette[((colour % n) + n) % n], dash);
  return b;
}

std::string gpQuote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o + "\"";
}

FigureFile drawFigure(const Gnuplot& gp, const std::string& dir, const FigureSpec& spec, bool png,
                      bool svg, std::string* error) {
  fs::create_directories(dir);
  FigureFile ff;
  ff.name = spec.name;
  ff.title = spec.title;
  ff.data = (fs::path(dir) / (spec.name + ".dat")).string();
  ff.script = (fs::path(dir) / (spec.name + ".gp")).string();
  const std::string datname = spec.name + ".dat";

  // Data: one block per series with at least one finite point, two blank lines between blocks.
  std::vector<std::vector<int>> index(spec.panels.size());  // block index per series (-1 = none)
  {
    std::ostringstream d;
    d << "# " << spec.title << "\n# written by tras report: one block per series (gnuplot "
      << "`index`), columns x y; NaN = no value\n";
    int block = 0;
    char buf[64];
    for (std::size_t p = 0; p < spec.panels.size(); ++p) {
      const Panel& pa = spec.panels[p];
      for (const Series& s : pa.series) {
        bool any = false;
        const std::size_t n = std::min(s.x.size(), s.y.size());
        for (std::size_t i = 0; i < n && !any; ++i)
          any = std::isfinite(s.x[i]) && std::isfinite(s.y[i]);
        if (!any) {
          index[p].push_back(-1);
          continue;
        }
        // Long records (e.g. 1 kHz identification data) are thinned to at most kMaxPoints.
        const std::size_t stride = n > kMaxPoints ? (n + kMaxPoints - 1) / kMaxPoints : 1;
        if (block > 0) d << "\n\n";
        d << "# block " << block << ": panel " << p + 1 << " (" << pa.title << "), series \""
          << s.title << "\"; x: " << pa.xlabel << "; y: " << pa.ylabel;
        if (stride > 1) d << "; every " << stride << "th of " << n << " samples";
        d << "\n";
        for (std::size_t i = 0; i < n; i += stride) {
          auto put = [&](double v) {
            if (std::isfinite(v))
              std::snprintf(buf, sizeof buf, "%.10g", v);
            else
              std::snprintf(buf, sizeof buf, "NaN");
            d << buf;
          };
          put(s.x[i]);
          d << ' ';
          put(s.y[i]);
          d << '\n';
        }
        index[p].push_back(block++);
      }
    }
    util::writeFileAtomic(ff.data, d.view());
  }

  // Script.
  {
    std::ostringstream g;
    g << "# " << spec.title << "\n"
      << "# Generated by `tras report`. Edit and re-run from this folder:  gnuplot " << spec.name
      << ".gp\n"
      << "# (only one format: gnuplot -e 'formats=\"svg\"' " << spec.name << ".gp)\n"
      << "# Data: " << datname << ", one block per series (selected with `index`), columns x y.\n"
      << "set encoding utf8\n";
    std::string formats;
    if (png) formats += "png";
    if (svg) formats += formats.empty() ? "svg" : " svg";
    g << "if (!exists(\"formats\")) formats = \"" << formats << "\"\n"
      << "do for [fmt in formats] {\n"
      << "  if (fmt eq \"png\") {\n";
    if (gp.found && !gp.pngcairo)
      g << "    set terminal png size " << spec.width << "," << spec.height
        << " enhanced background \"#ffffff\"\n";
    else
      g << "    set terminal pngcairo size " << spec.width << "," << spec.height
        << " enhanced font \"sans,10\" background \"#ffffff\"\n";
    g << "    set output \"" << spec.name << ".png\"\n"
      << "  } else {\n"
      << "    set terminal svg size " << spec.width << "," << spec.height
      << " enhanced font \"sans,11\" background \"#ffffff\"\n"
      << "    set output \"" << spec.name << ".svg\"\n"
      << "  }\n";
    const bool multi = spec.panels.size() > 1;
    if (multi)
      g << "  set multiplot layout " << spec.rows << "," << spec.cols << " title "
        << gpQuote(spec.title) << " noenhanced font \",12\"\n";
    for (std::size_t p = 0; p < spec.panels.size(); ++p) {
      const Panel& pa = spec.panels[p];
      g << "  # panel " << p + 1 << "\n"
        << "  unset logscale; unset arrow; unset label; unset object; set autoscale\n"
        << "  set title " << gpQuote(multi ? pa.title : spec.title) << " noenhanced\n"
        << "  set xlabel " << gpQuote(pa.xlabel) << "\n"
        << "  set ylabel " << gpQuote(pa.ylabel) << "\n"
        << "  set grid\n"
        << "  set key " << pa.key << " noenhanced\n";
      if (pa.logx)
        g << "  set logscale x\n  set format x \"10^{%L}\"\n";
      else
        g << "  set format x \"%g\"\n";
      if (pa.logy) g << "  set logscale y\n";
      for (const auto& c : pa.commands) g << "  " << c << "\n";
      std::string plot;
      for (std::size_t s = 0; s < pa.series.size(); ++s) {
        if (index[p][s] < 0) continue;
        if (!plot.empty()) plot += ", \\\n       ";
        plot += "\"" + datname + "\" index " + std::to_string(index[p][s]) + " using 1:2 with " +
                pa.series[s].style + " title " + gpQuote(pa.series[s].title);
      }
      if (plot.empty())
        g << "  set xrange [0:1]; set yrange [0:1]\n"
          << "  set label 1 \"no data\" at graph 0.5, graph 0.5 center\n"
          << "  plot -1 notitle\n"
          << "  set autoscale\n";
      else
        g << "  plot " << plot << "\n";
    }
    if (multi) g << "  unset multiplot\n";
    g << "  set output\n}\n";
    util::writeFileAtomic(ff.script, g.view());
  }

  if (!gp.found) return ff;
  std::error_code ec;
  for (const char* ext : {".png", ".svg"}) fs::remove(fs::path(dir) / (spec.name + ext), ec);
  const std::string log = spec.name + ".log";
  const int rc = run({gp.exe, spec.name + ".gp"}, dir, (fs::path(dir) / log).string());
  const std::string out = slurp((fs::path(dir) / log).string());
  if (rc != 0 && error) *error = "gnuplot failed on " + ff.script + ": " + firstLine(out);
  if (rc == 0) fs::remove(fs::path(dir) / log, ec);
  for (const char* ext : {".png", ".svg"}) {
    if ((std::string(ext) == ".png" && !png) || (std::string(ext) == ".svg" && !svg)) continue;
    const fs::path img = fs::path(dir) / (spec.name + ext);
    if (fs::exists(img) && fs::file_size(img) > 0) ff.images.push_back(img.string());
  }
  return ff;
}

}  // namespace tras::report
