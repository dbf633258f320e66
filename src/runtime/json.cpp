#include "runtime/json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>
#include <unordered_set>

namespace tras::runtime::json {
namespace {

constexpr int kMaxDepth = 64;

class Parser {
 public:
  explicit Parser(std::string_view t) : t_(t) {}

  ParseResult run() {
    ParseResult r;
    skipWs();
    if (!value(r.value, 0)) return fail(r);
    skipWs();
    if (p_ != t_.size()) {
      err_ = "unexpected text after the JSON value";
      return fail(r);
    }
    r.ok = true;
    return r;
  }

 private:
  ParseResult& fail(ParseResult& r) {
    r.ok = false;
    r.value = Value{};
    r.offset = p_;
    r.line = 1 + static_cast<int>(std::count(t_.begin(), t_.begin() + static_cast<long>(p_), '\n'));
    r.error = err_;
    return r;
  }
  bool bad(const char* why) {
    err_ = why;
    return false;
  }
  void skipWs() {
    while (p_ < t_.size() && (t_[p_] == ' ' || t_[p_] == '\t' || t_[p_] == '\n' || t_[p_] == '\r'))
      ++p_;
  }
  bool literal(std::string_view word) {
    if (t_.substr(p_, word.size()) != word) return bad("invalid literal");
    p_ += word.size();
    return true;
  }

  bool value(Value& v, int depth) {
    if (depth > kMaxDepth) return bad("nesting deeper than 64 levels");
    if (p_ >= t_.size()) return bad("unexpected end of text, expected a value");
    const char c = t_[p_];
    switch (c) {
      case '{':
        return object(v, depth);
      case '[':
        return array(v, depth);
      case '"':
        v.type = Value::Type::String;
        return string(v.string);
      case 't':
        v.type = Value::Type::Bool, v.boolean = true;
        return literal("true");
      case 'f':
        v.type = Value::Type::Bool, v.boolean = false;
        return literal("false");
      case 'n':
        v.type = Value::Type::Null;
        return literal("null");
      default:
        if (c == '-' || (c >= '0' && c <= '9')) return number(v);
        return bad("unexpected character, expected a value");
    }
  }

  bool object(Value& v, int depth) {
    v.type = Value::Type::Object;
    ++p_;
    skipWs();
    if (p_ < t_.size() && t_[p_] == '}') {
      ++p_;
      return true;
    }
    std::unordered_set<std::string> seen;  // duplicate check in O(1) per key (init-time code)
    for (;;) {
      skipWs();
      if (p_ >= t_.size() || t_[p_] != '"') return bad("expected a string key");
      std::string key;
      if (!string(key)) return false;
      if (!seen.insert(key).second) return bad("duplicate object key");
      skipWs();
      if (p_ >= t_.size() || t_[p_] != ':') return bad("expected ':' after the key");
      ++p_;
      skipWs();
      Value member;
      if (!value(member, depth + 1)) return false;
      v.object.emplace_back(std::move(key), std::move(member));
      skipWs();
      if (p_ < t_.size() && t_[p_] == ',') {
        ++p_;
        continue;
      }
      if (p_ < t_.size() && t_[p_] == '}') {
        ++p_;
        return true;
      }
      return bad("expected ',' or '}' in an object");
    }
  }

  bool array(Value& v, int depth) {
    v.type = Value::Type::Array;
    ++p_;
    skipWs();
    if (p_ < t_.size() && t_[p_] == ']') {
      ++p_;
      return true;
    }
    for (;;) {
      skipWs();
      Value item;
      if (!value(item, depth + 1)) return false;
      v.array.push_back(std::move(item));
      skipWs();
      if (p_ < t_.size() && t_[p_] == ',') {
        ++p_;
        continue;
      }
      if (p_ < t_.size() && t_[p_] == ']') {
        ++p_;
        return true;
      }
      return bad("expected ',' or ']' in an array");
    }
  }

