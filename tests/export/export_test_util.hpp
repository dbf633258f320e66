#pragma once
// Shared by the export tests: a fresh temp directory and the gain set of a shipped controller.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "config/controller_file.hpp"
#include "export/formats.hpp"
#include "util/file.hpp"

namespace tras::test {

/// A fresh, empty directory under the temp directory (unique per process and call).
inline std::filesystem::path tempDir(const std::string& prefix) {
  static int n = 0;
  const auto p = std::filesystem::temp_directory_path() /
                 (prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline std::string controllerPath(const std::string& name) {
  return std::string(TRAS_SOURCE_DIR) + "/scenarios/controllers/" + name + ".yaml";
}

/// The gain set of scenarios/controllers/<name>.yaml (force: past the safety checks).
inline exporter::GainSet gainSetOf(const std::string& name, bool force = false) {
  exporter::ExportOptions o;
  o.force = force;
  o.created_utc = "2026-01-01T00:00:00Z";
  return exporter::fromControllerFile(config::loadControllerFile(controllerPath(name)), o);
}

inline void writeFile(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

inline std::string readFile(const std::filesystem::path& p) {
  return util::tryReadFile(p.string()).value_or("");
}

}  // namespace tras::test
