// The MATLAB / Octave .m script: writer and reader.
#include <sstream>

#include "export/format_detail.hpp"
#include "util/error.hpp"
#include "util/file.hpp"

namespace tras::exporter {
namespace {
std::string escapeM(const std::string& s) {
  std::string r;
  for (char c : s) {
    r.push_back(c);
    if (c == '\'') r.push_back('\'');
  }
  return r;
}

void writeVariable(std::ostringstream& o, const Variable& v) {
  o << v.name << " = ";
  if (v.is_text) {
    o << "'" << escapeM(v.text) << "';";
  } else if (v.rows == 1 && v.cols == 1) {
    o << detail::mNumber(v.values[0]) << ";";
  } else {
    o << "[" << detail::matrixRows(v, "", "", "; ") << "];";
  }
  o << "  % " << (v.unit.empty() ? "" : "[" + v.unit + "] ") << v.doc << "\n";
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string suffixOf(const std::string& block) {
  return block == "horizontal" ? "_h" : block == "vertical" ? "_v" : "";
}

/// One block's part of the code section.
std::string blockCode(const std::string& x) {
  std::ostringstream o;
  o << "tras_n = size(A" << x << ", 1); tras_nu = size(B" << x << ", 2); tras_ny = size(C" << x
    << ", 1);\n"
    << "tras_E = eye(tras_ny); tras_E = tras_E(tracked" << x << ", :);\n"
    << "Acl" << x << " = [Ad" << x << ", Bd" << x << "*Ke" << x << ", -Bd" << x << "*K" << x
    << "; -Ts*tras_E*Cd" << x << ", eye(tras_nu), zeros(tras_nu, tras_n); Gy" << x << "*Cd" << x
    << ", Gu" << x << "*Ke" << x << ", F" << x << " - Gu" << x << "*K" << x << "];\n"
    << "Bcl" << x << " = [zeros(tras_n, tras_nu); Ts*eye(tras_nu); zeros(tras_n, tras_nu)];\n"
    << "Ccl" << x << " = [tras_E*Cd" << x << ", zeros(tras_nu, tras_nu + tras_n)];\n"
    << "Dcl" << x << " = zeros(tras_nu, tras_nu);\n"
    << "Ak" << x << " = [F" << x << " - Gu" << x << "*K" << x << ", Gu" << x << "*Ke" << x
    << "; zeros(tras_nu, tras_n), eye(tras_nu)];\n"
    << "Bk" << x << " = [zeros(tras_n, tras_nu), Gy" << x << "; Ts*eye(tras_nu), -Ts*tras_E];\n"
    << "Ck" << x << " = [-K" << x << ", Ke" << x << "];\n"
    << "Dk" << x << " = zeros(tras_nu, tras_nu + tras_ny);\n";
  return o.str();
}

}  // namespace

namespace detail {

std::string mCode(const std::vector<std::string>& suffixes) {
  if (suffixes.empty()) return "";
  std::ostringstream o;
  o << kMCodeMarker
    << " (not variables; `tras verify` checks it is unchanged) ----\n"
       "% Per block (suffix as above), by plain matrix algebra (no toolbox needed), unsaturated,\n"
       "% in deviations from the operating point (x0, u0, y0):\n"
       "%   closed loop r -> y(tracked) on the sampled design model, state [x; x_a; xhat]:\n"
       "%     Acl, Bcl, Ccl, Dcl (the engine's sampled closed loop; its eigenvalues are the\n"
       "%     JSON file's analysis.loops[].eigenvalues_sampled);\n"
       "%   controller, state [xhat; x_a], input [r; y], output u - u0: Ak, Bk, Ck, Dk.\n"
       "% With the Control System Toolbox (MATLAB) or Octave's control package: ss objects\n"
       "% plant (continuous design model), plant_d (sampled), ctrl and cl (sample time Ts).\n";
  for (const std::string& x : suffixes) o << blockCode(x);
  o << "clear tras_n tras_nu tras_ny tras_E\n"
       "tras_have_ss = exist('ss') > 0;\n"
       "if ~tras_have_ss && exist('OCTAVE_VERSION', 'builtin') > 0\n"
       "  try\n"
       "    pkg load control\n"
       "    tras_have_ss = exist('ss') > 0;\n"
       "  catch\n"
       "    tras_have_ss = false;\n"
       "  end\n"
       "end\n"
       "if tras_have_ss\n";
  for (const std::string& x : suffixes)
    o << "  plant" << x << " = ss(A" << x << ", B" << x << ", C" << x << ", D" << x << ");\n"
      << "  plant_d" << x << " = ss(Ad" << x << ", Bd" << x << ", Cd" << x << ", Dd" << x
      << ", Ts);\n"
      << "  ctrl" << x << " = ss(Ak" << x << ", Bk" << x << ", Ck" << x << ", Dk" << x << ", Ts);\n"
      << "  cl" << x << " = ss(Acl" << x << ", Bcl" << x << ", Ccl" << x << ", Dcl" << x
      << ", Ts);\n";
  o << "end\n";
  return o.str();
}

}  // namespace detail

std::string toMScript(const GainSet& s) {
  const std::string cs = detail::checksumOf(s);
  std::ostringstream o;
  o << detail::headerLines(s, "% ", cs);
  if (s.gains.controller == "dilqrc")
    o << "% Simulink: observer = Discrete State-Space block A = F, B = [Gu Gy], C = eye, D = 0,\n"
         "% sample time Ts, input [u_sat - u0; y - y0]; control u = u0 - K*xhat + Ke*x_a,\n"
         "% saturation [u_min, u_max], back-calculation gain Kb. Suffix _h / _v per plane.\n"
         "% Block mapping, order of operations and the saturated integrator update:\n"
         "% docs/simulink-dilqrc.md (also in the README written next to this file).\n";
  else
    o << "% Simulink: Discrete PID blocks (parallel) P, I, D, N = 1/Tf per term _hh _vv _hv _vh,\n"
         "% back-calculation Kb, saturation [u_min, u_max], offsets u0.\n";
  for (const Variable& v : variables(s.gains, cs)) writeVariable(o, v);
  const std::vector<Variable> design = designVariables(s);
  if (design.empty()) return o.str();
  o << "%\n% ---- Design (the engine's; not in the JSON gain file; design_sha256 covers it) ----\n"
       "% Continuous design model in deviations from the operating point x0, u0, y0 above:\n"
       "%   x' = A x + B (u - u0),  y - y0 = C x + D (u - u0);  sampled by ZOH at Ts: Ad, Bd, Cd, "
       "Dd.\n"
       "% LQI: min integral of x'Qx + x_a'Qi x_a + (u-u0)'R(u-u0), x_a' = r - y(tracked);\n"
       "% observer gain L (continuous); F, Gu, Gy above are c2d(A - L*C, [B L], Ts, 'zoh').\n";
  std::vector<std::string> suffixes;
  std::size_t next = 0;
  for (std::size_t i = 0; i < s.design.size() && i < s.gains.blocks.size(); ++i) {
    const runtime::DilqrcBlock& b = s.gains.blocks[i];
    const std::string sx = suffixOf(b.name);
    suffixes.push_back(sx);
    o << "% " << b.name << (sx.empty() ? "" : " (suffix " + sx + ")") << ": states "
      << joined(detail::stateNames(b.name)) << "; inputs " << joined(detail::inputNames(b))
      << "; outputs " << joined(detail::outputNames(b)) << "\n";
    // This block's variables: up to the next block's first one (design_plant*).
    for (; next < design.size(); ++next) {
      const Variable& v = design[next];
      if (v.name == "design_sha256") break;
      if (v.name.rfind("design_plant", 0) == 0 && v.name != "design_plant" + sx) break;
      writeVariable(o, v);
    }
  }
  for (; next < design.size(); ++next) writeVariable(o, design[next]);
  o << detail::mCode(suffixes);
  return o.str();
}

namespace detail {

std::vector<Variable> readM(const std::string& path) {
  std::vector<Variable> out;
  std::stringstream in(util::readFile(path, "cannot read file"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(kMCodeMarker, 0) == 0) break;  // the code section: no variables
    if (line.empty() || line[0] == '%') continue;
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) throw InputError(path, line, "expected 'name = value;'");
    Variable v;
    v.name = line.substr(0, eq);
    std::size_t p = eq + 3;
    if (p < line.size() && line[p] == '\'') {
      v.is_text = true;
      ++p;
      for (;;) {
        if (p >= line.size()) throw InputError(path, v.name, "unterminated string");
        if (line[p] == '\'') {
          if (p + 1 < line.size() && line[p + 1] == '\'') {
            v.text.push_back('\'');
            p += 2;
            continue;
          }
          break;
        }
        v.text.push_back(line[p++]);
      }
      v.rows = 1, v.cols = static_cast<int>(v.text.size());
    } else if (p < line.size() && line[p] == '[') {
      const auto close = line.find(']', p);
      if (close == std::string::npos) throw InputError(path, v.name, "expected ']'");
      parseMatrix(line.substr(p + 1, close - p - 1), ';', v, path);
    } else {
      const auto semi = line.find(';', p);
      if (semi == std::string::npos) throw InputError(path, v.name, "expected ';'");
      v.values = {parseNumber(line.substr(p, semi - p), path, v.name)};
    }
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace detail
}  // namespace tras::exporter
