// MATLAB .mat input: MAT v5 through the project's own reader (config/mat_v5), v7.3 (HDF5)
// through matio, both into the same value tree; plain vectors and matrices, and Simulink
// "structure with time" logs (a struct with .time and .signals(k).values), each signal taken
// with its own structure's time and all aligned on the common time range (mat_align.cpp).
#include <matio.h>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "config/mat_v5.hpp"
#include "identify/series.hpp"
#include "util/error.hpp"

namespace tras::identify {
namespace {

using config::mat::Array;
using config::mat::MatClass;

// ---- v7.3 through matio, converted to the v5 reader's tree --------------------------------

struct MatFile {
  mat_t* mat = nullptr;
  ~MatFile() {
    if (mat) Mat_Close(mat);
  }
};
struct VarDeleter {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using VarPtr = std::unique_ptr<matvar_t, VarDeleter>;

double elementAt(const matvar_t* v, std::size_t i) {
  switch (v->class_type) {
    case MAT_C_DOUBLE:
      return static_cast<const double*>(v->data)[i];
    case MAT_C_SINGLE:
      return static_cast<const float*>(v->data)[i];
    case MAT_C_INT8:
      return static_cast<const mat_int8_t*>(v->data)[i];
    case MAT_C_UINT8:
      return static_cast<const mat_uint8_t*>(v->data)[i];
    case MAT_C_INT16:
      return static_cast<const mat_int16_t*>(v->data)[i];
    case MAT_C_UINT16:
      return static_cast<const mat_uint16_t*>(v->data)[i];
    case MAT_C_INT32:
      return static_cast<const mat_int32_t*>(v->data)[i];
    case MAT_C_UINT32:
      return static_cast<const mat_uint32_t*>(v->data)[i];
    case MAT_C_INT64:
      return static_cast<double>(static_cast<const mat_int64_t*>(v->data)[i]);
    case MAT_C_UINT64:
      return static_cast<double>(static_cast<const mat_uint64_t*>(v->data)[i]);
    default:
      return 0;
  }
}

Array fromMatio(const matvar_t* v, int depth) {
  Array a;
  if (!v || depth > 64) return a;
  a.dims.assign(v->dims, v->dims + v->rank);
  a.logical = v->isLogical;
  a.complex = v->isComplex;
  const std::size_t n = a.numel();
  switch (v->class_type) {
    case MAT_C_STRUCT: {
      a.cls = MatClass::Struct;
      const unsigned nf = Mat_VarGetNumberOfFields(const_cast<matvar_t*>(v));
      char* const* names = Mat_VarGetStructFieldnames(v);
      for (unsigned f = 0; f < nf; ++f) a.fields.push_back(names && names[f] ? names[f] : "");
      for (std::size_t e = 0; e < n; ++e)
        for (unsigned f = 0; f < nf; ++f)
          a.items.push_back(
              fromMatio(Mat_VarGetStructFieldByIndex(const_cast<matvar_t*>(v), f, e), depth + 1));
      break;
    }
    case MAT_C_CELL:
      a.cls = MatClass::Cell;
      for (std::size_t e = 0; e < n; ++e)
        a.items.push_back(
            fromMatio(Mat_VarGetCell(const_cast<matvar_t*>(v), static_cast<int>(e)), depth + 1));
      break;
    case MAT_C_CHAR:
      a.cls = MatClass::Char;
      if (v->data && v->data_size == 1)
        a.text.assign(static_cast<const char*>(v->data), n);
      else if (v->data && v->data_size == 2)
        for (std::size_t i = 0; i < n; ++i) {  // labels only: non-ASCII shown as '?'
          const std::uint16_t c = static_cast<const std::uint16_t*>(v->data)[i];
          a.text += c < 0x80 ? static_cast<char>(c) : '?';
        }
      break;
    case MAT_C_DOUBLE:
    case MAT_C_SINGLE:
    case MAT_C_INT8:
    case MAT_C_UINT8:
    case MAT_C_INT16:
    case MAT_C_UINT16:
    case MAT_C_INT32:
    case MAT_C_UINT32:
    case MAT_C_INT64:
    case MAT_C_UINT64:
      a.cls = static_cast<MatClass>(v->class_type);  // matio's class ids are mxClassID's
      if (!v->isComplex && v->data) {
        a.real.resize(n);
        for (std::size_t i = 0; i < n; ++i) a.real[i] = elementAt(v, i);
      }
      break;
    case MAT_C_OPAQUE:
      a.cls = MatClass::Opaque;
      break;
    case MAT_C_SPARSE:
      a.cls = MatClass::Sparse;
      break;
    case MAT_C_FUNCTION:
      a.cls = MatClass::Function;
      break;
    default:
      a.cls = MatClass::Object;
      break;
  }
  return a;
}

// ---- the file, whichever format -------------------------------------------------------------

class Source {
 public:
  explicit Source(const std::string& file) : file_(file) {
    if (config::mat::sniffMat(file) == config::mat::MatFormat::V73) {
      f73_.mat = Mat_Open(file.c_str(), MAT_ACC_RDONLY);
      if (!f73_.mat) throw InputError(file, "", "cannot open as a MATLAB v7.3 (HDF5) .mat file");
    } else {
      v5_ = config::mat::MatV5File::open(file);
    }
  }
  const Array& var(const std::string& name) {
    const auto it = cache_.find(name);
    if (it != cache_.end()) return it->second;
    Array a;
    if (v5_) {
      a = v5_->read(name);
    } else {
      VarPtr v(Mat_VarRead(f73_.mat, name.c_str()));
      if (!v) throw InputError(file_, "variable '" + name + "'", "not found in the file");
      a = fromMatio(v.get(), 0);
    }
    return cache_.emplace(name, std::move(a)).first->second;
  }

