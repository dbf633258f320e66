// Internal to src/export: what the per-format files share (not a public header). Each format
// keeps its writer and its reader together: format_json.cpp (the reader is the runtime's
// loader), format_m.cpp, format_h.cpp, format_mat.cpp; variables.cpp builds the variable list
// and holds the number helpers below; verify.cpp dispatches on the extension.
#pragma once

#include <string>
#include <vector>

#include "export/formats.hpp"

namespace tras::exporter::detail {

/// checksum.value of the JSON gain file of `s`.
std::string checksumOf(const GainSet& s);
/// The comment header of the .m / .h files, every line starting with `prefix`.
std::string headerLines(const GainSet& s, const std::string& prefix, const std::string& cs);
/// A number in the .m / .h files: shortest round-trip, "-0.0" for negative zero.
std::string mNumber(double d);
/// The rows of a matrix variable, each `open` + "a, b, ..." + `close`, joined by `sep`.
std::string matrixRows(const Variable& v, const char* open, const char* close, const char* sep);
/// A finite number of a .m / .h file (blanks ignored); InputError(path, name, ...) otherwise.
double parseNumber(const std::string& tok, const std::string& path, const std::string& name);
/// Rows separated by `rowsep`, entries by ',' into v.rows, v.cols, v.values (row-major).
void parseMatrix(const std::string& body, char rowsep, Variable& v, const std::string& path);

/// Names with units of a block's states, measured outputs and inputs (as the JSON block lists).
std::vector<std::string> stateNames(const std::string& block);
std::vector<std::string> outputNames(const runtime::DilqrcBlock& b);
std::vector<std::string> inputNames(const runtime::DilqrcBlock& b);

/// The first line of the .m script's code section (after every variable): readM stops there and
/// verify() checks the section equals mCode() of the blocks read.
inline constexpr const char* kMCodeMarker = "%% ---- tras-kit code";
/// The .m code section for the DILQRC blocks with these variable suffixes ("_h", "_v" or ""):
/// closed-loop and controller matrices by plain matrix algebra, and `ss` objects when the
/// Control System Toolbox or Octave's control package is there. Empty for no blocks.
std::string mCode(const std::vector<std::string>& suffixes);

/// The readers of the derived formats (InputError naming the file on anything unexpected).
std::vector<Variable> readM(const std::string& path);
std::vector<Variable> readH(const std::string& path);
std::vector<Variable> readMat(const std::string& path);

}  // namespace tras::exporter::detail
