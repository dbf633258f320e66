// The MATLAB/Simulink kit in GNU Octave: the exported .m runs (with and without the control
// package), rebuilds the design there (lqr on the augmented plant, c2d of the plant and of the
// observer, lqe / the observer poles), and the exported controller — the runtime's linear
// equations, unsaturated small reference steps — simulated on the exported sampled design model
// matches the engine's own sampled closed loop (control::PlaneDesign::sampled /
// CoupledDesign::sampled, simulated here in C++ and written for Octave). Skipped with a message
// when octave-cli or its control package is absent (.ci/run installs both).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "config/controller_file.hpp"
#include "engine/controller.hpp"
#include "export/formats.hpp"
#include "tests/export/export_test_util.hpp"

namespace {

namespace fs = std::filesystem;

bool haveOctave() {
  return std::system("command -v octave-cli >/dev/null 2>&1") == 0;
}
bool haveControlPackage() {
  return std::system("octave-cli --no-gui --quiet --eval \"pkg load control\" >/dev/null 2>&1") ==
         0;
}

/// The engine's sampled closed loops (r → y_tracked, deviations), one per block, and names.
struct EngineLoop {
  std::string suffix;
  tras::control::LinearModel sampled;
};

std::vector<EngineLoop> engineLoops(const std::string& controller) {
  const auto built = tras::engine::buildController(
      tras::config::loadControllerFile(tras::test::controllerPath(controller)), true);
  std::vector<EngineLoop> out;
  if (built.coupled) {
    out.push_back({"", built.coupled->sampled});
    return out;
  }
  out.push_back({"_h", built.designs.at(0).sampled});
  out.push_back({"_v", built.designs.at(1).sampled});
  return out;
}

/// Step of amplitude `amp` (per reference) from the zero state: N samples of the output, one row
/// per sample, the row's entries space separated.
std::string stepResponse(const tras::control::LinearModel& m, const Eigen::VectorXd& amp, int N) {
  Eigen::VectorXd z = Eigen::VectorXd::Zero(m.A.rows());
  std::ostringstream o;
  o.precision(17);
  for (int k = 0; k < N; ++k) {
    const Eigen::VectorXd y = m.C * z + m.D * amp;
    for (Eigen::Index i = 0; i < y.size(); ++i) o << (i ? " " : "") << y[i];
    o << "\n";
    z = m.A * z + m.B * amp;
  }
  return o.str();
}

std::map<std::string, double> readResults(const fs::path& p) {
  std::map<std::string, double> out;
  std::ifstream in(p);
  std::string k;
  double v;
  while (in >> k >> v) out[k] = v;
  return out;
}

constexpr int kSamples = 400;  // 4 s at Ts = 0.01: past the slowest plane's rise

// The Octave side: for every block suffix sx, sources nothing itself (the .m is sourced first),
// simulates the runtime equations on (Ad, Bd, Cd) in absolute coordinates and compares with the
// engine's response; rebuilds the design; writes "key value" lines.
const char* kCheck = R"(
function check_block(fid, sx, amp, N)
  g = @(n) evalin('base', [n sx]);
  A = g('A'); B = g('B'); C = g('C'); D = g('D'); Ad = g('Ad'); Bd = g('Bd'); Cd = g('Cd');
  K = g('K'); Ke = g('Ke'); F = g('F'); Gu = g('Gu'); Gy = g('Gy'); L = g('L');
  u0 = g('u0'); y0 = g('y0'); umin = g('u_min'); umax = g('u_max'); Kb = g('Kb');
  tr = g('tracked'); Q = g('Q'); R = g('R'); Qi = g('Qi'); obs = g('observer');
  Ts = evalin('base', 'Ts');
  n = rows(A); nu = columns(B); ny = rows(C);
  % The runtime's step (src/runtime/dilqrc.hpp) on the sampled design model, absolute signals.
  x = zeros(n, 1); xh = zeros(n, 1); xa = zeros(nu, 1); r = y0(tr) + amp(:);
  Y = zeros(N, nu); nsat = 0;
  for k = 1:N
    y = y0 + Cd*x;
    u = u0 - K*xh + Ke*xa;
    us = min(max(u, umin), umax);
    nsat = nsat + any(us ~= u);
    xa = xa + Ts*((r - y(tr)) + Kb*(us - u));
    xh = F*xh + Gu*(us - u0) + Gy*(y - y0);
    Y(k, :) = (y(tr) - y0(tr))';
    x = Ad*x + Bd*(us - u0);
  end
  E = load(['engine' sx '.txt']);
  fprintf(fid, 'sim_err%s %.17g\n', sx, max(abs(Y(:) - E(:))));
  fprintf(fid, 'sim_peak%s %.17g\n', sx, max(abs(E(:))));
  fprintf(fid, 'sat%s %d\n', sx, nsat);
  % The .m's own closed loop (plain algebra) against the same response.
  Acl = g('Acl'); Bcl = g('Bcl'); Ccl = g('Ccl');
  z = zeros(rows(Acl), 1); Z = zeros(N, nu);
  for k = 1:N
    Z(k, :) = (Ccl*z)'; z = Acl*z + Bcl*amp(:);
  end
  fprintf(fid, 'cl_err%s %.17g\n', sx, max(abs(Z(:) - E(:))));
  % The design rebuilt with the control package.
  Ct = C(tr, :);
  Aa = [A, zeros(n, nu); -Ct, zeros(nu)]; Ba = [B; zeros(nu)];
  Ka = lqr(Aa, Ba, blkdiag(Q, Qi), R);
  fprintf(fid, 'lqr_rel%s %.17g\n', sx, max(abs(Ka(:) - [K, -Ke](:))) / max(abs(Ka(:))));
  pd = c2d(ss(A, B, C, D), Ts, 'zoh');
  fprintf(fid, 'c2d_plant%s %.17g\n', sx, max([max(abs(pd.a(:) - Ad(:))), max(abs(pd.b(:) - Bd(:)))]) / max(abs([Ad(:); Bd(:)])));
  od = c2d(ss(A - L*C, [B L], eye(n), zeros(n, nu + ny)), Ts, 'zoh');
  fprintf(fid, 'c2d_obs%s %.17g\n', sx, max([max(abs(od.a(:) - F(:))), max(abs(od.b(:) - [Gu Gy](:)))]) / max(abs([F(:); Gu(:); Gy(:)])));
  pe = sort(eig(A - L*C));
  if strcmp(obs, 'kalman')
    Lk = lqe(A, eye(n), C, g('Qn'), g('Rn'));
    fprintf(fid, 'obs_rel%s %.17g\n', sx, max(abs(Lk(:) - L(:))) / max(abs(L(:))));
  elseif strcmp(obs, 'factor')
    pw = sort(g('observer_factor') * eig(A - B*K));
    fprintf(fid, 'obs_rel%s %.17g\n', sx, max(abs(pe - pw)) / max(abs(pw)));
  else
    pr = g('observer_poles'); pw = sort(pr(:, 1) + 1i*pr(:, 2));
    fprintf(fid, 'obs_rel%s %.17g\n', sx, max(abs(pe - pw)) / max(abs(pw)));
  end
  % The ss objects the .m built.
  fprintf(fid, 'ss%s %d\n', sx, isa(evalin('base', ['cl' sx]), 'ss') && ...
          isa(evalin('base', ['ctrl' sx]), 'ss') && isa(evalin('base', ['plant' sx]), 'ss') && ...
          isa(evalin('base', ['plant_d' sx]), 'ss'));
  fprintf(fid, 'ss_poles%s %.17g\n', sx, max(abs(sort(pole(evalin('base', ['cl' sx]))) - sort(eig(Acl)))));
end
)";

