// Software in the loop: the rig runtime, built from the EXPORTED and re-loaded gain file (as the
// rig program does: runtime::loadInto, then the runtime step), driven in closed loop with the
// simulated plant, reproduces the engine's trace for the same controller file bitwise, for the
// decoupled, coupled and CCPIDC controllers on the paper's four closed-loop scenarios.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <variant>

#include "config/scenario.hpp"
#include "engine/evaluate.hpp"
#include "export/formats.hpp"
#include "runtime/gain_file.hpp"
#include "sim/closed_loop.hpp"
#include "sim/integrators.hpp"
#include "tests/export/export_test_util.hpp"
#include "tests/export/rig_loop.hpp"

namespace {

namespace rt = tras::runtime;
using tras::model::Output;
using tras::sim::Command;
using tras::sim::Estimates;

// The rig programs: load a gain file, then call the runtime step with the measurements.
template <int NYH, int NYV>
class RigDecoupled {
 public:
  explicit RigDecoupled(const std::string& path) {
    status = rt::loadInto(path, g_);
    h_ = rt::Dilqrc<3, 1, NYH>(g_.h);
    v_ = rt::Dilqrc<3, 1, NYV>(g_.v);
  }
  Command step(const Output<double>& y, double r_h, double r_v) {
    rt::Vec<NYH> yh{};
    rt::Vec<NYV> yv{};
    yh[0] = y[0];
    yv[0] = y[1];
    if constexpr (NYH == 2) yh[1] = y[2];
    if constexpr (NYV == 2) yv[1] = y[3];
    const auto oh = h_.step(yh, {r_h});
    const auto ov = v_.step(yv, {r_v});
    Command c;
    c.u << oh.u[0], ov.u[0];
    c.u_sat << oh.u_sat[0], ov.u_sat[0];
    return c;
  }
  Estimates estimates() const {
    Estimates e;
    for (int i = 0; i < 3; ++i)
      e.x_hat[i] = h_.x_hat_absolute()[i], e.x_hat[3 + i] = v_.x_hat_absolute()[i];
    e.x_a = {h_.x_a()[0], v_.x_a()[0]};
    return e;
  }
  rt::Status status;

 private:
  rt::DecoupledDilqrcGains<NYH, NYV> g_;
  rt::Dilqrc<3, 1, NYH> h_;
  rt::Dilqrc<3, 1, NYV> v_;
};

template <int NY>
class RigCoupled {
 public:
  explicit RigCoupled(const std::string& path) {
    status = rt::loadInto(path, g_);
    c_ = rt::Dilqrc<6, 2, NY>(g_);
  }
  Command step(const Output<double>& y, double r_h, double r_v) {
    rt::Vec<NY> ym{};
    for (int i = 0; i < NY; ++i) ym[static_cast<std::size_t>(i)] = y[i];
    const auto o = c_.step(ym, {r_h, r_v});
    Command c;
    c.u << o.u[0], o.u[1];
    c.u_sat << o.u_sat[0], o.u_sat[1];
    return c;
  }
  Estimates estimates() const {
    Estimates e;
    for (int i = 0; i < 6; ++i) e.x_hat[i] = c_.x_hat_absolute()[static_cast<std::size_t>(i)];
    e.x_a = {c_.x_a()[0], c_.x_a()[1]};
    return e;
  }
  rt::Status status;

 private:
  rt::DilqrcGains<6, 2, NY> g_;
  rt::Dilqrc<6, 2, NY> c_;
};

class RigCcpidc {
 public:
  explicit RigCcpidc(const std::string& path) {
    status = rt::loadInto(path, g_);
    c_ = rt::Ccpidc(g_);
  }
  Command step(const Output<double>& y, double r_h, double r_v) {
    const auto o = c_.step({y[0], y[1]}, {r_h, r_v});
    Command c;
    c.u << o.u[0], o.u[1];
    c.u_sat << o.u_sat[0], o.u_sat[1];
    return c;
  }
  Estimates estimates() const {
    Estimates e;
    e.x_a = c_.integrator();
    return e;
  }
  rt::Status status;

