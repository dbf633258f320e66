#pragma once
// The report under construction and what every section shares: notes, figures, the inputs
// section and small formatting helpers (internal to src/report).
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "report/document.hpp"
#include "report/gnuplot.hpp"
#include "report/report.hpp"
#include "results/manifest.hpp"

namespace tras::report {

namespace fs = std::filesystem;

struct Ctx {
  fs::path dir, figdir;
  results::Manifest manifest;
  ReportOptions opt;
  Gnuplot gp;
  Document doc;
  ReportResult res;
  std::set<std::string> names;     ///< figure stems used
  std::vector<fs::path> appendix;  ///< files shown at the end

  void note(const std::string& s);
  /// Draws a figure (or only writes its script and data without gnuplot) and adds it.
  void figure(FigureSpec spec, const std::string& caption);
};

/// printf-style number; non-finite as Inf / -Inf / n/a.
std::string fmt(double v, const char* f = "%.2f");
/// `p` relative to `base` (generic form).
std::string rel(const fs::path& p, const fs::path& base);
/// A file-name-safe stem: [a-z0-9_].
std::string slug(const std::string& s);
/// `s` as inline code.
std::string codeSpan(const std::string& s);
/// The sub-directories of `d`, sorted.
std::vector<fs::path> subdirs(const fs::path& d);
/// A file's bytes ("" if unreadable).
std::string slurp(const fs::path& file);

extern const std::string kTime;
extern const char* const kPlaneSuffix[2];
Panel makePanel(const std::string& title, const std::string& xlabel, const std::string& ylabel);
std::string angleLabel(int plane);
std::string planeName(int plane);

/// The "Inputs" section: the input files of `dir`'s manifest (with SHA-256) and their copies.
void inputsSection(Ctx& c, const fs::path& dir, int level);

// Sections by run kind (one file each).
void closedRunSection(Ctx& c);
void openRunSection(Ctx& c);
void campaignSection(Ctx& c);
void evaluationSection(Ctx& c, const fs::path& edir, int level);
/// A campaign without an assessment: the tuned controller's runs in best/<scenario>/.
void bestRunsSection(Ctx& c, const fs::path& bdir, int level);
void compareSection(Ctx& c);
void frontSection(Ctx& c, int level);  ///< front.json of a multi-objective run
void bodeSection(Ctx& c, const fs::path& adir, int level);
void identificationSection(Ctx& c);
void rigSection(Ctx& c);  ///< tras rig / tras plant runs (section_rig.cpp)

}  // namespace tras::report
