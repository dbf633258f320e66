// The gain-file loader refuses every defective file with the field and the reason, and applies
// nothing: corrupt JSON, wrong schema version, checksum mismatch, NaN gains, wrong dimensions,
// sample-time mismatch (one test each), plus limits, ranges and a partial-failure check.
#include <gtest/gtest.h>

#include <string>

#include "export/formats.hpp"
#include "runtime/gain_file.hpp"
#include "tests/export/export_test_util.hpp"
#include "util/error.hpp"

namespace {

using tras::runtime::LoadOptions;
using tras::runtime::parseGainFile;
namespace json = tras::runtime::json;

class GainFileRefusal : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    text_ = new std::string(tras::exporter::toJson(tras::test::gainSetOf("dilqrc_paper")));
  }
  static void TearDownTestSuite() { delete text_; }
  static const std::string& text() { return *text_; }

  /// Replaces the first occurrence of `from` (must exist) by `to`.
  static std::string replaced(std::string t, const std::string& from, const std::string& to) {
    const auto p = t.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) t.replace(p, from.size(), to);
    return t;
  }
  /// Re-signs a modified file (as a careless tool would), so only the content check can refuse.
  static std::string resigned(std::string t) {
    const auto r = json::parse(t);
    EXPECT_TRUE(r.ok) << r.error;
    const std::string old = r.value.find("checksum")->find("value")->string;
    return replaced(t, old, tras::runtime::gainChecksum(r.value));
  }
  static std::string firstK(const std::string& t) {
    const auto r = json::parse(t);
    const json::Value& k = r.value.find("blocks")->array[0].find("K")->find("value")->array[0];
    return json::formatNumber(k.array[0].number);
  }
  static inline std::string* text_ = nullptr;
};

TEST_F(GainFileRefusal, TheExportedFileLoadsAndMatchesTheEngineGains) {
  const auto r = parseGainFile(text(), LoadOptions{0.01});
  ASSERT_TRUE(r.status.ok) << r.status.message();
  EXPECT_EQ(r.file.blocks.size(), 2u);
  const auto s = tras::test::gainSetOf("dilqrc_paper");
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_EQ(r.file.blocks[b].K, s.gains.blocks[b].K);  // bitwise
    EXPECT_EQ(r.file.blocks[b].F, s.gains.blocks[b].F);
    EXPECT_EQ(r.file.blocks[b].Gy, s.gains.blocks[b].Gy);
  }
}

TEST_F(GainFileRefusal, CorruptJson) {
  const std::string t = text().substr(0, text().size() / 2);
  const auto r = parseGainFile(t);
  ASSERT_FALSE(r.status.ok);
  EXPECT_NE(r.status.reason.find("not valid JSON"), std::string::npos) << r.status.message();
  EXPECT_NE(r.status.reason.find("line"), std::string::npos);
}

TEST_F(GainFileRefusal, WrongSchemaVersion) {
  const auto r = parseGainFile(replaced(text(), "\"schema_version\": 1", "\"schema_version\": 2"));
  ASSERT_FALSE(r.status.ok);
  EXPECT_EQ(r.status.field, "schema_version");
  EXPECT_NE(r.status.reason.find("got 2"), std::string::npos) << r.status.message();
}

TEST_F(GainFileRefusal, ChecksumMismatch) {
  const std::string k = firstK(text());
  const auto r = parseGainFile(replaced(text(), k, "1" + k));  // K_h(1) x ~10, not re-signed
  ASSERT_FALSE(r.status.ok);
  EXPECT_EQ(r.status.field, "checksum.value");
  EXPECT_NE(r.status.reason.find("mismatch"), std::string::npos);
  // Layout does not matter (canonical form): re-indenting keeps the checksum valid.
  EXPECT_TRUE(parseGainFile(replaced(text(), "{\n  \"format\"", "{ \"format\"")).status.ok);
}

TEST_F(GainFileRefusal, NanGains) {
  const std::string k = firstK(text());
  // A NaN token is not JSON; null (what some writers emit for NaN) is not a number; 1e999 is
  // not a finite double. Re-signed where possible so that the value check itself refuses.
  const auto a = parseGainFile(replaced(text(), k, "NaN"));
  ASSERT_FALSE(a.status.ok);
  EXPECT_NE(a.status.reason.find("not valid JSON"), std::string::npos);
  const auto b = parseGainFile(resigned(replaced(text(), k, "null")));
  ASSERT_FALSE(b.status.ok);
  EXPECT_EQ(b.status.field, "blocks[0].K.value[0][0]");
  EXPECT_EQ(b.status.reason, "expected a finite number");
  const auto c = parseGainFile(replaced(text(), k, "1e999"));
  ASSERT_FALSE(c.status.ok);
  EXPECT_NE(c.status.reason.find("out of the range of a double"), std::string::npos);
}

