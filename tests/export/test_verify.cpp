// `verify` accepts every exported format and rejects tampered copies: JSON by its checksum, the
// .m/.mat/.h by their variables checksum, and a re-signed derived file by the JSON next to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "export/formats.hpp"
#include "tests/export/export_test_util.hpp"

namespace {

namespace fs = std::filesystem;
using tras::exporter::verify;

struct Exported {
  fs::path dir;
  tras::exporter::GainSet gs;
};

Exported exportAll(const std::string& name) {
  Exported e{tras::test::tempDir("gains_verify"), tras::test::gainSetOf(name, true)};
  tras::test::writeFile(e.dir / "g.json", tras::exporter::toJson(e.gs));
  tras::test::writeFile(e.dir / "g.m", tras::exporter::toMScript(e.gs));
  tras::test::writeFile(e.dir / "g.h", tras::exporter::toCHeader(e.gs));
  tras::exporter::writeMat(e.gs, (e.dir / "g.mat").string());
  return e;
}

std::string kText(const tras::exporter::GainSet& gs) {
  return tras::runtime::json::formatNumber(gs.gains.blocks[0].K[0]);
}

// A multi-line description stays inside the comment header of the .m and .h files.
TEST(Verify, MultiLineDescriptionStaysInTheCommentHeader) {
  Exported e{tras::test::tempDir("gains_verify_ml"), tras::test::gainSetOf("dilqrc_paper", true)};
  e.gs.gains.description = "first line\nsecond line\r\nthird";
  tras::test::writeFile(e.dir / "g.json", tras::exporter::toJson(e.gs));
  tras::test::writeFile(e.dir / "g.m", tras::exporter::toMScript(e.gs));
  tras::test::writeFile(e.dir / "g.h", tras::exporter::toCHeader(e.gs));
  for (const char* ext : {"m", "h"}) {
    const auto v = verify((e.dir / (std::string("g.") + ext)).string(), 0.01);
    EXPECT_TRUE(v.ok) << ext << ": " << v.error;
  }
  const std::string m = tras::exporter::toMScript(e.gs);
  EXPECT_NE(m.find("\n% second line"), std::string::npos);
  EXPECT_NE(m.find("\n% third"), std::string::npos);
}

TEST(Verify, AcceptsAllFourFormats) {
  const Exported e = exportAll("dilqrc_paper");
  for (const char* ext : {"json", "m", "h", "mat"}) {
    const auto v = verify((e.dir / (std::string("g.") + ext)).string(), 0.01);
    EXPECT_TRUE(v.ok) << ext << ": " << v.error;
    EXPECT_EQ(v.format, ext);
    if (std::string(ext) != "json")
      EXPECT_NE(v.summary.find("identical to"), std::string::npos) << v.summary;
    else
      EXPECT_NE(v.summary.find("horizontal"), std::string::npos) << v.summary;
  }
  // The variables read back from each derived format equal the in-memory ones exactly (the .m
  // and .mat also hold the design section).
  const std::string cs = tras::exporter::toDocument(e.gs).find("checksum")->find("value")->string;
  for (const char* ext : {"m", "h", "mat"}) {
    const auto ref = std::string(ext) == "h" ? tras::exporter::variables(e.gs.gains, cs)
                                             : tras::exporter::fileVariables(e.gs, cs);
    const auto got = tras::exporter::readVariables((e.dir / (std::string("g.") + ext)).string());
    ASSERT_EQ(got.size(), ref.size()) << ext;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      EXPECT_EQ(got[i].name, ref[i].name) << ext;
      EXPECT_EQ(got[i].values, ref[i].values) << ext << " " << ref[i].name;
      EXPECT_EQ(got[i].text, ref[i].text) << ext << " " << ref[i].name;
    }
  }
  fs::remove_all(e.dir);
}

TEST(Verify, RejectsTamperedTextCopies) {
  const Exported e = exportAll("dilqrc_paper");
  const std::string k = kText(e.gs);
  for (const char* ext : {"json", "m", "h"}) {
    const fs::path p = e.dir / (std::string("g.") + ext);
    std::string t = tras::test::readFile(p);
    const auto pos = t.find(k);
    ASSERT_NE(pos, std::string::npos) << ext;
    t.replace(pos, k.size(), "1" + k);  // K_h(1) x ~10
    const fs::path q = e.dir / (std::string("tampered.") + ext);
    tras::test::writeFile(q, t);
    const auto v = verify(q.string());
    EXPECT_FALSE(v.ok) << ext;
    EXPECT_NE(v.error.find("mismatch"), std::string::npos) << ext << ": " << v.error;
  }
  // A derived file edited and re-signed consistently is still caught by the JSON next to it.
  auto vars = tras::exporter::readVariables((e.dir / "g.m").string());
  // The gain variables only (up to variables_sha256; the design section after it is not needed).
  vars.erase(std::find_if(vars.begin(), vars.end(),
                          [](const auto& x) { return x.name == "variables_sha256"; }) +
                 1,
             vars.end());
  ASSERT_EQ(vars.back().name, "variables_sha256");
  vars[5].values[0] *= 1.01;  // K_h(1)
  ASSERT_EQ(vars[5].name, "K_h");
  const std::string newsum = tras::exporter::variablesChecksum(vars);
  std::string t = tras::test::readFile(e.dir / "g.m");
  t.replace(t.find(k), k.size(), tras::runtime::json::formatNumber(vars[5].values[0]));
  const std::string oldsum = vars.back().text;
  t.replace(t.find(oldsum), oldsum.size(), newsum);
  tras::test::writeFile(e.dir / "g.m", t);
  const auto v = verify((e.dir / "g.m").string());
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("differs from the gain file"), std::string::npos) << v.error;
  fs::remove_all(e.dir);
}