class OctaveKit : public ::testing::TestWithParam<const char*> {};

TEST_P(OctaveKit, ExportedControllerOnExportedModelMatchesTheEngine) {
  if (!haveOctave()) GTEST_SKIP() << "octave-cli not found: the .m kit not checked";
  if (!haveControlPackage()) GTEST_SKIP() << "Octave's control package missing: kit not checked";
  const std::string name = GetParam();
  const auto gs = tras::test::gainSetOf(name, /*force=*/true);
  const fs::path dir = tras::test::tempDir("gains_kit");
  tras::test::writeFile(dir / "g.m", tras::exporter::toMScript(gs));
  const std::vector<EngineLoop> loops = engineLoops(name);
  ASSERT_EQ(loops.size(), gs.design.size());
  std::ostringstream script;
  script << "1;\n"
         << kCheck << "source('g.m');\nfid = fopen('res.txt', 'w');\n"
         << "fprintf(fid, 'have_ss %d\\n', tras_have_ss);\n";
  for (const EngineLoop& l : loops) {
    // Small steps: 0.01 rad (second reference of the coupled loop −0.005 rad).
    Eigen::VectorXd amp(l.sampled.B.cols());
    amp[0] = 0.01;
    if (amp.size() > 1) amp[1] = -0.005;
    tras::test::writeFile(dir / ("engine" + l.suffix + ".txt"),
                          stepResponse(l.sampled, amp, kSamples));
    script << "check_block(fid, '" << l.suffix << "', [" << amp[0]
           << (amp.size() > 1 ? "; " + std::to_string(amp[1]) : std::string()) << "], " << kSamples
           << ");\n";
  }
  script << "fclose(fid);\n";
  tras::test::writeFile(dir / "kit.m", script.str());
  const std::string cmd =
      "cd '" + dir.string() + "' && octave-cli --no-gui --quiet kit.m >octave.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << tras::test::readFile(dir / "octave.log");
  const auto res = readResults(dir / "res.txt");
  EXPECT_EQ(res.at("have_ss"), 1.0);
  for (const EngineLoop& l : loops) {
    const std::string x = l.suffix;
    SCOPED_TRACE(name + " block '" + x + "'");
    // No saturation: the linear equations are the whole step.
    EXPECT_EQ(res.at("sat" + x), 0.0);
    // Exported controller on the exported model vs the engine's closed loop: the same linear
    // recursion evaluated in a different order (per-signal vs the stacked 2n+nu state), so
    // equal up to rounding: 1e-12 relative to the response's peak.
    const double peak = res.at("sim_peak" + x);
    EXPECT_GT(peak, 1e-3);
    EXPECT_LE(res.at("sim_err" + x), 1e-12 * peak);
    EXPECT_LE(res.at("cl_err" + x), 1e-12 * peak);
    // Design rebuilt in Octave: LQI gain (its Riccati solver against ours), ZOH of the plant
    // and of the observer (expm against ours; relative to the largest entry: the inteco
    // horizontal observer has entries near 1e6 from L ~ 1e8 on the rpm state, measured 1.1e-8),
    // the observer gain or poles.
    EXPECT_LE(res.at("lqr_rel" + x), 1e-6);
    EXPECT_LE(res.at("c2d_plant" + x), 1e-12);
    EXPECT_LE(res.at("c2d_obs" + x), 1e-7);
    EXPECT_LE(res.at("obs_rel" + x), 1e-6);
    EXPECT_EQ(res.at("ss" + x), 1.0);
    EXPECT_LE(res.at("ss_poles" + x), 1e-9);
    std::printf(
        "[kit] %s%s: sim err %.3g, cl err %.3g (peak %.3g rad), lqr rel %.3g, c2d %.3g / "
        "%.3g, observer rel %.3g\n",
        name.c_str(), x.c_str(), res.at("sim_err" + x), res.at("cl_err" + x), peak,
        res.at("lqr_rel" + x), res.at("c2d_plant" + x), res.at("c2d_obs" + x),
        res.at("obs_rel" + x));
  }
  fs::remove_all(dir);
}

