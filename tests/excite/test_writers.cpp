// The written files: the CSV holds the record exactly, the MAT file loads through config/mat_v5
// with the same series as the CSV (plain vectors and the structures with time), and the
// scenario loads and plays exactly the designed samples.
#include <gtest/gtest.h>

#include <filesystem>

#include "config/csv.hpp"
#include "config/mat_v5.hpp"
#include "config/scenario.hpp"
#include "excite/signals.hpp"
#include "excite/spec.hpp"
#include "excite/writers.hpp"
#include "sim/signal.hpp"

namespace fs = std::filesystem;
using namespace tras;

namespace {
const std::string kSrc = TRAS_SOURCE_DIR;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tras_excite_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(ExciteWriters, CsvMatAndScenarioCarryTheSameSamples) {
  for (const char* example : {"closed_loop_references", "open_loop_inputs"}) {
    const auto spec = excite::loadExcitationSpec(kSrc + "/scenarios/excite/" + example + ".yaml");
    const excite::Record r = excite::design(spec);
    const fs::path d = freshDir(example);
    excite::writeCsv(r, spec, (d / excite::kCsvFile).string());
    excite::writeMat(r, spec, (d / excite::kMatFile).string());
    excite::writeScenario(r, spec, (d / excite::kScenarioFile).string());

    const auto csv = config::readCsv((d / excite::kCsvFile).string());
    ASSERT_EQ(csv.header.size(), 3u);
    EXPECT_EQ(csv.column("t"), r.t);  // %.17g: exact
    for (std::size_t j = 0; j < 2; ++j) EXPECT_EQ(csv.column(spec.signals[j].name), r.x[j]);

    const auto mat = config::mat::MatV5File::open((d / excite::kMatFile).string());
    EXPECT_EQ(mat.variableList(), "t, " + spec.signals[0].name + ", " + spec.signals[1].name +
                                      ", excitation, excitation_" + spec.signals[0].name +
                                      ", excitation_" + spec.signals[1].name);
    EXPECT_EQ(mat.read("t").real, csv.column("t"));
    const auto all = mat.read(excite::kMatStruct);
    ASSERT_TRUE(all.isStruct());
    ASSERT_NE(all.field("time"), nullptr);
    EXPECT_EQ(all.field("time")->real, csv.column("t"));
    const auto* sig = all.field("signals");
    ASSERT_NE(sig, nullptr);
    const auto* values = sig->field("values");
    ASSERT_NE(values, nullptr);
    ASSERT_EQ(values->dims, (std::vector<std::size_t>{r.t.size(), 2}));
    EXPECT_EQ(sig->field("dimensions")->real, std::vector<double>{2});
    EXPECT_EQ(sig->field("label")->text, spec.signals[0].name + "," + spec.signals[1].name);
    for (std::size_t j = 0; j < 2; ++j) {
      const auto& col = csv.column(spec.signals[j].name);
      EXPECT_EQ(mat.read(spec.signals[j].name).real, col);
      EXPECT_TRUE(std::equal(col.begin(), col.end(), values->real.begin() + j * col.size()));
      const auto one = mat.read("excitation_" + spec.signals[j].name);
      EXPECT_EQ(one.field("signals")->field("values")->real, col);
    }

    // The scenario plays the designed samples on its own grid, exactly.
    const auto sc = config::loadScenario((d / excite::kScenarioFile).string());
    EXPECT_EQ(sc.open_loop, !spec.closed_loop);
    EXPECT_EQ(sc.steps() + 1, static_cast<int>(r.t.size()));
    const sim::Signal& a = sc.open_loop ? sc.u_h : sc.closed.r_h;
    const sim::Signal& b = sc.open_loop ? sc.u_v : sc.closed.r_v;
    EXPECT_EQ(sim::sample(a, sc.Ts, sc.steps() + 1), r.x[0]) << example;
    EXPECT_EQ(sim::sample(b, sc.Ts, sc.steps() + 1), r.x[1]) << example;
    if (!sc.open_loop) {
      EXPECT_EQ(sc.closed.delay_samples, 1);
      EXPECT_EQ(sc.closed.encoder_counts_per_turn, 4096);
    }
  }
}

TEST(ExciteWriters, ScenarioKeepsAnyDescriptionText) {
  const fs::path d = freshDir("description");
  const std::string text =
      "format: tras-excitation/1\nname: quote-test\ndescription: 'say \"hi\": a\\b # not a "
      "comment'\nloop: open\nTs: 0.01\nduration: 1\nsignals:\n  u_h: {kind: constant}\n"
      "  u_v: {kind: chirp, offset: 0.3, amplitude: 0.05, f0_hz: 0.5, f1_hz: 2}\n"
      "scenario:\n  plant: {model: " +
      kSrc + "/scenarios/models/inteco.yaml}\n";
  const auto spec = excite::loadExcitationString(text, (d / "spec.yaml").string());
  const auto r = excite::design(spec);
  excite::writeCsv(r, spec, (d / excite::kCsvFile).string());
  excite::writeScenario(r, spec, (d / excite::kScenarioFile).string());
  const auto sc = config::loadScenario((d / excite::kScenarioFile).string());
  EXPECT_EQ(sc.name, "quote-test");
  EXPECT_EQ(sc.description, "say \"hi\": a\\b # not a comment");
  EXPECT_EQ(sim::sample(sc.u_v, sc.Ts, sc.steps() + 1), r.x[1]);
}
