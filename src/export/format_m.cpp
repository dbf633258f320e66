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
}  // namespace

std::string toMScript(const GainSet& s) {
  const std::string cs = detail::checksumOf(s);
  std::ostringstream o;
  o << detail::headerLines(s, "% ", cs);
  if (s.gains.controller == "dilqrc")
    o << "% Simulink: observer = Discrete State-Space block A = F, B = [Gu Gy], C = eye, D = 0,\n"
         "% sample time Ts, input [u_sat - u0; y - y0]; control u = u0 - K*xhat + Ke*x_a,\n"
         "% saturation [u_min, u_max], back-calculation gain Kb. Suffix _h / _v per plane.\n";
  else
    o << "% Simulink: Discrete PID blocks (parallel) P, I, D, N = 1/Tf per term _hh _vv _hv _vh,\n"
         "% back-calculation Kb, saturation [u_min, u_max], offsets u0.\n";
  for (const Variable& v : variables(s.gains, cs)) {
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
  return o.str();
}

namespace detail {

std::vector<Variable> readM(const std::string& path) {
  std::vector<Variable> out;
  std::stringstream in(util::readFile(path, "cannot read file"));
  std::string line;
  while (std::getline(in, line)) {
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
