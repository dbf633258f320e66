#include "config/scenario.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <variant>

#include "config/csv.hpp"
#include "config/node.hpp"
#include "util/error.hpp"
#include "util/format.hpp"

namespace tras::config {
namespace {

/// A signal mapping ({type: step|sine|...}); shared by inputs and references.
sim::Signal parseSignal(const Node& n) {
  if (!n.isMap()) n.fail("expected a signal mapping with 'type'");
  const std::string type = n["type"].choice(
      {"constant", "step", "sine", "sum_of_sines", "square", "ramp", "table", "csv"});
  auto num = [&](const char* k, double def) { return n.has(k) ? n[k].number() : def; };
  auto positive = [&](const char* k) {
    const double v = n[k].number();
    if (!(v > 0)) n[k].fail("expected a positive number");
    return v;
  };
  if (type == "constant") {
    n.allowOnly({"type", "value"});
    return sim::Constant{n["value"].number()};
  }
  if (type == "step") {
    n.allowOnly({"type", "time", "initial", "final"});
    return sim::Step{num("time", 0.0), num("initial", 0.0), n["final"].number()};
  }
  if (type == "sine" || type == "square") {
    n.allowOnly({"type", "amplitude", "frequency_hz", "phase_rad", "offset"});
    const double a = n["amplitude"].number(), f = positive("frequency_hz");
    if (type == "sine") return sim::Sine{a, f, num("phase_rad", 0.0), num("offset", 0.0)};
    return sim::Square{a, f, num("phase_rad", 0.0), num("offset", 0.0)};
  }
  if (type == "sum_of_sines") {
    n.allowOnly({"type", "offset", "components"});
    sim::SumOfSines s{num("offset", 0.0), {}};
    const Node comps = n["components"];
    if (!comps.isSequence() || comps.size() == 0)
      comps.fail("expected a non-empty list of {amplitude, frequency_hz, phase_rad}");
    for (std::size_t i = 0; i < comps.size(); ++i) {
      const Node c = comps.at(i);
      c.allowOnly({"amplitude", "frequency_hz", "phase_rad"});
      const double f = c["frequency_hz"].number();
      if (!(f > 0)) c["frequency_hz"].fail("expected a positive number");
      s.components.push_back(sim::Sine{c["amplitude"].number(), f,
                                       c.has("phase_rad") ? c["phase_rad"].number() : 0, 0.0});
    }
    return s;
  }
  if (type == "ramp") {
    n.allowOnly({"type", "start", "slope", "initial"});
    return sim::Ramp{num("start", 0.0), n["slope"].number(), num("initial", 0.0)};
  }
  if (type == "csv") {
    // A recorded or generated reference: columns `time` (s) and `column`, linear interpolation,
    // held outside (path relative to the scenario file).
    n.allowOnly({"type", "file", "time", "column"});
    const std::string path = resolvePath(n.file(), n["file"].string());
    if (!std::filesystem::is_regular_file(path))
      n["file"].fail("expected an existing CSV file, '" + path + "' not found");
    const CsvTable csv = readCsv(path);
    sim::Table t{csv.column(n.has("time") ? n["time"].string() : "t"),
                 csv.column(n["column"].string())};
    if (t.t.empty()) n["file"].fail("expected at least one data row");
    for (std::size_t i = 1; i < t.t.size(); ++i)
      if (!(t.t[i] > t.t[i - 1]))
        throw InputError(path, "line " + std::to_string(i + 2),
                         "expected strictly increasing times");
    return t;
  }
  n.allowOnly({"type", "t", "v"});
  sim::Table t{n["t"].numbers(), n["v"].numbers()};
  if (t.t.empty()) n["t"].fail("expected at least one point");
  if (t.v.size() != t.t.size())
    n["v"].fail("expected as many values as t (" + std::to_string(t.t.size()) + ")");
  for (std::size_t i = 1; i < t.t.size(); ++i)
    if (!(t.t[i] > t.t[i - 1])) n["t"].at(i).fail("expected strictly increasing times");
  return t;
}

}  // namespace

int OpenLoopScenario::steps() const {
  return static_cast<int>(std::llround(duration / Ts));
}

namespace {

sim::NoiseSpec parseNoise(const Node& n, double Ts) {
  n.allowOnly({"kind", "stddev", "power", "sample_time", "seed"});
  sim::NoiseSpec s;
  const std::string k = n["kind"].choice({"none", "white", "band_limited"});
  // A setting the kind does not use is refused rather than silently ignored.
  if (k == "none") n.allowOnly({"kind", "seed"});
  if (k == "white") n.allowOnly({"kind", "stddev", "seed"});
  if (k == "band_limited") n.allowOnly({"kind", "power", "sample_time", "seed"});
  if (n.has("seed")) {
    const int seed = n["seed"].integer();
    if (seed < 0) n["seed"].fail("expected a non-negative integer");
    s.seed = static_cast<std::uint64_t>(seed);
  }
  if (k == "none") return s;
  if (k == "white") {
    s.kind = sim::NoiseSpec::Kind::White;
    s.stddev = n["stddev"].number();
    if (!(s.stddev >= 0)) n["stddev"].fail("expected a non-negative standard deviation (rad)");
    return s;
  }
  s.kind = sim::NoiseSpec::Kind::BandLimited;
  s.power = n["power"].number();
  if (!(s.power >= 0)) n["power"].fail("expected a non-negative noise power");
  if (n.has("sample_time")) {
    s.sample_time = n["sample_time"].number();
    if (!(s.sample_time >= Ts)) n["sample_time"].fail("expected a sample time >= Ts");
  }
  return s;
}

model::Plane parsePlane(const Node& n) {
  return n.choice({"horizontal", "vertical"}) == "horizontal" ? model::Plane::Horizontal
                                                              : model::Plane::Vertical;
}

void parseClosedLoop(const Node& root, Scenario& s) {
  ClosedLoopPart& c = s.closed;
  const Node ref = root["reference"];
  ref.allowOnly({"horizontal", "vertical"});
  c.r_h = parseSignal(ref["horizontal"]);
  c.r_v = parseSignal(ref["vertical"]);
  const double nyquist = 0.5 / s.Ts;
  for (const char* k : {"horizontal", "vertical"}) {
    const sim::Signal& sig = std::string(k) == "horizontal" ? c.r_h : c.r_v;
    if (sim::maxFrequency(sig) >= nyquist)
      ref[k].fail("expected frequencies below the Nyquist frequency " + std::to_string(nyquist) +
                  " Hz");
    if (!std::isfinite(sim::maxAbsOver(sig, s.duration)))
      ref[k].fail("the reference overflows to infinity within the run (duration " +
                  std::to_string(s.duration) + " s): expected finite values");
  }
  if (root.has("disturbances")) {
    const Node ds = root["disturbances"];
    if (!ds.isSequence()) ds.fail("expected a list of disturbances");
    for (std::size_t i = 0; i < ds.size(); ++i) {
      const Node d = ds.at(i);
      d.allowOnly({"kind", "plane", "shape", "time", "width", "amplitude"});
      Disturbance x;
      x.kind = d["kind"].choice({"input", "output"}) == "input" ? Disturbance::Kind::Input
                                                                : Disturbance::Kind::Output;
      x.plane = parsePlane(d["plane"]);
      const std::string shape = d["shape"].choice({"step", "pulse"});
      x.time = d["time"].number();
      if (!(x.time >= 0 && x.time <= s.duration))
        d["time"].fail("expected a time within the run [0, duration]");
      x.amplitude = d["amplitude"].number();
      if (shape == "pulse") {
        x.width = d["width"].number();
        if (!(x.width > 0)) d["width"].fail("expected a positive pulse width (s)");
      } else if (d.has("width")) {
        d["width"].fail("a step has no width (use shape: pulse)");
      }
      c.disturbances.push_back(x);
    }
  }
  if (root.has("noise")) {
    const Node n = root["noise"];
    n.allowOnly({"horizontal", "vertical"});
    if (n.has("horizontal")) c.noise_h = parseNoise(n["horizontal"], s.Ts);
    if (n.has("vertical")) c.noise_v = parseNoise(n["vertical"], s.Ts);
  }
  if (root.has("quantisation")) {
    const Node q = root["quantisation"];
    q.allowOnly({"encoder_counts_per_turn", "rpm_step"});
    if (q.has("encoder_counts_per_turn")) {
      c.encoder_counts_per_turn = q["encoder_counts_per_turn"].integer();
      if (c.encoder_counts_per_turn < 0)  // 0 (or absent): no quantisation
        q["encoder_counts_per_turn"].fail("expected a positive count, or 0 for none");
    }
    if (q.has("rpm_step")) {
      c.rpm_step = q["rpm_step"].number();
      if (!(c.rpm_step >= 0)) q["rpm_step"].fail("expected a non-negative step in rpm");
    }
  }
  if (root.has("actuator")) {
    const Node a = root["actuator"];
    a.allowOnly({"u_h", "u_v"});
    for (int j = 0; j < 2; ++j) {
      const char* k = j == 0 ? "u_h" : "u_v";
      if (!a.has(k)) continue;
      const auto v = a[k].numbers();
      if (v.size() != 2 || !(v[0] < v[1]) || v[0] < -1 || v[1] > 1)
        a[k].fail("expected [lo, hi] with -1 <= lo < hi <= 1 (normalised input range)");
      c.u_min[j] = v[0], c.u_max[j] = v[1];
    }
  }
  if (root.has("delay_samples")) {
    c.delay_samples = root["delay_samples"].integer();
    if (c.delay_samples < 0 || c.delay_samples > 1000)
      root["delay_samples"].fail("expected an integer between 0 and 1000");
  }
  if (root.has("failure")) {
    const Node f = root["failure"];
    f.allowOnly({"at_end_stop", "max_rotor_rpm"});
    if (f.has("at_end_stop")) c.fail_at_end_stop = f["at_end_stop"].boolean();
    if (f.has("max_rotor_rpm")) {
      c.max_rotor_rpm = f["max_rotor_rpm"].number();
      if (!(c.max_rotor_rpm > 0)) f["max_rotor_rpm"].fail("expected a positive speed (rpm)");
    }
  }
  if (root.has("metrics")) {
    const Node m = root["metrics"];
    m.allowOnly({"settling_band", "settling"});
    if (m.has("settling_band")) {
      c.settling_band = m["settling_band"].number();
      if (!(c.settling_band > 0 && c.settling_band < 1))
        m["settling_band"].fail("expected a fraction in (0, 1), e.g. 0.05 for 5 %");
    }
    if (m.has("settling"))
      c.settling_measured_final =
          m["settling"].choice({"reference", "measured_final"}) == "measured_final";
  }
}

/// The model's end stops of one plane.
std::pair<double, double> endStops(const LoadedModel& m, bool horizontal) {
  const model::Limits l = std::visit([](const auto& x) { return x.params().limits; }, m.model);
  return horizontal ? std::pair{l.alpha_h_min, l.alpha_h_max}
                    : std::pair{l.alpha_v_min, l.alpha_v_max};
}

/// "(degrees? 45 deg = 0.7854 rad)" when v read as degrees is within (lo, hi).
std::string degreesHint(double v, double lo, double hi) {
  const double rad = v * std::numbers::pi / 180;
  if (!(rad > lo && rad < hi)) return "";
  return util::format(" (degrees? %g deg = %.4g rad)", v, rad);
}

/// An angle a plane cannot reach: beyond (or, for a reference, at) the model's end stops.
void checkAngle(const Node& n, double v, const LoadedModel& m, bool horizontal, bool reference,
                const std::string& when) {
  const auto [lo, hi] = endStops(m, horizontal);
  const bool bad = reference ? !(v > lo && v < hi) : !(v >= lo && v <= hi);
  if (!bad) return;
  n.fail(util::format("expected %s within the %s end stops (%g, %g) rad of the model, got %g%s%s",
                      reference ? "a reference" : "an angle", horizontal ? "azimuth" : "pitch", lo,
                      hi, v, when.c_str(), degreesHint(v, lo, hi).c_str()));
}

/// References and initial angles within the end stops (a reference in degrees runs into a stop).
void checkWithinStops(const Node& root, const Scenario& s) {
  if (root.has("initial_state")) {
    const Node i = root["initial_state"];
    if (i.has("alpha_h")) checkAngle(i["alpha_h"], s.initial.alpha_h, s.model, true, false, "");
    if (i.has("alpha_v")) checkAngle(i["alpha_v"], s.initial.alpha_v, s.model, false, false, "");
  }
  if (s.open_loop) return;
  const int n = s.steps() + 1;
  for (int p = 0; p < 2; ++p) {
    const std::vector<double> r = sim::sample(p == 0 ? s.closed.r_h : s.closed.r_v, s.Ts, n);
    for (std::size_t k = 0; k < r.size(); ++k) {
      const auto [lo, hi] = endStops(s.model, p == 0);
      if (!(r[k] > lo && r[k] < hi)) {
        checkAngle(root["reference"][p == 0 ? "horizontal" : "vertical"], r[k], s.model, p == 0,
                   true, util::format(" at t = %g s", static_cast<double>(k) * s.Ts));
      }
    }
  }
}

}  // namespace

Scenario loadOpenLoopScenario(const std::string& file) {
  Scenario s = loadScenario(file);
  if (!s.open_loop)
    throw InputError(file, "input", "expected an open-loop scenario (an `input:` section)");
  return s;
}

Scenario loadScenario(const std::string& file) {
  const Node root = Node::loadFile(file);
  root.expectFormat("tras-scenario/1");
  root.allowOnly({"format", "name", "description", "plant", "Ts", "duration", "initial_state",
                  "input", "reference", "disturbances", "noise", "quantisation", "actuator",
                  "delay_samples", "failure", "metrics"});
  const std::string fmt = root["format"].string();
  if (fmt != "tras-scenario/1")
    root["format"].fail("expected 'tras-scenario/1', got '" + fmt + "'");
  Scenario s;
  s.file = file;
  s.name = root["name"].string();
  if (s.name.empty() || s.name.find_first_of("/\\ ") != std::string::npos)
    root["name"].fail("expected a non-empty name without spaces or slashes");
  if (root.has("description")) s.description = root["description"].string();

  const Node plant = root["plant"];
  plant.allowOnly({"model", "integrator", "substeps", "rtol"});
  s.model_file = resolvePath(file, plant["model"].string());
  if (!std::filesystem::is_regular_file(s.model_file))
    plant["model"].fail("expected an existing model file, '" + s.model_file + "' not found");
  s.model = loadModelFile(s.model_file);
  if (plant.has("integrator")) {
    const Node in = plant["integrator"];
    s.integrator.method = sim::methodFromName(in.choice({"rk4", "dp5", "ode5", "cvode"}));
  }
  if (plant.has("substeps")) {
    s.integrator.substeps = plant["substeps"].integer();
    if (s.integrator.substeps < 1 || s.integrator.substeps > 1000)
      plant["substeps"].fail("expected an integer between 1 and 1000");
  }
  if (plant.has("rtol")) {
    s.integrator.cvode.rtol = plant["rtol"].number();
    if (!(s.integrator.cvode.rtol > 0)) plant["rtol"].fail("expected a positive number");
  }

  s.Ts = root["Ts"].number();
  if (!(s.Ts > 0) || s.Ts > 1) root["Ts"].fail("expected a sample time in (0, 1] s");
  s.duration = root["duration"].number();
  if (!(s.duration > 0)) root["duration"].fail("expected a positive duration in s");
  const double ratio = s.duration / s.Ts;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * std::max(1.0, ratio))
    root["duration"].fail("expected a whole number of sample times Ts = " + std::to_string(s.Ts) +
                          " s");
  // Every sample of a run is kept (traces, metrics, the report's figure data). Measured peak
  // (issue 18, `simulate --controller` with its report): 0.71 GB at 2e5 samples, 3.45 GB at
  // 1e6, i.e. ~3.5 kB a sample; a run must fit in 2 GB, so more than 5e5 samples (83 min at
  // 10 ms) is refused up front (9.9e6 samples were accepted and ended in std::bad_alloc).
  constexpr double kMaxSamples = 5e5, kBytesPerSample = 3500;
  if (ratio > kMaxSamples) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "duration/Ts = %.4g samples would need about %.3g GB of traces and report "
                  "data per run; expected at most 5e5 samples (shorten the run or raise Ts)",
                  ratio, ratio * kBytesPerSample / 1e9);
    root["duration"].fail(buf);
  }

  if (root.has("initial_state")) {
    const Node i = root["initial_state"];
    i.allowOnly({"alpha_h", "alpha_v", "omega_h", "omega_v", "w_h", "w_v"});
    auto get = [&](const char* k, double& v) {
      if (i.has(k)) v = i[k].number();
    };
    get("alpha_h", s.initial.alpha_h), get("alpha_v", s.initial.alpha_v);
    get("omega_h", s.initial.omega_h), get("omega_v", s.initial.omega_v);
    get("w_h", s.initial.w_h), get("w_v", s.initial.w_v);
  }

  if (root.has("input") && root.has("reference"))
    root["reference"].fail(
        "expected exactly one of `input:` (open loop) or `reference:` (closed loop), got both");
  if (!root.has("input") && !root.has("reference"))
    throw InputError(file, "input/reference",
                     "missing: expected exactly one of `input:` (open loop) or `reference:` "
                     "(closed loop)");
  if (root.has("reference")) {
    s.open_loop = false;
    parseClosedLoop(root, s);
    checkWithinStops(root, s);
    return s;
  }
  for (const char* k :
       {"disturbances", "noise", "quantisation", "actuator", "delay_samples", "failure", "metrics"})
    if (root.has(k)) root[k].fail("only allowed in a closed-loop scenario (with `reference:`)");
  const Node input = root["input"];
  input.allowOnly({"u_h", "u_v"});
  s.u_h = parseSignal(input["u_h"]);
  s.u_v = parseSignal(input["u_v"]);
  const double nyquist = 0.5 / s.Ts;
  const int n = s.steps() + 1;
  for (const char* k : {"u_h", "u_v"}) {
    const sim::Signal& sig = std::string(k) == "u_h" ? s.u_h : s.u_v;
    if (sim::maxFrequency(sig) >= nyquist)
      input[k].fail("expected frequencies below the Nyquist frequency " + std::to_string(nyquist) +
                    " Hz");
    for (double v : sim::sample(sig, s.Ts, n))
      if (!(std::abs(v) <= 1.0)) {
        input[k].fail("expected values within the normalised input range [-1, 1], got " +
                      std::to_string(v));
      }
  }
  checkWithinStops(root, s);
  return s;
}

}  // namespace tras::config
