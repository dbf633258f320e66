// Excitation specs: the shipped examples load; a table of malformed specs, each refused with an
// InputError naming the file, the dotted key, the line and what was expected.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "excite/spec.hpp"
#include "util/error.hpp"

using namespace tras::excite;

namespace {
const std::string kSrc = TRAS_SOURCE_DIR;

std::string base(const std::string& u_h = "{kind: prbs, offset: 0, amplitude: 0.2, band: [0, 0.1]}",
                 const std::string& top = "") {
  return "format: tras-excitation/1\nname: b\nloop: open\nTs: 0.01\nduration: 10\n" + top +
         "signals:\n  u_h: " + u_h + "\n  u_v: {kind: constant, offset: 0.3}\n";
}
}  // namespace

TEST(ExcitationSpec, ShippedExamplesLoad) {
  const auto c = loadExcitationSpec(kSrc + "/scenarios/excite/closed_loop_references.yaml");
  EXPECT_TRUE(c.closed_loop);
  ASSERT_EQ(c.signals.size(), 2u);
  EXPECT_EQ(c.signals[0].name, "r_h");
  EXPECT_EQ(c.signals[0].kind, Kind::Multisine);
  EXPECT_EQ(c.signals[0].lines.front(), 2);  // 0.05 Hz on a 1/30 Hz grid: ceil(1.5) = 2
  EXPECT_EQ(c.signals[0].lines.back(), 30);  // 1 Hz
  EXPECT_EQ(c.signals[1].clock, 50);
  EXPECT_EQ(c.window, 6000);
  EXPECT_EQ(c.samples(), 300 + 6000 + 200 + 1);
  EXPECT_NE(c.scenario_yaml.find("/scenarios/models/inteco.yaml"), std::string::npos);
  const auto o = loadExcitationSpec(kSrc + "/scenarios/excite/open_loop_inputs.yaml");
  EXPECT_FALSE(o.closed_loop);
  EXPECT_EQ(o.signals[1].kind, Kind::Chirp);
  EXPECT_EQ(o.signals[1].sweep, Sweep::Log);
}

TEST(ExcitationSpec, BadInputTable) {
  struct Bad {
    std::string text, fragment;
  };
  const std::vector<Bad> cases = {
      {"format: tras-scenario/1\nname: x\n", "expected 'tras-excitation/1'"},
      {base() + "extra: 1\n", "extra"},
      {base() + "name: again\n", "duplicate key"},
      {base() + "? [a, b]\n: 1\n", "complex key"},
      {base("{kind: prbs, offset: 0, amplitude: 0.2, band: [0, 0.3]}"),
       "signals.u_h.band: expected 1/B to be a whole number of samples"},
      {base("{kind: prbs, offset: 0, amplitude: 0.2, band: [0.1, 0.5]}"), "expected [0, B]"},
      {base("{kind: prbs, offset: 0, amplitude: 0.2, levels: [0, 1]}"),
       "exactly one of `amplitude`"},
      {base("{kind: prbs, offset: 0, amplitude: 0.2, order: 31}"),
       "signals.u_h.order: expected a register length in [2, 30]"},
      {base("{kind: prbs, offset: 0, levels: [0.3, 0.1]}"),
       "signals.u_h.levels: expected [lo, hi] with lo < hi"},
      {base("{kind: prbs, offset: 0, amplitude: -0.2}"),
       "signals.u_h.amplitude: expected a value > 0"},
      {base("{kind: prbs, offset: 0.5, amplitude: 0.2, limits: [-0.2, 0.2]}"),
       "signals.u_h.offset: expected the offset within the limits"},
      {base("{kind: prbs, offset: 0, amplitude: 0.2, limits: [-2, 0.5]}"),
       "signals.u_h.limits: expected [lo, hi] with -1 <= lo < hi <= 1"},
      {base("{kind: prbs, offset: 0, amplitude: 0.2, rate_limit: 0}"),
       "signals.u_h.rate_limit: expected a value > 0"},
      {base("{kind: noise, offset: 0}"), "signals.u_h.kind"},
      {base("{kind: chirp, amplitude: 0.1, f0_hz: 0.1, f1_hz: 60}"),
       "signals.u_h.f1_hz: expected a frequency in [0, 50) Hz"},
      {base("{kind: chirp, amplitude: 0.1, f0_hz: 0, f1_hz: 2, sweep: log}"),
       "signals.u_h.f0_hz: expected a frequency in (0, 50) Hz"},
      {base("{kind: chirp, f0_hz: 0.1, f1_hz: 2}"), "signals.u_h.amplitude"},
      {base("{kind: multisine, amplitude: 0.1, band_hz: [0.1, 1], frequencies_hz: [0.1]}"),
       "exactly one of `band_hz"},
      {base("{kind: multisine, amplitude: 0.1, frequencies_hz: [0.1, 0.25]}"),
       "signals.u_h.frequencies_hz[1]: expected a line of the grid k * 0.1 Hz"},
      {base("{kind: multisine, amplitude: 0.1, band_hz: [0.01, 0.05]}"),
       "signals.u_h.band_hz: expected a band holding at least one line"},
      {base("{kind: multisine, amplitude: 0.1, band_hz: [0.1, 1], periods: 3}"),
       "signals.u_h.periods: expected a whole number >= 1 dividing the window of 1000 samples"},
      {base("{kind: constant, offset: 0, amplitude: 1}"), "amplitude"},
      {base("{kind: prbs, offset: 0, amplitude: 0.2}", "lead_in_s: 0.015\n"),
       "lead_in_s: expected a whole number of samples at Ts = 0.01 s"},
      {base("{kind: prbs, offset: 0, amplitude: 0.2}", "seed: -1\n"), "seed: expected an integer"},
      {"format: tras-excitation/1\nname: b\nloop: open\nTs: 0.01\nduration: 1e6\nsignals: {}\n",
       "duration: expected at most 10^7 samples"},
      {"format: tras-excitation/1\nname: b\nloop: sideways\nTs: 0.01\nduration: 1\nsignals: {}\n",
       "loop"},
      {"format: tras-excitation/1\nname: b\nloop: closed\nTs: 0.01\nduration: 1\nsignals:\n  u_h: "
       "{kind: constant}\n",
       "u_h"},
      {"format: tras-excitation/1\nname: b c\nloop: open\nTs: 0.01\nduration: 1\nsignals: {}\n",
       "name: expected a non-empty name without spaces"},
      {base() + "scenario: {plant: {model: m.yaml}, noise: {}}\n", "scenario.noise: unknown key"},
      {base() + "scenario: {initial_state: {}}\n", "scenario.plant"},
  };
  std::map<bool, int> count;
  for (const auto& c : cases) {
    try {
      (void)loadExcitationString(c.text, "bad.yaml");
      ADD_FAILURE() << "accepted:\n" << c.text;
    } catch (const tras::InputError& e) {
      const std::string m = e.what();
      const bool ok = m.find(c.fragment) != std::string::npos && m.rfind("bad.yaml", 0) == 0;
      EXPECT_TRUE(ok) << "message: " << m << "\nexpected fragment: " << c.fragment;
      ++count[ok];
    }
  }
  std::printf("excitation spec bad input: %d of %zu refused as expected\n", count[true],
              cases.size());
}

TEST(ExcitationSpec, ErrorsNameTheLine) {
  try {
    (void)loadExcitationString(base("{kind: prbs, offset: 0, amplitude: 0.2, order: 1}"),
                               "bad.yaml");
    FAIL();
  } catch (const tras::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 7"), std::string::npos) << e.what();
  }
}
