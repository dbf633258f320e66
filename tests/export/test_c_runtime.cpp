// The C runtime (src/runtime_c) against the C++ runtime: the C steps reproduce the engine's
// closed-loop traces bitwise on the SIL scenarios (the engine runs the C++ step), the C loader of
// the exported header gives the JSON file's gains bit for bit and refuses corrupt or unstable
// headers, and a non-finite measurement commands the documented safe output. The header loader
// and the C sources are compiled by the system C compiler with -std=c99 -Wall -Wextra -Werror
// -pedantic -ffp-contract=off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <variant>

#include "config/scenario.hpp"
#include "engine/evaluate.hpp"
#include "export/formats.hpp"
#include "runtime/gain_file.hpp"
#include "runtime_c/tras_runtime.h"
#include "sim/closed_loop.hpp"
#include "sim/integrators.hpp"
#include "tests/export/export_test_util.hpp"
#include "tests/export/rig_loop.hpp"

namespace {

namespace rt = tras::runtime;
using tras::model::Output;
using tras::sim::Command;
using tras::sim::Estimates;

tras_dilqrc_gains cGains(const rt::DilqrcBlock& b) {
  tras_dilqrc_gains g;
  std::memset(&g, 0, sizeof g);
  g.nx = b.nx, g.nu = b.nu, g.ny = b.ny;
  const auto nx = static_cast<std::size_t>(b.nx), nu = static_cast<std::size_t>(b.nu),
             ny = static_cast<std::size_t>(b.ny);
  for (std::size_t i = 0; i < nu; ++i) {
    for (std::size_t j = 0; j < nx; ++j) g.K[i][j] = b.K[i * nx + j];
    for (std::size_t j = 0; j < nu; ++j) g.Ke[i][j] = b.Ke[i * nu + j];
    g.u0[i] = b.u0[i], g.u_min[i] = b.u_min[i], g.u_max[i] = b.u_max[i];
    g.tracked[i] = b.tracked[i];
  }
  for (std::size_t i = 0; i < nx; ++i) {
    for (std::size_t j = 0; j < nx; ++j) g.F[i][j] = b.F[i * nx + j], g.Ad[i][j] = b.Ad[i * nx + j];
    for (std::size_t j = 0; j < nu; ++j)
      g.Gu[i][j] = b.Gu[i * nu + j], g.Bd[i][j] = b.Bd[i * nu + j];
    for (std::size_t j = 0; j < ny; ++j) g.Gy[i][j] = b.Gy[i * ny + j];
    g.x0[i] = b.x0[i];
  }
  for (std::size_t i = 0; i < ny; ++i) {
    for (std::size_t j = 0; j < nx; ++j) g.Cd[i][j] = b.Cd[i * nx + j];
    g.y0[i] = b.y0[i];
  }
  g.Kb = b.Kb, g.Ts = b.Ts;
  return g;
}

tras_ccpidc_gains cGains(const rt::CcpidcGains& c) {
  tras_ccpidc_gains g;
  std::memset(&g, 0, sizeof g);
  const rt::PidTerm* t[4] = {&c.h_to_uh, &c.v_to_uv, &c.h_to_uv, &c.v_to_uh};
  for (int p = 0; p < 4; ++p) g.term[p] = {t[p]->kp, t[p]->ki, t[p]->kd, t[p]->tf};
  g.derivative_on = c.derivative_on == rt::DerivativeOn::Error ? TRAS_DERIVATIVE_ON_ERROR
                                                               : TRAS_DERIVATIVE_ON_MEASUREMENT;
  g.anti_windup = c.anti_windup == rt::AntiWindup::BackCalculation
                      ? TRAS_ANTI_WINDUP_BACK_CALCULATION
                  : c.anti_windup == rt::AntiWindup::Clamping ? TRAS_ANTI_WINDUP_CLAMPING
                                                              : TRAS_ANTI_WINDUP_NONE;
  for (int j = 0; j < 2; ++j)
    g.kb[j] = c.kb[j], g.u_min[j] = c.u_min[j], g.u_max[j] = c.u_max[j], g.u0[j] = c.u0[j];
  g.Ts = c.Ts;
  return g;
}

/// The rig program in C: the gain file's DILQRC blocks (decoupled: measurements split as
/// test_sil does; coupled: the first ny outputs), stepped by tras_dilqrc_step.
class RigCDilqrc {
 public:
  explicit RigCDilqrc(const rt::GainFile& f) : coupled_(f.structure == "coupled") {
    for (std::size_t b = 0; b < f.blocks.size(); ++b) {
      const tras_dilqrc_gains g = cGains(f.blocks[b]);
      status = tras_dilqrc_init(&c_[b], &g);
      if (status != TRAS_OK) return;
    }
  }
  Command step(const Output<double>& y, double r_h, double r_v) {
    Command c;
    if (coupled_) {
      double ym[4], r[2] = {r_h, r_v};
      for (int i = 0; i < c_[0].g.ny; ++i) ym[i] = y[i];
      tras_dilqrc_output o;
      tras_dilqrc_step(&c_[0], ym, r, &o);
      c.u << o.u[0], o.u[1];
      c.u_sat << o.u_sat[0], o.u_sat[1];
      return c;
    }
    double yh[2] = {y[0], y[2]}, yv[2] = {y[1], y[3]};
    tras_dilqrc_output oh, ov;
    tras_dilqrc_step(&c_[0], yh, &r_h, &oh);
    tras_dilqrc_step(&c_[1], yv, &r_v, &ov);
    c.u << oh.u[0], ov.u[0];
    c.u_sat << oh.u_sat[0], ov.u_sat[0];
    return c;
  }
  Estimates estimates() const {
    Estimates e;
    if (coupled_) {
      for (int i = 0; i < 6; ++i) e.x_hat[i] = c_[0].xhat[i] + c_[0].g.x0[i];
      e.x_a = {c_[0].xa[0], c_[0].xa[1]};
    } else {
      for (int i = 0; i < 3; ++i)
        e.x_hat[i] = c_[0].xhat[i] + c_[0].g.x0[i], e.x_hat[3 + i] = c_[1].xhat[i] + c_[1].g.x0[i];
      e.x_a = {c_[0].xa[0], c_[1].xa[0]};
    }
    return e;
  }
  int status = TRAS_OK;

