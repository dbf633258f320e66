// The variables of the derived formats (.m, .mat, .h), their checksum, and the helpers the .m
// and .h files share (comment header, numbers written and read back).
#include <sstream>

#include "export/format_detail.hpp"
#include "runtime/sha256.hpp"
#include "util/error.hpp"

namespace tras::exporter {
namespace {
using runtime::json::formatNumber;

Variable numVar(const std::string& name, int rows, int cols, std::vector<double> v,
                const std::string& unit, const std::string& doc) {
  Variable x;
  x.name = name, x.rows = rows, x.cols = cols, x.values = std::move(v), x.unit = unit, x.doc = doc;
  return x;
}
Variable textVar(const std::string& name, const std::string& text, const std::string& doc) {
  Variable x;
  x.name = name, x.is_text = true, x.text = text, x.rows = 1,
  x.cols = static_cast<int>(text.size()), x.doc = doc;
  return x;
}

}  // namespace

std::vector<Variable> variables(const runtime::GainFile& g, const std::string& json_checksum) {
  std::vector<Variable> v;
  v.push_back(
      textVar("gain_format",
              std::string(runtime::kGainFormat) + "/" + std::to_string(runtime::kGainSchemaVersion),
              "schema of the gain file these variables were generated from"));
  v.push_back(textVar("gain_name", g.name, "controller name"));
  v.push_back(textVar("gain_checksum", json_checksum, "checksum.value of the JSON gain file"));
  v.push_back(numVar("gain_forced", 1, 1, {g.forced ? 1.0 : 0.0}, "1",
                     "1 if exported with --force past the safety checks"));
  v.push_back(numVar("Ts", 1, 1, {g.Ts}, "s", "sample time"));
  for (const runtime::DilqrcBlock& b : g.blocks) {
    const std::string sx = b.name == "horizontal" ? "_h" : b.name == "vertical" ? "_v" : "";
    const int nx = b.nx, nu = b.nu, ny = b.ny;
    v.push_back(numVar("K" + sx, nu, nx, b.K, "u per state unit", "state-feedback gain"));
    v.push_back(numVar("Ke" + sx, nu, nu, b.Ke, "u/(rad*s)", "integral gain (paper sign)"));
    v.push_back(numVar("F" + sx, nx, nx, b.F, "1", "observer A matrix (discrete, ZOH)"));
    v.push_back(numVar("Gu" + sx, nx, nu, b.Gu, "state unit per u", "observer B matrix, u part"));
    v.push_back(
        numVar("Gy" + sx, nx, ny, b.Gy, "state unit per output unit", "observer B matrix, y part"));
    v.push_back(numVar("u0" + sx, nu, 1, b.u0, "1", "input trim"));
    v.push_back(numVar("y0" + sx, ny, 1, b.y0, "rad | rpm", "output trim"));
    v.push_back(numVar("x0" + sx, nx, 1, b.x0, "state units", "observer operating point"));
    v.push_back(numVar("u_min" + sx, nu, 1, b.u_min, "1", "lower saturation limit"));
    v.push_back(numVar("u_max" + sx, nu, 1, b.u_max, "1", "upper saturation limit"));
    v.push_back(numVar("Kb" + sx, 1, 1, {b.Kb}, "rad per u", "back-calculation gain"));
    v.push_back(numVar("Ad" + sx, nx, nx, b.Ad, "1", "design model A sampled at Ts (ZOH)"));
    v.push_back(
        numVar("Bd" + sx, nx, nu, b.Bd, "state unit per u", "design model B sampled at Ts"));
    v.push_back(numVar("Cd" + sx, ny, nx, b.Cd, "output unit per state unit", "design model C"));
  }
  if (g.controller == "ccpidc") {
    const runtime::CcpidcGains& c = g.ccpidc;
    const std::pair<const char*, const runtime::PidTerm*> terms[4] = {
        {"hh", &c.h_to_uh}, {"vv", &c.v_to_uv}, {"hv", &c.h_to_uv}, {"vh", &c.v_to_uh}};
    for (const auto& [sx, t] : terms) {
      const std::string s = sx;
      v.push_back(numVar("P_" + s, 1, 1, {t->kp}, "1/rad", "proportional gain"));
      v.push_back(numVar("I_" + s, 1, 1, {t->ki}, "1/(rad*s)", "integral gain"));
      v.push_back(numVar("D_" + s, 1, 1, {t->kd}, "s/rad", "derivative gain"));
      v.push_back(numVar("Tf_" + s, 1, 1, {t->tf}, "s", "derivative filter time constant"));
    }
    v.push_back(numVar("Kb_h", 1, 1, {c.kb[0]}, "1/s", "back-calculation gain, u_h"));
    v.push_back(numVar("Kb_v", 1, 1, {c.kb[1]}, "1/s", "back-calculation gain, u_v"));
    v.push_back(numVar("u0_h", 1, 1, {c.u0[0]}, "1", "offset u_h"));
    v.push_back(numVar("u0_v", 1, 1, {c.u0[1]}, "1", "offset u_v"));
    v.push_back(numVar("u_min_h", 1, 1, {c.u_min[0]}, "1", "lower limit u_h"));
    v.push_back(numVar("u_max_h", 1, 1, {c.u_max[0]}, "1", "upper limit u_h"));
    v.push_back(numVar("u_min_v", 1, 1, {c.u_min[1]}, "1", "lower limit u_v"));
    v.push_back(numVar("u_max_v", 1, 1, {c.u_max[1]}, "1", "upper limit u_v"));
    v.push_back(textVar("derivative_on",
                        c.derivative_on == runtime::DerivativeOn::Error ? "error" : "measurement",
                        "derivative on the error or on -y"));
    v.push_back(textVar("anti_windup",
                        c.anti_windup == runtime::AntiWindup::BackCalculation ? "back_calculation"
                        : c.anti_windup == runtime::AntiWindup::Clamping      ? "clamping"
                                                                              : "none",
                        "anti-windup scheme"));
  }
  v.push_back(textVar("variables_sha256", variablesChecksum(v),
                      "SHA-256 over every variable above (see SCHEMA.md)"));
  return v;
}

namespace {

Variable matVar(const std::string& name, const Eigen::MatrixXd& m, const std::string& unit,
                const std::string& doc) {
  std::vector<double> v;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) v.push_back(m(i, j));
  return numVar(name, static_cast<int>(m.rows()), static_cast<int>(m.cols()), std::move(v), unit,
                doc);
}

std::string suffixOf(const std::string& block) {
  return block == "horizontal" ? "_h" : block == "vertical" ? "_v" : "";
}

/// One block's design variables (design_sha256 not included).
void addDesign(const PlaneDesign& p, const runtime::DilqrcBlock& b, std::vector<Variable>& v) {
  const std::string sx = suffixOf(p.name);
  v.push_back(textVar("design_plant" + sx, p.plant_source.empty() ? "unknown" : p.plant_source,
                      "how the design model was obtained"));
  v.push_back(matVar("A" + sx, p.A, "1/s",
                     "continuous design model x' = A x + B u (deviation from x0, u0)"));
  v.push_back(matVar("B" + sx, p.B, "state unit/s per u", "continuous design model input matrix"));
  v.push_back(matVar("C" + sx, p.C, "output unit per state unit",
                     "measured outputs y - y0 = C x (row 1: the angle)"));
  v.push_back(matVar("D" + sx, p.D, "output unit per u", "feedthrough (zero on the TRAS)"));
  v.push_back(matVar("Q" + sx, p.Q, "cost per state unit^2", "LQI plant-state weight"));
  v.push_back(matVar("R" + sx, p.R, "cost per u^2", "LQI input weight"));
  v.push_back(
      matVar("Qi" + sx, p.Qi, "cost per (rad*s)^2", "LQI integral weight: Q_aug = blkdiag(Q, Qi)"));
  v.push_back(textVar("integral" + sx, p.integral,
                      "integral weight convention: paper (Qi = angle weight of Q) or explicit"));
  v.push_back(matVar("L" + sx, p.L, "state unit/s per output unit",
                     "observer gain: xhat' = A xhat + B u + L (y - C xhat)"));
  v.push_back(textVar("observer" + sx, p.observer, "how L was chosen: factor, poles or kalman"));
  if (p.observer == "factor")
    v.push_back(numVar("observer_factor" + sx, 1, 1, {p.observer_factor}, "1",
                       "observer poles = factor * eig(A - B K)"));
  if (p.observer == "poles") {
    Eigen::MatrixXd ri(p.observer_poles.size(), 2);
    for (Eigen::Index i = 0; i < p.observer_poles.size(); ++i)
      ri(i, 0) = p.observer_poles[i].real(), ri(i, 1) = p.observer_poles[i].imag();
    v.push_back(matVar("observer_poles" + sx, ri, "1/s", "requested observer poles [re, im]"));
  }
  if (p.observer == "kalman") {
    v.push_back(matVar("Qn" + sx, p.Qn, "state unit^2/s",
                       "Kalman process noise intensity: L = lqe(A, eye, C, Qn, Rn)"));
    v.push_back(matVar("Rn" + sx, p.Rn, "output unit^2*s", "Kalman measurement noise intensity"));
  }
  v.push_back(matVar("Ad" + sx, p.Ad, "1",
                     "design model sampled by ZOH at Ts: x[k+1] = Ad x[k] + Bd u[k]"));
  v.push_back(matVar("Bd" + sx, p.Bd, "state unit per u", "sampled input matrix (ZOH)"));
  v.push_back(matVar("Cd" + sx, p.Cd, "output unit per state unit", "sampled output matrix (= C)"));
  v.push_back(matVar("Dd" + sx, p.Dd, "output unit per u", "sampled feedthrough (= D)"));
  std::vector<double> tracked;
  for (int t : b.tracked) tracked.push_back(t + 1.0);
  v.push_back(numVar("tracked" + sx, b.nu, 1, tracked, "1",
                     "rows of y the integrators track, 1-based: e = r - y(tracked)"));
  for (std::size_t i = 0; i < p.Gamma_S.size(); ++i)
    v.push_back(matVar("Gamma_S" + std::to_string(i + 1) + sx, p.Gamma_S[i], "s",
                       "runtime integrator gain for saturation pattern " + std::to_string(i + 1) +
                           " (bit j-1 = input j saturated): x_a += Gamma_S*(e + Kb*(u_sat - u)); "
                           "unsaturated: Ts*eye"));
}

}  // namespace

