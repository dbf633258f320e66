// The closed-loop run allocates only its up-front reservations: the same count for a short
// and a long run, i.e. nothing per step (controller step, plant step, trace writes).
#include <gtest/gtest.h>

#include "config/controller_file.hpp"
#include "config/scenario.hpp"
#include "engine/controller.hpp"
#include "engine/evaluate.hpp"
#include "tests/util/counting_new.hpp"

using namespace tras;

namespace {
long allocationsFor(const engine::AnyController& c, const config::Scenario& s, std::size_t n) {
  sim::ClosedLoopInputs in = engine::closedLoopInputs(s);
  in.r_h.resize(n), in.r_v.resize(n), in.d_in.resize(n), in.d_out.resize(n), in.noise.resize(n);
  const sim::ClosedLoopOptions opt = engine::closedLoopOptions(s);
  const auto& m = std::get<model::IntecoModel<double>>(s.model.model);
  return std::visit(
      [&](const auto& c0) {
        auto ctrl = c0;
        sim::FixedStepper<model::IntecoModel<double>> st(m, sim::Method::Dp5, 1);
        const long a0 = test::allocations();
        const auto tr = sim::runClosedLoop(m, st, ctrl, in, opt, model::State<double>::Zero());
        const long a = test::allocations() - a0;
        EXPECT_EQ(tr.t.size(), n);
        return a;
      },
      c);
}
}  // namespace

TEST(ClosedLoopAllocations, NoneGrowWithRunLength) {
  const auto s = config::loadScenario(TRAS_SOURCE_DIR "/scenarios/paper_step.yaml");
  for (const char* f : {"dilqrc_paper.yaml", "ccpidc_manual.yaml"}) {
    const auto c =
        config::loadControllerFile(std::string(TRAS_SOURCE_DIR) + "/scenarios/controllers/" + f);
    const engine::BuiltController bc = engine::buildController(c);
    const long a100 = allocationsFor(bc.controller, s, 100);
    const long a3000 = allocationsFor(bc.controller, s, 3000);
    EXPECT_EQ(a100, a3000) << f;
    EXPECT_LE(a3000, 16) << f;  // the trace's reservations and the delay line
  }
}
