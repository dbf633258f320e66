#include "report/context.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "results/names.hpp"
#include "util/file.hpp"
#include "util/format.hpp"
#include "util/names.hpp"

namespace tras::report {

void Ctx::note(const std::string& s) {
  res.notes.push_back(s);
  doc.note(s);
}

void Ctx::figure(FigureSpec spec, const std::string& caption) {
  if (!opt.figures) return;
  std::string stem = spec.name;
  for (int k = 2; names.count(stem); ++k) stem = spec.name + "_" + std::to_string(k);
  names.insert(stem);
  spec.name = stem;
  std::string err;
  FigureFile f;
  try {
    f = drawFigure(gp, figdir.string(), spec, opt.png, opt.svg, &err);
  } catch (const std::exception& e) {
    err = std::string("figure ") + stem + ": " + e.what();
  }
  if (!err.empty()) note(err);
  if (gp.found) res.figures.push_back(f);
  doc.figure(f, caption);
}

std::string fmt(double v, const char* f) {
  if (!std::isfinite(v)) return std::isinf(v) ? (v > 0 ? "Inf" : "-Inf") : "n/a";
  return util::format(f, v);
}

std::string rel(const fs::path& p, const fs::path& base) {
  std::error_code ec;
  const fs::path r = fs::relative(p, base, ec);
  return ec || r.empty() ? p.generic_string() : r.generic_string();
}

std::string slug(const std::string& s) {
  return util::slug(s, "x");
}

std::vector<fs::path> subdirs(const fs::path& d) {
  std::vector<fs::path> v;
  std::error_code ec;
  if (!fs::is_directory(d, ec)) return v;
  for (const auto& e : fs::directory_iterator(d, ec))
    if (e.is_directory()) v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

std::string slurp(const fs::path& file) {
  return util::tryReadFile(file.string()).value_or("");
}

const std::string kTime = "time t [s]";
const char* const kPlaneSuffix[2] = {"h", "v"};

Panel makePanel(const std::string& title, const std::string& xlabel, const std::string& ylabel) {
  Panel p;
  p.title = title, p.xlabel = xlabel, p.ylabel = ylabel;
  return p;
}

std::string angleLabel(int plane) {
  return plane == 0 ? "azimuth angle α_h [rad]" : "pitch angle α_v [rad]";
}
std::string planeName(int plane) {
  return results::kPlaneNames[plane];
}

std::string codeSpan(const std::string& s) {
  std::string o(1, '`');
  o.append(s).push_back('`');
  return o;
}

void inputsSection(Ctx& c, const fs::path& dir, int level) {
  const results::Manifest m = dir == c.dir ? c.manifest : results::readManifest(dir);
  if (m.inputs.empty()) {
    c.note("the manifest of `" + rel(dir, c.dir) +
           "` lists no input files (no `inputs/` folder): "
           "the input files are not recorded");
    return;
  }
  c.doc.heading(level, "Inputs");
  std::vector<std::vector<std::string>> rows;
  for (const auto& i : m.inputs) {
    const std::string copy = i.copy.empty() ? "" : rel(dir / i.copy, c.dir);
    rows.push_back({i.role, codeSpan(i.path), copy.empty() ? "" : codeSpan(copy),
                    codeSpan(i.sha256.substr(0, 16) + "…")});
    if (!i.copy.empty() && fs::is_regular_file(dir / i.copy)) c.appendix.push_back(dir / i.copy);
  }
  c.doc.table({"role", "file", "copy", "SHA-256"}, rows,
              "The files the run read (manifest.json); the copies' contents are in the appendix "
              "\"Input files\".");
}

}  // namespace tras::report