// Without Octave's control package (a `pkg` that fails shadows the real one) the .m still runs:
// the matrices are there, no ss object is built.
TEST(OctaveKit, RunsWithoutTheControlPackage) {
  if (!haveOctave()) GTEST_SKIP() << "octave-cli not found: the .m kit not checked";
  const auto gs = tras::test::gainSetOf("dilqrc_paper", /*force=*/true);
  const fs::path dir = tras::test::tempDir("gains_kit_noctl");
  fs::create_directories(dir / "nopkg");
  tras::test::writeFile(dir / "nopkg" / "pkg.m",
                        "function pkg(varargin)\n  error('no packages here');\nend\n");
  tras::test::writeFile(dir / "g.m", tras::exporter::toMScript(gs));
  tras::test::writeFile(dir / "run.m",
                        "warning('off', 'all');\naddpath([pwd '/nopkg']);\nsource('g.m');\n"
                        "fid = fopen('res.txt', 'w');\n"
                        "fprintf(fid, 'have_ss %d\\n', tras_have_ss);\n"
                        "fprintf(fid, 'cl_exists %d\\n', exist('cl_h', 'var'));\n"
                        "fprintf(fid, 'acl_rows %d\\n', rows(Acl_h));\n"
                        "fprintf(fid, 'rho %.17g\\n', max(abs(eig(Acl_h))));\nfclose(fid);\n");
  const std::string cmd =
      "cd '" + dir.string() + "' && octave-cli --no-gui --quiet run.m >octave.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << tras::test::readFile(dir / "octave.log");
  const auto res = readResults(dir / "res.txt");
  EXPECT_EQ(res.at("have_ss"), 0.0);
  EXPECT_EQ(res.at("cl_exists"), 0.0);
  EXPECT_EQ(res.at("acl_rows"), 7.0);  // [x (3); x_a (1); xhat (3)]
  // The spectral radius of the .m's closed loop is the exported analysis' (horizontal loop).
  EXPECT_NEAR(res.at("rho"), gs.analysis.at(0).spectral_radius, 1e-12);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Controllers, OctaveKit,
                         ::testing::Values("dilqrc_paper", "dilqrc_paper_qi_explicit",
                                           "dilqrc_inteco_hover", "dilqrc_coupled"));

}  // namespace
