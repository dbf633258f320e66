#include "export/formats.hpp"

#include <matio.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/sha256.hpp"
#include "util/error.hpp"

namespace tras::exporter {
namespace {
namespace fs = std::filesystem;
using runtime::json::formatNumber;
using runtime::json::Value;

// ---- document construction -------------------------------------------------------------------

Value str(const std::string& s) {
  Value v;
  v.type = Value::Type::String;
  v.string = s;
  return v;
}
Value num(double d) {
  Value v;
  if (!std::isfinite(d)) return v;  // null: infinite margins, undefined frequencies
  v.type = Value::Type::Number;
  v.number = d;
  return v;
}
Value boolean(bool b) {
  Value v;
  v.type = Value::Type::Bool;
  v.boolean = b;
  return v;
}
Value arr() {
  Value v;
  v.type = Value::Type::Array;
  return v;
}
Value obj() {
  Value v;
  v.type = Value::Type::Object;
  return v;
}
void put(Value& o, const std::string& k, Value v) {
  o.object.emplace_back(k, std::move(v));
}
Value vec(const std::vector<double>& x) {
  Value a = arr();
  for (double d : x) a.array.push_back(num(d));
  return a;
}
Value mat(const std::vector<double>& x, int rows, int cols) {
  Value a = arr();
  for (int i = 0; i < rows; ++i) {
    Value r = arr();
    for (int j = 0; j < cols; ++j)
      r.array.push_back(num(x[static_cast<std::size_t>(i * cols + j)]));
    a.array.push_back(std::move(r));
  }
  return a;
}
Value param(Value value, const std::string& unit, double lo, double hi, const std::string& doc) {
  Value p = obj();
  put(p, "value", std::move(value));
  put(p, "unit", str(unit));
  put(p, "min", num(lo));
  put(p, "max", num(hi));
  put(p, "doc", str(doc));
  return p;
}
Value strings(const std::vector<std::string>& s) {
  Value a = arr();
  for (const auto& x : s) a.array.push_back(str(x));
  return a;
}

constexpr double kBig = 1e9, kOff = 1e6;

std::vector<std::string> stateNames(const std::string& block) {
  std::vector<std::string> h = {"alpha_h [rad]", "S_h [angular momentum, model units]",
                                "rotor_h [rpm (inteco) or I_h*w_h (paper)]"};
  std::vector<std::string> v = {"alpha_v [rad]", "S_v [angular momentum, model units]",
                                "rotor_v [rpm (inteco) or I_v*w_v (paper)]"};
  if (block == "horizontal") return h;
  if (block == "vertical") return v;
  h.insert(h.end(), v.begin(), v.end());
  return h;
}
std::vector<std::string> outputNames(const runtime::DilqrcBlock& b) {
  if (b.name == "horizontal")
    return b.ny == 1 ? std::vector<std::string>{"alpha_h [rad]"}
                     : std::vector<std::string>{"alpha_h [rad]", "w_h [rpm]"};
  if (b.name == "vertical")
    return b.ny == 1 ? std::vector<std::string>{"alpha_v [rad]"}
                     : std::vector<std::string>{"alpha_v [rad]", "w_v [rpm]"};
  if (b.ny == 2) return {"alpha_h [rad]", "alpha_v [rad]"};
  return {"alpha_h [rad]", "alpha_v [rad]", "w_h [rpm]", "w_v [rpm]"};
}
std::vector<std::string> inputNames(const runtime::DilqrcBlock& b) {
  if (b.name == "horizontal") return {"u_h [1]"};
  if (b.name == "vertical") return {"u_v [1]"};
  return {"u_h [1]", "u_v [1]"};
}

Value blockValue(const runtime::DilqrcBlock& b) {
  Value o = obj();
  put(o, "name", str(b.name));
  put(o, "nx", num(b.nx));
  put(o, "nu", num(b.nu));
  put(o, "ny", num(b.ny));
  put(o, "inputs", strings(inputNames(b)));
  put(o, "outputs", strings(outputNames(b)));
  put(o, "states", strings(stateNames(b.name)));
  put(o, "Ts", param(num(b.Ts), "s", 1e-4, 1, "sample time of this block (equals the file's Ts)"));
  put(o, "K",
      param(mat(b.K, b.nu, b.nx), "u per state unit", -kBig, kBig,
            "state-feedback gain, u = u0 - K xhat + Ke x_a"));
  put(o, "Ke",
      param(mat(b.Ke, b.nu, b.nu), "u/(rad*s)", -kBig, kBig,
            "integral gain (paper sign), x_a' = r - y_tracked + Kb (u_sat - u)"));
  put(o, "F",
      param(mat(b.F, b.nx, b.nx), "1", -kBig, kBig,
            "observer transition: xhat[k+1] = F xhat + Gu (u_sat - u0) + Gy (y - y0)"));
  put(o, "Gu",
      param(mat(b.Gu, b.nx, b.nu), "state unit per u", -kBig, kBig,
            "observer input matrix (fed the saturated input)"));
  put(o, "Gy",
      param(mat(b.Gy, b.nx, b.ny), "state unit per output unit", -kBig, kBig,
            "observer output-injection matrix"));
  put(o, "u0", param(vec(b.u0), "1", -1, 1, "input trim (absolute, normalised, +-1 = +-24 V)"));
  put(o, "y0", param(vec(b.y0), "rad | rpm (see outputs)", -kOff, kOff, "output trim (absolute)"));
  put(o, "x0",
      param(vec(b.x0), "state units (see states)", -kOff, kOff,
            "design operating point of the observer state (absolute)"));
  put(o, "u_min", param(vec(b.u_min), "1", -1, 1, "lower saturation limit (absolute)"));
  put(o, "u_max", param(vec(b.u_max), "1", -1, 1, "upper saturation limit (absolute)"));
  put(o, "Kb",
      param(num(b.Kb), "rad per u", 0, 1e3,
            "back-calculation anti-windup gain (0 disables; paper 1)"));
  Value t = obj();
  Value idx = arr();
  for (int i : b.tracked) idx.array.push_back(num(i));
  put(t, "value", std::move(idx));
  put(t, "doc", str("0-based rows of y tracked by the integrators: e_i = r_i - y[tracked[i]]"));
  put(o, "tracked", std::move(t));
  return o;
}

Value pidValue(const runtime::PidTerm& t, const std::string& what) {
  Value o = obj();
  put(o, "kp", param(num(t.kp), "1/rad", -kOff, kOff, what + ": proportional gain"));
  put(o, "ki", param(num(t.ki), "1/(rad*s)", -kOff, kOff, what + ": integral gain"));
  put(o, "kd", param(num(t.kd), "s/rad", -kOff, kOff, what + ": derivative gain"));
  put(o, "tf", param(num(t.tf), "s", 0, 10, what + ": derivative filter time constant (N = 1/tf)"));
  return o;
}

Value ccpidcValue(const runtime::CcpidcGains& g) {
  Value o = obj();
  put(o, "h_to_uh", pidValue(g.h_to_uh, "e_h -> u_h"));
  put(o, "v_to_uv", pidValue(g.v_to_uv, "e_v -> u_v"));
  put(o, "h_to_uv", pidValue(g.h_to_uv, "e_h -> u_v (cross)"));
  put(o, "v_to_uh", pidValue(g.v_to_uh, "e_v -> u_h (cross)"));
  put(o, "derivative_on",
      str(g.derivative_on == runtime::DerivativeOn::Error ? "error" : "measurement"));
  put(o, "anti_windup",
      str(g.anti_windup == runtime::AntiWindup::BackCalculation ? "back_calculation"
          : g.anti_windup == runtime::AntiWindup::Clamping      ? "clamping"
                                                                : "none"));
  put(o, "Ts", param(num(g.Ts), "s", 1e-4, 1, "sample time (equals the file's Ts)"));
  put(o, "Kb",
      param(vec({g.kb[0], g.kb[1]}), "1/s", 0, 1e3,
            "back-calculation gain per output [u_h, u_v] (Ts*Kb < 2)"));
  put(o, "u_min", param(vec({g.u_min[0], g.u_min[1]}), "1", -1, 1, "lower limits [u_h, u_v]"));
  put(o, "u_max", param(vec({g.u_max[0], g.u_max[1]}), "1", -1, 1, "upper limits [u_h, u_v]"));
  put(o, "u0", param(vec({g.u0[0], g.u0[1]}), "1", -1, 1, "offsets (feed-forward) [u_h, u_v]"));
  return o;
}

Value complexList(const std::vector<std::complex<double>>& z) {
  Value a = arr();
  for (const auto& c : z) a.array.push_back(vec({c.real(), c.imag()}));
  return a;
}

// ---- JSON text -------------------------------------------------------------------------------

void escaped(std::string& out, const std::string& s) {
  // The canonical form's escaping (a single-member canonical() call would do the same).
  Value v = str(s);
  out += runtime::json::canonical(v);
}
bool flat(const Value& v) {  // numbers, or arrays of numbers: one line
  if (!v.isArray()) return v.type != Value::Type::Object;
  for (const Value& x : v.array)
    if (x.isObject() || (x.isArray() && !flat(x))) return false;
  for (const Value& x : v.array)
    if (x.isArray())
      for (const Value& y : x.array)
        if (y.isArray()) return false;
  return true;
}
void pretty(std::string& out, const Value& v, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (v.isObject()) {
    if (v.object.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    for (std::size_t i = 0; i < v.object.size(); ++i) {
      out += pad + "  ";
      escaped(out, v.object[i].first);
      out += ": ";
      pretty(out, v.object[i].second, indent + 2);
      out += i + 1 < v.object.size() ? ",\n" : "\n";
    }
    out += pad + "}";
  } else if (v.isArray() && !(flat(v) && !(v.array.size() > 1 && v.array[0].isArray()))) {
    out += "[\n";
    for (std::size_t i = 0; i < v.array.size(); ++i) {
      out += pad + "  ";
      pretty(out, v.array[i], indent + 2);
      out += i + 1 < v.array.size() ? ",\n" : "\n";
    }
    out += pad + "]";
  } else {
    out += runtime::json::canonical(v);  // one line: numbers in shortest round-trip form
  }
}

// ---- variables -------------------------------------------------------------------------------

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

std::string mNumber(double d) {
  std::string s = formatNumber(d);
  if (s == "-0") s = "-0.0";
  return s;
}

}  // namespace

runtime::json::Value toDocument(const GainSet& s) {
  const runtime::GainFile& g = s.gains;
  Value d = obj();
  put(d, "format", str(runtime::kGainFormat));
  put(d, "schema_version", num(runtime::kGainSchemaVersion));
  put(d, "name", str(g.name));
  put(d, "description", str(g.description));
  put(d, "controller", str(g.controller));
  put(d, "structure", str(g.structure));
  put(d, "Ts", param(num(g.Ts), "s", 1e-4, 1, "sample time of the controller step"));
  Value disc = obj();
  if (g.controller == "dilqrc") {
    put(disc, "observer", str("zoh"));
    put(disc, "observer_form",
        str("continuous observer xhat' = (A - L C) xhat + B u + L y discretised by zero-order "
            "hold with [u; y] held over the sample: [F, [Gu Gy]] = c2d(A - L C, [B L], Ts, zoh)"));
    put(disc, "integrator",
        str("exact over the sample for the current saturation pattern (forward Euler, "
            "x_a += Ts e, when unsaturated)"));
    put(disc, "control_law", str("u = u0 - K xhat + Ke x_a; u_sat = min(max(u, u_min), u_max)"));
    put(disc, "plant_model_for_analysis", str("zoh"));
  } else {
    put(disc, "derivative", str("backward_euler"));
    put(disc, "integrator", str("forward_euler"));
  }
  put(d, "discretisation", std::move(disc));
  if (g.controller == "dilqrc") {
    Value b = arr();
    for (const auto& blk : g.blocks) b.array.push_back(blockValue(blk));
    put(d, "blocks", std::move(b));
  } else {
    put(d, "ccpidc", ccpidcValue(g.ccpidc));
  }
  Value an = obj();
  put(an, "loop", str("broken at the plant input; margins of the loop sampled at Ts (plant ZOH)"));
  Value loops = arr();
  for (const LoopAnalysis& a : s.analysis) {
    Value l = obj();
    put(l, "name", str(a.name));
    put(l, "eigenvalues_continuous", complexList(a.eig_continuous));
    put(l, "eigenvalues_sampled", complexList(a.eig_sampled));
    put(l, "spectral_radius", num(a.spectral_radius));
    if (a.has_margins) {
      put(l, "gain_margin_db", num(a.gain_margin_db));
      put(l, "gm_frequency_rad_s", num(a.gm_frequency));
      put(l, "phase_margin_deg", num(a.phase_margin_deg));
      put(l, "pm_frequency_rad_s", num(a.pm_frequency));
      put(l, "gain_margin_db_continuous", num(a.gain_margin_db_continuous));
      put(l, "phase_margin_deg_continuous", num(a.phase_margin_deg_continuous));
    }
    loops.array.push_back(std::move(l));
  }
  put(an, "loops", std::move(loops));
  put(d, "analysis", std::move(an));
  Value sf = obj();
  put(sf, "passed", boolean(s.safety_passed));
  put(sf, "forced", boolean(g.forced));
  put(sf, "min_gain_margin_db", num(s.thresholds.min_gain_margin_db));
  put(sf, "min_phase_margin_deg", num(s.thresholds.min_phase_margin_deg));
  put(sf, "max_spectral_radius", num(s.thresholds.max_spectral_radius));
  put(sf, "violations", strings(s.violations));
  put(d, "safety", std::move(sf));
  Value pv = obj();
  put(pv, "tool", str(s.provenance.tool));
  put(pv, "created_utc", str(s.provenance.created_utc));
  Value files = arr();
  for (const SourceFile& f : s.provenance.files) {
    Value x = obj();
    put(x, "role", str(f.role));
    put(x, "path", str(f.path));
    put(x, "sha256", str(f.sha256));
    files.array.push_back(std::move(x));
  }
  put(pv, "files", std::move(files));
  put(pv, "plant_sources", strings(s.provenance.plant_sources));
  if (!s.provenance.campaign.empty()) {
    Value c = obj();
    put(c, "name", str(s.provenance.campaign));
    put(c, "run_id", str(s.provenance.run_id));
    put(c, "journal_fnv1a64", str(s.provenance.campaign_fnv1a64));
    put(pv, "campaign", std::move(c));
  }
  put(d, "provenance", std::move(pv));
  Value cs = obj();
  put(cs, "algorithm", str(runtime::kChecksumAlgorithm));
  put(cs, "value", str(runtime::gainChecksum(d)));
  put(d, "checksum", std::move(cs));
  return d;
}

std::string toJson(const GainSet& s) {
  std::string out;
  pretty(out, toDocument(s), 0);
  out += "\n";
  return out;
}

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

std::string variablesChecksum(const std::vector<Variable>& vars) {
  std::string s;
  for (const Variable& v : vars) {
    if (v.name == "variables_sha256") continue;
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

namespace {
std::string checksumOf(const GainSet& s) {
  return toDocument(s).find("checksum")->find("value")->string;
}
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
std::string escapeM(const std::string& s) {
  std::string r;
  for (char c : s) {
    r.push_back(c);
    if (c == '\'') r.push_back('\'');
  }
  return r;
}
std::string escapeC(const std::string& s) {
  std::string r;
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';  // no raw control characters in a literal
    if (c == '"' || c == '\\') r.push_back('\\');
    r.push_back(c);
  }
  return r;
}
}  // namespace

std::string toMScript(const GainSet& s) {
  const std::string cs = checksumOf(s);
  std::ostringstream o;
  o << headerLines(s, "% ", cs);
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
      o << mNumber(v.values[0]) << ";";
    } else {
      o << "[";
      for (int i = 0; i < v.rows; ++i) {
        if (i) o << "; ";
        for (int j = 0; j < v.cols; ++j)
          o << (j ? ", " : "") << mNumber(v.values[static_cast<std::size_t>(i * v.cols + j)]);
      }
      o << "];";
    }
    o << "  % " << (v.unit.empty() ? "" : "[" + v.unit + "] ") << v.doc << "\n";
  }
  return o.str();
}

std::string toCHeader(const GainSet& s) {
  const std::string cs = checksumOf(s);
  std::ostringstream o;
  o << headerLines(s, "// ", cs);
  o << "// Names: tras_<variable> (variables as in the .m file; matrices row-major [rows][cols]).\n"
       "// No dependencies; C99 or C++11 and later.\n"
       "#ifndef TRAS_GAINS_H\n#define TRAS_GAINS_H\n"
       "#ifdef __cplusplus\n#define TRAS_GAINS_CONST static constexpr\n#else\n"
       "#define TRAS_GAINS_CONST static const\n#endif\n";
  for (const Variable& v : variables(s.gains, cs)) {
    o << "TRAS_GAINS_CONST ";
    if (v.is_text) {
      o << "char tras_" << v.name << "[] = \"" << escapeC(v.text) << "\";";
    } else if (v.rows == 1 && v.cols == 1) {
      o << "double tras_" << v.name << " = " << mNumber(v.values[0]) << ";";
    } else {
      o << "double tras_" << v.name << "[" << v.rows << "][" << v.cols << "] = {";
      for (int i = 0; i < v.rows; ++i) {
        o << (i ? ", {" : "{");
        for (int j = 0; j < v.cols; ++j)
          o << (j ? ", " : "") << mNumber(v.values[static_cast<std::size_t>(i * v.cols + j)]);
        o << "}";
      }
      o << "};";
    }
    o << "  // " << (v.unit.empty() ? "" : "[" + v.unit + "] ") << v.doc << "\n";
  }
  o << "#undef TRAS_GAINS_CONST\n#endif  // TRAS_GAINS_H\n";
  return o.str();
}

void writeMat(const GainSet& s, const std::string& path) {
  const std::string cs = checksumOf(s);
  std::string header = "MATLAB 5.0 MAT-file, TRAS gains " + s.gains.name + ", checksum " + cs;
  header.resize(std::min<std::size_t>(header.size(), 116));
  mat_t* m = Mat_CreateVer(path.c_str(), header.c_str(), MAT_FT_MAT5);
  if (!m) throw InputError(path, "", "cannot create the .mat file");
  for (const Variable& v : variables(s.gains, cs)) {
    matvar_t* var = nullptr;
    std::vector<double> colmajor;
    std::string text = v.text;
    if (v.is_text) {
      size_t dims[2] = {1, text.size()};
      var = Mat_VarCreate(v.name.c_str(), MAT_C_CHAR, MAT_T_UINT8, 2, dims, text.data(), 0);
    } else {
      colmajor.resize(v.values.size());
      for (int i = 0; i < v.rows; ++i)
        for (int j = 0; j < v.cols; ++j)
          colmajor[static_cast<std::size_t>(j * v.rows + i)] =
              v.values[static_cast<std::size_t>(i * v.cols + j)];
      size_t dims[2] = {static_cast<size_t>(v.rows), static_cast<size_t>(v.cols)};
      var = Mat_VarCreate(v.name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, colmajor.data(), 0);
    }
    const int rc = var ? Mat_VarWrite(m, var, MAT_COMPRESSION_NONE) : 1;
    if (var) Mat_VarFree(var);
    if (rc != 0) {
      Mat_Close(m);
      throw InputError(path, v.name, "cannot write the variable to the .mat file");
    }
  }
  Mat_Close(m);
}

// ---- reading back ------------------------------------------------------------------------------

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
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

std::vector<Variable> readM(const std::string& path) {
  std::vector<Variable> out;
  std::stringstream in(slurp(path));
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

std::vector<Variable> readH(const std::string& path) {
  std::vector<Variable> out;
  std::stringstream in(slurp(path));
  std::string line;
  const std::string lead = "TRAS_GAINS_CONST ";
  while (std::getline(in, line)) {
    if (line.rfind(lead, 0) != 0) continue;
    std::string rest = line.substr(lead.size());
    Variable v;
    const auto eq = rest.find(" = ");
    if (eq == std::string::npos) throw InputError(path, line, "expected a declaration");
    std::string decl = rest.substr(0, eq);
    const bool text = decl.rfind("char tras_", 0) == 0;
    if (!text && decl.rfind("double tras_", 0) != 0)
      throw InputError(path, line, "expected 'double tras_NAME' or 'char tras_NAME[]'");
    decl = decl.substr(text ? 10 : 12);
    const auto br = decl.find('[');
    v.name = decl.substr(0, br);
    std::string init = rest.substr(eq + 3);
    const auto semi = init.rfind(';');
    if (semi == std::string::npos) throw InputError(path, v.name, "expected ';'");
    init = init.substr(0, semi);
    if (text) {
      v.is_text = true;
      if (init.size() < 2 || init.front() != '"' || init.back() != '"')
        throw InputError(path, v.name, "expected a string literal");
      for (std::size_t i = 1; i + 1 < init.size(); ++i) {
        if (init[i] == '\\') ++i;
        v.text.push_back(init[i]);
      }
      v.rows = 1, v.cols = static_cast<int>(v.text.size());
    } else if (br == std::string::npos) {
      v.values = {parseNumber(init, path, v.name)};
    } else {
      int r = 0, c = 0;
      if (std::sscanf(decl.c_str() + br, "[%d][%d]", &r, &c) != 2)
        throw InputError(path, v.name, "expected [rows][cols]");
      // {{a, b}, {c, d}} -> rows separated by '|'
      std::string body;
      for (std::size_t i = 1; i + 1 < init.size(); ++i) body.push_back(init[i]);
      std::string flat;
      for (std::size_t i = 0; i < body.size(); ++i) {
        if (body[i] == '{') continue;
        if (body[i] == '}') {
          flat.push_back('|');
          while (i + 1 < body.size() && (body[i + 1] == ',' || body[i + 1] == ' ')) ++i;
          continue;
        }
        flat.push_back(body[i]);
      }
      if (!flat.empty() && flat.back() == '|') flat.pop_back();
      parseMatrix(flat, '|', v, path);
      if (v.rows != r || v.cols != c)
        throw InputError(path, v.name,
                         "declared [" + std::to_string(r) + "][" + std::to_string(c) +
                             "] does not match the initialiser");
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<Variable> readMat(const std::string& path) {
  mat_t* m = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (!m) throw InputError(path, "", "cannot open as a .mat file");
  std::vector<Variable> out;
  std::string error;
  while (matvar_t* var = Mat_VarReadNext(m)) {
    Variable v;
    v.name = var->name ? var->name : "";
    if (var->rank != 2) {
      error = v.name + ": expected a 2-D variable";
    } else if (var->class_type == MAT_C_CHAR) {
      v.is_text = true;
      const std::size_t n = var->dims[0] * var->dims[1];
      const auto* bytes = static_cast<const unsigned char*>(var->data);
      const std::size_t width = var->data_size > 0 ? static_cast<std::size_t>(var->data_size) : 1;
      for (std::size_t i = 0; bytes && i < n; ++i)
        v.text.push_back(static_cast<char>(bytes[i * width]));
      v.rows = 1, v.cols = static_cast<int>(v.text.size());
    } else if (var->class_type == MAT_C_DOUBLE && var->data_type == MAT_T_DOUBLE &&
               !var->isComplex) {
      v.rows = static_cast<int>(var->dims[0]);
      v.cols = static_cast<int>(var->dims[1]);
      const auto* d = static_cast<const double*>(var->data);
      v.values.resize(static_cast<std::size_t>(v.rows * v.cols));
      for (int i = 0; d && i < v.rows; ++i)
        for (int j = 0; j < v.cols; ++j)
          v.values[static_cast<std::size_t>(i * v.cols + j)] =
              d[static_cast<std::size_t>(j * v.rows + i)];
    } else {
      error = v.name + ": expected a real double matrix or a char array";
    }
    Mat_VarFree(var);
    if (!error.empty()) break;
    out.push_back(std::move(v));
  }
  Mat_Close(m);
  if (!error.empty()) throw InputError(path, "", error);
  return out;
}

const Variable* findVar(const std::vector<Variable>& vs, const std::string& name) {
  for (const Variable& v : vs)
    if (v.name == name) return &v;
  return nullptr;
}

std::string formatOf(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".json") return "json";
  if (ext == ".mat") return "mat";
  if (ext == ".m") return "m";
  if (ext == ".h" || ext == ".hpp") return "h";
  return "";
}

std::string summaryOf(const runtime::GainFile& f) {
  std::ostringstream o;
  char buf[256];
  o << "gain file " << f.name << ": " << f.controller << " (" << f.structure << "), schema "
    << runtime::kGainFormat << "/" << f.schema_version << ", Ts = " << formatNumber(f.Ts)
    << " s, checksum " << f.checksum.substr(0, 16) << "...\n";
  for (const runtime::DilqrcBlock& b : f.blocks) {
    std::snprintf(buf, sizeof buf, "  %-10s nx=%d nu=%d ny=%d  K = [", b.name.c_str(), b.nx, b.nu,
                  b.ny);
    o << buf;
    for (std::size_t i = 0; i < b.K.size(); ++i) o << (i ? " " : "") << formatNumber(b.K[i]);
    o << "]  Ke = [";
    for (std::size_t i = 0; i < b.Ke.size(); ++i) o << (i ? " " : "") << formatNumber(b.Ke[i]);
    o << "]  Kb = " << formatNumber(b.Kb) << "  u in [";
    for (std::size_t i = 0; i < b.u_min.size(); ++i)
      o << (i ? "; " : "") << formatNumber(b.u_min[i]) << ", " << formatNumber(b.u_max[i]);
    o << "]\n";
  }
  if (f.controller == "ccpidc") {
    const runtime::CcpidcGains& c = f.ccpidc;
    const std::pair<const char*, const runtime::PidTerm*> t[4] = {{"h_to_uh", &c.h_to_uh},
                                                                  {"v_to_uv", &c.v_to_uv},
                                                                  {"h_to_uv", &c.h_to_uv},
                                                                  {"v_to_uh", &c.v_to_uh}};
    for (const auto& [n, p] : t) {
      std::snprintf(buf, sizeof buf, "  %-8s kp=%.6g ki=%.6g kd=%.6g tf=%.6g\n", n, p->kp, p->ki,
                    p->kd, p->tf);
      o << buf;
    }
  }
  if (const Value* an = f.document.find("analysis"))
    if (const Value* loops = an->find("loops"))
      for (const Value& l : loops->array) {
        auto g = [&](const char* k) {
          const Value* x = l.find(k);
          if (!x || !x->isNumber()) return std::string("-");
          char b[32];
          std::snprintf(b, sizeof b, "%.4g", x->number);
          return std::string(b);
        };
        o << "  analysis " << l.find("name")->string << ": spectral radius "
          << g("spectral_radius");
        if (l.find("gain_margin_db"))
          o << ", GM " << g("gain_margin_db") << " dB, PM " << g("phase_margin_deg")
            << " deg (sampled loop)\n";
        else
          o << " (MIMO loop: no margins)\n";
      }
  o << "  safety: " << (f.forced ? "FORCED past failed checks" : "checks passed") << "\n";
  return o.str();
}

}  // namespace

std::vector<Variable> readVariables(const std::string& path) {
  const std::string f = formatOf(path);
  if (f == "m") return readM(path);
  if (f == "h") return readH(path);
  if (f == "mat") return readMat(path);
  throw InputError(path, "", "expected a .m, .h or .mat file");
}

Verification verify(const std::string& path, double expected_Ts) {
  Verification r;
  r.format = formatOf(path);
  runtime::LoadOptions lo;
  lo.expected_Ts = expected_Ts;
  if (r.format == "json") {
    const runtime::LoadResult lr = runtime::loadGainFile(path, lo);
    if (!lr.status.ok) {
      r.error = lr.status.message();
      return r;
    }
    r.ok = true;
    r.summary = summaryOf(lr.file);
    return r;
  }
  if (r.format.empty()) {
    r.error = path + ": unknown format (expected .json, .mat, .m or .h)";
    return r;
  }
  std::vector<Variable> vars;
  try {
    vars = readVariables(path);
  } catch (const InputError& e) {
    r.error = e.what();
    return r;
  }
  auto refuse = [&](const std::string& why) {
    r.error = path + ": " + why;
    return r;
  };
  const Variable* fmt = findVar(vars, "gain_format");
  if (!fmt || !fmt->is_text) return refuse("gain_format: missing");
  if (fmt->text !=
      std::string(runtime::kGainFormat) + "/" + std::to_string(runtime::kGainSchemaVersion))
    return refuse("gain_format: expected tras-gains/1, got " + fmt->text);
  const Variable* vs = findVar(vars, "variables_sha256");
  if (!vs || !vs->is_text) return refuse("variables_sha256: missing");
  const std::string actual = variablesChecksum(vars);
  if (vs->text != actual)
    return refuse("variables_sha256: mismatch: the file says " + vs->text +
                  ", its variables hash to " + actual + " (file modified after export?)");
  for (const Variable& v : vars) {
    if (v.is_text) continue;
    if (static_cast<int>(v.values.size()) != v.rows * v.cols) return refuse(v.name + ": bad size");
    for (double d : v.values)
      if (!std::isfinite(d)) return refuse(v.name + ": expected finite values");
  }
  const Variable* ts = findVar(vars, "Ts");
  if (!ts || ts->is_text || ts->values.size() != 1 || !(ts->values[0] >= 1e-4) ||
      !(ts->values[0] <= 1))
    return refuse("Ts: expected a sample time in [1e-4, 1] s");
  if (expected_Ts > 0 && std::abs(ts->values[0] - expected_Ts) > 1e-12 * expected_Ts)
    return refuse("Ts: the file's sample time differs from the rig's");
  for (const char* sx : {"", "_h", "_v"}) {
    const Variable* lo_ = findVar(vars, std::string("u_min") + sx);
    const Variable* hi_ = findVar(vars, std::string("u_max") + sx);
    if (!lo_ || !hi_) continue;
    for (std::size_t i = 0; i < lo_->values.size() && i < hi_->values.size(); ++i)
      if (!(lo_->values[i] < hi_->values[i]) || lo_->values[i] < -1 || hi_->values[i] > 1)
        return refuse(std::string("u_min") + sx + ": expected -1 <= u_min < u_max <= 1");
  }
  const Variable* gain_name = findVar(vars, "gain_name");
  const Variable* gain_checksum = findVar(vars, "gain_checksum");
  if (!gain_name || !gain_checksum)
    return refuse("gain_name, gain_checksum: expected both (written by every export)");
  std::ostringstream o;
  o << r.format << " gain export " << gain_name->text << ": " << vars.size()
    << " variables, variables_sha256 ok, from gain file " << gain_checksum->text << "\n";
  // Cross-check against the JSON next to it, when present.
  const fs::path json = fs::path(path).replace_extension(".json");
  if (fs::exists(json)) {
    const runtime::LoadResult lr = runtime::loadGainFile(json.string(), lo);
    if (!lr.status.ok) return refuse("the gain file next to it is invalid: " + lr.status.message());
    const std::vector<Variable> ref = variables(lr.file, lr.file.checksum);
    if (variablesChecksum(ref) != actual)
      return refuse("differs from the gain file " + json.string() + " next to it");
    o << "  identical to " << json.string() << "\n" << summaryOf(lr.file);
  }
  if (const Variable* f = findVar(vars, "gain_forced");
      f && !f->values.empty() && f->values[0] != 0)
    o << "  WARNING: exported with --force past failed safety checks\n";
  r.ok = true;
  r.summary = o.str();
  return r;
}

}  // namespace tras::exporter
