#pragma once
// A new folder for a run that the user did not name: the default id (a time stamp), made unique.
#include <filesystem>
#include <string>
#include <system_error>

#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::util {

/// Creates the folder parent/stem, or parent/stem-2, stem-3, ... when that name exists, and
/// returns the name it created. The name is reserved by the creation itself (create_directory
/// fails on an existing name), so runs started in the same second, even concurrently, get
/// different folders. `option` names the command-line option of `parent` in errors.
inline std::string createFreshDirectory(const std::filesystem::path& parent,
                                        const std::string& stem, const std::string& option) {
  createDirectories(parent, option);
  constexpr int kMaxSuffix = 100000;
  for (int i = 1; i <= kMaxSuffix; ++i) {
    const std::string name = i == 1 ? stem : stem + "-" + std::to_string(i);
    std::error_code ec;
    if (std::filesystem::create_directory(parent / name, ec)) return name;
    if (ec && ec != std::errc::file_exists)
      throw WriteError((parent / name).string(), "cannot create the folder: " + ec.message());
  }
  throw WriteError((parent / stem).string(), "no free folder name from " + stem + " to " + stem +
                                                 "-" + std::to_string(kMaxSuffix));
}

}  // namespace tras::util
