#include "results/run_dir.hpp"

#include <system_error>

#include "results/manifest.hpp"
#include "results/names.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::results {
namespace fs = std::filesystem;

std::unique_ptr<util::DirLock> prepareRunDir(const fs::path& dir, bool force,
                                             const std::string& option) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(dir.string(), option, "exists and is not a folder; name a folder for the run");
  util::createDirectories(dir, option);
  auto lock = std::make_unique<util::DirLock>(dir);
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != util::DirLock::kFileName) old.push_back(e.path());
  if (old.empty()) return lock;
  // A tras run that stopped before its manifest (bad input found after the inputs were copied,
  // a kill): only inputs/ and hidden temporaries. Replaceable with --force like a finished run.
  bool unfinished = true;
  for (const fs::path& p : old) {
    const std::string n = p.filename().string();
    unfinished = unfinished && (n == file::kInputs || n.starts_with("."));
  }
  if (!force) {
    std::string what = unfinished ? "holds an unfinished run (inputs/ but no manifest.json)"
                                  : "holds files of another run";
    if (hasManifest(dir)) {
      try {
        const Manifest m = readManifest(dir);
        what = "holds a " + std::string(kindName(m.kind)) + " run ('" + m.name + "', " +
               m.created_utc + ")";
      } catch (const InputError&) {
        what = "holds a run (its manifest.json does not read)";
      }
    }
    throw InputError(dir.string(), option,
                     what + "; pass --force to replace it, or choose another " + option +
                         " (runs are never mixed in one folder)");
  }
  if (!hasManifest(dir) && !unfinished)
    throw InputError(dir.string(), option,
                     "holds files but no manifest.json (not a tras run folder): --force removes "
                     "only tras runs; empty it yourself or choose another " +
                         option);
  for (const fs::path& p : old) {
    fs::remove_all(p, ec);
    if (ec) throw WriteError(p.string(), "cannot remove the earlier run's file: " + ec.message());
  }
  return lock;
}

}  // namespace tras::results
