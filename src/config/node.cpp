#include "config/node.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "util/error.hpp"
#include "util/file.hpp"

namespace tras::config {

Node::Node(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

Node Node::loadFile(const std::string& file) {
  return loadString(util::readFile(file, "cannot open file"), file);
}

namespace {

int lineOf(const YAML::Node& n) {
  return n.Mark().line + 1;
}

/// Every mapping key must be a plain scalar, and appear once: yaml-cpp keeps both entries of a
/// repeated key and `node[key]` silently returns one of them. `budget` bounds the walk (aliases
/// can make a small file a huge tree).
void checkKeys(const YAML::Node& n, const std::string& file, const std::string& path,
               std::size_t& budget) {
  if (budget == 0)
    throw InputError(file, path.empty() ? "<top level>" : path,
                     "more than 1000000 YAML nodes (aliases expanding?)");
  --budget;
  if (n.IsSequence()) {
    std::size_t i = 0;
    for (const auto& item : n)
      checkKeys(item, file, path + "[" + std::to_string(i++) + "]", budget);
    return;
  }
  if (!n.IsMap()) return;
  std::unordered_map<std::string, int> seen;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) {
      YAML::Emitter e;
      e << YAML::Flow << kv.first;
      throw InputError(file, path.empty() ? "<top level>" : path,
                       std::string("expected a plain key name, got the complex key '") + e.c_str() +
                           "' (line " + std::to_string(lineOf(kv.first)) + ")");
    }
    const std::string k = kv.first.Scalar();
    const std::string p = path.empty() ? k : path + "." + k;
    const auto [it, fresh] = seen.emplace(k, lineOf(kv.first));
    if (!fresh)
      throw InputError(file, p,
                       "duplicate key (" + file + ":" + std::to_string(it->second) + " and " +
                           file + ":" + std::to_string(lineOf(kv.first)) + "); give it once");
    checkKeys(kv.second, file, p, budget);
  }
}

}  // namespace

Node Node::loadString(const std::string& text, const std::string& file) {
  try {
    YAML::Node n = YAML::Load(text);
    if (!n.IsMap()) throw InputError(file, "", "expected a YAML mapping at the top level");
    std::size_t budget = 1000000;
    checkKeys(n, file, "", budget);
    return Node(n, file, "");
  } catch (const YAML::Exception& e) {
    throw InputError(file, "",
                     "invalid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
}

int Node::line() const {
  const YAML::Mark m = node_.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

std::string Node::describe() const {
  const int l = line();
  return l > 0 ? " (line " + std::to_string(l) + ")" : std::string();
}

void Node::fail(const std::string& expected) const {
  throw InputError(file_, path_.empty() ? "<top level>" : path_, expected + describe());
}

bool Node::has(const std::string& key) const {
  return node_.IsMap() && node_[key];
}

Node Node::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a mapping containing '" + key + "'");
  const YAML::Node c = node_[key];
  const std::string p = path_.empty() ? key : path_ + "." + key;
  if (!c) throw InputError(file_, p, "missing required key" + describe());
  return Node(c, file_, p);
}

std::optional<Node> Node::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

void Node::allowOnly(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a mapping");
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    for (const char* a : allowed) ok = ok || k == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      const std::string p = path_.empty() ? k : path_ + "." + k;
      const int l = kv.first.Mark().line + 1;
      throw InputError(file_, p,
                       "unknown key (allowed here: " + list + ") (line " + std::to_string(l) + ")");
    }
  }
}

namespace {
/// What each tras-*/1 format holds, for "this is a ... file" messages.
std::string formatKind(const std::string& f) {
  static const std::pair<const char*, const char*> kKinds[] = {
      {"tras-model/1", "a plant model file"},
      {"tras-scenario/1", "a scenario file"},
      {"tras-design/1", "a controller design file"},
      {"tras-controller/1", "a controller file"},
      {"tras-campaign/1", "a tuning campaign file"},
      {"tras-identify/1", "an identification config"},
      {"tras-paper-tables/1", "the paper's tables"}};
  for (const auto& [name, kind] : kKinds)
    if (f == name) return kind;
  return "";
}
}  // namespace

void Node::expectFormat(const std::string& expected) const {
  const std::string want = "'" + expected + "' (" + formatKind(expected) + ")";
  if (!node_.IsMap()) fail("expected a YAML mapping with format: " + want);
  if (!has("format")) {
    // A tras-run/1 directory or an unrelated YAML file: say what the file would have to be.
    throw InputError(file_, "format", "missing: expected format: " + want);
  }
  const Node f = (*this)["format"];
  if (!f.isScalar()) f.fail("expected " + want);
  const std::string got = f.node_.Scalar();
  if (got == expected) return;
  const std::string kind = formatKind(got);
  f.fail("expected " + want + "; this is " +
         (kind.empty() ? "a '" + got + "' file" : kind + " ('" + got + "')"));
}

Node Node::at(std::size_t i) const {
  if (!node_.IsSequence()) fail("expected a sequence");
  return Node(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

double Node::number() const {
  if (!node_.IsScalar()) fail("expected a number");
  const std::string s = node_.Scalar();
  const char* b = s.c_str();
  char* e = nullptr;
  const double v = std::strtod(b, &e);
  const bool special = s == ".nan" || s == ".NaN" || s == ".NAN" || s == ".inf" || s == "-.inf" ||
                       s == "+.inf" || s == ".Inf" || s == "-.Inf";
  if (special || (e != b && *e == '\0' && !std::isfinite(v)))
    fail("expected a finite number, got '" + s + "'");
  if (e == b || *e != '\0') fail("expected a number, got '" + s + "'");
  return v;
}

int Node::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > 1e9) fail("expected an integer, got " + node_.Scalar());
  return static_cast<int>(v);
}

bool Node::boolean() const {
  if (!node_.IsScalar()) fail("expected true or false");
  const std::string s = node_.Scalar();
  if (s == "true") return true;
  if (s == "false") return false;
  fail("expected true or false, got '" + s + "'");
}

std::string Node::string() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::vector<double> Node::numbers() const {
  if (!node_.IsSequence()) fail("expected a sequence of numbers");
  std::vector<double> v;
  v.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) v.push_back(at(i).number());
  return v;
}

std::string Node::choice(std::initializer_list<const char*> words) const {
  const std::string s = string();
  std::string list;
  for (const char* w : words) {
    if (s == w) return s;
    list += (list.empty() ? "" : ", ") + std::string(w);
  }
  fail("expected one of " + list + ", got '" + s + "'");
}

double Node::quantity(const std::string& unit) const {
  if (!isMap()) fail("expected {value: <number>, unit: " + unit + "}");
  allowOnly({"value", "unit", "note"});
  const std::string u = (*this)["unit"].string();
  if (u != unit) (*this)["unit"].fail("expected unit '" + unit + "', got '" + u + "'");
  return (*this)["value"].number();
}

std::pair<double, double> Node::range(const std::string& unit) const {
  if (!isMap()) fail("expected {value: [<lo>, <hi>], unit: " + unit + "}");
  allowOnly({"value", "unit", "note"});
  const std::string u = (*this)["unit"].string();
  if (u != unit) (*this)["unit"].fail("expected unit '" + unit + "', got '" + u + "'");
  const Node v = (*this)["value"];
  const std::vector<double> r = v.numbers();
  if (r.size() != 2) v.fail("expected two numbers [lo, hi]");
  if (!(r[0] < r[1])) v.fail("expected lo < hi");
  return {r[0], r[1]};
}

std::string resolvePath(const std::string& file, const std::string& relative) {
  std::filesystem::path p(relative);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

}  // namespace tras::config
