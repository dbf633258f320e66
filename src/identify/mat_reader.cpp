// MATLAB .mat input through matio (v5 and v7.3/HDF5): plain vectors and matrices, and
// Simulink "structure with time" logs (a struct with .time and .signals(k).values).
#include <matio.h>

#include <memory>
#include <string>

#include "identify/series.hpp"
#include "util/error.hpp"

namespace tras::identify {
namespace {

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

bool isNumeric(const matvar_t* v) {
  return v->class_type == MAT_C_DOUBLE || v->class_type == MAT_C_SINGLE ||
         (v->class_type >= MAT_C_INT8 && v->class_type <= MAT_C_UINT64);
}

// Column `col` (1-based) of a numeric matrix; a row vector counts as one column.
std::vector<double> column(const matvar_t* v, int col, const std::string& file,
                           const std::string& what) {
  if (!v || !isNumeric(v) || v->isComplex || v->rank != 2 || !v->data)
    throw InputError(file, what, "expected a real numeric vector or matrix");
  std::size_t rows = v->dims[0], cols = v->dims[1];
  if (rows == 1 && cols > 1 && col == 1) std::swap(rows, cols);  // row vector
  if (col < 1 || static_cast<std::size_t>(col) > cols)
    throw InputError(file, what,
                     "expected column 1.." + std::to_string(cols) + ", got " + std::to_string(col));
  std::vector<double> out(rows);
  for (std::size_t i = 0; i < rows; ++i) out[i] = elementAt(v, i + (col - 1) * rows);
  return out;
}

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {
    f_.mat = Mat_Open(file.c_str(), MAT_ACC_RDONLY);
    if (!f_.mat) throw InputError(file, "", "cannot open as a MATLAB .mat file (v5 or v7.3)");
  }
  const matvar_t* var(const std::string& name) {
    for (auto& [n, v] : vars_)
      if (n == name) return v.get();
    matvar_t* v = Mat_VarRead(f_.mat, name.c_str());
    if (!v) throw InputError(file_, "variable '" + name + "'", "not found in the file");
    vars_.emplace_back(name, VarPtr(v));
    return v;
  }
  std::vector<double> values(const SignalSource& src, const std::string& what) {
    const matvar_t* v = var(src.var);
    const std::string w = what + " (variable '" + src.var + "')";
    if (src.signal == 0) {
      if (v->class_type == MAT_C_STRUCT)
        throw InputError(file_, w, "is a struct: give 'signal: k' for .signals(k).values");
      return column(v, src.col, file_, w);
    }
    if (v->class_type != MAT_C_STRUCT)
      throw InputError(file_, w,
                       "expected a Simulink structure with time (a struct with 'signals')");
    matvar_t* sigs = Mat_VarGetStructFieldByName(const_cast<matvar_t*>(v), "signals", 0);
    if (!sigs || sigs->class_type != MAT_C_STRUCT)
      throw InputError(file_, w, "expected a field 'signals' (struct array)");
    std::size_t n = 1;
    for (int d = 0; d < sigs->rank; ++d) n *= sigs->dims[d];
    if (src.signal < 1 || static_cast<std::size_t>(src.signal) > n)
      throw InputError(
          file_, w,
          "expected signal 1.." + std::to_string(n) + ", got " + std::to_string(src.signal));
    matvar_t* vals = Mat_VarGetStructFieldByName(sigs, "values", src.signal - 1);
    if (!vals)
      throw InputError(file_, w,
                       "signals(" + std::to_string(src.signal) + ") has no field 'values'");
    return column(vals, src.col, file_, w + ".signals(" + std::to_string(src.signal) + ").values");
  }
  std::vector<double> time(const std::string& name) {
    const matvar_t* v = var(name);
    if (v->class_type != MAT_C_STRUCT)
      throw InputError(file_, "time (variable '" + name + "')",
                       "expected a structure with a field 'time'");
    matvar_t* t = Mat_VarGetStructFieldByName(const_cast<matvar_t*>(v), "time", 0);
    if (!t)
      throw InputError(file_, "time (variable '" + name + "')",
                       "the structure has no field 'time'");
    return column(t, 1, file_, "time (variable '" + name + ".time')");
  }

 private:
  std::string file_;
  MatFile f_;
  std::vector<std::pair<std::string, VarPtr>> vars_;
};

}  // namespace

Series readMatRaw(const std::string& file, const Mapping& m) {
  Reader r(file);
  Series s;
  s.file = file;
  std::string struct_var;
  for (int i = 0; i < kSignals; ++i) {
    if (!m.signals[i]) continue;
    const SignalSource& src = *m.signals[i];
    if (src.var.empty())
      throw InputError(file, std::string("mapping.") + signalName(i),
                       "expected 'var' (a variable name)");
    s.s[i] = r.values(src, std::string("signal '") + signalName(i) + "'");
    for (double& v : s.s[i]) v *= src.scale;
    if (src.signal > 0 && struct_var.empty()) struct_var = src.var;
  }
  if (m.time && !m.time->var.empty()) {
    const matvar_t* tv = r.var(m.time->var);
    s.t = tv->class_type == MAT_C_STRUCT ? r.time(m.time->var) : r.values(*m.time, "time");
    for (double& v : s.t) v *= m.time->scale;
  } else {
    if (struct_var.empty())
      throw InputError(file, "mapping.t",
                       "expected a time variable (no structure with time is mapped)");
    s.t = r.time(struct_var);
  }
  return s;
}

}  // namespace tras::identify