 private:
  rt::CcpidcGains g_;
  rt::Ccpidc c_;
};

/// Largest |difference| over every recorded signal; -1 if the lengths differ.
double maxDifference(const tras::sim::ClosedLoopTrace& a, const tras::sim::ClosedLoopTrace& b) {
  if (a.t.size() != b.t.size()) return -1;
  double d = 0;
  auto acc = [&](double x, double y) { d = std::max(d, std::abs(x - y)); };
  for (std::size_t k = 0; k < a.t.size(); ++k) {
    for (int j = 0; j < 2; ++j) {
      acc(a.u[k][j], b.u[k][j]);
      acc(a.u_sat[k][j], b.u_sat[k][j]);
      acc(a.u_plant[k][j], b.u_plant[k][j]);
      acc(a.y_seen[k][static_cast<std::size_t>(j)], b.y_seen[k][static_cast<std::size_t>(j)]);
      acc(a.est[k].x_a[static_cast<std::size_t>(j)], b.est[k].x_a[static_cast<std::size_t>(j)]);
    }
    for (int j = 0; j < 6; ++j) {
      acc(a.x[k][j], b.x[k][j]);
      acc(a.est[k].x_hat[static_cast<std::size_t>(j)], b.est[k].x_hat[static_cast<std::size_t>(j)]);
    }
  }
  return d;
}

struct Case {
  const char* controller;
};

class Sil : public ::testing::TestWithParam<const char*> {};

TEST_P(Sil, RuntimeFromLoadedFileReproducesEngineTraceBitwise) {
  const std::string name = GetParam();
  const auto dir = tras::test::tempDir("gains_sil");
  const auto cf = tras::config::loadControllerFile(tras::test::controllerPath(name));
  const tras::exporter::GainSet gs = tras::test::gainSetOf(name, /*force=*/true);
  const std::string path = (dir / (name + ".json")).string();
  tras::test::writeFile(path, tras::exporter::toJson(gs));
  const tras::engine::BuiltController engine = tras::engine::buildController(cf);
  for (const char* sc : {"paper_step", "paper_square", "paper_disturbance", "paper_noisy_sine"}) {
    SCOPED_TRACE(sc);
    const auto s =
        tras::config::loadScenario(std::string(TRAS_SOURCE_DIR) + "/scenarios/" + sc + ".yaml");
    ASSERT_EQ(s.Ts, gs.gains.Ts);
    const tras::engine::Evaluation ev = tras::engine::evaluate(s, engine.controller);
    tras::sim::ClosedLoopTrace rig;
    rt::Status st;
    const auto& b = gs.gains.blocks;
    if (gs.gains.controller == "ccpidc") {
      RigCcpidc c(path);
      st = c.status;
      rig = tras::test::runRig(s, c);
    } else if (gs.gains.structure == "coupled") {
      if (b[0].ny == 2) {
        RigCoupled<2> c(path);
        st = c.status, rig = tras::test::runRig(s, c);
      } else {
        RigCoupled<4> c(path);
        st = c.status, rig = tras::test::runRig(s, c);
      }
    } else if (b[0].ny == 1 && b[1].ny == 1) {
      RigDecoupled<1, 1> c(path);
      st = c.status, rig = tras::test::runRig(s, c);
    } else if (b[0].ny == 1 && b[1].ny == 2) {
      RigDecoupled<1, 2> c(path);
      st = c.status, rig = tras::test::runRig(s, c);
    } else if (b[0].ny == 2 && b[1].ny == 1) {
      RigDecoupled<2, 1> c(path);
      st = c.status, rig = tras::test::runRig(s, c);
    } else if (b[0].ny == 2 && b[1].ny == 2) {
      RigDecoupled<2, 2> c(path);
      st = c.status, rig = tras::test::runRig(s, c);
    } else {
      FAIL() << "unexpected output layout";
    }
    ASSERT_TRUE(st.ok) << st.message();
    ASSERT_EQ(rig.failed, ev.trace.failed);
    ASSERT_GT(rig.t.size(), 100u);
    const double d = maxDifference(ev.trace, rig);
    std::printf("[ SIL ] %-26s %-18s %zu samples: max |engine - runtime| = %g\n", name.c_str(), sc,
                rig.t.size(), d);
    EXPECT_LE(d, 1e-12);  // the requirement
    EXPECT_EQ(d, 0.0);    // and in fact bitwise
  }
  std::filesystem::remove_all(dir);
}

// Negative control: the comparison sees a one-ulp change of one gain.
TEST(SilControl, OneUlpChangeOfOneGainIsVisible) {
  const auto dir = tras::test::tempDir("gains_sil_ulp");
  const auto cf = tras::config::loadControllerFile(tras::test::controllerPath("dilqrc_paper"));
  tras::exporter::GainSet gs = tras::test::gainSetOf("dilqrc_paper");
  double& k = gs.gains.blocks[0].K[0];
  k = std::nextafter(k, 1e300);
  const std::string path = (dir / "ulp.json").string();
  tras::test::writeFile(path, tras::exporter::toJson(gs));
  const auto s =
      tras::config::loadScenario(std::string(TRAS_SOURCE_DIR) + "/scenarios/paper_step.yaml");
  const auto ev = tras::engine::evaluate(s, tras::engine::buildController(cf).controller);
  RigDecoupled<1, 1> c(path);
  ASSERT_TRUE(c.status.ok) << c.status.message();
  const double d = maxDifference(ev.trace, tras::test::runRig(s, c));
  EXPECT_GT(d, 0.0);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Controllers, Sil,
                         ::testing::Values("dilqrc_paper", "dilqrc_paper_qi_explicit",
                                           "dilqrc_inteco_hover", "dilqrc_coupled",
                                           "ccpidc_manual"));

}  // namespace
