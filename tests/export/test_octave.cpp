// The exported .m and .mat load in GNU Octave and define every documented variable (gain and
// design section) with the exact values (.mat: bitwise; .m: ≤ 1e-15 relative, in fact bitwise); and
// the C header compiles (C and C++) and holds the same values. Skipped with a message when
// octave-cli / a compiler is absent (.ci/run installs octave, so CI runs it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "export/formats.hpp"
#include "tests/export/export_test_util.hpp"

namespace {

using tras::exporter::Variable;

bool have(const char* cmd) {
  return std::system((std::string("command -v ") + cmd + " >/dev/null 2>&1").c_str()) == 0;
}

/// name -> (class, rows, cols, row-major values or text) as printed by the dump scripts.
struct Dumped {
  std::string cls;
  int rows = 0, cols = 0;
  std::vector<double> values;
  std::string text;
};

std::map<std::string, Dumped> parseDump(const std::string& path) {
  std::map<std::string, Dumped> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string name;
    Dumped d;
    ls >> name >> d.cls >> d.rows >> d.cols;
    if (d.cls == "char") {
      std::getline(ls, d.text);
      if (!d.text.empty() && d.text[0] == ' ') d.text.erase(0, 1);
    } else {
      std::string tok;
      while (ls >> tok) d.values.push_back(std::strtod(tok.c_str(), nullptr));
    }
    out[name] = d;
  }
  return out;
}

/// Octave statements printing one variable `v` named `n` as "n class rows cols values...".
const char* kDumpFunction =
    "function dumpvar(fid, n, v)\n"
    "  fprintf(fid, '%s %s %d %d', n, class(v), rows(v), columns(v));\n"
    "  if ischar(v)\n    fprintf(fid, ' %s', v);\n"
    "  else\n    w = v.'; fprintf(fid, ' %.17g', w(:));\n  end\n"
    "  fprintf(fid, '\\n');\n"
    "end\n";

void compare(const std::vector<Variable>& expected, const std::map<std::string, Dumped>& got,
             double rel_tol, const std::string& what) {
  ASSERT_EQ(got.size(), expected.size()) << what << ": number of variables";
  for (const Variable& v : expected) {
    SCOPED_TRACE(what + " " + v.name);
    const auto it = got.find(v.name);
    ASSERT_NE(it, got.end()) << "missing";
    const Dumped& d = it->second;
    if (v.is_text) {
      EXPECT_EQ(d.cls, "char");
      EXPECT_EQ(d.text, v.text);
      continue;
    }
    EXPECT_EQ(d.cls, "double");
    ASSERT_EQ(d.rows, v.rows);
    ASSERT_EQ(d.cols, v.cols);
    ASSERT_EQ(d.values.size(), v.values.size());
    for (std::size_t i = 0; i < v.values.size(); ++i) {
      if (rel_tol == 0)
        EXPECT_EQ(d.values[i], v.values[i]) << "entry " << i;
      else
        EXPECT_LE(std::abs(d.values[i] - v.values[i]), rel_tol * std::abs(v.values[i]))
            << "entry " << i;
    }
  }
}

class Octave : public ::testing::TestWithParam<const char*> {};