 private:
  bool coupled_;
  tras_dilqrc c_[2];
};

class RigCCcpidc {
 public:
  explicit RigCCcpidc(const rt::GainFile& f) {
    const tras_ccpidc_gains g = cGains(f.ccpidc);
    status = tras_ccpidc_init(&c_, &g);
  }
  Command step(const Output<double>& y, double r_h, double r_v) {
    const double ym[2] = {y[0], y[1]}, r[2] = {r_h, r_v};
    tras_ccpidc_output o;
    tras_ccpidc_step(&c_, ym, r, &o);
    Command c;
    c.u << o.u[0], o.u[1];
    c.u_sat << o.u_sat[0], o.u_sat[1];
    return c;
  }
  Estimates estimates() const {
    Estimates e;
    e.x_a = {c_.integ[0], c_.integ[1]};
    return e;
  }
  int status = TRAS_OK;

 private:
  tras_ccpidc c_;
};

/// Number of recorded doubles that differ bit for bit (u, u_sat, states, estimates); -1 if the
/// lengths differ.
long bitDifferences(const tras::sim::ClosedLoopTrace& a, const tras::sim::ClosedLoopTrace& b) {
  if (a.t.size() != b.t.size()) return -1;
  long n = 0;
  auto cmp = [&](double x, double y) { n += std::memcmp(&x, &y, sizeof x) != 0; };
  for (std::size_t k = 0; k < a.t.size(); ++k) {
    for (int j = 0; j < 2; ++j) {
      cmp(a.u[k][j], b.u[k][j]);
      cmp(a.u_sat[k][j], b.u_sat[k][j]);
      cmp(a.est[k].x_a[static_cast<std::size_t>(j)], b.est[k].x_a[static_cast<std::size_t>(j)]);
    }
    for (int j = 0; j < 6; ++j) {
      cmp(a.x[k][j], b.x[k][j]);
      cmp(a.est[k].x_hat[static_cast<std::size_t>(j)], b.est[k].x_hat[static_cast<std::size_t>(j)]);
    }
  }
  return n;
}

class CSil : public ::testing::TestWithParam<const char*> {};

TEST_P(CSil, CStepReproducesTheEngineTraceBitwise) {
  const std::string name = GetParam();
  const auto cf = tras::config::loadControllerFile(tras::test::controllerPath(name));
  const auto gs = tras::test::gainSetOf(name, /*force=*/true);
  const rt::LoadResult lr = rt::parseGainFile(tras::exporter::toJson(gs));
  ASSERT_TRUE(lr.status.ok) << lr.status.message();
  const tras::engine::BuiltController engine = tras::engine::buildController(cf);
  for (const char* sc : {"paper_step", "paper_square", "paper_disturbance", "paper_noisy_sine"}) {
    SCOPED_TRACE(sc);
    const auto s =
        tras::config::loadScenario(std::string(TRAS_SOURCE_DIR) + "/scenarios/" + sc + ".yaml");
    const tras::engine::Evaluation ev = tras::engine::evaluate(s, engine.controller);
    tras::sim::ClosedLoopTrace rig;
    if (lr.file.controller == "ccpidc") {
      RigCCcpidc c(lr.file);
      ASSERT_EQ(c.status, TRAS_OK);
      rig = tras::test::runRig(s, c);
    } else {
      RigCDilqrc c(lr.file);
      ASSERT_EQ(c.status, TRAS_OK) << tras_status_text(c.status);
      rig = tras::test::runRig(s, c);
    }
    ASSERT_EQ(rig.failed, ev.trace.failed);
    ASSERT_GT(rig.t.size(), 100u);
    const long d = bitDifferences(ev.trace, rig);
    std::printf("[ C SIL ] %-26s %-18s %zu samples: doubles differing from the C++ runtime = %ld\n",
                name.c_str(), sc, rig.t.size(), d);
    EXPECT_EQ(d, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Controllers, CSil,
                         ::testing::Values("dilqrc_paper", "dilqrc_paper_qi_explicit",
                                           "dilqrc_inteco_hover", "dilqrc_coupled",
                                           "ccpidc_manual"));

// The step's fail-safe: a non-finite measurement or reference commands u_sat = 0 and leaves the
// state alone; an invalid controller commands 0 as well.
TEST(CRuntime, NonFiniteInputCommandsTheSafeOutput) {
  const auto gs = tras::test::gainSetOf("dilqrc_coupled");
  const tras_dilqrc_gains g = cGains(gs.gains.blocks[0]);
  tras_dilqrc c;
  ASSERT_EQ(tras_dilqrc_init(&c, &g), TRAS_OK);
  double y[4] = {0.1, -0.05, 0, 0}, r[2] = {0.2, 0.1};
  tras_dilqrc_output o;
  for (int k = 0; k < 5; ++k) ASSERT_EQ(tras_dilqrc_step(&c, y, r, &o), TRAS_OK);
  const tras_dilqrc before = c;
  y[1] = NAN;
  EXPECT_EQ(tras_dilqrc_step(&c, y, r, &o), TRAS_E_INPUT);
  EXPECT_EQ(o.u_sat[0], 0.0);
  EXPECT_EQ(o.u_sat[1], 0.0);
  EXPECT_TRUE(std::isnan(o.u[0]));
  EXPECT_EQ(o.pattern, 3u);
  EXPECT_EQ(std::memcmp(&before, &c, sizeof c), 0);  // state untouched
  y[1] = -0.05, r[0] = INFINITY;
  EXPECT_EQ(tras_dilqrc_step(&c, y, r, &o), TRAS_E_INPUT);
  EXPECT_EQ(o.u_sat[0], 0.0);
  tras_dilqrc_gains bad = g;
  bad.u_min[0] = bad.u_max[0];
  EXPECT_EQ(tras_dilqrc_init(&c, &bad), TRAS_E_LIMITS);
  r[0] = 0.2;
  EXPECT_EQ(tras_dilqrc_step(&c, y, r, &o), TRAS_E_INVALID);
  EXPECT_EQ(o.u_sat[1], 0.0);
  // CCPIDC alike.
  const auto pid = tras::test::gainSetOf("ccpidc_manual", true);
  const tras_ccpidc_gains pg = cGains(pid.gains.ccpidc);
  tras_ccpidc p;
  ASSERT_EQ(tras_ccpidc_init(&p, &pg), TRAS_OK);
  tras_ccpidc_output po;
  const double yn[2] = {NAN, 0}, rr[2] = {0, 0};
  EXPECT_EQ(tras_ccpidc_step(&p, yn, rr, &po), TRAS_E_INPUT);
  EXPECT_EQ(po.u_sat[0], 0.0);
  EXPECT_EQ(p.integ[0], 0.0);
}

// ---- the exported C header through the C loader, compiled as strict C99 ----------------------

bool have(const char* cmd) {
  return std::system((std::string("command -v ") + cmd + " >/dev/null 2>&1").c_str()) == 0;
}

const char* kLoaderProgram = R"(#include <stdio.h>
#include "gains.h"
#include "runtime_c/tras_gains_header.h"
static void put(const char* name, const double* v, int n) {
  int i;
  printf("%s", name);
  for (i = 0; i < n; ++i) printf(" %a", v[i]);
  printf("\n");
}
int main(void) {
  tras_header_gains g;
  int b, i;
  const int s = tras_gains_from_header(&g, 0.01);
  printf("status %d %s\n", s, tras_status_text(s));
  if (s != TRAS_OK) return 0;
  for (b = 0; b < g.nblocks; ++b) {
    const tras_dilqrc_gains* k = &g.block[b];
    printf("block %d %d %d %d\n", b, k->nx, k->nu, k->ny);
    for (i = 0; i < k->nu; ++i) put("K", k->K[i], k->nx), put("Ke", k->Ke[i], k->nu);
    for (i = 0; i < k->nx; ++i)
      put("F", k->F[i], k->nx), put("Gu", k->Gu[i], k->nu), put("Gy", k->Gy[i], k->ny),
          put("Ad", k->Ad[i], k->nx), put("Bd", k->Bd[i], k->nu);
    for (i = 0; i < k->ny; ++i) put("Cd", k->Cd[i], k->nx);
    put("u0", k->u0, k->nu), put("y0", k->y0, k->ny), put("x0", k->x0, k->nx);
    put("u_min", k->u_min, k->nu), put("u_max", k->u_max, k->nu);
    put("Kb", &k->Kb, 1), put("Ts", &k->Ts, 1);
  }
  if (g.kind == TRAS_KIND_CCPIDC) {
    for (i = 0; i < 4; ++i) put("pid", &g.ccpidc.term[i].kp, 4);
    put("kb", g.ccpidc.kb, 2), put("u0", g.ccpidc.u0, 2);
    put("u_min", g.ccpidc.u_min, 2), put("u_max", g.ccpidc.u_max, 2);
    printf("options %d %d\n", g.ccpidc.derivative_on, g.ccpidc.anti_windup);
  }
  return 0;
}
)";

const char* kCFlags = "-std=c99 -Wall -Wextra -Werror -pedantic -ffp-contract=off -O2";

/// The C runtime's sources compiled once per process by the system C compiler (strict C99).
std::string cRuntimeObjects() {
  static const std::string objs = [] {
    const auto dir = tras::test::tempDir("gains_c_objects");
    const std::string src = std::string(TRAS_SOURCE_DIR) + "/src";
    std::string list;
    for (const char* f : {"tras_dilqrc", "tras_ccpidc", "tras_stability"}) {
      const std::string o = (dir / (std::string(f) + ".o")).string();
      const std::string cmd = std::string("cc ") + kCFlags + " -I'" + src + "' -c '" + src +
                              "/runtime_c/" + f + ".c' -o '" + o + "' >'" + o + ".log' 2>&1";
      EXPECT_EQ(std::system(cmd.c_str()), 0) << tras::test::readFile(o + ".log");
      list += " '" + o + "'";
    }
    return list;
  }();
  return objs;
}

/// Writes the header of `gs`, compiles the loader program as strict C99 and runs it: its output.
std::string runLoader(const tras::exporter::GainSet& gs, const std::string& tag) {
  const auto dir = tras::test::tempDir("gains_c_" + tag);
  tras::test::writeFile(dir / "gains.h", tras::exporter::toCHeader(gs));
  tras::test::writeFile(dir / "main.c", kLoaderProgram);
  const std::string src = std::string(TRAS_SOURCE_DIR) + "/src";
  const std::string d = dir.string();
  const std::string cmd = "cd '" + d + "' && cc " + kCFlags + " -I. -I'" + src + "' main.c" +
                          cRuntimeObjects() + " -lm -o loader >cc.log 2>&1 && ./loader >out.txt";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << tras::test::readFile(dir / "cc.log");
  const std::string out = tras::test::readFile(dir / "out.txt");
  std::filesystem::remove_all(dir);
  return out;
}

/// Every value line "name v v v" of the loader's output, in order.
std::vector<std::pair<std::string, std::vector<double>>> values(const std::string& out) {
  std::vector<std::pair<std::string, std::vector<double>>> v;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string name, tok;
    ls >> name;
    if (name == "status" || name == "block" || name == "options") continue;
    std::vector<double> x;
    while (ls >> tok) x.push_back(std::strtod(tok.c_str(), nullptr));
    v.emplace_back(name, x);
  }
  return v;
}

class CHeader : public ::testing::TestWithParam<const char*> {};

TEST_P(CHeader, LoaderGivesTheJsonGainsBitwise) {
  if (!have("cc")) GTEST_SKIP() << "no C compiler";
  const auto gs = tras::test::gainSetOf(GetParam(), /*force=*/true);
  const std::string out = runLoader(gs, "ok");
  ASSERT_EQ(out.rfind("status 0 ok", 0), 0u) << out;
  const rt::LoadResult lr = rt::parseGainFile(tras::exporter::toJson(gs));
  ASSERT_TRUE(lr.status.ok);
  // The same values in the loader's print order, from the JSON file.
  std::vector<std::pair<std::string, std::vector<double>>> want;
  auto rows = [&](const char* n, const std::vector<double>& v, int r, int c, int row) {
    want.emplace_back(n, std::vector<double>(v.begin() + row * c, v.begin() + (row + 1) * c));
    (void)r;
  };
  for (const rt::DilqrcBlock& b : lr.file.blocks) {
    for (int i = 0; i < b.nu; ++i) rows("K", b.K, b.nu, b.nx, i), rows("Ke", b.Ke, b.nu, b.nu, i);
    for (int i = 0; i < b.nx; ++i) {
      rows("F", b.F, b.nx, b.nx, i), rows("Gu", b.Gu, b.nx, b.nu, i);
      rows("Gy", b.Gy, b.nx, b.ny, i), rows("Ad", b.Ad, b.nx, b.nx, i);
      rows("Bd", b.Bd, b.nx, b.nu, i);
    }
    for (int i = 0; i < b.ny; ++i) rows("Cd", b.Cd, b.ny, b.nx, i);
    want.emplace_back("u0", b.u0), want.emplace_back("y0", b.y0), want.emplace_back("x0", b.x0);
    want.emplace_back("u_min", b.u_min), want.emplace_back("u_max", b.u_max);
    want.emplace_back("Kb", std::vector<double>{b.Kb});
    want.emplace_back("Ts", std::vector<double>{b.Ts});
  }
  if (lr.file.controller == "ccpidc") {
    const rt::CcpidcGains& c = lr.file.ccpidc;
    for (const rt::PidTerm* t : {&c.h_to_uh, &c.v_to_uv, &c.h_to_uv, &c.v_to_uh})
      want.emplace_back("pid", std::vector<double>{t->kp, t->ki, t->kd, t->tf});
    want.emplace_back("kb", std::vector<double>{c.kb[0], c.kb[1]});
    want.emplace_back("u0", std::vector<double>{c.u0[0], c.u0[1]});
    want.emplace_back("u_min", std::vector<double>{c.u_min[0], c.u_min[1]});
    want.emplace_back("u_max", std::vector<double>{c.u_max[0], c.u_max[1]});
  }
  const auto got = values(out);
  ASSERT_EQ(got.size(), want.size()) << out;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].first, want[i].first) << i;
    EXPECT_EQ(got[i].second, want[i].second) << got[i].first << " (line " << i << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Controllers, CHeader,
                         ::testing::Values("dilqrc_paper", "dilqrc_inteco_hover", "dilqrc_coupled",
                                           "ccpidc_manual"));

