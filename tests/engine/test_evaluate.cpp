// The closed-loop engine end to end: the paper's controller on the paper's step scenario,
// trim offsets, delay, quantisation, noise determinism, and failure as a scored result.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "config/controller_file.hpp"
#include "config/scenario.hpp"
#include "engine/controller.hpp"
#include "engine/evaluate.hpp"

using namespace tras;

namespace {
const std::string kSrc = TRAS_SOURCE_DIR;

engine::Evaluation run(const std::string& scenario, const std::string& controller) {
  const auto s = config::loadScenario(kSrc + "/scenarios/" + scenario);
  const auto c = config::loadControllerFile(kSrc + "/scenarios/controllers/" + controller);
  return engine::evaluate(s, engine::buildController(c).controller);
}

std::string write(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}
}  // namespace

namespace {
// The paper's step on inteco: the run completes, both planes settle (5 % band) at the regression
// settling times of this simulation, without overshoot, and end on the references.
engine::Evaluation expectPaperStep(const std::string& controller, double st_h, double st_v) {
  const engine::Evaluation ev = run("paper_step.yaml", controller);
  EXPECT_FALSE(ev.failed) << ev.failure;
  EXPECT_EQ(ev.trace.t.size(), 3001u);
  EXPECT_TRUE(ev.horizontal.valid) << ev.horizontal.failure;
  EXPECT_TRUE(ev.vertical.valid) << ev.vertical.failure;
  EXPECT_TRUE(ev.horizontal.settled);
  EXPECT_TRUE(ev.vertical.settled);
  EXPECT_NEAR(ev.horizontal.settling_time, st_h, 0.05);
  EXPECT_NEAR(ev.vertical.settling_time, st_v, 0.05);
  EXPECT_LT(ev.horizontal.overshoot, 1.0);
  EXPECT_LT(ev.vertical.overshoot, 1.0);
  EXPECT_NEAR(ev.trace.y_seen.back()[0], 0.8, 0.01);
  EXPECT_NEAR(ev.trace.y_seen.back()[1], 0.3, 0.01);
  return ev;
}
}  // namespace

TEST(Evaluate, PaperDilqrcOnPaperStep) {
  // Regression values of this simulation (README "Closed loop"); the paper's are hardware.
  const engine::Evaluation ev = expectPaperStep("dilqrc_paper.yaml", 3.29, 2.40);
  EXPECT_NEAR(ev.horizontal.iae, 1.10, 0.02);
  EXPECT_NEAR(ev.vertical.iae, 0.58, 0.02);
}

TEST(Evaluate, CoupledDilqrcOnPaperStep) {
  // designs/inteco_coupled.yaml as shipped: faster than the decoupled paper design.
  expectPaperStep("dilqrc_coupled.yaml", 2.25, 1.98);
}

TEST(Evaluate, ControllerStepIsTheRuntimeStep) {
  // The engine's commands equal a fresh runtime controller driven with the traced measurements.
  const auto s = config::loadScenario(kSrc + "/scenarios/paper_step.yaml");
  const auto c = config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_paper.yaml");
  const engine::BuiltController bc = engine::buildController(c);
  const engine::Evaluation ev = engine::evaluate(s, bc.controller);
  auto ctrl = std::get<sim::DecoupledDilqrc<1, 1>>(bc.controller);
  for (std::size_t k = 0; k < ev.trace.t.size(); ++k) {
    const sim::Command cmd = ctrl.step(ev.trace.y_meas[k], ev.trace.r[k][0], ev.trace.r[k][1]);
    ASSERT_EQ(cmd.u_sat[0], ev.trace.u_sat[k][0]) << k;
    ASSERT_EQ(cmd.u_sat[1], ev.trace.u_sat[k][1]) << k;
  }
}