TEST_P(Octave, MatAndMScriptDefineTheDocumentedVariablesExactly) {
  if (!have("octave-cli")) GTEST_SKIP() << "octave-cli not found: .m/.mat loading not checked";
  const std::string name = GetParam();
  const auto gs = tras::test::gainSetOf(name, /*force=*/true);
  const auto dir = tras::test::tempDir("gains_octave");
  tras::test::writeFile(dir / "g.m", tras::exporter::toMScript(gs));
  tras::exporter::writeMat(gs, (dir / "g.mat").string());
  const std::string checksum =
      tras::exporter::toDocument(gs).find("checksum")->find("value")->string;
  // Gain and design variables (the .m and .mat hold both).
  const std::vector<Variable> vars = tras::exporter::fileVariables(gs, checksum);
  std::ostringstream names;
  for (const Variable& v : vars) names << "'" << v.name << "', ";
  std::ostringstream script;
  script << "1;\n" << kDumpFunction;
  script << "S = load('" << (dir / "g.mat").string() << "');\n"
         << "fid = fopen('" << (dir / "mat.txt").string() << "', 'w');\n"
         << "f = fieldnames(S);\nfor i = 1:numel(f)\n  dumpvar(fid, f{i}, S.(f{i}));\nend\n"
         << "fclose(fid);\n"
         << "clear S f i fid;\n"
         << "source('" << (dir / "g.m").string() << "');\n"
         << "fid = fopen('" << (dir / "m.txt").string() << "', 'w');\n"
         << "names = {" << names.str() << "};\n"
         << "for i = 1:numel(names)\n  dumpvar(fid, names{i}, eval(names{i}));\nend\n"
         << "fclose(fid);\n";
  tras::test::writeFile(dir / "dump.m", script.str());
  const std::string cmd =
      "cd '" + dir.string() + "' && octave-cli --no-gui --quiet dump.m >octave.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << tras::test::readFile(dir / "octave.log");
  compare(vars, parseDump((dir / "mat.txt").string()), 0.0, ".mat");
  compare(vars, parseDump((dir / "m.txt").string()), 1e-15, ".m");
  // And in fact the .m values are exact too.
  compare(vars, parseDump((dir / "m.txt").string()), 0.0, ".m exact");
  std::filesystem::remove_all(dir);
}

TEST_P(Octave, CHeaderCompilesAsCAndCxxWithTheSameValues) {
  if (!have("c++") || !have("cc")) GTEST_SKIP() << "no C/C++ compiler: header not compiled";
  const std::string name = GetParam();
  const auto gs = tras::test::gainSetOf(name, /*force=*/true);
  const auto dir = tras::test::tempDir("gains_header");
  tras::test::writeFile(dir / "gains.h", tras::exporter::toCHeader(gs));
  const std::string checksum =
      tras::exporter::toDocument(gs).find("checksum")->find("value")->string;
  const std::vector<Variable> vars = tras::exporter::variables(gs.gains, checksum);
  // A program printing every variable as the Octave dump does.
  std::ostringstream prog;
  prog << "#include <stdio.h>\n#include \"gains.h\"\nint main(void) {\n";
  for (const Variable& v : vars) {
    if (v.is_text) {
      prog << "  printf(\"" << v.name << " char 1 %d %s\\n\", (int)(sizeof tras_" << v.name
           << " - 1), tras_" << v.name << ");\n";
    } else if (v.rows == 1 && v.cols == 1) {
      prog << "  printf(\"" << v.name << " double 1 1 %.17g\\n\", tras_" << v.name << ");\n";
    } else {
      prog << "  printf(\"" << v.name << " double " << v.rows << " " << v.cols << "\");\n"
           << "  for (int i = 0; i < " << v.rows << "; ++i) for (int j = 0; j < " << v.cols
           << "; ++j) printf(\" %.17g\", tras_" << v.name << "[i][j]);\n  printf(\"\\n\");\n";
    }
  }
  prog << "  return 0;\n}\n";
  tras::test::writeFile(dir / "p.c", prog.str());
  tras::test::writeFile(dir / "p.cpp", prog.str());
  const std::string d = dir.string();
  ASSERT_EQ(
      std::system(("cd '" + d +
                   "' && cc -std=c99 -Wall -Wextra -Werror -o pc p.c >cc.log 2>&1 && ./pc >c.txt")
                      .c_str()),
      0)
      << tras::test::readFile(dir / "cc.log");
  ASSERT_EQ(std::system(("cd '" + d +
                         "' && c++ -std=c++17 -Wall -Wextra -Werror -o pcxx p.cpp >cxx.log 2>&1 && "
                         "./pcxx >cxx.txt")
                            .c_str()),
            0)
      << tras::test::readFile(dir / "cxx.log");
  compare(vars, parseDump((dir / "c.txt").string()), 0.0, "C header (C)");
  compare(vars, parseDump((dir / "cxx.txt").string()), 0.0, "C header (C++)");
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Controllers, Octave,
                         ::testing::Values("dilqrc_paper", "dilqrc_inteco_hover", "dilqrc_coupled",
                                           "ccpidc_manual"));

}  // namespace