TEST_F(GainFileRefusal, WrongDimensions) {
  const std::string k = firstK(text());
  const auto a = parseGainFile(resigned(replaced(text(), k + ",", "")));  // K row of 2
  ASSERT_FALSE(a.status.ok);
  EXPECT_EQ(a.status.field, "blocks[0].K.value[0]");
  EXPECT_NE(a.status.reason.find("1x3"), std::string::npos) << a.status.message();
  const auto b = parseGainFile(resigned(replaced(text(), "\"nx\": 3", "\"nx\": 2")));
  ASSERT_FALSE(b.status.ok);
  EXPECT_EQ(b.status.field, "blocks[0].states");
  // Typed extraction refuses a size mismatch and leaves the target alone.
  const auto ok = parseGainFile(text());
  ASSERT_TRUE(ok.status.ok);
  tras::runtime::DecoupledDilqrcGains<2, 2> target;
  target.h.Kb = 42.0;
  const auto st = tras::runtime::extract(ok.file, target);
  EXPECT_FALSE(st.ok);
  EXPECT_EQ(st.field, "blocks[0] (horizontal)");
  EXPECT_EQ(target.h.Kb, 42.0);
}

TEST_F(GainFileRefusal, SampleTimeMismatch) {
  // The rig runs at 20 ms: a 10 ms file is refused.
  const auto a = parseGainFile(text(), LoadOptions{0.02});
  ASSERT_FALSE(a.status.ok);
  EXPECT_EQ(a.status.field, "Ts");
  // Inside the file: one block at another sample time.
  const std::string t =
      replaced(text(), "\"Ts\": {\n        \"value\": 0.01", "\"Ts\": {\n        \"value\": 0.02");
  const auto b = parseGainFile(resigned(t));
  ASSERT_FALSE(b.status.ok);
  EXPECT_EQ(b.status.field, "blocks[0].Ts");
  EXPECT_NE(b.status.reason.find("differs"), std::string::npos);
}

TEST_F(GainFileRefusal, LimitsAndRanges) {
  // u_max above the normalised +-1 range, and u_min >= u_max.
  const std::string umax = "\"u_max\": {\n        \"value\": [1]";
  const auto a =
      parseGainFile(resigned(replaced(text(), umax, "\"u_max\": {\n        \"value\": [1.5]")));
  ASSERT_FALSE(a.status.ok);
  EXPECT_EQ(a.status.field, "blocks[0].u_max.value[0]");
  const auto b =
      parseGainFile(resigned(replaced(text(), umax, "\"u_max\": {\n        \"value\": [-1]")));
  ASSERT_FALSE(b.status.ok);
  EXPECT_EQ(b.status.field, "blocks[0].u_min");
  const auto c = parseGainFile(resigned(
      replaced(text(), "\"Kb\": {\n        \"value\": 1", "\"Kb\": {\n        \"value\": -1")));
  ASSERT_FALSE(c.status.ok);
  EXPECT_EQ(c.status.field, "blocks[0].Kb.value");
}

TEST_F(GainFileRefusal, NothingIsAppliedWhenALaterBlockFails) {
  // The horizontal block is fine, the vertical one is not: the target keeps its old gains.
  const auto dir = tras::test::tempDir("gains_partial");
  const std::string t = text();
  const auto vpos = t.find("\"name\": \"vertical\"");
  ASSERT_NE(vpos, std::string::npos);
  std::string bad = t;
  const auto kb = bad.find("\"Kb\": {\n        \"value\": 1", vpos);
  ASSERT_NE(kb, std::string::npos);
  const std::string kbText = "\"Kb\": {\n        \"value\": 1";
  bad.replace(kb, kbText.size(), "\"Kb\": {\n        \"value\": -5");
  tras::test::writeFile(dir / "bad.json", resigned(bad));
  tras::runtime::DecoupledDilqrcGains<1, 1> target;
  target.h.Kb = 7.0;
  target.v.Kb = 8.0;
  const auto st = tras::runtime::loadInto((dir / "bad.json").string(), target);
  ASSERT_FALSE(st.ok);
  EXPECT_NE(st.field.find("blocks[1].Kb"), std::string::npos) << st.message();
  EXPECT_EQ(target.h.Kb, 7.0);
  EXPECT_EQ(target.v.Kb, 8.0);
  tras::test::writeFile(dir / "good.json", t);
  ASSERT_TRUE(tras::runtime::loadInto((dir / "good.json").string(), target).ok);
  EXPECT_EQ(target.h.Kb, 1.0);
  std::filesystem::remove_all(dir);
}

