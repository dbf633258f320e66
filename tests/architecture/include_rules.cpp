#include "tests/architecture/include_rules.hpp"

#include <fstream>
#include <regex>
#include <sstream>

namespace tras::architecture {
namespace fs = std::filesystem;
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t`");
  const auto b = s.find_last_not_of(" \t`");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string c;
  std::getline(ss, c, '|');  // before the first bar
  while (std::getline(ss, c, '|')) out.push_back(trim(c));
  if (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

/// "src/engine" or "tuners/" → "engine" / "tuners".
std::string roomName(std::string cell) {
  cell = trim(cell);
  if (cell.rfind("src/", 0) == 0) cell = cell.substr(4);
  while (!cell.empty() && cell.back() == '/') cell.pop_back();
  return cell;
}

}  // namespace

Rules parseRules(const std::string& md) {
  Rules r;
  std::stringstream ss(md);
  std::string line;
  bool in_section = false;
  while (std::getline(ss, line)) {
    if (line.rfind("## ", 0) == 0) {
      in_section = line.rfind("## Rooms", 0) == 0;
      continue;
    }
    if (!in_section || line.empty() || line[0] != '|') continue;
    const std::vector<std::string> c = cells(line);
    if (c.size() < 3 || c[0] == "room" || c[0].find("---") != std::string::npos) continue;
    const std::string room = roomName(c[0]);
    std::set<std::string>& allowed = r.may_include[room];
    std::stringstream deps(c[2]);
    std::string d;
    while (std::getline(deps, d, ',')) {
      d = trim(d);
      if (d == "—" || d == "-" || d.empty()) continue;
      if (d == "yaml/json") {
        r.file_format_rooms.insert(room);
        continue;
      }
      allowed.insert(roomName(d));
    }
  }
  return r;
}

std::vector<Violation> check(const fs::path& root, const Rules& rules) {
  std::vector<Violation> out;
  const std::regex inc(R"(^\s*#\s*include\s*[<"]([^">]+)[">])");
  const std::regex third_party(R"(^(yaml-cpp/|nlohmann/))");
  for (const char* top : {"src", "tuners"}) {
    if (!fs::exists(root / top)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      if (!e.is_regular_file()) continue;
      const std::string ext = e.path().extension().string();
      if (ext != ".hpp" && ext != ".cpp" && ext != ".h") continue;
      const fs::path rel = fs::relative(e.path(), root);
      auto it = rel.begin();
      std::string room = it->string();
      if (room == "src") room = (++it)->string();
      if (it == rel.end() || std::next(it) == rel.end()) continue;  // files directly in src/
      const std::string file = rel.generic_string();
      const auto rule = rules.may_include.find(room);
      if (rule == rules.may_include.end()) {
        out.push_back({file, 0, "room '" + room + "' is not in docs/architecture.md"});
        continue;
      }
      std::ifstream in(e.path());
      std::string line;
      int n = 0;
      while (std::getline(in, line)) {
        ++n;
        std::smatch m;
        if (!std::regex_search(line, m, inc)) continue;
        const std::string target = m[1];
        if (std::regex_search(target, third_party)) {
          if (ext == ".hpp" && !rules.file_format_rooms.count(room))
            out.push_back({file, n,
                           "a public header of '" + room + "' includes " + target +
                               " (only file-format rooms may)"});
          continue;
        }
        const auto slash = target.find('/');
        if (slash == std::string::npos) continue;
        const std::string to = target.substr(0, slash);
        if (to == room || !rules.may_include.count(to)) continue;  // own room or not a room
        if (!rule->second.count(to))
          out.push_back({file, n, "'" + room + "' may not include '" + to + "' (" + target + ")"});
      }
    }
  }
  return out;
}

}  // namespace tras::architecture