std::vector<Variable> designVariables(const GainSet& s) {
  std::vector<Variable> v;
  if (s.gains.controller != "dilqrc") return v;
  for (std::size_t i = 0; i < s.design.size() && i < s.gains.blocks.size(); ++i)
    addDesign(s.design[i], s.gains.blocks[i], v);
  if (v.empty()) return v;
  // Names the gain variables already define stay theirs (one definition per name).
  const std::vector<Variable> taken = variables(s.gains, "");
  std::vector<Variable> out;
  for (Variable& d : v) {
    bool clash = false;
    for (const Variable& t : taken) clash |= t.name == d.name;
    if (!clash) out.push_back(std::move(d));
  }
  out.push_back(textVar("design_sha256", variablesChecksum(out),
                        "SHA-256 over the design variables above (as variables_sha256)"));
  return out;
}

std::vector<Variable> fileVariables(const GainSet& s, const std::string& json_checksum) {
  std::vector<Variable> v = variables(s.gains, json_checksum);
  for (Variable& d : designVariables(s)) v.push_back(std::move(d));
  return v;
}

std::string variablesChecksum(const std::vector<Variable>& vars) {
  std::string s;
  for (const Variable& v : vars) {
    if (v.name == "variables_sha256" || v.name == "design_sha256") continue;
    if (v.is_text) {
      s += v.name + "='" + v.text + "';\n";
      continue;
    }
    s += v.name + "=" + std::to_string(v.rows) + "," + std::to_string(v.cols) + ":";
    for (std::size_t i = 0; i < v.values.size(); ++i) {
      if (i) s += ",";
      s += formatNumber(v.values[i]);
    }
    s += ";\n";
  }
  return runtime::sha256_hex(s);
}

