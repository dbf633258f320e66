#pragma once
// Runs the `tras` binary in a child under an address-space limit (RLIMIT_AS via the shell's
// `ulimit -v`, issue 18: mutated or absurd inputs must never grow the process beyond a bound).
// Sanitizer builds reserve terabytes of shadow address space, so there the limit is off.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "util/file.hpp"

namespace tras::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressLimitApplies = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressLimitApplies = false;
#else
inline constexpr bool kAddressLimitApplies = true;
#endif
#else
inline constexpr bool kAddressLimitApplies = true;
#endif

/// The bound every command must stay under, whatever its input (MiB of address space).
inline constexpr long kAddressLimitMb = 2048;

/// `tras args` (a shell word list) with RLIMIT_AS = kAddressLimitMb; stdout discarded, stderr
/// into `err`. Returns the exit code, or 128 + the signal that ended the process.
inline int runTrasLimited(const std::string& args, std::string& err) {
  static int n = 0;
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() /
      ("tras_limited_err_" + std::to_string(getpid()) + "_" + std::to_string(n++));
  const std::string limit =
      kAddressLimitApplies ? "ulimit -v " + std::to_string(kAddressLimitMb * 1024) + " && " : "";
  const std::string cmd = limit + "exec " + std::string(TRAS_BINARY) + " " + args +
                          " > /dev/null 2> '" + log.string() + "'";
  const int st = std::system(cmd.c_str());
  err = util::tryReadFile(log.string()).value_or("");
  std::filesystem::remove(log);
  if (WIFEXITED(st)) return WEXITSTATUS(st);
  return WIFSIGNALED(st) ? 128 + WTERMSIG(st) : -1;
}

}  // namespace tras::test
