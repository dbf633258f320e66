// The export formats, all generated from one GainSet: the canonical JSON gain file, a MATLAB /
// Octave .mat (matio, MAT 5) and .m script with the Simulink variable names, and a C header
// (constexpr / const arrays, no dependencies). Verification of any of them. See SCHEMA.md.
#pragma once

#include <string>
#include <vector>

#include "export/gain_set.hpp"
#include "runtime/json.hpp"

namespace tras::exporter {

/// One named variable of the .m / .mat / .h formats: a rows×cols double matrix (row-major) or,
/// when is_text, a character string.
struct Variable {
  std::string name;
  int rows = 1, cols = 1;
  std::vector<double> values;
  bool is_text = false;
  std::string text;
  std::string unit, doc;
};

/// The gain-file document (with its checksum member).
runtime::json::Value toDocument(const GainSet& s);
/// The JSON text of toDocument() (numbers in shortest round-trip form, matrices one row a line).
std::string toJson(const GainSet& s);

/// The documented variables for the gains in `g` (checksum = the JSON file's), in file order,
/// ending with variables_sha256 over all the others (variablesChecksum()).
std::vector<Variable> variables(const runtime::GainFile& g, const std::string& json_checksum);
/// The design section of the .m and .mat, after variables(): per DILQRC block (suffix as there)
/// the continuous design model, weights, observer, the model sampled at Ts, the tracked rows and
/// the runtime's integrator gains per saturation pattern (from s.design), ending with
/// design_sha256 over them. Empty for a CCPIDC. Names variables() already defines are left out.
std::vector<Variable> designVariables(const GainSet& s);
/// What the .m and .mat hold: variables(s.gains, json_checksum) then designVariables(s).
std::vector<Variable> fileVariables(const GainSet& s, const std::string& json_checksum);
/// SHA-256 (hex) over "name=rows,cols:v,v,...;\n" (row-major, shortest round-trip numbers) or
/// "name='text';\n" for every variable except variables_sha256 and design_sha256, in order.
std::string variablesChecksum(const std::vector<Variable>& vars);

std::string toMScript(const GainSet& s);
std::string toCHeader(const GainSet& s);
/// The README written next to the exports (`<stem>.README.md`): the controller's blocks, signals,
/// offsets, limits, analysis and safety verdict, the files (`formats`: json, mat, m, h), then
/// docs/rig-bringup.md and, for a DILQRC, docs/simulink-dilqrc.md (compiled in).
std::string toReadme(const GainSet& s, const std::string& stem,
                     const std::vector<std::string>& formats);
/// Writes the .mat file (MAT 5, uncompressed); an unwritable path is an InputError.
void writeMat(const GainSet& s, const std::string& path);

/// Reads back the variables of a .m, .h or .mat file written by this exporter.
std::vector<Variable> readVariables(const std::string& path);

/// Result of verify(): ok, a summary to print, or the reason for refusal.
struct Verification {
  bool ok = false;
  std::string format;  ///< json, mat, m, h
  std::string summary;
  std::string error;
};

/// Validates a gain file of any format (JSON: the runtime loader; others: variables checksum,
/// finiteness, limits, and identity with the .json next to it when present).
Verification verify(const std::string& path, double expected_Ts = 0.0);

}  // namespace tras::exporter
