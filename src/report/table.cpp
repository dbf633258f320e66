#include "report/table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace tras::report {
namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r' || s[a] == '"')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r' || s[b - 1] == '"')) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t c = line.find(',', start);
    cells.push_back(
        trim(line.substr(start, c == std::string::npos ? std::string::npos : c - start)));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return cells;
}

}  // namespace

int Table::col(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> Table::numbers(const std::string& name) const {
  const int c = col(name);
  std::vector<double> v;
  if (c < 0) return v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(parseNumber(r[c]));
  return v;
}

std::vector<std::string> Table::strings(const std::string& name) const {
  const int c = col(name);
  std::vector<std::string> v;
  if (c < 0) return v;
  for (const auto& r : rows) v.push_back(r[c]);
  return v;
}

double parseNumber(const std::string& s) {
  const std::string t = trim(s);
  if (t.empty()) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0') return std::numeric_limits<double>::quiet_NaN();
  return v;
}

std::optional<Table> readTable(const std::string& file, std::string* error) {
  std::ifstream f(file);
  if (!f) {
    if (error) *error = file + ": cannot be read";
    return std::nullopt;
  }
  Table t;
  t.file = file;
  std::string line;
  while (std::getline(f, line)) {
    if (trim(line).empty() || line[0] == '#') continue;
    if (t.header.empty()) {
      t.header = split(line);
      continue;
    }
    auto cells = split(line);
    cells.resize(t.header.size());
    t.rows.push_back(std::move(cells));
  }
  if (t.header.empty()) {
    if (error) *error = file + ": empty (no header row)";
    return std::nullopt;
  }
  return t;
}

}  // namespace tras::report
