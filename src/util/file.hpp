#pragma once
// Reading a whole file into a string (the one place that does it).
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "util/error.hpp"

namespace tras::util {

/// The bytes of `path`, or nullopt when it cannot be opened or read (a directory included).
inline std::optional<std::string> tryReadFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return std::move(ss).str();
}

/// The bytes of `path`; InputError(path, "", expected) when it cannot be read.
inline std::string readFile(const std::string& path,
                            const std::string& expected = "cannot read the file") {
  std::optional<std::string> s = tryReadFile(path);
  if (!s) throw InputError(path, "", expected);
  return std::move(*s);
}

}  // namespace tras::util