// A re-signed file whose stored analysis is malformed — a loop without a name, or a loop that is
// not an object — is refused by the loader, naming the field (tras verify crashed on both).
TEST_F(GainFileRefusal, MalformedStoredAnalysisLoops) {
  const std::string& t = text();
  const auto loops = t.find("\"loops\"");
  ASSERT_NE(loops, std::string::npos);
  std::string no_name = t;
  const auto name = no_name.find("\"name\"", loops);
  ASSERT_NE(name, std::string::npos);
  no_name.replace(name, 6, "\"nome\"");
  auto r = parseGainFile(resigned(no_name));
  ASSERT_FALSE(r.status.ok);
  EXPECT_EQ(r.status.field, "analysis.loops[0].name") << r.status.message();
  EXPECT_NE(r.status.reason.find("non-empty string"), std::string::npos) << r.status.message();
  // The first loop object replaced by a number.
  const auto open = t.find('{', t.find('[', loops));
  std::size_t close = open;
  for (int depth = 0; close < t.size(); ++close) {
    depth += t[close] == '{' ? 1 : t[close] == '}' ? -1 : 0;
    if (depth == 0) break;
  }
  ASSERT_LT(close, t.size());
  std::string number = t;
  number.replace(open, close - open + 1, "42");
  r = parseGainFile(resigned(number));
  ASSERT_FALSE(r.status.ok);
  EXPECT_EQ(r.status.field, "analysis.loops[0]") << r.status.message();
  EXPECT_NE(r.status.reason.find("expected an object"), std::string::npos) << r.status.message();
  // loops itself not an array.
  std::string scalar = t;
  const auto arr = scalar.find('[', loops);
  scalar.replace(loops, arr - loops, "\"loops\": 7, \"was_loops\": ");
  r = parseGainFile(resigned(scalar));
  ASSERT_FALSE(r.status.ok);
  EXPECT_EQ(r.status.field, "analysis.loops") << r.status.message();
}

TEST_F(GainFileRefusal, UnsafeGainsAreRefusedUnlessForced) {
  tras::exporter::ExportOptions o;
  o.thresholds.min_gain_margin_db = 60;  // no design has 60 dB
  const auto cf = tras::config::loadControllerFile(tras::test::controllerPath("dilqrc_paper"));
  EXPECT_THROW(tras::exporter::fromControllerFile(cf, o), tras::InputError);
  o.force = true;
  const auto s = tras::exporter::fromControllerFile(cf, o);
  EXPECT_FALSE(s.safety_passed);
  EXPECT_EQ(s.violations.size(), 2u);  // both planes
  const auto r = parseGainFile(tras::exporter::toJson(s));
  ASSERT_TRUE(r.status.ok) << r.status.message();
  EXPECT_TRUE(r.file.forced);  // recorded
}

}  // namespace

namespace {

TEST(CcpidcSafety, CheckedOnTheHoverLinearisationWhenAModelIsGiven) {
  tras::exporter::ExportOptions o;
  const auto cf = tras::config::loadControllerFile(tras::test::controllerPath("ccpidc_manual"));
  // No design model: refused unless forced.
  EXPECT_THROW(tras::exporter::fromControllerFile(cf, o), tras::InputError);
  o.ccpidc_model = std::string(TRAS_SOURCE_DIR) + "/scenarios/models/inteco.yaml";
  const auto s = tras::exporter::fromControllerFile(cf, o);
  ASSERT_EQ(s.analysis.size(), 1u);
  EXPECT_EQ(s.analysis[0].eig_sampled.size(), 14u);
  EXPECT_LT(s.analysis[0].spectral_radius, 1.0);
  EXPECT_GT(s.analysis[0].spectral_radius, 0.9);  // slow integral modes at Ts = 10 ms
  EXPECT_TRUE(s.safety_passed);
  // A destabilising proportional gain is caught.
  auto bad = cf;
  bad.ccpidc.v_to_uv.kp = -5.0;
  EXPECT_THROW(tras::exporter::fromControllerFile(bad, o), tras::InputError);
}

}  // namespace