 private:
  std::string file_;
  MatFile f73_;
  std::optional<config::mat::MatV5File> v5_;
  std::map<std::string, Array> cache_;
};

// ---- mapping semantics ----------------------------------------------------------------------

const char* kSaveHint =
    "save the log as 'Structure with time' (or 'Array') in the To Workspace / To File block "
    "(Save format), or convert in MATLAB before saving";

// Refuses what is not a real numeric array, saying what it is.
void requireNumeric(const Array& a, const std::string& file, const std::string& what) {
  if (a.isNumeric()) return;
  if (a.cls == MatClass::Opaque)
    throw InputError(file, what, "is a " + a.describe() + ", which cannot be read; " + kSaveHint);
  if (a.complex)
    throw InputError(file, what, "is complex (" + a.describe() + "), expected real values");
  throw InputError(file, what, "expected a real numeric vector or matrix, got " + a.describe());
}

// Column `col` (1-based) of a numeric matrix; a row vector counts as one column.
std::vector<double> column(const Array& a, int col, const std::string& file,
                           const std::string& what) {
  requireNumeric(a, file, what);
  if (a.dims.size() != 2)
    throw InputError(file, what, "expected a vector or matrix, got " + a.describe());
  std::size_t rows = a.dims[0], cols = a.dims[1];
  if (rows == 1 && cols > 1 && col == 1) std::swap(rows, cols);  // row vector
  if (col < 1 || static_cast<std::size_t>(col) > cols)
    throw InputError(file, what,
                     "expected column 1.." + std::to_string(cols) + ", got " + std::to_string(col) +
                         " (" + a.describe() + ")");
  const auto first = a.real.begin() + static_cast<std::ptrdiff_t>((col - 1) * rows);
  return std::vector<double>(first, first + static_cast<std::ptrdiff_t>(rows));
}

const Array& requireStruct(const Array& v, const std::string& file, const std::string& w) {
  if (v.cls == MatClass::Opaque)
    throw InputError(file, w, "is a " + v.describe() + ", which cannot be read; " + kSaveHint);
  if (!v.isStruct())
    throw InputError(file, w,
                     "expected a Simulink structure with time (a struct with 'time' and "
                     "'signals'), got " +
                         v.describe());
  if (v.numel() != 1)
    throw InputError(file, w, "expected a 1x1 structure with time, got " + v.describe());
  return v;
}

// A signal's values and (for structure signals) the variable whose .time it comes with.
struct Taken {
  std::vector<double> v;
  std::string time_var;  // "" = a plain variable
};

Taken take(Source& r, const std::string& file, const SignalSource& src, const std::string& what) {
  const Array& v = r.var(src.var);
  const std::string w = what + " (variable '" + src.var + "')";
  if (src.signal == 0) {
    if (v.isStruct())
      throw InputError(file, w, "is a struct: give 'signal: k' for .signals(k).values");
    return {column(v, src.col, file, w), ""};
  }
  requireStruct(v, file, w);
  const Array* sigs = v.field("signals");
  if (!sigs)
    throw InputError(file, w,
                     "expected a field 'signals'; the struct has fields: " + v.fieldList());
  if (!sigs->isStruct())
    throw InputError(file, w + ".signals", "expected a struct array, got " + sigs->describe());
  const std::size_t n = sigs->numel();
  if (src.signal < 1 || static_cast<std::size_t>(src.signal) > n)
    throw InputError(file, w,
                     "expected signal 1.." + std::to_string(n) + ", got " +
                         std::to_string(src.signal) + " (signals is " + sigs->describe() + ")");
  const std::string k = std::to_string(src.signal);
  const Array* vals = sigs->field("values", static_cast<std::size_t>(src.signal - 1));
  if (!vals)
    throw InputError(file, w,
                     "signals(" + k + ") has no field 'values'; its fields: " + sigs->fieldList());
  return {column(*vals, src.col, file, w + ".signals(" + k + ").values"), src.var};
}

std::vector<double> structTime(Source& r, const std::string& file, const std::string& name) {
  const std::string w = "time (variable '" + name + "')";
  const Array& v = requireStruct(r.var(name), file, w);
  const Array* t = v.field("time");
  if (!t)
    throw InputError(file, w,
                     "the structure has no field 'time' (its fields: " + v.fieldList() +
                         "); log 'Structure with time', not 'Structure'");
  return column(*t, 1, file, "time (variable '" + name + ".time')");
}

}  // namespace

Series readMatRaw(const std::string& file, const Mapping& m) {
  Source r(file);
  std::vector<TimeGroup> groups;
  auto group = [&](const std::string& key) -> TimeGroup& {
    for (auto& g : groups)
      if (g.source == key) return g;
    groups.push_back({});
    groups.back().source = key;
    return groups.back();
  };
  const double tscale = m.time ? m.time->scale : 1.0;
  // The time of plain variables: the mapped 't' (a vector or a structure's time), else the
  // first mapped structure's time.
  std::string ref;
  if (m.time && !m.time->var.empty()) {
    const Array& tv = r.var(m.time->var);
    if (tv.isStruct() || tv.cls == MatClass::Opaque) {
      ref = m.time->var + ".time";
      group(ref).t = structTime(r, file, m.time->var);
    } else {
      ref = m.time->var;
      group(ref).t = column(tv, m.time->col, file, "time (variable '" + m.time->var + "')");
    }
  }
  Series s;
  s.file = file;
  std::vector<int> plain;
  for (int i = 0; i < kSignals; ++i) {
    if (!m.signals[i]) continue;
    const SignalSource& src = *m.signals[i];
    if (src.var.empty())
      throw InputError(file, std::string("mapping.") + signalName(i),
                       "expected 'var' (a variable name)");
    Taken tk = take(r, file, src, std::string("signal '") + signalName(i) + "'");
    for (double& v : tk.v) v *= src.scale;
    s.s[i] = std::move(tk.v);
    if (tk.time_var.empty()) {
      plain.push_back(i);
      continue;
    }
    const std::string key = tk.time_var + ".time";  // a structure signal: its own time
    if (ref.empty()) ref = key;
    if (group(key).t.empty()) {
      std::vector<double> t = structTime(r, file, tk.time_var);
      group(key).t = std::move(t);
    }
    group(key).signals.push_back(i);
  }
  if (ref.empty())
    throw InputError(file, "mapping.t",
                     "expected a time variable (no structure with time is mapped)");
  for (int i : plain) group(ref).signals.push_back(i);
  for (auto& g : groups)
    for (double& v : g.t) v *= tscale;
  alignTimeGroups(s, groups);
  return s;
}

}  // namespace tras::identify
