#pragma once
// A run directory a command names itself (simulate, identify, analyze --out): never two runs
// mixed in one folder.
#include <filesystem>
#include <memory>
#include <string>

#include "util/dir_lock.hpp"

namespace tras::results {

/// Makes `dir` ready for a new run and locks it (util::DirLock, held by the returned object):
/// created when absent; an existing empty folder is used; an existing run (it has manifest.json,
/// or any files) is refused unless `force`, which first removes everything in it (only when it is
/// a tras run: manifest.json, or an unfinished one: only inputs/ and hidden temporaries); a path
/// that is a file is refused. InputError naming `dir` and
/// `option` ("--out").
std::unique_ptr<util::DirLock> prepareRunDir(const std::filesystem::path& dir, bool force,
                                             const std::string& option = "--out");

}  // namespace tras::results
