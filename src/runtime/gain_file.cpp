#include "runtime/gain_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "runtime/sha256.hpp"
#include "runtime_c/tras_runtime.h"

namespace tras::runtime {
namespace {

using json::Value;

/// Hard bounds this loader enforces on top of the file's own [min, max].
struct Bounds {
  double lo, hi;
};
constexpr Bounds kTsBounds{1e-4, 1.0};
constexpr Bounds kMatrixBounds{-1e9, 1e9};
constexpr Bounds kInputBounds{-1.0, 1.0};
constexpr Bounds kOffsetBounds{-1e6, 1e6};
constexpr Bounds kKbBounds{0.0, 1e3};
constexpr Bounds kPidBounds{-1e6, 1e6};
constexpr Bounds kTfBounds{0.0, 10.0};

std::string num(double v) {
  return json::formatNumber(v);
}

/// Thrown inside this file only and turned into a Status at the API boundary.
struct Failure {
  Status status;
};
[[noreturn]] void fail(const std::string& field, const std::string& reason) {
  throw Failure{Status::fail(field, reason)};
}

const Value& member(const Value& obj, const std::string& path, const char* key) {
  const Value* v = obj.find(key);
  if (!v) fail(path.empty() ? key : path + "." + key, "missing");
  return *v;
}
std::string join(const std::string& path, const char* key) {
  return path.empty() ? std::string(key) : path + "." + key;
}

std::string stringAt(const Value& obj, const std::string& path, const char* key) {
  const Value& v = member(obj, path, key);
  if (!v.isString()) fail(join(path, key), "expected a string");
  return v.string;
}

int intAt(const Value& obj, const std::string& path, const char* key, int lo, int hi) {
  const Value& v = member(obj, path, key);
  if (!v.isNumber() || v.number != std::floor(v.number) || v.number < lo || v.number > hi)
    fail(join(path, key),
         "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v.number);
}

bool boolAt(const Value& obj, const std::string& path, const char* key) {
  const Value& v = member(obj, path, key);
  if (v.type != Value::Type::Bool) fail(join(path, key), "expected true or false");
  return v.boolean;
}

double finiteNumber(const Value& v, const std::string& field) {
  if (!v.isNumber() || !std::isfinite(v.number)) fail(field, "expected a finite number");
  return v.number;
}

/// A parameter {value, unit, min, max, doc}: value of `rows`×`cols` (rows = 0: a vector of
/// `cols`; rows = cols = 0: a scalar), unit as expected (empty: any string), every entry finite
/// and inside both [min, max] and the hard bounds. Row-major result.
std::vector<double> param(const Value& obj, const std::string& path, const char* key, int rows,
                          int cols, const std::string& unit, Bounds hard) {
  const std::string f = join(path, key);
  const Value& p = member(obj, path, key);
  if (!p.isObject()) fail(f, "expected {value, unit, min, max, doc}");
  for (const auto& m : p.object)
    if (m.first != "value" && m.first != "unit" && m.first != "min" && m.first != "max" &&
        m.first != "doc")
      fail(f + "." + m.first, "unknown key (expected value, unit, min, max, doc)");
  const std::string u = stringAt(p, f, "unit");
  if (!unit.empty() && u != unit) fail(f + ".unit", "expected \"" + unit + "\", got \"" + u + "\"");
  stringAt(p, f, "doc");
  const double lo = finiteNumber(member(p, f, "min"), f + ".min");
  const double hi = finiteNumber(member(p, f, "max"), f + ".max");
  if (!(lo <= hi)) fail(f, "min must not exceed max");
  const Value& v = member(p, f, "value");
  std::vector<double> out;
  auto take = [&](const Value& x, const std::string& where) {
    const double d = finiteNumber(x, where);
    if (d < lo || d > hi)
      fail(where, num(d) + " is outside the declared range [" + num(lo) + ", " + num(hi) + "]");
    if (d < hard.lo || d > hard.hi)
      fail(where,
           num(d) + " is outside the loader's bounds [" + num(hard.lo) + ", " + num(hard.hi) + "]");
    out.push_back(d);
  };
  const std::string vf = f + ".value";
  if (rows == 0 && cols == 0) {
    take(v, vf);
  } else if (rows == 0) {
    if (!v.isArray() || v.array.size() != static_cast<std::size_t>(cols))
      fail(vf, "expected an array of " + std::to_string(cols) + " numbers");
    for (std::size_t j = 0; j < v.array.size(); ++j)
      take(v.array[j], vf + "[" + std::to_string(j) + "]");
  } else {
    const std::string shape = std::to_string(rows) + "x" + std::to_string(cols);
    if (!v.isArray() || v.array.size() != static_cast<std::size_t>(rows))
      fail(vf, "expected a " + shape + " matrix (" + std::to_string(rows) + " rows)");
    for (std::size_t i = 0; i < v.array.size(); ++i) {
      const Value& row = v.array[i];
      const std::string rf = vf + "[" + std::to_string(i) + "]";
      if (!row.isArray() || row.array.size() != static_cast<std::size_t>(cols))
        fail(rf, "expected a " + shape + " matrix (rows of " + std::to_string(cols) + ")");
      for (std::size_t j = 0; j < row.array.size(); ++j)
        take(row.array[j], rf + "[" + std::to_string(j) + "]");
    }
  }
  return out;
}

double scalar(const Value& obj, const std::string& path, const char* key, const std::string& unit,
              Bounds hard) {
  return param(obj, path, key, 0, 0, unit, hard)[0];
}

void sameTs(double ts, double top, const std::string& field) {
  if (ts != top)
    fail(field, "sample time " + num(ts) + " s differs from the file's Ts " + num(top) + " s");
}

void checkLimits(const std::vector<double>& lo, const std::vector<double>& hi,
                 const std::vector<double>& u0, const std::string& path) {
  for (std::size_t i = 0; i < lo.size(); ++i) {
    if (!(lo[i] < hi[i]))
      fail(path + ".u_min", "u_min[" + std::to_string(i) + "] = " + num(lo[i]) +
                                " must be below u_max = " + num(hi[i]));
    if (u0[i] < lo[i] || u0[i] > hi[i])
      fail(path + ".u0", "trim input " + num(u0[i]) + " is outside the saturation limits [" +
                             num(lo[i]) + ", " + num(hi[i]) + "]");
  }
}

DilqrcBlock block(const Value& b, const std::string& path, double Ts) {
  if (!b.isObject()) fail(path, "expected an object");
  DilqrcBlock k;
  k.name = stringAt(b, path, "name");
  k.nx = intAt(b, path, "nx", 1, 6);
  k.nu = intAt(b, path, "nu", 1, 2);
  k.ny = intAt(b, path, "ny", 1, 4);
  const int nx = k.nx, nu = k.nu, ny = k.ny;
  for (const char* key : {"inputs", "outputs", "states"}) {
    const Value& a = member(b, path, key);
    const std::size_t n = static_cast<std::size_t>(key[0] == 'i' ? nu : key[0] == 'o' ? ny : nx);
    if (!a.isArray() || a.array.size() != n)
      fail(join(path, key), "expected " + std::to_string(n) + " names");
  }
  k.Ts = scalar(b, path, "Ts", "s", kTsBounds);
  sameTs(k.Ts, Ts, join(path, "Ts"));
  k.K = param(b, path, "K", nu, nx, "", kMatrixBounds);
  k.Ke = param(b, path, "Ke", nu, nu, "", kMatrixBounds);
  k.F = param(b, path, "F", nx, nx, "1", kMatrixBounds);
  k.Gu = param(b, path, "Gu", nx, nu, "", kMatrixBounds);
  k.Gy = param(b, path, "Gy", nx, ny, "", kMatrixBounds);
  k.u0 = param(b, path, "u0", 0, nu, "1", kInputBounds);
  k.y0 = param(b, path, "y0", 0, ny, "", kOffsetBounds);
  k.x0 = param(b, path, "x0", 0, nx, "", kOffsetBounds);
  k.u_min = param(b, path, "u_min", 0, nu, "1", kInputBounds);
  k.u_max = param(b, path, "u_max", 0, nu, "1", kInputBounds);
  k.Kb = scalar(b, path, "Kb", "", kKbBounds);
  k.Ad = param(b, path, "Ad", nx, nx, "1", kMatrixBounds);
  k.Bd = param(b, path, "Bd", nx, nu, "", kMatrixBounds);
  k.Cd = param(b, path, "Cd", ny, nx, "", kMatrixBounds);
  checkLimits(k.u_min, k.u_max, k.u0, path);
  const Value& t = member(b, path, "tracked");
  const std::string tf = join(path, "tracked");
  const Value* tv = t.find("value");
  if (!tv || !tv->isArray() || tv->array.size() != static_cast<std::size_t>(nu))
    fail(tf + ".value", "expected " + std::to_string(nu) + " output indices");
  for (std::size_t i = 0; i < tv->array.size(); ++i) {
    const Value& x = tv->array[i];
    if (!x.isNumber() || x.number != std::floor(x.number) || x.number < 0 || x.number >= ny)
      fail(tf + ".value[" + std::to_string(i) + "]",
           "expected an output index in [0, " + std::to_string(ny) + ")");
    k.tracked.push_back(static_cast<int>(x.number));
  }
  return k;
}

void checkDilqrcStructure(const GainFile& f) {
  if (f.structure == "decoupled") {
    if (f.blocks.size() != 2) fail("blocks", "expected 2 blocks (horizontal, vertical)");
    const char* names[2] = {"horizontal", "vertical"};
    for (std::size_t i = 0; i < 2; ++i) {
      const DilqrcBlock& b = f.blocks[i];
      const std::string p = "blocks[" + std::to_string(i) + "]";
      if (b.name != names[i]) fail(p + ".name", std::string("expected \"") + names[i] + "\"");
      if (b.nx != 3 || b.nu != 1 || (b.ny != 1 && b.ny != 2))
        fail(p, "a decoupled plane needs nx = 3, nu = 1, ny = 1 or 2");
    }
  } else if (f.structure == "coupled") {
    if (f.blocks.size() != 1) fail("blocks", "expected 1 block (coupled)");
    const DilqrcBlock& b = f.blocks[0];
    if (b.name != "coupled") fail("blocks[0].name", "expected \"coupled\"");
    if (b.nx != 6 || b.nu != 2 || (b.ny != 2 && b.ny != 4))
      fail("blocks[0]", "a coupled DILQRC needs nx = 6, nu = 2, ny = 2 or 4");
  } else {
    fail("structure", "expected \"decoupled\" or \"coupled\" for a dilqrc");
  }
  // Every block must build a valid runtime step.
  Status s;
  if (f.structure == "coupled") {
    if (f.blocks[0].ny == 2) {
      DilqrcGains<6, 2, 2> g;
      s = toGains(f.blocks[0], g, "blocks[0]");
    } else {
      DilqrcGains<6, 2, 4> g;
      s = toGains(f.blocks[0], g, "blocks[0]");
    }
  } else {
    for (std::size_t i = 0; i < f.blocks.size(); ++i) {
      const DilqrcBlock& b = f.blocks[i];
      const std::string where = "blocks[" + std::to_string(i) + "]";
      if (b.ny == 1) {
        DilqrcGains<3, 1, 1> g;
        s = toGains(b, g, where);
      } else {
        DilqrcGains<3, 1, 2> g;
        s = toGains(b, g, where);
      }
      if (!s.ok) break;
    }
  }
  if (!s.ok) throw Failure{s};
}

PidTerm pidTerm(const Value& c, const std::string& path, const char* key) {
  const Value& t = member(c, path, key);
  const std::string p = join(path, key);
  if (!t.isObject()) fail(p, "expected {kp, ki, kd, tf}");
  PidTerm r;
  r.kp = scalar(t, p, "kp", "1/rad", kPidBounds);
  r.ki = scalar(t, p, "ki", "1/(rad*s)", kPidBounds);
  r.kd = scalar(t, p, "kd", "s/rad", kPidBounds);
  r.tf = scalar(t, p, "tf", "s", kTfBounds);
  return r;
}

CcpidcGains ccpidc(const Value& doc, double Ts) {
  const Value& c = member(doc, "", "ccpidc");
  if (!c.isObject()) fail("ccpidc", "expected an object");
  CcpidcGains g;
  g.h_to_uh = pidTerm(c, "ccpidc", "h_to_uh");
  g.v_to_uv = pidTerm(c, "ccpidc", "v_to_uv");
  g.h_to_uv = pidTerm(c, "ccpidc", "h_to_uv");
  g.v_to_uh = pidTerm(c, "ccpidc", "v_to_uh");
  const std::string d = stringAt(c, "ccpidc", "derivative_on");
  if (d == "error")
    g.derivative_on = DerivativeOn::Error;
  else if (d == "measurement")
    g.derivative_on = DerivativeOn::Measurement;
  else
    fail("ccpidc.derivative_on", "expected \"error\" or \"measurement\"");
  const std::string a = stringAt(c, "ccpidc", "anti_windup");
  if (a == "back_calculation")
    g.anti_windup = AntiWindup::BackCalculation;
  else if (a == "clamping")
    g.anti_windup = AntiWindup::Clamping;
  else if (a == "none")
    g.anti_windup = AntiWindup::None;
  else
    fail("ccpidc.anti_windup", "expected \"back_calculation\", \"clamping\" or \"none\"");
  g.Ts = scalar(c, "ccpidc", "Ts", "s", kTsBounds);
  sameTs(g.Ts, Ts, "ccpidc.Ts");
  const auto kb = param(c, "ccpidc", "Kb", 0, 2, "1/s", kKbBounds);
  const auto lo = param(c, "ccpidc", "u_min", 0, 2, "1", kInputBounds);
  const auto hi = param(c, "ccpidc", "u_max", 0, 2, "1", kInputBounds);
  const auto u0 = param(c, "ccpidc", "u0", 0, 2, "1", kInputBounds);
  checkLimits(lo, hi, u0, "ccpidc");
  for (std::size_t j = 0; j < 2; ++j)
    g.kb[j] = kb[j], g.u_min[j] = lo[j], g.u_max[j] = hi[j], g.u0[j] = u0[j];
  if (!g.valid()) fail("ccpidc", "gains rejected by the runtime step (CcpidcGains::valid)");
  return g;
}

/// The block in the C runtime's struct (sizes already checked against its maxima).
tras_dilqrc_gains cGains(const DilqrcBlock& b) {
  tras_dilqrc_gains g;
  std::memset(&g, 0, sizeof g);
  g.nx = b.nx, g.nu = b.nu, g.ny = b.ny;
  const auto nx = static_cast<std::size_t>(b.nx), nu = static_cast<std::size_t>(b.nu),
             ny = static_cast<std::size_t>(b.ny);
  auto at = [](const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : NAN; };
  for (std::size_t i = 0; i < nu; ++i) {
    for (std::size_t j = 0; j < nx; ++j) g.K[i][j] = at(b.K, i * nx + j);
    for (std::size_t j = 0; j < nu; ++j) g.Ke[i][j] = at(b.Ke, i * nu + j);
    g.u0[i] = at(b.u0, i), g.u_min[i] = at(b.u_min, i), g.u_max[i] = at(b.u_max, i);
    g.tracked[i] = i < b.tracked.size() ? b.tracked[i] : static_cast<int>(i);
  }
  for (std::size_t i = 0; i < nx; ++i) {
    for (std::size_t j = 0; j < nx; ++j) g.F[i][j] = at(b.F, i * nx + j);
    for (std::size_t j = 0; j < nx; ++j) g.Ad[i][j] = at(b.Ad, i * nx + j);
    for (std::size_t j = 0; j < nu; ++j) g.Gu[i][j] = at(b.Gu, i * nu + j);
    for (std::size_t j = 0; j < nu; ++j) g.Bd[i][j] = at(b.Bd, i * nu + j);
    for (std::size_t j = 0; j < ny; ++j) g.Gy[i][j] = at(b.Gy, i * ny + j);
    g.x0[i] = at(b.x0, i);
  }
  for (std::size_t i = 0; i < ny; ++i) {
    for (std::size_t j = 0; j < nx; ++j) g.Cd[i][j] = at(b.Cd, i * nx + j);
    g.y0[i] = at(b.y0, i);
  }
  g.Kb = b.Kb, g.Ts = b.Ts;
  return g;
}

bool cSizesOk(const DilqrcBlock& b) {
  return b.nx >= 1 && b.nx <= TRAS_MAX_NX && b.nu >= 1 && b.nu <= TRAS_MAX_NU && b.ny >= b.nu &&
         b.ny <= TRAS_MAX_NY;
}

/// The file's own threshold on the sampled closed loop, never wider than the unit circle.
double spectralLimit(const Value& safety) {
  const Value& v = member(safety, "safety", "max_spectral_radius");
  if (!v.isNumber() || !std::isfinite(v.number) || !(v.number > 0))
    fail("safety.max_spectral_radius", "expected a positive finite number");
  return std::min(1.0, v.number);
}

/// Judges every DILQRC block from the file's content alone: the observer F, then the closed loop
/// of the block's design model (Ad, Bd, Cd) with its controller, integrator and observer.
void checkStability(const GainFile& f, double limit, const LoadOptions& o) {
  if (o.accept_unstable) return;
  for (std::size_t i = 0; i < f.blocks.size(); ++i) {
    const DilqrcBlock& b = f.blocks[i];
    const std::string at = "blocks[" + std::to_string(i) + "]";
    const double rho_f = spectralRadius(b.F, b.nx);
    if (!(rho_f < 1))
      fail(at + ".F", "the observer is unstable (spectral radius " + num(rho_f) + " >= 1)");
    const double rho = closedLoopSpectralRadius(b);
    const std::string what =
        "the closed loop recomputed from this file (design model Ad, Bd, Cd "
        "with the block's K, Ke, F, Gu, Gy, Ts; linear, unsaturated) ";
    if (!(rho < 1))
      fail(at + " (" + b.name + ")", what + "is unstable: spectral radius " + num(rho) +
                                         " >= 1 (the stored analysis is not trusted)");
    if (!(rho < limit) && !f.forced)
      fail(at + " (" + b.name + ")", what + "has spectral radius " + num(rho) +
                                         ", not below safety.max_spectral_radius " + num(limit));
  }
}

GainFile content(const Value& doc, const LoadOptions& o) {
  GainFile f;
  f.schema_version = kGainSchemaVersion;
  f.name = stringAt(doc, "", "name");
  f.description = stringAt(doc, "", "description");
  f.controller = stringAt(doc, "", "controller");
  f.structure = stringAt(doc, "", "structure");
  f.Ts = scalar(doc, "", "Ts", "s", kTsBounds);
  if (o.expected_Ts > 0 && std::abs(f.Ts - o.expected_Ts) > 1e-12 * o.expected_Ts)
    fail("Ts", "the file's sample time " + num(f.Ts) + " s differs from the rig's " +
                   num(o.expected_Ts) + " s");
  const Value& disc = member(doc, "", "discretisation");
  if (!disc.isObject()) fail("discretisation", "expected an object");
  const Value& safety = member(doc, "", "safety");
  if (!safety.isObject()) fail("safety", "expected an object");
  f.forced = boolAt(safety, "safety", "forced");
  const double limit = spectralLimit(safety);
  // The exporter's verdict: refused gains are only loaded when the export was forced.
  const bool passed = boolAt(safety, "safety", "passed");
  if (!passed && !f.forced)
    fail("safety.passed", "false without safety.forced: the exporter refused these gains");
  const Value& violations = member(safety, "safety", "violations");
  if (!violations.isArray()) fail("safety.violations", "expected an array");
  if (passed && !violations.array.empty())
    fail("safety.violations", "expected none when safety.passed is true");
  for (const char* key : {"analysis", "provenance"})
    if (!member(doc, "", key).isObject()) fail(key, "expected an object");
  // The stored sampled closed loops must be stable (LoadOptions::accept_unstable overrides).
  // Every stored loop is an object with a name and its sampled eigenvalues (a re-signed file
  // with a loop that is a number, or without a name, is corrupt: refused here, never a crash in
  // a reader of the analysis).
  if (const Value* loops = member(doc, "", "analysis").find("loops")) {
    if (!loops->isArray()) fail("analysis.loops", "expected an array of loop objects");
    for (std::size_t i = 0; i < loops->array.size(); ++i) {
      const std::string at = "analysis.loops[" + std::to_string(i) + "]";
      if (!loops->array[i].isObject()) fail(at, "expected an object");
      const Value* name = loops->array[i].find("name");
      if (!name || !name->isString() || name->string.empty())
        fail(at + ".name", "expected a non-empty string");
      const Value* ev = loops->array[i].find("eigenvalues_sampled");
      if (!ev || !ev->isArray()) fail(at + ".eigenvalues_sampled", "expected an array");
      for (const Value& z : ev->array) {
        if (!z.isArray() || z.array.size() != 2 || !z.array[0].isNumber() || !z.array[1].isNumber())
          fail("analysis.loops[" + std::to_string(i) + "].eigenvalues_sampled",
               "expected [re, im] pairs");
        const double m = std::hypot(z.array[0].number, z.array[1].number);
        if (!(m < 1) && !o.accept_unstable)
          fail("analysis.loops[" + std::to_string(i) + "].eigenvalues_sampled",
               "an eigenvalue of modulus " + num(m) + " >= 1: the closed loop is unstable");
      }
    }
  }
  if (f.controller == "dilqrc") {
    const std::string m = stringAt(disc, "discretisation", "observer");
    if (m != "zoh") fail("discretisation.observer", "expected \"zoh\" (what the runtime executes)");
    const Value& bl = member(doc, "", "blocks");
    if (!bl.isArray()) fail("blocks", "expected an array");
    for (std::size_t i = 0; i < bl.array.size(); ++i)
      f.blocks.push_back(block(bl.array[i], "blocks[" + std::to_string(i) + "]", f.Ts));
    checkDilqrcStructure(f);
    checkStability(f, limit, o);
    if (doc.find("ccpidc")) fail("ccpidc", "not allowed in a dilqrc file");
  } else if (f.controller == "ccpidc") {
    if (f.structure != "cross_coupled")
      fail("structure", "expected \"cross_coupled\" for a ccpidc");
    const std::string m = stringAt(disc, "discretisation", "derivative");
    if (m != "backward_euler")
      fail("discretisation.derivative", "expected \"backward_euler\" (what the runtime executes)");
    f.ccpidc = ccpidc(doc, f.Ts);
    if (doc.find("blocks")) fail("blocks", "not allowed in a ccpidc file");
  } else {
    fail("controller", "expected \"dilqrc\" or \"ccpidc\"");
  }
  return f;
}

}  // namespace

double spectralRadius(const std::vector<double>& a, int n) {
  double rho = NAN;
  if (n < 1 || n > TRAS_EIG_MAX || a.size() != static_cast<std::size_t>(n) * n) return NAN;
  if (tras_spectral_radius(n, a.data(), &rho, nullptr, nullptr) != TRAS_OK) return NAN;
  return rho;
}

double closedLoopSpectralRadius(const DilqrcBlock& b) {
  if (!cSizesOk(b)) return NAN;
  const tras_dilqrc_gains g = cGains(b);
  for (int i = 0; i < b.nu; ++i)
    if (g.tracked[i] < 0 || g.tracked[i] >= b.ny) return NAN;
  double m[TRAS_EIG_MAX * TRAS_EIG_MAX];
  int n = 0;
  tras_dilqrc_closed_loop(&g, m, &n);
  double rho = NAN;
  if (tras_spectral_radius(n, m, &rho, nullptr, nullptr) != TRAS_OK) return NAN;
  return rho;
}

std::string gainChecksum(const json::Value& doc) {
  return sha256_hex(json::canonical(doc, "checksum"));
}

LoadResult parseGainFile(std::string_view text, const LoadOptions& o) {
  LoadResult r;
  json::ParseResult p = json::parse(text);
  if (!p.ok) {
    r.status = Status::fail("", "not valid JSON (line " + std::to_string(p.line) + ", byte " +
                                    std::to_string(p.offset) + "): " + p.error);
    return r;
  }
  const Value& doc = p.value;
  try {
    if (!doc.isObject()) fail("", "expected a JSON object at the top level");
    const std::string fmt = stringAt(doc, "", "format");
    if (fmt != kGainFormat) fail("format", "expected \"tras-gains\", got \"" + fmt + "\"");
    const Value& ver = member(doc, "", "schema_version");
    if (!ver.isNumber() || ver.number != kGainSchemaVersion)
      fail("schema_version", "this runtime reads schema version " +
                                 std::to_string(kGainSchemaVersion) + ", got " +
                                 (ver.isNumber() ? num(ver.number) : std::string("a non-number")));
    const Value& cs = member(doc, "", "checksum");
    if (!cs.isObject()) fail("checksum", "expected {algorithm, value}");
    const std::string alg = stringAt(cs, "checksum", "algorithm");
    if (alg != kChecksumAlgorithm)
      fail("checksum.algorithm", std::string("expected \"") + kChecksumAlgorithm + "\"");
    const std::string stored = stringAt(cs, "checksum", "value");
    const std::string actual = gainChecksum(doc);
    if (stored != actual)
      fail("checksum.value", "mismatch: the file says " + stored + ", its content hashes to " +
                                 actual + " (file modified after export?)");
    GainFile f = content(doc, o);
    f.checksum = stored;
    f.document = std::move(p.value);
    r.file = std::move(f);
  } catch (const Failure& e) {
    r.status = e.status;
    r.file = GainFile{};
  }
  return r;
}

LoadResult loadGainFile(const std::string& path, const LoadOptions& o) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    LoadResult r;
    r.status = Status::fail(path, "cannot open the file");
    return r;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  LoadResult r = parseGainFile(ss.str(), o);
  if (!r.status.ok) r.status.field = r.status.field.empty() ? path : path + ": " + r.status.field;
  return r;
}

Status extract(const GainFile& f, CcpidcGains& out) {
  if (f.controller != "ccpidc")
    return Status::fail("controller", "expected a ccpidc file, got " + f.controller);
  if (!f.ccpidc.valid()) return Status::fail("ccpidc", "invalid gains");
  out = f.ccpidc;
  return {};
}

}  // namespace tras::runtime