namespace detail {
using runtime::json::Value;

std::string headerLines(const GainSet& s, const std::string& prefix, const std::string& cs) {
  std::ostringstream o;
  o << prefix << "TRAS controller gains '" << s.gains.name << "' (" << s.gains.controller << ", "
    << s.gains.structure << "), generated by " << s.provenance.tool << " on "
    << s.provenance.created_utc << "\n";
  // Every line of a multi-line description is a comment line.
  std::string d = s.gains.description;
  for (std::size_t at = d.find('\n'); at != std::string::npos; at = d.find('\n', at + 1))
    d.insert(at + 1, prefix);
  for (char& c : d)
    if (c == '\r') c = ' ';
  o << prefix << d << "\n";
  o << prefix << "From the gain file " << runtime::kGainFormat << "/" << runtime::kGainSchemaVersion
    << " with checksum " << cs << " (sha256, canonical JSON); schema: src/export/SCHEMA.md.\n";
  if (s.gains.forced) o << prefix << "WARNING: exported with --force past the safety checks.\n";
  o << prefix << "Values are exact (shortest round-trip decimal). Do not edit: variables_sha256\n"
    << prefix << "covers every variable and `tras verify` checks it.\n";
  return o.str();
}

std::string mNumber(double d) {
  std::string s = formatNumber(d);
  if (s == "-0") s = "-0.0";
  return s;
}

std::string matrixRows(const Variable& v, const char* open, const char* close, const char* sep) {
  std::string s;
  for (int i = 0; i < v.rows; ++i) {
    s += i ? sep : "";
    s += open;
    for (int j = 0; j < v.cols; ++j)
      s += (j ? ", " : "") + mNumber(v.values[static_cast<std::size_t>(i * v.cols + j)]);
    s += close;
  }
  return s;
}

double parseNumber(const std::string& tok, const std::string& path, const std::string& name) {
  std::string t;
  for (char c : tok)
    if (c != ' ' && c != '\t') t.push_back(c);
  if (t.empty()) throw InputError(path, name, "expected a number");
  Value v;
  const auto r = runtime::json::parse(t == "-0.0" ? "-0" : t);
  if (!r.ok || !r.value.isNumber())
    throw InputError(path, name, "expected a finite number, got '" + t + "'");
  return r.value.number;
}

/// Rows separated by `rowsep`, entries by ',' (braces already stripped for C).
void parseMatrix(const std::string& body, char rowsep, Variable& v, const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::stringstream rs(body);
  std::string row;
  while (std::getline(rs, row, rowsep)) {
    std::vector<double> r;
    std::stringstream es(row);
    std::string e;
    while (std::getline(es, e, ',')) r.push_back(parseNumber(e, path, v.name));
    rows.push_back(r);
  }
  v.rows = static_cast<int>(rows.size());
  v.cols = rows.empty() ? 0 : static_cast<int>(rows[0].size());
  for (const auto& r : rows) {
    if (static_cast<int>(r.size()) != v.cols)
      throw InputError(path, v.name, "rows of unequal length");
    v.values.insert(v.values.end(), r.begin(), r.end());
  }
}

}  // namespace detail
}  // namespace tras::exporter
