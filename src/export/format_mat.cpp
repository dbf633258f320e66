// The .mat file (MAT 5, uncompressed): written with matio; read back by a reader of the subset
// it writes (real double matrices, char arrays) that bounds every size by the bytes actually
// there before it allocates (a mutated file is an InputError, never a crash or a huge resize).
#include <matio.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>

#include "export/format_detail.hpp"
#include "util/error.hpp"
#include "util/file.hpp"

namespace tras::exporter {

void writeMat(const GainSet& s, const std::string& path) {
  const std::string cs = detail::checksumOf(s);
  std::string header = "MATLAB 5.0 MAT-file, TRAS gains " + s.gains.name + ", checksum " + cs;
  header.resize(std::min<std::size_t>(header.size(), 116));
  mat_t* m = Mat_CreateVer(path.c_str(), header.c_str(), MAT_FT_MAT5);
  if (!m) throw InputError(path, "", "cannot create the .mat file");
  for (const Variable& v : variables(s.gains, cs)) {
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
      throw InputError(path, v.name, "cannot write the variable to the .mat file");
    }
  }
  Mat_Close(m);
}

namespace {
namespace fs = std::filesystem;

// MAT 5 data types and the two array classes read back (MathWorks, "MAT-File Format", level 5).
enum : std::uint32_t {
  miINT8 = 1,
  miUINT8 = 2,
  miINT16 = 3,
  miUINT16 = 4,
  miINT32 = 5,
  miUINT32 = 6,
  miSINGLE = 7,
  miDOUBLE = 9,
  miINT64 = 12,
  miUINT64 = 13,
  miMATRIX = 14,
  miCOMPRESSED = 15,
  miUTF8 = 16,
  miUTF16 = 17,
};
constexpr std::uint32_t kCharClass = 4, kDoubleClass = 6;
/// No gain file comes near this; a larger .mat is refused before it is read.
constexpr std::uintmax_t kMaxMatBytes = std::uintmax_t{64} << 20;

std::size_t elementSize(std::uint32_t type) {
  switch (type) {
    case miINT8:
    case miUINT8:
    case miUTF8:
      return 1;
    case miINT16:
    case miUINT16:
    case miUTF16:
      return 2;
    case miINT32:
    case miUINT32:
    case miSINGLE:
      return 4;
    case miDOUBLE:
    case miINT64:
    case miUINT64:
      return 8;
    default:
      return 0;
  }
}

/// `n` (<= 8) bytes at `at` as a little-endian unsigned number (the caller checked the bounds).
std::uint64_t le(const std::string& b, std::size_t at, std::size_t n) {
  std::uint64_t u = 0;
  for (std::size_t i = n; i-- > 0;) u = (u << 8) | static_cast<unsigned char>(b[at + i]);
  return u;
}

/// One stored element of a numeric type as a double.
double numberAt(const std::string& b, std::size_t at, std::uint32_t type) {
  const std::uint64_t u = le(b, at, elementSize(type));
  switch (type) {
    case miINT8:
      return static_cast<std::int8_t>(u);
    case miINT16:
      return static_cast<std::int16_t>(u);
    case miINT32:
      return static_cast<std::int32_t>(u);
    case miINT64:
      return static_cast<double>(static_cast<std::int64_t>(u));
    case miSINGLE:
      return std::bit_cast<float>(static_cast<std::uint32_t>(u));
    case miDOUBLE:
      return std::bit_cast<double>(u);
    default:
      return static_cast<double>(u);  // the unsigned types
  }
}

/// A data element: its type and where its payload lies in the file.
struct Element {
  std::uint32_t type = 0;
  std::size_t data = 0, size = 0;
};

/// The element at p (small-element form included) inside [p, end); advances p past it and its
/// padding. Every size is checked against `end` before anything is read or allocated.
Element element(const std::string& b, std::size_t& p, std::size_t end, const std::string& path,
                const std::string& what) {
  if (end - p < 8)
    throw InputError(path, what,
                     "truncated: expected an 8-byte element tag at byte " + std::to_string(p) +
                         ", " + std::to_string(end - p) + " bytes left");
  const std::uint64_t w0 = le(b, p, 4), w1 = le(b, p + 4, 4);
  Element e;
  if (w0 >> 16) {  // small data element: size and type in the first word, data in the second
    e.type = static_cast<std::uint32_t>(w0 & 0xffff), e.size = w0 >> 16, e.data = p + 4;
    if (e.size > 4)
      throw InputError(
          path, what,
          "a small data element declares " + std::to_string(e.size) + " bytes (at most 4)");
    p += 8;
    return e;
  }
  e.type = static_cast<std::uint32_t>(w0), e.size = w1, e.data = p + 8;
  if (e.size > end - e.data)
    throw InputError(path, what,
                     "truncated: the element declares " + std::to_string(e.size) + " bytes, " +
                         std::to_string(end - e.data) + " are left");
  p = e.data + std::min<std::size_t>(e.size + (8 - e.size % 8) % 8, end - e.data);
  return e;
}

/// One miMATRIX element: a real 2-D double matrix or a char array whose data length equals
/// its dimensions times the element size of its stored type.
Variable matrix(const std::string& b, const Element& m, const std::string& path,
                const std::string& what) {
  std::size_t q = m.data;
  const std::size_t end = m.data + m.size;
  const Element flags = element(b, q, end, path, what + ": array flags");
  if (flags.type != miUINT32 || flags.size != 8)
    throw InputError(path, what, "expected 8 bytes of array flags (miUINT32)");
  const std::uint64_t f = le(b, flags.data, 4);
  const std::uint32_t cls = static_cast<std::uint32_t>(f & 0xff);
  const Element dims = element(b, q, end, path, what + ": dimensions");
  if (dims.type != miINT32 || dims.size != 8)
    throw InputError(path, what, "expected a 2-D variable (two miINT32 dimensions)");
  const auto rows = static_cast<std::int32_t>(le(b, dims.data, 4));
  const auto cols = static_cast<std::int32_t>(le(b, dims.data + 4, 4));
  const Element name = element(b, q, end, path, what + ": name");
  if (name.type != miINT8) throw InputError(path, what, "expected the variable name (miINT8)");
  Variable v;
  v.name.assign(b, name.data, name.size);
  const std::string key = v.name.empty() ? what : v.name;
  if (rows < 0 || cols < 0) throw InputError(path, key, "negative dimensions");
  if (f & 0x800) throw InputError(path, key, "expected a real variable, not a complex one");
  if (cls != kDoubleClass && cls != kCharClass)
    throw InputError(
        path, key,
        "expected a real double matrix or a char array, got array class " + std::to_string(cls));
  const Element data = element(b, q, end, path, key + ": data");
  const std::size_t width = elementSize(data.type);
  const bool text_type = data.type == miUTF8 || data.type == miUTF16;
  if (width == 0 || (cls == kDoubleClass && text_type) || (cls == kCharClass && width > 2))
    throw InputError(path, key, "unexpected stored data type " + std::to_string(data.type));
  // rows, cols < 2^31: the product fits; compared with the bytes the element really holds.
  const std::uint64_t n = static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols);
  if (n > data.size / width || n * width != data.size)
    throw InputError(path, key,
                     "declares " + std::to_string(rows) + " x " + std::to_string(cols) +
                         " elements of " + std::to_string(width) + " bytes but holds " +
                         std::to_string(data.size) + " bytes of data");
  if (cls == kCharClass) {
    v.is_text = true;
    for (std::size_t i = 0; i < n; ++i) v.text.push_back(b[data.data + i * width]);
    v.rows = 1, v.cols = static_cast<int>(v.text.size());
    return v;
  }
  v.rows = rows, v.cols = cols;
  v.values.resize(n);  // n <= the file's size (checked above)
  for (std::size_t i = 0; i < static_cast<std::size_t>(rows); ++i)
    for (std::size_t j = 0; j < static_cast<std::size_t>(cols); ++j)
      v.values[i * cols + j] = numberAt(b, data.data + (j * rows + i) * width, data.type);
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
  const std::string b = util::readFile(path, "cannot read file");
  if (b.size() < 128 || le(b, 124, 2) != 0x0100)
    throw InputError(path, "", "not a MAT 5 file (128-byte header with version 0x0100)");
  if (b[126] != 'I' || b[127] != 'M')
    throw InputError(path, "", "expected a little-endian MAT 5 file (as tras export writes)");
  std::vector<Variable> out;
  for (std::size_t p = 128; p < b.size();) {
    const std::string what = "variable " + std::to_string(out.size() + 1);
    const Element m = element(b, p, b.size(), path, what);
    if (m.type == miCOMPRESSED)
      throw InputError(path, what,
                       "compressed: expected an uncompressed MAT 5 variable (as tras export "
                       "writes; Octave: save -v6)");
    if (m.type != miMATRIX)
      throw InputError(path, what,
                       "expected a matrix element (type 14), got type " + std::to_string(m.type));
    out.push_back(matrix(b, m, path, what));
  }
  return out;
}

}  // namespace detail
}  // namespace tras::exporter