  static int hex(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }
  bool hex4(unsigned& out) {
    if (p_ + 4 > t_.size()) return bad("truncated \\u escape");
    out = 0;
    for (int i = 0; i < 4; ++i) {
      const int h = hex(t_[p_ + static_cast<std::size_t>(i)]);
      if (h < 0) return bad("invalid \\u escape");
      out = out * 16 + static_cast<unsigned>(h);
    }
    p_ += 4;
    return true;
  }
  static void utf8(std::string& s, unsigned cp) {
    if (cp < 0x80) {
      s.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      s.push_back(static_cast<char>(0xC0 | (cp >> 6)));
      s.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      s.push_back(static_cast<char>(0xE0 | (cp >> 12)));
      s.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      s.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      s.push_back(static_cast<char>(0xF0 | (cp >> 18)));
      s.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      s.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      s.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }

  bool string(std::string& s) {
    ++p_;  // opening quote
    for (;;) {
      if (p_ >= t_.size()) return bad("unterminated string");
      const auto c = static_cast<unsigned char>(t_[p_]);
      if (c == '"') {
        ++p_;
        return true;
      }
      if (c < 0x20) return bad("control character in a string");
      if (c != '\\') {
        s.push_back(static_cast<char>(c));
        ++p_;
        continue;
      }
      ++p_;
      if (p_ >= t_.size()) return bad("unterminated escape");
      const char e = t_[p_++];
      switch (e) {
        case '"':
          s.push_back('"');
          break;
        case '\\':
          s.push_back('\\');
          break;
        case '/':
          s.push_back('/');
          break;
        case 'b':
          s.push_back('\b');
          break;
        case 'f':
          s.push_back('\f');
          break;
        case 'n':
          s.push_back('\n');
          break;
        case 'r':
          s.push_back('\r');
          break;
        case 't':
          s.push_back('\t');
          break;
        case 'u': {
          unsigned cp = 0;
          if (!hex4(cp)) return false;
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            unsigned lo = 0;
            if (t_.substr(p_, 2) != "\\u") return bad("unpaired surrogate in \\u escape");
            p_ += 2;
            if (!hex4(lo)) return false;
            if (lo < 0xDC00 || lo > 0xDFFF) return bad("unpaired surrogate in \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
            return bad("unpaired surrogate in \\u escape");
          }
          utf8(s, cp);
          break;
        }
        default:
          return bad("invalid escape in a string");
      }
    }
  }

  bool number(Value& v) {
    const std::size_t start = p_;
    if (t_[p_] == '-') ++p_;
    if (p_ >= t_.size()) return bad("invalid number");
    if (t_[p_] == '0') {
      ++p_;
    } else if (t_[p_] >= '1' && t_[p_] <= '9') {
      while (p_ < t_.size() && t_[p_] >= '0' && t_[p_] <= '9') ++p_;
    } else {
      return bad("invalid number");
    }
    if (p_ < t_.size() && t_[p_] == '.') {
      ++p_;
      if (p_ >= t_.size() || t_[p_] < '0' || t_[p_] > '9') return bad("invalid number");
      while (p_ < t_.size() && t_[p_] >= '0' && t_[p_] <= '9') ++p_;
    }
    if (p_ < t_.size() && (t_[p_] == 'e' || t_[p_] == 'E')) {
      ++p_;
      if (p_ < t_.size() && (t_[p_] == '+' || t_[p_] == '-')) ++p_;
      if (p_ >= t_.size() || t_[p_] < '0' || t_[p_] > '9') return bad("invalid number");
      while (p_ < t_.size() && t_[p_] >= '0' && t_[p_] <= '9') ++p_;
    }
    if (p_ < t_.size() && t_[p_] >= '0' && t_[p_] <= '9') return bad("leading zero in a number");
    double d = 0.0;
    const char* first = t_.data() + start;
    const char* last = t_.data() + p_;
    const auto res = std::from_chars(first, last, d);  // locale-independent, correctly rounded
    if (res.ec != std::errc() || res.ptr != last || !std::isfinite(d)) {
      p_ = start;
      return bad("number out of the range of a double");
    }
    v.type = Value::Type::Number;
    v.number = d;
    return true;
  }

  std::string_view t_;
  std::size_t p_ = 0;
  std::string err_;
};

void canonicalString(std::string& out, const std::string& s) {
  static constexpr char kHex[] = "0123456789abcdef";
  out.push_back('"');
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          out += "\\u00";
          out.push_back(kHex[c >> 4]);
          out.push_back(kHex[c & 15]);
        } else {
          out.push_back(ch);
        }
    }
  }
  out.push_back('"');
}

void canonicalValue(std::string& out, const Value& v, std::string_view skip) {
  switch (v.type) {
    case Value::Type::Null:
      out += "null";
      break;
    case Value::Type::Bool:
      out += v.boolean ? "true" : "false";
      break;
    case Value::Type::Number:
      out += formatNumber(v.number);
      break;
    case Value::Type::String:
      canonicalString(out, v.string);
      break;
    case Value::Type::Array:
      out.push_back('[');
      for (std::size_t i = 0; i < v.array.size(); ++i) {
        if (i) out.push_back(',');
        canonicalValue(out, v.array[i], {});
      }
      out.push_back(']');
      break;
    case Value::Type::Object: {
      std::vector<const std::pair<std::string, Value>*> members;
      for (const auto& m : v.object)
        if (skip.empty() || m.first != skip) members.push_back(&m);
      std::sort(members.begin(), members.end(),
                [](const auto* a, const auto* b) { return a->first < b->first; });
      out.push_back('{');
      for (std::size_t i = 0; i < members.size(); ++i) {
        if (i) out.push_back(',');
        canonicalString(out, members[i]->first);
        out.push_back(':');
        canonicalValue(out, members[i]->second, {});
      }
      out.push_back('}');
      break;
    }
  }
}

}  // namespace

const Value* Value::find(std::string_view key) const {
  if (type != Type::Object) return nullptr;
  for (const auto& m : object)
    if (m.first == key) return &m.second;
  return nullptr;
}

ParseResult parse(std::string_view text) {
  return Parser(text).run();
}

std::string canonical(const Value& v, std::string_view skip_top_level_key) {
  std::string out;
  canonicalValue(out, v, skip_top_level_key);
  return out;
}

std::string formatNumber(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace tras::runtime::json
