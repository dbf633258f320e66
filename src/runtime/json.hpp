// A small strict JSON reader (RFC 8259) and the canonical serialisation the gain-file checksum is
// computed over. Standard library only; meant for init-time use (it allocates), never in a step.
//
// Strict: one value, no trailing text, no comments, no duplicate object keys, no leading zeros,
// nesting depth ≤ 64, numbers must be finite doubles. Canonical form (gain-file checksum): no
// whitespace, object members sorted by key (bytewise), numbers as the shortest decimal that
// round-trips to the same double (std::to_chars), strings with only ", \ and control characters
// escaped (\" \\ \b \f \n \r \t, others \u00xx lower-case hex), true/false/null as written.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tras::runtime::json {

/// One JSON value (object members kept in file order).
struct Value {
  enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Value> array;
  std::vector<std::pair<std::string, Value>> object;

  bool isNumber() const { return type == Type::Number; }
  bool isString() const { return type == Type::String; }
  bool isArray() const { return type == Type::Array; }
  bool isObject() const { return type == Type::Object; }
  /// Member `key` of an object, or nullptr (also when this is not an object).
  const Value* find(std::string_view key) const;
};

/// Result of parse(): ok, or the byte offset, line and reason of the first defect.
struct ParseResult {
  bool ok = false;
  Value value;
  std::size_t offset = 0;
  int line = 0;
  std::string error;
};

/// Parses `text` strictly (see the file comment).
ParseResult parse(std::string_view text);

/// Canonical serialisation of `v`; with skip_top_level_key set, that member of the top-level
/// object is left out (the checksum's own field).
std::string canonical(const Value& v, std::string_view skip_top_level_key = {});

/// Shortest round-trip decimal form of a finite double (std::to_chars; "-0" for negative zero).
std::string formatNumber(double v);

}  // namespace tras::runtime::json
