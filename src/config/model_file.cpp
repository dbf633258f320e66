#include "config/model_file.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "config/csv.hpp"
#include "config/node.hpp"
#include "util/error.hpp"

namespace tras::config {
namespace {

using model::Characteristic;

template <class P>
struct Binding {
  ParamInfo info;
  double P::*member;
};

const std::vector<Binding<model::IntecoParams<double>>>& intecoBindings() {
  using P = model::IntecoParams<double>;
  static const std::vector<Binding<P>> b = {
      {{"inv_I_h", "rpm/s", "tail rotor speed gain 1/I_h per unit u_h"}, &P::inv_I_h},
      {{"inv_I_v", "rpm/s", "main rotor speed gain 1/I_v per unit u_v"}, &P::inv_I_v},
      {{"l_t", "m", "tail rotor thrust arm"}, &P::l_t},
      {{"l_m", "m", "main rotor thrust arm"}, &P::l_m},
      {{"D_h", "kg m^2", "azimuth inertia J_h = D_h cos^2(a_v) + E_h"}, &P::D_h},
      {{"E_h", "kg m^2", "azimuth inertia, constant part"}, &P::E_h},
      {{"J_v", "kg m^2", "pitch inertia"}, &P::J_v},
      {{"k_fh", "N m s/rad", "azimuth viscous friction"}, &P::k_fh},
      {{"k_fv", "N m s/rad", "pitch viscous friction"}, &P::k_fv},
      {{"g_c", "N m", "gravity/counterweight torque, cos term"}, &P::g_c},
      {{"g_s", "N m", "gravity/counterweight torque, sin term"}, &P::g_s},
      {{"k_c", "kg m^2", "centrifugal coupling k_c W_h^2 sin cos"}, &P::k_c},
      {{"k_hv", "N m", "tail motor reaction torque on pitch per unit u_h"}, &P::k_hv},
      {{"c_vh", "N m", "main motor reaction torque on azimuth per unit u_v"}, &P::c_vh},
      {{"a_h", "N m s/(rad rpm)", "tail rotor-speed damping (0 = off, as the book)"}, &P::a_h},
      {{"a_v", "N m s/(rad rpm)", "main rotor-speed damping (0 = off, as the book)"}, &P::a_v},
      {{"k_spring", "N m/rad", "cable restoring torque on azimuth, -k_spring a_h (optional, 0)",
        true},
       &P::k_spring},
  };
  return b;
}

const std::vector<Binding<model::PaperParams<double>>>& paperBindings() {
  using P = model::PaperParams<double>;
  static const std::vector<Binding<P>> b = {
      {{"A1", "N m", "mechanical constant (A1 - B1 is the cos gravity torque, D4b)"}, &P::A1},
      {{"B1", "N m", "mechanical constant"}, &P::B1},
      {{"C1", "kg m", "mechanical constant (g C1 is the sin gravity torque)"}, &P::C1},
      {{"g", "m/s^2", "gravitational acceleration"}, &P::g},
      {{"I_h", "s/rpm", "tail rotor state scaling x3 = I_h w_h (not an inertia, D9)"}, &P::I_h},
      {{"I_v", "s/rpm", "main rotor state scaling x6 = I_v w_v (not an inertia, D9)"}, &P::I_v},
      {{"J_h", "kg m^2", "inertia about the vertical axis"}, &P::J_h},
      {{"J_v", "kg m^2", "inertia about the horizontal axis"}, &P::J_v},
      {{"k_h", "N m s/rad", "azimuth friction"}, &P::k_h},
      {{"k_v", "N m s/rad", "pitch friction"}, &P::k_v},
      {{"l_m", "m", "main rotor arm"}, &P::l_m},
      {{"l_t", "m", "tail rotor arm"}, &P::l_t},
      {{"a1", "N m s/(rad rpm)", "tail rotor-speed damping (sign corrected, D3)"}, &P::a1},
      {{"a2", "N m s/(rad rpm)", "main rotor-speed damping (spurious k_v removed, D5)"}, &P::a2},
  };
  return b;
}

template <class P>
std::vector<ParamInfo> infos(const std::vector<Binding<P>>& b) {
  std::vector<ParamInfo> v;
  v.reserve(b.size());
  for (const auto& x : b) v.push_back(x.info);
  return v;
}

/// Plausible magnitudes of a lab helicopter's parameters (both models): |v| <= hi, and |v| >= lo
/// unless v = 0 where a term may be off (lo_zero). Roughly four decades around the INTECO rig's
/// values, so a typo in an exponent (J_v = 1e308, 1e-300) or a unit slip by 10^6 is refused while
/// any identified or hand-tuned model of a real rig loads.
struct Plausible {
  const char* key;
  double lo, hi;
  bool zero_ok;
};
constexpr Plausible kPlausible[] = {
    {"inv_I_h", 1.0, 1e7, false},  {"inv_I_v", 1.0, 1e7, false}, {"l_t", 1e-3, 10, false},
    {"l_m", 1e-3, 10, false},      {"D_h", 1e-6, 100, true},     {"E_h", 1e-6, 100, false},
    {"J_v", 1e-6, 100, false},     {"J_h", 1e-6, 100, false},    {"k_fh", 1e-9, 100, true},
    {"k_fv", 1e-9, 100, true},     {"k_h", 1e-9, 100, true},     {"k_v", 1e-9, 100, true},
    {"g_c", 1e-9, 1e3, true},      {"g_s", 1e-9, 1e3, true},     {"k_c", 1e-9, 100, true},
    {"k_hv", 1e-9, 100, true},     {"c_vh", 1e-9, 100, true},    {"a_h", 1e-12, 1, true},
    {"a_v", 1e-12, 1, true},       {"a1", 1e-12, 1, true},       {"a2", 1e-12, 1, true},
    {"k_spring", 1e-9, 1e3, true}, {"A1", 1e-9, 1e3, true},      {"B1", 1e-9, 1e3, true},
    {"C1", 1e-9, 1e3, true},       {"g", 0.1, 100, true},        {"I_h", 1e-9, 1, false},
    {"I_v", 1e-9, 1, false},
};

void checkPlausible(const Node& params, const char* key, double v) {
  for (const Plausible& r : kPlausible) {
    if (std::string(key) != r.key) continue;
    const double a = std::abs(v);
    if ((v == 0 && r.zero_ok) || (a >= r.lo && a <= r.hi)) return;
    std::ostringstream s;
    s << "implausible value " << v << " (expected |value| in [" << r.lo << ", " << r.hi << "]"
      << (r.zero_ok ? " or 0" : "") << " for a lab rig; a typo in the exponent or the unit?)";
    const Node n = params[key];
    n["value"].fail(s.str());
  }
}

template <class P>
void readParameters(const Node& params, const std::vector<Binding<P>>& bindings, P& p) {
  std::vector<const char*> keys;
  keys.reserve(bindings.size());
  for (const auto& b : bindings) keys.push_back(b.info.key);
  // allowOnly takes an initializer_list; check unknown keys by hand for a runtime list.
  if (!params.isMap()) params.fail("expected a mapping of parameters");
  for (const auto& kv : params.raw()) {
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    for (const char* key : keys) ok = ok || k == key;
    if (!ok) {
      std::string list;
      for (const char* key : keys) list += (list.empty() ? "" : ", ") + std::string(key);
      throw InputError(params.file(), params.path() + "." + k,
                       "unknown parameter (expected: " + list + ") (line " +
                           std::to_string(kv.first.Mark().line + 1) + ")");
    }
  }
  for (const auto& b : bindings) {
    if (b.info.optional && !params.has(b.info.key)) continue;  // the model's default
    p.*(b.member) = params[b.info.key].quantity(b.info.unit);
    checkPlausible(params, b.info.key, p.*(b.member));
  }
}

struct TableData {
  std::vector<double> speed, control, thrust;
};

TableData readTable(const Node& n) {
  TableData t;
  if (n.has("file")) {
    if (n.has("speed_rpm") || n.has("control") || n.has("thrust_N"))
      n.fail("give either 'file' or inline 'speed_rpm'/'control'/'thrust_N', not both");
    const std::string path = resolvePath(n.file(), n["file"].string());
    const CsvTable csv = readCsv(path);
    t.control = csv.column("control");
    t.speed = csv.column("speed_rpm");
    t.thrust = csv.column("thrust_N");
    // Monotonicity errors below name the CSV file and its column.
    for (std::size_t i = 1; i < t.speed.size(); ++i)
      if (!(t.speed[i] > t.speed[i - 1]))
        throw InputError(path, "column 'speed_rpm', line " + std::to_string(i + 2),
                         "expected strictly increasing speeds (breakpoints), got " +
                             std::to_string(t.speed[i - 1]) + " then " +
                             std::to_string(t.speed[i]));
  } else {
    t.speed = n["speed_rpm"].numbers();
    t.control = n["control"].numbers();
    t.thrust = n["thrust_N"].numbers();
    if (t.control.size() != t.speed.size())
      n["control"].fail("expected as many values as speed_rpm (" + std::to_string(t.speed.size()) +
                        "), got " + std::to_string(t.control.size()));
    if (t.thrust.size() != t.speed.size())
      n["thrust_N"].fail("expected as many values as speed_rpm (" + std::to_string(t.speed.size()) +
                         "), got " + std::to_string(t.thrust.size()));
    for (std::size_t i = 1; i < t.speed.size(); ++i)
      if (!(t.speed[i] > t.speed[i - 1]))
        n["speed_rpm"].at(i).fail("expected strictly increasing breakpoints, got " +
                                  std::to_string(t.speed[i - 1]) + " then " +
                                  std::to_string(t.speed[i]));
  }
  if (t.speed.size() < 2) n.fail("expected a table of at least 2 points");
  return t;
}

double polyval(const std::vector<double>& c, double x) {
  double a = 0;
  for (double k : c) a = a * x + k;
  return a;
}

// Least-squares polynomial fit in a scaled variable (well conditioned), returned in w (rpm),
// highest power first.
std::vector<double> polyfit(const std::vector<double>& w, const std::vector<double>& y, int deg) {
  double scale = 0;
  for (double x : w) scale = std::max(scale, std::abs(x));
  Eigen::MatrixXd V(w.size(), deg + 1);
  Eigen::VectorXd b(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double s = w[i] / scale;
    for (int k = 0; k <= deg; ++k) V(i, k) = std::pow(s, deg - k);
    b[i] = y[i];
  }
  const Eigen::VectorXd c = V.colPivHouseholderQr().solve(b);
  std::vector<double> out(deg + 1);
  for (int k = 0; k <= deg; ++k) out[k] = c[k] / std::pow(scale, deg - k);
  return out;
}

void requireMonotone(const Node& where, const std::vector<double>& c, double lo, double hi) {
  const int n = 4000;
  double prev = polyval(c, lo);
  for (int i = 1; i <= n; ++i) {
    const double w = lo + (hi - lo) * i / n;
    const double v = polyval(c, w);
    if (!(v > prev)) {
      std::ostringstream s;
      s << "expected speed_to_control to increase strictly over speed_range_rpm [" << lo << ", "
        << hi << "] (else the rotor has no unique equilibrium, spec D8); it stops increasing near "
        << w << " rpm";
      where.fail(s.str());
    }
    prev = v;
  }
}

Characteristic<double> readCharacteristic(const Node& n, std::string& note) {
  if (!n.isMap()) n.fail("expected a mapping with 'kind'");
  const std::string kind = n["kind"].choice({"table", "polynomial", "fitted_polynomial"});
  if (kind == "table") {
    n.allowOnly({"kind", "file", "speed_rpm", "control", "thrust_N", "note"});
    TableData t = readTable(n);
    note = "table, " + std::to_string(t.speed.size()) +
           " points, linear interpolation and "
           "extrapolation";
    return Characteristic<double>::table(std::move(t.speed), std::move(t.control),
                                         std::move(t.thrust));
  }
  if (kind == "polynomial") {
    n.allowOnly({"kind", "speed_to_control", "speed_to_thrust", "speed_range_rpm", "note"});
    const auto c = n["speed_to_control"].numbers();
    const auto f = n["speed_to_thrust"].numbers();
    if (c.empty()) n["speed_to_control"].fail("expected at least one coefficient");
    if (f.empty()) n["speed_to_thrust"].fail("expected at least one coefficient");
    const auto [lo, hi] = n["speed_range_rpm"].range("rpm");
    requireMonotone(n["speed_to_control"], c, lo, hi);
    note = "polynomial, degrees " + std::to_string(c.size() - 1) + "/" +
           std::to_string(f.size() - 1) + ", clamped to [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "] rpm";
    return Characteristic<double>::polynomial(c, f, lo, hi);
  }
  n.allowOnly(
      {"kind", "degree", "file", "speed_rpm", "control", "thrust_N", "speed_range_rpm", "note"});
  const int deg = n["degree"].integer();
  if (deg < 1 || deg > 9) n["degree"].fail("expected a degree between 1 and 9");
  const TableData t = readTable(n);
  if (static_cast<int>(t.speed.size()) <= deg)
    n["degree"].fail("expected fewer than " + std::to_string(t.speed.size()) + " (table points)");
  double lo = t.speed.front(), hi = t.speed.back();
  if (n.has("speed_range_rpm")) std::tie(lo, hi) = n["speed_range_rpm"].range("rpm");
  const auto c = polyfit(t.speed, t.control, deg);
  const auto f = polyfit(t.speed, t.thrust, deg);
  requireMonotone(n["degree"], c, lo, hi);
  note = "polynomial least-squares fit of degree " + std::to_string(deg) + " to a " +
         std::to_string(t.speed.size()) + "-point table, clamped to [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "] rpm";
  return Characteristic<double>::polynomial(c, f, lo, hi);
}