TEST(Evaluate, TrimOffsetsHoldTheHoverPoint) {
  // Designed at the inteco hover trim; starting there with the reference at the trim, the loop
  // must stay put: u = u0 (about 0.30 on the main rotor) from the first sample on.
  const std::string scn = write("tras_hover.yaml", R"(format: tras-scenario/1
name: hover
plant: {model: )" + kSrc + R"(/scenarios/models/inteco.yaml, integrator: dp5}
Ts: 0.01
duration: 5
initial_state: {alpha_h: 0, alpha_v: 0, w_h: -1054.2957, w_v: 1929.1329}
reference:
  horizontal: {type: constant, value: 0}
  vertical: {type: constant, value: 0}
)");
  const auto s = config::loadScenario(scn);
  const auto c =
      config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_inteco_hover.yaml");
  const engine::Evaluation ev = engine::evaluate(s, engine::buildController(c).controller);
  ASSERT_FALSE(ev.failed);
  EXPECT_NEAR(ev.trace.u_sat[0][1], 0.3048, 2e-3);
  EXPECT_NEAR(ev.trace.u_sat[0][0], -0.102, 2e-3);
  double worst = 0;
  for (const auto& y : ev.trace.y_seen) worst = std::max({worst, std::abs(y[0]), std::abs(y[1])});
  EXPECT_LT(worst, 1e-3);
}

TEST(Evaluate, DelayQuantisationAndNoiseDeterminism) {
  const std::string scn = write("tras_dq.yaml", R"(format: tras-scenario/1
name: dq
plant: {model: )" + kSrc + R"(/scenarios/models/inteco.yaml, integrator: rk4}
Ts: 0.01
duration: 3
reference:
  horizontal: {type: step, final: 0.2}
  vertical: {type: step, final: 0.1}
noise:
  horizontal: {kind: white, stddev: 0.01, seed: 3}
quantisation: {encoder_counts_per_turn: 4096}
delay_samples: 3
)");
  const auto s = config::loadScenario(scn);
  const auto c = config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_paper.yaml");
  const auto bc = engine::buildController(c);
  const engine::Evaluation a = engine::evaluate(s, bc.controller);
  const engine::Evaluation b = engine::evaluate(s, bc.controller);
  const double q = 2 * 3.14159265358979323846 / 4096;
  for (std::size_t k = 0; k < a.trace.t.size(); ++k) {
    ASSERT_EQ(a.trace.u_sat[k][0], b.trace.u_sat[k][0]);  // same seed, same run
    const double m = a.trace.y_meas[k][0] / q;
    ASSERT_NEAR(m, std::round(m), 1e-9);  // encoder counts
    if (k < 3) {
      EXPECT_EQ(a.trace.u_plant[k][0], 0.0);
    } else {
      EXPECT_EQ(a.trace.u_plant[k][0], a.trace.u_sat[k - 3][0]);
    }
  }
}

TEST(Evaluate, FailureIsAScoredResult) {
  // A destabilising PID (wrong sign) drives the beam into its stop: the run stops early,
  // flagged, with a finite penalty in [1000, 2000]; no NaN anywhere.
  const std::string ctl = write("tras_bad_pid.yaml", R"(format: tras-controller/1
controller: ccpidc
Ts: 0.01
pid:
  h_to_uh: {kp: -3, ki: -1, kd: 0}
  v_to_uv: {kp: -3, ki: -1, kd: 0}
)");
  const auto s = config::loadScenario(kSrc + "/scenarios/paper_step.yaml");
  const engine::Evaluation ev =
      engine::evaluate(s, engine::buildController(config::loadControllerFile(ctl)).controller);
  EXPECT_TRUE(ev.failed);
  EXPECT_NE(ev.failure.find("end stop"), std::string::npos) << ev.failure;
  EXPECT_GE(ev.penalty, engine::kFailurePenalty);
  EXPECT_LE(ev.penalty, 2 * engine::kFailurePenalty);
  EXPECT_TRUE(std::isfinite(ev.penalty));
  EXPECT_LT(ev.trace.t.size(), 3001u);
  EXPECT_TRUE(std::isfinite(ev.horizontal.iae));
  EXPECT_TRUE(std::isfinite(metrics::cost(ev.vertical)));
}

