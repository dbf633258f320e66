#pragma once
// Writing a file so that a full disk cannot lose data: the bytes go to a temporary name beside
// the target (checked write, fdatasync, checked close), then rename() replaces the target in one
// step. Any failure is a tras::WriteError naming the target; the temporary is removed and an
// earlier file under the target name is left as it was. The one place that writes run files.
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include "util/error.hpp"
#include "util/file.hpp"

namespace tras::util {

/// An open temporary file that becomes `target` on commit(); removed if never committed.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
    static std::atomic<unsigned> counter{0};
    // Appended piece by piece: GCC 12's -Wrestrict misfires on "." + std::string.
    std::string name(1, '.');
    name.append(target_.filename().string());
    name.append(".tmp-");
    name.append(std::to_string(::getpid()));
    name.push_back('-');
    name.append(std::to_string(counter++));
    temp_ = target_.parent_path() / name;
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) fail(errno);
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(temp_.c_str());
  }

  /// The temporary's path (for writers that open the file themselves, e.g. matio): close
  /// this object's descriptor with release() first.
  const std::filesystem::path& tempPath() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  /// Closes this object's descriptor (checked) so another writer can use tempPath().
  void release() {
    if (fd_ >= 0 && ::close(fd_) != 0) {
      fd_ = -1;
      fail(errno);
    }
    fd_ = -1;
  }

  /// Appends bytes; every short write is retried, any error is a WriteError.
  void write(std::string_view bytes) {
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail(n < 0 ? errno : ENOSPC);
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }

  /// fdatasync, close and rename onto the target. Reopens the temporary when release() was used.
  void commit() {
    if (fd_ < 0) fd_ = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) fail(errno);
    if (::fdatasync(fd_) != 0 && errno != EINVAL) fail(errno);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail(errno);
    if (::rename(temp_.c_str(), target_.c_str()) != 0) fail(errno);
    committed_ = true;
  }

 private:
  [[noreturn]] void fail(int err) const { throw WriteError(target_.string(), std::strerror(err)); }
  std::filesystem::path target_, temp_;
  int fd_ = -1;
  bool committed_ = false;
};

/// Writes `bytes` as the whole content of `path` (temporary name, checked, renamed).
inline void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes) {
  AtomicFile f(path);
  f.write(bytes);
  f.commit();
}

/// Same, with the content produced by `fill` on a stream.
inline void writeFileAtomic(const std::filesystem::path& path,
                            const std::function<void(std::ostream&)>& fill) {
  std::ostringstream ss;
  fill(ss);
  writeFileAtomic(path, ss.view());
}

/// Creates `dir` and its parents. A path component that is a file is bad input (InputError
/// naming `option`); any other failure (permissions, a full disk) is a WriteError.
inline void createDirectories(const std::filesystem::path& dir, const std::string& option) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return;
  std::filesystem::create_directories(dir, ec);
  if (!ec) return;
  if (ec == std::errc::not_a_directory || ec == std::errc::file_exists)
    throw InputError(dir.string(), option,
                     "cannot create the folder: it, or a folder above it, exists and is not a "
                     "folder");
  throw WriteError(dir.string(), "cannot create the folder: " + ec.message());
}

/// Copies `from` to `to` through writeFileAtomic; InputError when `from` cannot be read.
inline void copyFileAtomic(const std::filesystem::path& from, const std::filesystem::path& to) {
  writeFileAtomic(to, readFile(from.string()));
}

}  // namespace tras::util
