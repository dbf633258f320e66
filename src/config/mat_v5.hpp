#pragma once
// MATLAB MAT v5 reader (level 5, as written by MATLAB -v6/-v7, Simulink, Octave, matio): a
// small value tree of numeric, logical, char, struct and cell arrays. Standard library + zlib;
// every declared length is checked against the bytes present before anything is allocated, and
// every defect is an InputError naming the file, the variable, the path inside it and the byte
// offset. v7.3 (HDF5) files are only detected (sniffMat); MCOS objects (Simulink Dataset,
// timeseries, string, table) are returned as MatClass::Opaque nodes with their class name.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tras::config::mat {

/// MATLAB array classes (mxClassID values as stored in the array flags).
enum class MatClass : int {
  Cell = 1,
  Struct = 2,
  Object = 3,  ///< old-style class object: a struct with a class name
  Char = 4,
  Sparse = 5,  ///< detected, data not read
  Double = 6,
  Single = 7,
  Int8 = 8,
  UInt8 = 9,
  Int16 = 10,
  UInt16 = 11,
  Int32 = 12,
  UInt32 = 13,
  Int64 = 14,
  UInt64 = 15,
  Function = 16,  ///< function handle: detected, data not read
  Opaque = 17,    ///< MCOS object (class_name e.g. "Simulink.SimulationData.Dataset")
};
/// "double", "struct", "MCOS object", ...
const char* className(MatClass c);

/// One MATLAB array. Numeric and logical data are converted to double (column-major); int64
/// values beyond 2^53 lose precision. Complex arrays keep no data (complex = true).
struct Array {
  MatClass cls = MatClass::Double;
  std::vector<std::size_t> dims = {0, 0};
  bool logical = false, complex = false;
  std::string class_name;           ///< Object and Opaque: the MATLAB class
  std::vector<double> real;         ///< numeric/logical, numel() values
  std::string text;                 ///< char: UTF-8, column-major
  std::vector<std::string> fields;  ///< Struct/Object field names, in file order
  std::vector<Array> items;         ///< Struct: element e, field f at e*fields.size()+f; Cell: e
  std::size_t offset = 0;           ///< byte offset of this array's element (see Variable)

  std::size_t numel() const;
  bool isNumeric() const;  ///< numeric or logical class, real, data present
  bool isStruct() const { return cls == MatClass::Struct || cls == MatClass::Object; }
  /// Field `name` of struct element `e` (0-based), nullptr if absent or out of range.
  const Array* field(std::string_view name, std::size_t e = 0) const;
  bool hasField(std::string_view name) const;
  /// "values, dimensions, label" (or "none").
  std::string fieldList() const;
  /// "12000x2 double", "1x2 struct", "MCOS object of class 'timeseries'".
  std::string describe() const;
};

/// A top-level variable as indexed when the file is opened.
struct Variable {
  std::string name;
  MatClass cls = MatClass::Double;
  std::size_t offset = 0;   ///< file byte offset of the variable's element
  bool compressed = false;  ///< a miCOMPRESSED element (offsets inside are decompressed bytes)
};

/// Resource limits (the defaults suit rig logs of hours; the fuzzer uses smaller ones).
struct Limits {
  std::size_t max_inflated = std::size_t{1} << 31;  ///< decompressed bytes per variable
  int max_depth = 64;                               ///< struct/cell nesting
};

/// What a file's header says it is.
enum class MatFormat { V5, V73, V4OrOther };
/// Reads the 128-byte header (InputError when the file cannot be read).
MatFormat sniffMat(const std::string& path);

class MatV5File {
 public:
  /// Reads and indexes a MAT v5 file; InputError if it is not one (v7.3 and v4 are named) or
  /// its element structure is broken (truncated, lengths beyond the file).
  static MatV5File open(const std::string& path, const Limits& limits = {});
  /// The same from bytes in memory; `label` names the source in errors.
  static MatV5File fromBytes(std::vector<std::uint8_t> bytes, const std::string& label,
                             const Limits& limits = {});

  const std::string& label() const { return label_; }
  const std::string& headerText() const { return header_text_; }  ///< trailing blanks cut
  bool bigEndian() const { return swap_; }
  /// Named variables in file order (the unnamed MCOS subsystem element is left out).
  const std::vector<Variable>& variables() const { return vars_; }
  const Variable* find(std::string_view name) const;
  /// "a, b, c" (or "none").
  std::string variableList() const;
  /// Parses variable `name` fully; InputError if absent (listing what is there) or malformed.
  Array read(std::string_view name) const;

 private:
  std::string label_, header_text_;
  bool swap_ = false;
  Limits limits_;
  std::vector<std::uint8_t> bytes_;
  std::vector<Variable> vars_;
  std::vector<std::vector<std::uint8_t>> inflated_;  ///< per variable; empty if uncompressed
  void index();
};

}  // namespace tras::config::mat
