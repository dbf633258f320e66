#pragma once
// An exclusive lock on a run directory (flock on <dir>/.tras.lock), held for as long as the
// object lives: two processes can never write one run at once. The kernel drops it when the
// process dies, so a killed run never leaves a stale lock.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "util/error.hpp"

namespace tras::util {

class DirLock {
 public:
  static constexpr const char* kFileName = ".tras.lock";

  /// Takes the lock of `dir` (which must exist) without waiting; InputError naming the dir and
  /// the holder's pid when another process holds it.
  explicit DirLock(const std::filesystem::path& dir) : path_(dir / kFileName) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0) throw WriteError(path_.string(), std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char buf[32] = {};
      const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
      ::close(fd_);
      fd_ = -1;
      if (err != EWOULDBLOCK) throw WriteError(path_.string(), std::strerror(err));
      const std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "?";
      throw InputError(dir.string(), "",
                       "the run is in use by another tras process (pid " + pid +
                           "); wait for it to finish, or choose another run id");
    }
    const std::string pid = std::to_string(::getpid());
    if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
      // The pid is only for the message above; the lock itself is what counts.
    }
  }
  /// The lock of `dir` shared within this process: a second acquire while the first is alive
  /// returns the same lock (a resume in the process that was interrupted, as the tests do);
  /// other processes are refused as by the constructor.
  static std::shared_ptr<const DirLock> acquire(const std::filesystem::path& dir) {
    static std::mutex m;
    static std::map<std::string, std::weak_ptr<const DirLock>> held;
    std::error_code ec;
    const std::string key = std::filesystem::weakly_canonical(dir, ec).string();
    const std::lock_guard<std::mutex> g(m);
    if (auto p = held[key].lock()) return p;
    auto p = std::make_shared<const DirLock>(dir);
    held[key] = p;
    return p;
  }

  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  ~DirLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the flock
  }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace tras::util
