// The .mat file (MAT 5, uncompressed): written with matio; read back with config::mat (the
// bounded MAT v5 reader: every size is checked against the bytes there before it allocates),
// keeping only real 2-D double matrices and char arrays (a mutated file is an InputError, never a
// crash or a huge resize). Compressed and big-endian files read too.
#include <matio.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>

#include "config/mat_v5.hpp"
#include "export/format_detail.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::exporter {

void writeMat(const GainSet& s, const std::string& path) {
  const std::string cs = detail::checksumOf(s);
  std::string header = "MATLAB 5.0 MAT-file, TRAS gains " + s.gains.name + ", checksum " + cs;
  header.resize(std::min<std::size_t>(header.size(), 116));
  // matio writes the temporary; its fwrite results are not all checked, so the file is read
  // back with the bounded reader before it replaces `path` (a short write cannot pass).
  util::AtomicFile out(path);
  out.release();
  const std::string temp = out.tempPath().string();
  mat_t* m = Mat_CreateVer(temp.c_str(), header.c_str(), MAT_FT_MAT5);
  if (!m) throw WriteError(path, "matio cannot create the file");
  std::size_t written = 0;
  for (const Variable& v : fileVariables(s, cs)) {
    matvar_t* var = nullptr;
    std::vector<double> colmajor;
    std::string text = v.text;
    if (v.is_text) {
      size_t dims[2] = {1, text.size()};
      var = Mat_VarCreate(v.name.c_str(), MAT_C_CHAR, MAT_T_UINT8, 2, dims, text.data(), 0);
    } else {
      colmajor.resize(v.values.size());
      for (int i = 0; i < v.rows; ++i)
        for (int j = 0; j < v.cols; ++j)
          colmajor[static_cast<std::size_t>(j * v.rows + i)] =
              v.values[static_cast<std::size_t>(i * v.cols + j)];
      size_t dims[2] = {static_cast<size_t>(v.rows), static_cast<size_t>(v.cols)};
      var = Mat_VarCreate(v.name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, colmajor.data(), 0);
    }
    const int rc = var ? Mat_VarWrite(m, var, MAT_COMPRESSION_NONE) : 1;
    if (var) Mat_VarFree(var);
    if (rc != 0) {
      Mat_Close(m);
      throw WriteError(path, "matio cannot write the variable " + v.name);
    }
    ++written;
  }
  if (Mat_Close(m) != 0) throw WriteError(path, "closing the file failed");
  try {
    if (detail::readMat(temp).size() != written)
      throw WriteError(path, "the written file does not read back all variables");
  } catch (const InputError& e) {
    throw WriteError(path, std::string("the written file does not read back: ") + e.expected());
  }
  out.commit();
}

namespace {
namespace fs = std::filesystem;
namespace mat = config::mat;

/// No gain file comes near this; a larger .mat (or compressed variable) is refused.
constexpr std::uintmax_t kMaxMatBytes = std::uintmax_t{64} << 20;

/// A double or char array read by config::mat as the exporter's Variable: a real 2-D double
/// matrix (row-major) or a char array (its text in one row).
Variable toVariable(const mat::Array& a, const std::string& path, const std::string& name) {
  const std::string key = "variable '" + name + "'";
  if (a.complex) throw InputError(path, key, "expected a real variable, got " + a.describe());
  if (a.dims.size() != 2)
    throw InputError(path, key, "expected a 2-D variable, got " + a.describe());
  Variable v;
  v.name = name;
  if (a.cls == mat::MatClass::Char) {
    v.is_text = true;
    v.text = a.text;
    v.rows = 1, v.cols = static_cast<int>(v.text.size());
    return v;
  }
  // dims < 2^31 each (MAT v5 stores int32) and numel() values are present (read checked it).
  const std::size_t rows = a.dims[0], cols = a.dims[1];
  v.rows = static_cast<int>(rows), v.cols = static_cast<int>(cols);
  v.values.resize(a.real.size());
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j) v.values[i * cols + j] = a.real[j * rows + i];
  return v;
}

}  // namespace

namespace detail {

std::vector<Variable> readMat(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "", "cannot read file");
  if (size > kMaxMatBytes)
    throw InputError(path, "",
                     std::to_string(size) + " bytes: larger than any gain file (at most " +
                         std::to_string(kMaxMatBytes) + ")");
  mat::Limits limits;
  limits.max_inflated = kMaxMatBytes;
  limits.max_depth = 1;  // gain variables are matrices and strings: nothing nests
  const mat::MatV5File file = mat::MatV5File::open(path, limits);
  std::vector<Variable> out;
  for (const mat::Variable& mv : file.variables()) {
    const std::string what = "variable " + std::to_string(out.size() + 1);
    if (mv.name.empty())
      throw InputError(path, what + " (byte " + std::to_string(mv.offset) + ")",
                       "expected a named variable, the name is empty");
    for (const Variable& seen : out)
      if (seen.name == mv.name)
        throw InputError(path, "variable '" + mv.name + "'",
                         "appears twice (byte " + std::to_string(mv.offset) + ")");
    if (mv.cls != mat::MatClass::Double && mv.cls != mat::MatClass::Char)
      throw InputError(path, "variable '" + mv.name + "'",
                       std::string("expected a real double matrix or a char array, got class ") +
                           mat::className(mv.cls));
    out.push_back(toVariable(file.read(mv.name), path, mv.name));
  }
  return out;
}

}  // namespace detail
}  // namespace tras::exporter