TEST(Evaluate, OverspeedIsAFailure) {
  const std::string scn = write("tras_overspeed.yaml", R"(format: tras-scenario/1
name: overspeed
plant: {model: )" + kSrc + R"(/scenarios/models/inteco.yaml}
Ts: 0.01
duration: 5
reference:
  horizontal: {type: step, final: 0.8}
  vertical: {type: step, final: 0.3}
failure: {max_rotor_rpm: 500}
)");
  const auto s = config::loadScenario(scn);
  const auto c = config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_paper.yaml");
  const engine::Evaluation ev = engine::evaluate(s, engine::buildController(c).controller);
  EXPECT_TRUE(ev.failed);
  EXPECT_NE(ev.failure.find("overspeed"), std::string::npos) << ev.failure;
  EXPECT_TRUE(std::isfinite(ev.penalty));
}

TEST(Evaluate, PaperControllerRunsOnPaperModelToo) {
  const std::string scn = write("tras_paper_model.yaml", R"(format: tras-scenario/1
name: paper-model-step
plant: {model: )" + kSrc + R"(/scenarios/models/paper.yaml, integrator: dp5}
Ts: 0.01
duration: 30
reference:
  horizontal: {type: step, final: 0.8}
  vertical: {type: step, final: 0.3}
)");
  const auto s = config::loadScenario(scn);
  const auto c = config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_paper.yaml");
  const engine::Evaluation ev = engine::evaluate(s, engine::buildController(c).controller);
  ASSERT_FALSE(ev.failed) << ev.failure;
  EXPECT_TRUE(ev.horizontal.settled);
  EXPECT_TRUE(ev.vertical.settled);
  EXPECT_NEAR(ev.trace.y_seen.back()[0], 0.8, 0.01);
  EXPECT_NEAR(ev.trace.y_seen.back()[1], 0.3, 0.01);
}

TEST(Evaluate, EveryShippedControllerRunsThePaperStep) {
  const auto s = config::loadScenario(kSrc + "/scenarios/paper_step.yaml");
  const engine::PreparedScenario p = engine::prepare(s, /*record_full=*/false);
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kSrc + "/scenarios/controllers")) {
    if (e.path().extension() != ".yaml") continue;
    const auto c = config::loadControllerFile(e.path().string());
    const engine::Evaluation ev = engine::evaluate(p, engine::buildController(c).controller);
    EXPECT_FALSE(ev.failed) << e.path() << ": " << ev.failure;
    EXPECT_NEAR(ev.trace.y_seen.back()[0], 0.8, 0.05) << e.path();
    EXPECT_NEAR(ev.trace.y_seen.back()[1], 0.3, 0.05) << e.path();
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(Evaluate, EveryShippedClosedLoopScenarioRuns) {
  const auto c = config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_paper.yaml");
  const auto bc = engine::buildController(c);
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kSrc + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const auto s = config::loadScenario(e.path().string());
    if (s.open_loop) continue;
    const engine::Evaluation ev = engine::evaluate(s, bc.controller, /*record_full=*/false);
    EXPECT_FALSE(ev.failed) << e.path() << ": " << ev.failure;
    EXPECT_TRUE(ev.horizontal.valid && ev.vertical.valid) << e.path();
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(Evaluate, CsvAndTableReferences) {
  const auto s = config::loadScenario(kSrc + "/scenarios/reference_types.yaml");
  const sim::ClosedLoopInputs in = engine::closedLoopInputs(s);
  EXPECT_NEAR(in.r_h[500], 0.5, 1e-12);        // t = 5 s: the CSV's breakpoint
  EXPECT_NEAR(in.r_h[1750], 0.1, 1e-12);       // t = 17.5 s: halfway from 0.5 to -0.3
  EXPECT_NEAR(in.r_v[200], 0.125, 1e-12);      // t = 2 s: halfway from 0 to 0.25
  EXPECT_NEAR(in.d_in[1220][1], 0.15, 1e-12);  // the input pulse at 12-12.5 s
  EXPECT_EQ(in.d_in[1260][1], 0.0);
}