// Corrupt or unstable headers (generated consistently, so only the content check can refuse)
// are refused by the C loader with the documented status.
TEST(CHeaderRefusals, CorruptOrUnstableGainsAreRefused) {
  if (!have("cc")) GTEST_SKIP() << "no C compiler";
  struct Case {
    const char* what;
    const char* controller;
    std::function<void(tras::exporter::GainSet&)> edit;
    int status;
  };
  const std::vector<Case> cases = {
      {"K negated", "dilqrc_paper",
       [](auto& s) {
         for (double& k : s.gains.blocks[0].K) k = -k;
       },
       TRAS_E_UNSTABLE},
      {"coupled K negated", "dilqrc_coupled",
       [](auto& s) {
         for (double& k : s.gains.blocks[0].K) k = -k;
       },
       TRAS_E_UNSTABLE},
      {"design model Ad x3", "dilqrc_paper",
       [](auto& s) {
         for (double& a : s.gains.blocks[1].Ad) a *= 3;
       },
       TRAS_E_UNSTABLE},
      {"observer F x5", "dilqrc_paper",
       [](auto& s) {
         for (double& f : s.gains.blocks[0].F) f *= 5;
       },
       TRAS_E_OBSERVER},
      {"Kb beyond the bound", "dilqrc_paper", [](auto& s) { s.gains.blocks[1].Kb = 5000; },
       TRAS_E_RANGE},
      {"u_max above 1", "dilqrc_coupled", [](auto& s) { s.gains.blocks[0].u_max[1] = 1.5; },
       TRAS_E_RANGE},
      {"u_min = u_max", "dilqrc_paper",
       [](auto& s) { s.gains.blocks[0].u_min[0] = s.gains.blocks[0].u_max[0]; }, TRAS_E_LIMITS},
      {"Ts of another rig", "dilqrc_paper",
       [](auto& s) {
         s.gains.Ts = 0.02;
         for (auto& b : s.gains.blocks) b.Ts = 0.02;
       },
       TRAS_E_RANGE},
      {"PID tf negative", "ccpidc_manual", [](auto& s) { s.gains.ccpidc.h_to_uh.tf = -1; },
       TRAS_E_RANGE},
      {"PID Ts*Kb >= 2", "ccpidc_manual", [](auto& s) { s.gains.ccpidc.kb[0] = 300; },
       TRAS_E_INVALID},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    auto gs = tras::test::gainSetOf(c.controller, /*force=*/true);
    c.edit(gs);
    const std::string out = runLoader(gs, "bad");
    EXPECT_EQ(out.rfind("status " + std::to_string(c.status) + " ", 0), 0u) << out;
    std::printf("[ C refusal ] %-22s -> %s", c.what, out.substr(0, out.find('\n') + 1).c_str());
  }
}

}  // namespace
