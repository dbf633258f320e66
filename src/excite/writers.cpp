#include "excite/writers.hpp"

#include <matio.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <sstream>

#include "config/mat_v5.hpp"
#include "config/scenario.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/format.hpp"

namespace tras::excite {
namespace {

/// matio variables freed on every path (a struct owns its fields once set).
struct Var {
  matvar_t* v = nullptr;
  explicit Var(matvar_t* p) : v(p) {}
  Var(const Var&) = delete;
  Var& operator=(const Var&) = delete;
  ~Var() {
    if (v) Mat_VarFree(v);
  }
  matvar_t* release() {
    matvar_t* p = v;
    v = nullptr;
    return p;
  }
};

matvar_t* column(const char* name, const std::vector<double>& x) {
  size_t dims[2] = {x.size(), 1};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(x.data()), 0);
}

matvar_t* matrix(const char* name, const std::vector<std::vector<double>>& cols,
                 const std::vector<std::size_t>& pick) {
  const std::size_t n = cols.empty() ? 0 : cols[0].size();
  std::vector<double> cm;
  cm.reserve(n * pick.size());
  for (std::size_t j : pick) cm.insert(cm.end(), cols[j].begin(), cols[j].end());
  size_t dims[2] = {n, pick.size()};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, cm.data(), 0);
}

matvar_t* text(const char* name, std::string s) {
  size_t dims[2] = {1, s.size()};
  return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims, s.data(), 0);
}

/// A Simulink structure with time: {time, signals{values, dimensions, label}}.
matvar_t* structureWithTime(const char* name, const Record& r, const ExcitationSpec& spec,
                            const std::vector<std::size_t>& pick) {
  const char* top[] = {"time", "signals"};
  const char* sig[] = {"values", "dimensions", "label"};
  size_t one[2] = {1, 1};
  Var s(Mat_VarCreateStruct(name, 2, one, top, 2));
  Var g(Mat_VarCreateStruct(nullptr, 2, one, sig, 3));
  if (!s.v || !g.v) return nullptr;
  std::string label;
  for (std::size_t j : pick) label += (label.empty() ? "" : ",") + spec.signals[j].name;
  const std::vector<double> dim{static_cast<double>(pick.size())};
  size_t d11[2] = {1, 1};
  Var values(matrix(nullptr, r.x, pick));
  Var dims(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d11,
                         const_cast<double*>(dim.data()), 0));
  Var lab(text(nullptr, label));
  Var time(column(nullptr, r.t));
  if (!values.v || !dims.v || !lab.v || !time.v) return nullptr;
  Mat_VarSetStructFieldByName(g.v, "values", 0, values.release());
  Mat_VarSetStructFieldByName(g.v, "dimensions", 0, dims.release());
  Mat_VarSetStructFieldByName(g.v, "label", 0, lab.release());
  Mat_VarSetStructFieldByName(s.v, "time", 0, time.release());
  Mat_VarSetStructFieldByName(s.v, "signals", 0, g.release());
  return s.release();
}

/// A YAML double-quoted scalar (any text, escaped by yaml-cpp).
std::string quoted(const std::string& text) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << text;
  return e.c_str();
}

std::string csvLine(const Record& r, std::size_t k) {
  std::string s = util::format("%.17g", r.t[k]);
  for (const auto& x : r.x) s += util::format(",%.17g", x[k]);
  return s;
}

}  // namespace

void writeCsv(const Record& r, const ExcitationSpec& spec, const std::string& path) {
  util::writeFileAtomic(path, [&](std::ostream& o) {
    o << "t";
    for (const auto& s : spec.signals) o << "," << s.name;
    o << "\n";
    for (std::size_t k = 0; k < r.t.size(); ++k) o << csvLine(r, k) << "\n";
  });
}

void writeMat(const Record& r, const ExcitationSpec& spec, const std::string& path) {
  std::string header = "MATLAB 5.0 MAT-file, TRAS excitation " + spec.name;
  header.resize(std::min<std::size_t>(header.size(), 116));
  util::AtomicFile out(path);
  out.release();
  const std::string temp = out.tempPath().string();
  mat_t* m = Mat_CreateVer(temp.c_str(), header.c_str(), MAT_FT_MAT5);
  if (!m) throw WriteError(path, "matio cannot create the file");
  std::vector<std::pair<std::string, matvar_t*>> vars;
  vars.emplace_back("t", column("t", r.t));
  std::vector<std::size_t> all;
  for (std::size_t j = 0; j < spec.signals.size(); ++j) {
    all.push_back(j);
    vars.emplace_back(spec.signals[j].name, column(spec.signals[j].name.c_str(), r.x[j]));
  }
  vars.emplace_back(kMatStruct, structureWithTime(kMatStruct, r, spec, all));
  for (std::size_t j = 0; j < spec.signals.size(); ++j) {
    const std::string n = std::string(kMatStruct) + "_" + spec.signals[j].name;
    vars.emplace_back(n, structureWithTime(n.c_str(), r, spec, {j}));
  }
  std::string failed;
  for (auto& [name, v] : vars) {
    if (failed.empty() && (!v || Mat_VarWrite(m, v, MAT_COMPRESSION_NONE) != 0)) failed = name;
    if (v) Mat_VarFree(v);
  }
  if (Mat_Close(m) != 0 && failed.empty()) throw WriteError(path, "closing the file failed");
  if (!failed.empty()) throw WriteError(path, "matio cannot write the variable " + failed);
  // matio's writes are not all checked: the file must read back whole before it replaces path.
  try {
    const auto f = config::mat::MatV5File::open(temp);
    if (f.variables().size() != vars.size())
      throw WriteError(path, "the written file does not read back all variables");
    const auto s = f.read(kMatStruct);
    const auto* g = s.field("signals");
    const auto* v = g ? g->field("values") : nullptr;
    if (!v || v->real.size() != r.t.size() * r.x.size())
      throw WriteError(path, "the written structure with time does not read back");
  } catch (const InputError& e) {
    throw WriteError(path, std::string("the written file does not read back: ") + e.expected());
  }
  out.commit();
}

void writeScenario(const Record& r, const ExcitationSpec& spec, const std::string& path) {
  std::ostringstream o;
  o << "# The experiment of excitation spec " << spec.file << " (written by `tras excite`):\n"
    << "# the designed signals play from " << kCsvFile << " beside this file.\n"
    << "format: tras-scenario/1\nname: " << quoted(spec.name) << "\n";
  if (!spec.description.empty()) o << "description: " << quoted(spec.description) << "\n";
  o << spec.scenario_yaml << util::format("Ts: %.17g\nduration: %.17g\n", r.Ts, r.t.back());
  const char* file = kCsvFile;
  if (spec.closed_loop)
    o << "reference:\n  horizontal: {type: csv, file: " << file
      << ", time: t, column: " << spec.signals[0].name
      << "}\n  vertical: {type: csv, file: " << file
      << ", time: t, column: " << spec.signals[1].name << "}\n";
  else
    for (const auto& s : spec.signals)
      o << (&s == &spec.signals[0] ? "input:\n" : "") << "  " << s.name
        << ": {type: csv, file: " << file << ", time: t, column: " << s.name << "}\n";
  util::writeFileAtomic(path, o.view());
  (void)config::loadScenario(path);  // what was written must load as a scenario
}

}  // namespace tras::excite
