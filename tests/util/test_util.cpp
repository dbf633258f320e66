// The small helpers of src/util: the one slug rule (existing run ids unchanged), printf into a
// string of any length, whole-file reads that name the file, time stamps in their formats.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "util/file.hpp"
#include "util/format.hpp"
#include "util/names.hpp"
#include "util/time.hpp"

namespace fs = std::filesystem;
using namespace tras;

TEST(Slug, KeepsLettersDigitsDotsAndDashesLowerCased) {
  EXPECT_EQ(util::slug("CCPIDC (PSO)"), "ccpidc_pso");
  EXPECT_EQ(util::slug("DILQRC paper, q_i = 25"), "dilqrc_paper_q_i_25");
  EXPECT_EQ(util::slug("pso-v2.1"), "pso-v2.1");
  EXPECT_EQ(util::slug("  a   b  "), "a_b");
  // Run ids and folders written before (slug + "_seed" N) are slugs already: unchanged.
  for (const char* id : {"pso_seed1", "nlopt-cobyla_seed3", "paper_step", "dilqrc_paper_pso",
                         "20260101-120000", "x.y-z"})
    EXPECT_EQ(util::slug(id), id) << id;
}

TEST(Slug, NeverADotNameAndFallsBackWhenNothingIsLeft) {
  EXPECT_EQ(util::slug(".."), "run");
  EXPECT_EQ(util::slug("."), "run");
  EXPECT_EQ(util::slug("../../x"), "x");
  EXPECT_EQ(util::slug(".hidden"), "hidden");
  EXPECT_EQ(util::slug("", "controller"), "controller");
  EXPECT_EQ(util::slug("(*)", "x"), "x");
  for (const char* s : {"CCPIDC (PSO)", "../../x", "a..b", "_a_", "Ä b"})
    EXPECT_EQ(util::slug(util::slug(s)), util::slug(s)) << s;  // idempotent
}

TEST(Format, PrintfIntoAStringOfAnyLength) {
  EXPECT_EQ(util::format("%.2f", 3.14159), "3.14");
  EXPECT_EQ(util::format("%.*f", 3, 2.0), "2.000");
  EXPECT_EQ(util::format("%.17g", 0.1), "0.10000000000000001");
  EXPECT_EQ(util::format("%s|%d", "ab", 7), "ab|7");
  const std::string big(1000, 'x');
  EXPECT_EQ(util::format("<%s>", big.c_str()), "<" + big + ">");  // past the stack buffer
  EXPECT_EQ(util::format("%s", ""), "");
}

TEST(ReadFile, ReturnsTheBytesOrAnInputErrorNamingTheFile) {
  const fs::path p = fs::temp_directory_path() / ("tras_util_read_" + std::to_string(::getpid()));
  const std::string bytes("a\0b\r\nc", 6);
  std::ofstream(p, std::ios::binary) << bytes;
  EXPECT_EQ(util::readFile(p.string()), bytes);
  EXPECT_EQ(util::tryReadFile(p.string()).value(), bytes);
  fs::remove(p);
  EXPECT_FALSE(util::tryReadFile(p.string()).has_value());
  EXPECT_FALSE(util::tryReadFile(fs::temp_directory_path().string()).has_value());  // a folder
  try {
    util::readFile(p.string(), "cannot read the journal");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), p.string());
    EXPECT_EQ(std::string(e.what()), p.string() + ": cannot read the journal");
  }
}

TEST(TimeStamp, FormatsTheCurrentTime) {
  EXPECT_TRUE(std::regex_match(util::timestamp(), std::regex(R"(\d{8}-\d{6})")));
  EXPECT_TRUE(std::regex_match(util::isoUtc(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
  EXPECT_TRUE(std::regex_match(util::timeStamp("%Y-%m-%d %H:%M:%S UTC", util::Zone::Utc),
                               std::regex(R"(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d UTC)")));
  EXPECT_EQ(util::timeStamp("", util::Zone::Local), "");
}
