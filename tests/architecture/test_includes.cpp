// The rooms of docs/architecture.md and the arrows between them, kept by this test: every
// #include in src/ and tuners/ must follow an allowed arrow.
#include <gtest/gtest.h>

#include <set>

#include <unistd.h>
#include <fstream>
#include <sstream>

#include "tests/architecture/include_rules.hpp"

namespace fs = std::filesystem;
using namespace tras::architecture;

namespace {
const fs::path kSrc = TRAS_SOURCE_DIR;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string describe(const std::vector<Violation>& v) {
  std::string s;
  for (const auto& x : v) s += "\n  " + x.file + ":" + std::to_string(x.line) + ": " + x.what;
  return s;
}
}  // namespace

TEST(Architecture, RulesAreReadFromTheDocument) {
  const Rules r = parseRules(read(kSrc / "docs/architecture.md"));
  ASSERT_TRUE(r.may_include.count("runtime"));
  // The rig's code depends on nothing but itself: the C++ runtime on the C runtime's stability
  // check (one eigenvalue routine for both loaders), the C runtime on nothing.
  EXPECT_EQ(r.may_include.at("runtime"), std::set<std::string>{"runtime_c"});
  ASSERT_TRUE(r.may_include.count("runtime_c"));
  EXPECT_TRUE(r.may_include.at("runtime_c").empty());
  EXPECT_TRUE(r.may_include.at("tuners").empty());  // generic: no TRAS types
  EXPECT_TRUE(r.may_include.count("engine"));
  EXPECT_TRUE(r.may_include.at("engine").count("sim"));
  EXPECT_FALSE(r.may_include.at("engine").count("report"));
  EXPECT_TRUE(r.file_format_rooms.count("config"));
}

TEST(Architecture, EveryIncludeFollowsAnAllowedArrow) {
  const Rules r = parseRules(read(kSrc / "docs/architecture.md"));
  const std::vector<Violation> v = check(kSrc, r);
  EXPECT_TRUE(v.empty()) << v.size() << " forbidden includes:" << describe(v);
}

// The checker itself: a planted tree with one allowed and three forbidden includes.
TEST(Architecture, APlantedForbiddenIncludeIsFound) {
  const fs::path root = fs::temp_directory_path() / ("tras_arch_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "src/runtime");
  fs::create_directories(root / "src/engine");
  fs::create_directories(root / "src/attic");
  std::ofstream(root / "src/runtime/step.hpp") << "#include \"engine/campaign.hpp\"\n";
  std::ofstream(root / "src/engine/a.hpp")
      << "#include \"runtime/step.hpp\"\n#include <nlohmann/json.hpp>\n";
  std::ofstream(root / "src/engine/a.cpp") << "#include <nlohmann/json.hpp>\n";  // .cpp: fine
  std::ofstream(root / "src/attic/old.cpp") << "\n";
  const Rules r = parseRules(
      "## Rooms\n| room | job | may include |\n|---|---|---|\n| `src/runtime` | step | — |\n"
      "| `src/engine` | runs | runtime |\n## Next\n| `src/attic` | x | engine |\n");
  const std::vector<Violation> v = check(root, r);
  ASSERT_EQ(v.size(), 3u) << describe(v);
  std::string all = describe(v);
  EXPECT_NE(all.find("src/runtime/step.hpp:1: 'runtime' may not include 'engine'"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("src/engine/a.hpp:2: a public header of 'engine' includes nlohmann/json.hpp"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("room 'attic' is not in docs/architecture.md"), std::string::npos) << all;
  fs::remove_all(root);
}
