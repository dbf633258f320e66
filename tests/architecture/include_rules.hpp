#pragma once
// Reads the rooms and their allowed arrows from docs/architecture.md (the table under
// "## Rooms": `| room | job | may include |`) and checks the #include lines of a source tree
// against them: an include "a/b.hpp" from room R is allowed when a == R or a is in R's list;
// third-party YAML/JSON headers only in the rooms marked for them.
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace tras::architecture {

struct Rules {
  std::map<std::string, std::set<std::string>> may_include;  ///< room → rooms it may include
  std::set<std::string> file_format_rooms;  ///< rooms whose headers may include yaml-cpp/nlohmann
};

/// Parses the rules from the Markdown text; an unreadable table gives empty rules.
Rules parseRules(const std::string& markdown);

struct Violation {
  std::string file;  ///< relative to the root
  int line = 0;
  std::string what;
};

/// Every forbidden include under root/src and root/tuners (room = first folder under src/, or
/// "tuners"); unknown rooms are violations too.
std::vector<Violation> check(const std::filesystem::path& root, const Rules& rules);

}  // namespace tras::architecture
