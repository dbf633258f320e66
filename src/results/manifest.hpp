#pragma once
// manifest.json (tras-run/1): what kind of run a directory holds, the inputs it read (with
// SHA-256 of their bytes), the files it wrote, the tool version and the creation time. Every
// command that writes a run directory writes one; report and export read runs through it.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tras::results {

enum class RunKind {
  SimulateOpenLoop,
  SimulateClosedLoop,
  Tune,
  Analyze,
  Identify,
  Compare,
  Rig,
  Plant
};

/// "simulate-open-loop", "simulate-closed-loop", "tune", "analyze", "identify", "compare", "rig",
/// "plant".
const char* kindName(RunKind k);
/// The kind named `name`, or nullopt.
std::optional<RunKind> parseKind(const std::string& name);

/// An input file: its role ("scenario", "model", "controller", "design", "campaign", ...), the
/// path as given, the SHA-256 of its bytes, and its copy in the run directory ("" if none).
struct InputFile {
  std::string role, path, sha256, copy;
};

/// Hashes `path` (an InputError if it cannot be read).
InputFile hashInput(const std::string& role, const std::string& path);
/// hashInput for each (role, path) of `inputs`, each copied into `dir`'s inputs folder (copy set).
std::vector<InputFile> recordInputs(const std::vector<std::pair<std::string, std::string>>& inputs,
                                    const std::filesystem::path& dir);

struct Manifest {
  std::string format;  ///< "tras-run/1"
  RunKind kind = RunKind::SimulateClosedLoop;
  std::string tool_version, created_utc;  ///< "tras-workbench 0.1.0", "2026-01-01T00:00:00Z"
  std::string name;                       ///< scenario, campaign, design or identification name
  std::string controller_kind;            ///< closed loop: "dilqrc" | "ccpidc"
  std::string campaign_copy;              ///< tune: the campaign file's copy (relative)
  std::vector<std::string> parts;         ///< what else the run holds: "assessment", "analysis"
  std::vector<InputFile> inputs;
  std::vector<std::string> files;  ///< written files, relative, sorted (not reports, figures)
  std::vector<std::string> runs;   ///< nested run directories (each with its own manifest)
};

/// A manifest of `kind` stamped with this tool's version and the current UTC time.
Manifest newManifest(RunKind kind, const std::string& name, std::vector<InputFile> inputs);

/// Lists the files under `dir` into m.files / m.runs (a sub-directory with a manifest.json is
/// a nested run, listed in runs and not descended; report.md/html and figures/ are left out)
/// and writes dir/manifest.json.
void writeManifest(const std::filesystem::path& dir, Manifest m);

/// Reads dir/manifest.json; InputError (file, key, what was expected) on any defect.
Manifest readManifest(const std::filesystem::path& dir);
/// True if dir holds a manifest.json.
bool hasManifest(const std::filesystem::path& dir);

/// Adds parts and inputs to dir's manifest and lists its files again.
void extendManifest(const std::filesystem::path& dir, const std::vector<std::string>& parts,
                    const std::vector<InputFile>& inputs);

}  // namespace tras::results
