#pragma once
// Validated access to YAML documents: every read knows its file and dotted key path, so a
// malformed input is reported as "file: key: what was expected (line N)" (tras::InputError).
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace tras::config {

class Node {
 public:
  Node(YAML::Node node, std::string file, std::string path);

  /// Parses a YAML file; a missing file or a syntax error is an InputError.
  static Node loadFile(const std::string& file);
  /// Parses YAML text (tests, embedded defaults); `file` names it in messages.
  static Node loadString(const std::string& text, const std::string& file);

  bool has(const std::string& key) const;
  /// A required child: a missing key is an InputError.
  Node operator[](const std::string& key) const;
  std::optional<Node> optional(const std::string& key) const;
  /// Refuses any key not in `allowed` (a typo must never fall back to a default).
  void allowOnly(std::initializer_list<const char*> allowed) const;
  /// The document's `format:` must be `expected` (e.g. "tras-campaign/1"); another tras file
  /// (a model given where a campaign belongs) is refused naming both kinds. Call it first.
  void expectFormat(const std::string& expected) const;

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  std::size_t size() const { return node_.size(); }
  Node at(std::size_t i) const;

  double number() const;                ///< a finite number
  int integer() const;                  ///< an integer
  bool boolean() const;                 ///< true/false
  std::string string() const;           ///< a scalar string
  std::vector<double> numbers() const;  ///< a sequence of finite numbers
  /// One of the given words; anything else is an InputError listing them.
  std::string choice(std::initializer_list<const char*> words) const;

  /// {value: x, unit: u} with u exactly `unit`.
  double quantity(const std::string& unit) const;
  /// {value: [lo, hi], unit: u} with lo < hi.
  std::pair<double, double> range(const std::string& unit) const;

  [[noreturn]] void fail(const std::string& expected) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  /// 1-based line of this node in its file, or 0 when unknown.
  int line() const;
  const YAML::Node& raw() const { return node_; }

 private:
  std::string describe() const;
  YAML::Node node_;
  std::string file_, path_;
};

/// Resolves `relative` against the directory of `file` (absolute paths are kept).
std::string resolvePath(const std::string& file, const std::string& relative);

}  // namespace tras::config