model::Limits readLimits(const Node& n) {
  n.allowOnly({"alpha_h", "alpha_v", "end_stop"});
  model::Limits L;
  std::tie(L.alpha_h_min, L.alpha_h_max) = n["alpha_h"].range("rad");
  std::tie(L.alpha_v_min, L.alpha_v_max) = n["alpha_v"].range("rad");
  const std::string s = n["end_stop"].choice({"book", "inelastic"});
  L.end_stop = s == "book" ? model::EndStop::Book : model::EndStop::Inelastic;
  return L;
}

LoadedModel load(const Node& root) {
  root.expectFormat("tras-model/1");
  root.allowOnly({"format", "model", "description", "parameters", "characteristics", "limits"});
  const std::string fmt = root["format"].string();
  if (fmt != "tras-model/1") root["format"].fail("expected 'tras-model/1', got '" + fmt + "'");
  LoadedModel out;
  out.file = root.file();
  if (root.has("description")) out.description = root["description"].string();
  const std::string kind = root["model"].choice({"paper", "inteco"});
  const Node chars = root["characteristics"];
  chars.allowOnly({"tail", "main"});
  std::string note_t, note_m;
  Characteristic<double> tail = readCharacteristic(chars["tail"], note_t);
  Characteristic<double> main = readCharacteristic(chars["main"], note_m);
  out.notes = {"tail (azimuth) rotor: " + note_t, "main (pitch) rotor: " + note_m};
  const model::Limits limits = readLimits(root["limits"]);
  if (kind == "inteco") {
    model::IntecoParams<double> p;
    readParameters(root["parameters"], intecoBindings(), p);
    p.tail = std::move(tail);
    p.main = std::move(main);
    p.limits = limits;
    if (!(p.inv_I_h > 0)) root["parameters"]["inv_I_h"].fail("expected a positive value");
    if (!(p.inv_I_v > 0)) root["parameters"]["inv_I_v"].fail("expected a positive value");
    if (!(p.J_v > 0)) root["parameters"]["J_v"].fail("expected a positive value");
    if (!(p.E_h > 0)) root["parameters"]["E_h"].fail("expected a positive value");
    out.model = model::IntecoModel<double>(std::move(p));
  } else {
    model::PaperParams<double> p;
    readParameters(root["parameters"], paperBindings(), p);
    p.tail = std::move(tail);
    p.main = std::move(main);
    p.limits = limits;
    for (const char* k : {"I_h", "I_v", "J_h", "J_v"})
      if (!(parameterValue(model::PaperModel<double>(p), k) > 0))
        root["parameters"][k].fail("expected a positive value");
    out.model = model::PaperModel<double>(std::move(p));
  }
  return out;
}

}  // namespace

