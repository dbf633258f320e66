#pragma once
// Error types shared by every room. InputError means "the user's file or argument is wrong"
// (the CLI exits with 2); anything else escaping to the CLI is an internal error (exit 1).
#include <stdexcept>
#include <string>

namespace tras {

/// A malformed input: names the file, the key (dotted path) and what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key, std::string expected)
      : std::runtime_error(format(file, key, expected)),
        file_(std::move(file)),
        key_(std::move(key)),
        expected_(std::move(expected)) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& expected() const { return expected_; }

 private:
  static std::string format(const std::string& file, const std::string& key,
                            const std::string& expected) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!key.empty()) s += ": " + key;
    return s + ": " + expected;
  }
  std::string file_, key_, expected_;
};

/// An output file that could not be written (disk full, no permission, a read-only folder): the
/// CLI exits with 3. Nothing half-written is left under the final name (util/atomic_file.hpp).
class WriteError : public std::runtime_error {
 public:
  WriteError(std::string path, const std::string& why)
      : std::runtime_error(path + ": cannot write the file (" + why + ")"),
        path_(std::move(path)) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// A numerical or physical failure (no trim point, a diverging run) that is not the user's typo.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tras