TEST(Verify, RejectsTamperedMatFile) {
  const Exported e = exportAll("dilqrc_paper");
  std::string bytes = tras::test::readFile(e.dir / "g.mat");
  const double k = e.gs.gains.blocks[0].K[0];
  char pattern[8];
  std::memcpy(pattern, &k, 8);
  const auto pos = bytes.find(std::string(pattern, 8));
  ASSERT_NE(pos, std::string::npos);
  bytes[pos] = static_cast<char>(bytes[pos] ^ 1);  // one ulp-level bit of K_h(1)
  tras::test::writeFile(e.dir / "tampered.mat", bytes);
  const auto v = verify((e.dir / "tampered.mat").string());
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("variables_sha256: mismatch"), std::string::npos) << v.error;
  // Sample time mismatch against the rig's.
  EXPECT_FALSE(verify((e.dir / "g.mat").string(), 0.02).ok);
  EXPECT_FALSE(verify((e.dir / "g.json").string(), 0.02).ok);
  fs::remove_all(e.dir);
}

// The design section (after variables_sha256) has its own checksum, the .m's code section must be
// the exporter's, and no variable may be defined twice (the later one would win in MATLAB).
TEST(Verify, RejectsTamperedDesignAndCodeSections) {
  const Exported e = exportAll("dilqrc_inteco_hover");
  const std::string m = tras::test::readFile(e.dir / "g.m");
  auto tamper = [&](std::string t, const std::string& name) {
    const fs::path q = e.dir / (name + ".m");
    tras::test::writeFile(q, t);
    return verify(q.string());
  };
  // A design value (first entry of Q_h).
  std::string t = m;
  const auto q = t.find("\nQ_h = [");
  ASSERT_NE(q, std::string::npos);
  const auto digit = t.find_first_of("123456789", q + 8);
  t[digit] = t[digit] == '9' ? '8' : static_cast<char>(t[digit] + 1);
  auto v = tamper(t, "design");
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("design_sha256: mismatch"), std::string::npos) << v.error;
  // A line appended to the code section, even a comment.
  v = tamper(m + "K_h = [0, 0, 0];\n", "code");
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("code section"), std::string::npos) << v.error;
  v = tamper(m.substr(0, m.find("%% ---- tras-kit code")), "nocode");
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("code section"), std::string::npos) << v.error;
  // A gain redefined in the design section, re-signed: caught as a double definition.
  auto vars = tras::exporter::readVariables((e.dir / "g.m").string());
  ASSERT_EQ(vars.back().name, "design_sha256");
  tras::exporter::Variable k = vars[5];
  ASSERT_EQ(k.name, "K_h");
  k.values[0] *= 2;
  vars.insert(vars.end() - 1, k);
  const auto vs = std::find_if(vars.begin(), vars.end(),
                               [](const auto& x) { return x.name == "variables_sha256"; });
  const std::string dsum =
      tras::exporter::variablesChecksum(std::vector<tras::exporter::Variable>(vs + 1, vars.end()));
  t = m;
  const std::string old = vars.back().text;
  t.replace(t.find(old), old.size(), dsum);
  t.insert(t.find("design_sha256 = "), "K_h = [" + tras::runtime::json::formatNumber(k.values[0]) +
                                           ", " + tras::runtime::json::formatNumber(k.values[1]) +
                                           ", " + tras::runtime::json::formatNumber(k.values[2]) +
                                           "];\n");
  v = tamper(t, "twice");
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("K_h: defined twice"), std::string::npos) << v.error;
  // The untouched files pass, and the summary names the design section.
  for (const char* ext : {"m", "mat"}) {
    v = verify((e.dir / (std::string("g.") + ext)).string());
    EXPECT_TRUE(v.ok) << ext << ": " << v.error;
    EXPECT_NE(v.summary.find("design_sha256 ok"), std::string::npos) << v.summary;
  }
  fs::remove_all(e.dir);
}

}  // namespace