const char* LoadedModel::kind() const {
  return std::holds_alternative<model::PaperModel<double>>(model) ? "paper" : "inteco";
}

const std::vector<ParamInfo>& parameterInfo(const std::string& kind) {
  static const std::vector<ParamInfo> inteco = infos(intecoBindings());
  static const std::vector<ParamInfo> paper = infos(paperBindings());
  if (kind == "inteco") return inteco;
  if (kind == "paper") return paper;
  throw InputError("", "model", "expected paper or inteco, got '" + kind + "'");
}

double parameterValue(const AnyModel& m, const std::string& key) {
  if (const auto* pm = std::get_if<model::PaperModel<double>>(&m)) {
    for (const auto& b : paperBindings())
      if (key == b.info.key) return pm->params().*(b.member);
  } else {
    const auto& im = std::get<model::IntecoModel<double>>(m);
    for (const auto& b : intecoBindings())
      if (key == b.info.key) return im.params().*(b.member);
  }
  throw InputError("", "parameter '" + key + "'", "not a parameter of this model");
}

void setParameterValue(AnyModel& m, const std::string& key, double value) {
  if (auto* pm = std::get_if<model::PaperModel<double>>(&m)) {
    for (const auto& b : paperBindings())
      if (key == b.info.key) {
        // Rebuilt: the paper model keeps values derived from its parameters.
        model::PaperParams<double> p = pm->params();
        p.*(b.member) = value;
        *pm = model::PaperModel<double>(p);
        return;
      }
  } else {
    auto& im = std::get<model::IntecoModel<double>>(m);
    for (const auto& b : intecoBindings())
      if (key == b.info.key) {
        im.params().*(b.member) = value;
        return;
      }
  }
  throw InputError("", "parameter '" + key + "'", "not a parameter of this model");
}

