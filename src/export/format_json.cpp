// The canonical JSON gain file (tras-gains/1, SCHEMA.md): the document and its text. Its reader
// is the runtime's strict loader (runtime::loadGainFile), which verify() calls.
#include <cmath>
#include <complex>

#include "export/format_detail.hpp"

namespace tras::exporter {
namespace detail {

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

}  // namespace detail

namespace {
using detail::inputNames;
using detail::outputNames;
using detail::stateNames;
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
  put(o, "Ad",
      param(mat(b.Ad, b.nx, b.nx), "1", -kBig, kBig,
            "design model sampled at Ts (ZOH), deviation coordinates: x[k+1] = Ad x + Bd (u_sat - "
            "u0), y - y0 = Cd x; the loader recomputes the closed loop from it"));
  put(o, "Bd",
      param(mat(b.Bd, b.nx, b.nu), "state unit per u", -kBig, kBig,
            "design model input matrix sampled at Ts (ZOH)"));
  put(o, "Cd",
      param(mat(b.Cd, b.ny, b.nx), "output unit per state unit", -kBig, kBig,
            "design model output matrix (measured outputs y, the rows Gy is fed)"));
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

namespace detail {
std::string checksumOf(const GainSet& s) {
  return toDocument(s).find("checksum")->find("value")->string;
}
}  // namespace detail

}  // namespace tras::exporter