namespace {

// The CCPIDC loop matrix used by the safety check is what the runtime step executes: propagate
// a small plant with runtime::Ccpidc and with the matrix, for both derivative conventions.
TEST(CcpidcSafety, LoopMatrixMatchesTheRuntimeStep) {
  Eigen::MatrixXd Ad(3, 3), Bd(3, 2), C(2, 3);
  Ad << 0.98, 0.05, 0.0, -0.1, 0.95, 0.02, 0.0, 0.01, 0.9;
  Bd << 0.01, 0.0, 0.02, 0.005, 0.0, 0.03;
  C << 1, 0, 0, 0, 0, 1;
  for (auto on : {tras::runtime::DerivativeOn::Error, tras::runtime::DerivativeOn::Measurement}) {
    auto g = tras::config::loadControllerFile(tras::test::controllerPath("ccpidc_manual")).ccpidc;
    g.derivative_on = on;
    g.u0 = {0, 0};
    g.u_min = {-1e9, -1e9};
    g.u_max = {1e9, 1e9};  // unsaturated
    g.h_to_uv = {0.2, 0.1, 0.3, 0.02};
    const Eigen::MatrixXd M = tras::exporter::ccpidcClosedLoop(g, Ad, Bd, C);
    tras::runtime::Ccpidc c(g);
    ASSERT_TRUE(c.valid());
    Eigen::VectorXd x(3), z = Eigen::VectorXd::Zero(11);
    x << 0.1, -0.2, 0.05;
    z.head(3) = x;
    double worst = 0;
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector2d y = C * x;
      const auto o = c.step({y[0], y[1]}, {0.0, 0.0});
      x = Ad * x + Bd * Eigen::Vector2d(o.u[0], o.u[1]);
      z = M * z;
      worst = std::max(worst, (x - z.head(3)).cwiseAbs().maxCoeff());
      worst = std::max(worst, std::abs(c.integrator()[0] - z[3]));
    }
    EXPECT_LT(worst, 1e-12);
  }
}

}  // namespace

namespace {
class GainFileContent : public GainFileRefusal {};
}  // namespace

// A re-signed file whose content says the exporter refused it, or whose observer or stored
// sampled closed loop is unstable, is refused (the checksum is no authority on content).
TEST_F(GainFileContent, RefusedVerdictUnstableObserverOrLoop) {
  const auto a = parseGainFile(resigned(replaced(text(), "\"passed\": true", "\"passed\": false")));
  ASSERT_FALSE(a.status.ok);
  EXPECT_EQ(a.status.field, "safety.passed");

  // F of the first block: its first entry made 5 (eigenvalue far outside the unit circle).
  const auto r = json::parse(text());
  const json::Value& f00 = r.value.find("blocks")->array[0].find("F")->find("value")->array[0];
  const std::string f = json::formatNumber(f00.array[0].number);
  const std::string key = "\"F\"";
  std::string t = text();
  const auto at = t.find(f, t.find(key));
  ASSERT_NE(at, std::string::npos);
  t.replace(at, f.size(), "5");
  const auto b = parseGainFile(resigned(t));
  ASSERT_FALSE(b.status.ok);
  EXPECT_EQ(b.status.field, "blocks[0].F");
  EXPECT_NE(b.status.reason.find("unstable"), std::string::npos);
  LoadOptions accept;
  accept.accept_unstable = true;  // explicit opt-in of the rig integrator only
  EXPECT_TRUE(parseGainFile(resigned(t), accept).status.ok);

  // A stored sampled eigenvalue moved onto the unit circle.
  const json::Value& z =
      r.value.find("analysis")->find("loops")->array[0].find("eigenvalues_sampled")->array[0];
  const std::string re = json::formatNumber(z.array[0].number);
  const auto c = parseGainFile(resigned(replaced(text(), "[" + re + ",", "[1.0,")));
  ASSERT_FALSE(c.status.ok);
  EXPECT_EQ(c.status.field, "analysis.loops[0].eigenvalues_sampled");

  // The untouched file loads: the estimate tells the slow observer (0.25x) from 1.
  EXPECT_TRUE(parseGainFile(text()).status.ok);
}