LoadedModel loadModelFile(const std::string& file) {
  return load(Node::loadFile(file));
}

LoadedModel loadModelString(const std::string& text, const std::string& file) {
  return load(Node::loadString(text, file));
}

namespace {

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + g17(v[i]);
  return s + "]";
}

void writeCharacteristic(std::ostream& f, const char* name,
                         const model::Characteristic<double>& c) {
  if (c.kind() == model::Characteristic<double>::Kind::Table) {
    f << "  " << name << ":\n    kind: table\n    speed_rpm: " << list(c.speeds())
      << "\n    control: " << list(c.controlData()) << "\n    thrust_N: " << list(c.thrustData())
      << "\n";
  } else {
    f << "  " << name << ":\n    kind: polynomial\n    speed_to_control: " << list(c.controlData())
      << "\n    speed_to_thrust: " << list(c.thrustData()) << "\n    speed_range_rpm: {value: ["
      << g17(c.speedMin()) << ", " << g17(c.speedMax()) << "], unit: rpm}\n";
  }
}

/// A YAML double-quoted scalar.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

}  // namespace

std::string modelFileYaml(const model::IntecoParams<double>& p, const std::string& description) {
  std::ostringstream f;
  f << "# TRAS model file written by tras (identified parameters; see identification.json).\n"
    << "format: tras-model/1\nmodel: inteco\ndescription: " << quoted(description)
    << "\nparameters:\n";
  const AnyModel m = model::IntecoModel<double>(p);
  for (const auto& pi : parameterInfo("inteco"))
    f << "  " << pi.key << ": {value: " << g17(parameterValue(m, pi.key)) << ", unit: " << pi.unit
      << "}\n";
  f << "characteristics:\n";
  writeCharacteristic(f, "tail", p.tail);
  writeCharacteristic(f, "main", p.main);
  f << "limits:\n  alpha_h: {value: [" << g17(p.limits.alpha_h_min) << ", "
    << g17(p.limits.alpha_h_max) << "], unit: rad}\n  alpha_v: {value: ["
    << g17(p.limits.alpha_v_min) << ", " << g17(p.limits.alpha_v_max)
    << "], unit: rad}\n  end_stop: "
    << (p.limits.end_stop == model::EndStop::Book ? "book" : "inelastic") << "\n";
  return f.str();
}

}  // namespace tras::config
