#include "excite/spec.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "config/node.hpp"
#include "util/error.hpp"
#include "util/format.hpp"

namespace tras::excite {
namespace {
using config::Node;

std::string num(double v) {
  return util::format("%.10g", v);
}

/// A duration in seconds as a whole number of samples (at most 10^7 samples).
int samplesOf(const Node& n, double Ts, bool positive) {
  const double s = n.number();
  if (s < 0 || (positive && s == 0))
    n.fail(positive ? "expected a duration > 0 (s)" : "expected a duration >= 0 (s)");
  const double k = s / Ts;
  if (k > 1e7) n.fail("expected at most 10^7 samples (" + num(s) + " s at Ts = " + num(Ts) + " s)");
  const double r = std::round(k);
  if (std::abs(k - r) > 1e-6 * std::max(1.0, k))
    n.fail("expected a whole number of samples at Ts = " + num(Ts) + " s, got " + num(s) + " s");
  return static_cast<int>(r);
}

void positive(const Node& n, const char* key, double& out) {
  if (!n.has(key)) return;
  out = n[key].number();
  if (out <= 0) n[key].fail("expected a value > 0");
}

/// Maximal-length registers exist for 2..30 (excite/signals.cpp has the taps).
constexpr int kMaxOrder = 30;

void prbs(const Node& n, SignalSpec& s, int window) {
  n.allowOnly({"kind", "offset", "amplitude", "levels", "limits", "rate_limit", "band", "order"});
  if (n.has("levels") == n.has("amplitude"))
    n.fail(
        "expected exactly one of `amplitude` (levels offset +- amplitude) or `levels: [lo, hi]`");
  if (n.has("levels")) {
    const auto v = n["levels"].numbers();
    if (v.size() != 2 || !(v[0] < v[1])) n["levels"].fail("expected [lo, hi] with lo < hi");
    s.levels = std::pair{v[0], v[1]};
  }
  if (n.has("band")) {
    const auto b = n["band"].numbers();
    if (b.size() != 2 || b[0] != 0 || !(b[1] > 0 && b[1] <= 1))
      n["band"].fail(
          "expected [0, B] with 0 < B <= 1 (MATLAB idinput: B is a fraction of the Nyquist "
          "frequency)");
    s.band_high = b[1];
    const double c = 1 / b[1];
    if (c > 1e6) n["band"].fail("expected B >= 1e-6 (each bit held at most 10^6 samples)");
    s.clock = static_cast<int>(std::lround(c));
    if (std::abs(c - s.clock) > 1e-3 * c)
      n["band"].fail(
          "expected 1/B to be a whole number of samples (each bit is held 1/B samples), got 1/B "
          "= " +
          num(c) + "; e.g. B = " + num(1.0 / s.clock));
  }
  if (n.has("order")) {
    s.order = n["order"].integer();
    if (s.order < 2 || s.order > kMaxOrder)
      n["order"].fail("expected a register length in [2, " + std::to_string(kMaxOrder) + "]");
  } else {
    s.order = 2;
    while (s.order < kMaxOrder && ((1LL << s.order) - 1) * s.clock < window) ++s.order;
  }
}

void chirp(const Node& n, SignalSpec& s, double Ts) {
  n.allowOnly({"kind", "offset", "amplitude", "limits", "rate_limit", "f0_hz", "f1_hz", "sweep"});
  s.f0_hz = n["f0_hz"].number(), s.f1_hz = n["f1_hz"].number();
  s.sweep =
      n.has("sweep") && n["sweep"].choice({"linear", "log"}) == "log" ? Sweep::Log : Sweep::Linear;
  const double nyq = 0.5 / Ts;
  for (const char* k : {"f0_hz", "f1_hz"}) {
    const double f = n[k].number();
    if (f < 0 || f >= nyq || (s.sweep == Sweep::Log && f == 0))
      n[k].fail("expected a frequency in " + std::string(s.sweep == Sweep::Log ? "(0, " : "[0, ") +
                num(nyq) + ") Hz (below the Nyquist frequency" +
                (s.sweep == Sweep::Log ? "; a log sweep needs f > 0)" : ")") + ", got " + num(f));
  }
}

void multisine(const Node& n, SignalSpec& s, int window, double Ts) {
  n.allowOnly({"kind", "offset", "amplitude", "limits", "rate_limit", "band_hz", "every",
               "frequencies_hz", "phases", "periods"});
  if (n.has("periods")) {
    s.periods = n["periods"].integer();
    if (s.periods < 1 || window % s.periods != 0)
      n["periods"].fail("expected a whole number >= 1 dividing the window of " +
                        std::to_string(window) + " samples");
  }
  if (n.has("phases"))
    s.phases = n["phases"].choice({"schroeder", "random"}) == "random" ? Phases::Random
                                                                       : Phases::Schroeder;
  const int period = window / s.periods;
  const double df = 1 / (period * Ts);
  const int kmax = (period - 1) / 2;  // below the Nyquist frequency
  if (n.has("band_hz") == n.has("frequencies_hz"))
    n.fail("expected exactly one of `band_hz: [lo, hi]` or `frequencies_hz: [...]`");
  if (n.has("band_hz")) {
    const auto b = n["band_hz"].numbers();
    if (b.size() != 2 || !(b[0] >= 0 && b[0] <= b[1]))
      n["band_hz"].fail("expected [lo, hi] (Hz) with 0 <= lo <= hi");
    if (n.has("every")) {
      s.every = n["every"].integer();
      if (s.every < 1 || s.every > 1000000) n["every"].fail("expected an integer in [1, 10^6]");
    }
    const double k0 = std::max(1.0, std::ceil(b[0] / df - 1e-9));
    const double khi = std::min(b[1] / df + 1e-9, static_cast<double>(kmax));
    if (k0 <= khi)
      for (int k = static_cast<int>(k0); k <= khi; k += s.every) s.lines.push_back(k);
    if (s.lines.empty())
      n["band_hz"].fail("expected a band holding at least one line of the frequency grid (" +
                        num(df) + " Hz steps up to " + num(kmax * df) + " Hz)");
  } else {
    if (n.has("every")) n["every"].fail("`every` goes with `band_hz`");
    const Node f = n["frequencies_hz"];
    const auto v = f.numbers();
    if (v.empty()) f.fail("expected at least one frequency");
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double k = v[i] / df;
      const int r = k > 0 && k < 1e9 ? static_cast<int>(std::lround(k)) : 0;
      if (std::abs(k - r) > 1e-6 * std::max(1.0, k) || r < 1 || r > kmax)
        f.at(i).fail("expected a line of the grid k * " + num(df) + " Hz (1 <= k <= " +
                     std::to_string(kmax) + "; the period is " + num(period * Ts) + " s), got " +
                     num(v[i]) + " Hz (nearest " + num(std::max(1, r) * df) + ")");
      if (!s.lines.empty() && r <= s.lines.back()) f.at(i).fail("expected increasing frequencies");
      s.lines.push_back(r);
    }
  }
}

SignalSpec signal(const Node& n, const std::string& name, bool closed, int window, double Ts) {
  SignalSpec s;
  s.name = name;
  if (!n.isMap()) n.fail("expected a map {kind: prbs|chirp|multisine|constant, ...}");
  const std::string kind = n["kind"].choice({"constant", "prbs", "chirp", "multisine"});
  s.offset = n.has("offset") ? n["offset"].number() : 0;
  // Open loop: normalised motor inputs (+-1 = +-24 V); closed loop: references (rad).
  const double range = closed ? 10.0 : 1.0;
  s.min = -range, s.max = range;
  if (n.has("limits")) {
    const auto l = n["limits"].numbers();
    if (l.size() != 2 || !(l[0] < l[1]) || l[0] < -range || l[1] > range)
      n["limits"].fail("expected [lo, hi] with " + num(-range) + " <= lo < hi <= " + num(range) +
                       (closed ? " (rad)" : " (normalised input, +-1 = +-24 V)"));
    s.min = l[0], s.max = l[1];
  }
  if (s.offset < s.min || s.offset > s.max)
    n["offset"].fail("expected the offset within the limits [" + num(s.min) + ", " + num(s.max) +
                     "]");
  if (n.has("rate_limit")) positive(n, "rate_limit", s.rate_limit);
  if (kind == "constant") {
    n.allowOnly({"kind", "offset", "limits", "rate_limit"});
    return s;
  }
  if (n.has("amplitude")) positive(n, "amplitude", s.amplitude);
  if (kind == "prbs") {
    s.kind = Kind::Prbs;
    prbs(n, s, window);
  } else {
    if (!n.has("amplitude")) (void)n["amplitude"];  // the missing-key error
    if (kind == "chirp") {
      s.kind = Kind::Chirp;
      chirp(n, s, Ts);
    } else {
      s.kind = Kind::Multisine;
      multisine(n, s, window, Ts);
    }
  }
  return s;
}

/// The scenario section re-emitted, its plant.model resolved (the scenario is written elsewhere).
std::string scenarioPart(const Node& n, bool closed) {
  if (!n.isMap()) n.fail("expected a map (the scenario's plant, initial_state, noise, ...)");
  if (closed)
    n.allowOnly({"plant", "initial_state", "disturbances", "noise", "quantisation", "actuator",
                 "delay_samples", "failure", "metrics"});
  else
    n.allowOnly({"plant", "initial_state"});  // the rest belongs to closed-loop scenarios
  YAML::Node copy = YAML::Clone(n.raw());
  const Node plant = n["plant"];
  if (!plant.isMap()) plant.fail("expected a map {model: FILE, integrator, substeps}");
  const std::string model = plant["model"].string();
  copy["plant"]["model"] =
      std::filesystem::absolute(config::resolvePath(n.file(), model)).lexically_normal().string();
  YAML::Emitter e;
  e << copy;
  if (!e.good()) n.fail("expected a scenario section that can be written back as YAML");
  return std::string(e.c_str()) + "\n";
}

ExcitationSpec load(const Node& root) {
  root.expectFormat("tras-excitation/1");
  root.allowOnly({"format", "name", "description", "loop", "Ts", "duration", "lead_in_s",
                  "lead_out_s", "seed", "signals", "scenario"});
  ExcitationSpec s;
  s.file = root.file();
  s.name = root["name"].string();
  if (s.name.empty() || s.name.find_first_of("/\\ ") != std::string::npos)
    root["name"].fail("expected a non-empty name without spaces or slashes");
  if (root.has("description")) s.description = root["description"].string();
  s.closed_loop = root["loop"].choice({"open", "closed"}) == "closed";
  s.Ts = root["Ts"].number();
  if (!(s.Ts >= 1e-5 && s.Ts <= 1)) root["Ts"].fail("expected a sample time in [1e-5, 1] s");
  s.window = samplesOf(root["duration"], s.Ts, true);
  if (root.has("lead_in_s")) s.lead_in = samplesOf(root["lead_in_s"], s.Ts, false);
  if (root.has("lead_out_s")) s.lead_out = samplesOf(root["lead_out_s"], s.Ts, false);
  if (s.samples() > 10000001)
    root["duration"].fail("expected at most 10^7 samples in all (lead-in + duration + lead-out)");
  if (root.has("seed")) {
    const double v = root["seed"].number();
    if (v < 0 || v > 9007199254740992.0 || v != std::floor(v))
      root["seed"].fail("expected an integer in [0, 2^53]");
    s.seed = static_cast<std::uint64_t>(v);
  }
  const Node sig = root["signals"];
  if (!sig.isMap())
    sig.fail("expected a map with one signal per " +
             std::string(s.closed_loop ? "plane (r_h, r_v)" : "input (u_h, u_v)"));
  const char* a = s.closed_loop ? "r_h" : "u_h";
  const char* b = s.closed_loop ? "r_v" : "u_v";
  if (s.closed_loop)
    sig.allowOnly({"r_h", "r_v"});
  else
    sig.allowOnly({"u_h", "u_v"});
  for (const char* k : {a, b})
    s.signals.push_back(signal(sig[k], k, s.closed_loop, s.window, s.Ts));
  if (root.has("scenario")) s.scenario_yaml = scenarioPart(root["scenario"], s.closed_loop);
  return s;
}

}  // namespace

ExcitationSpec loadExcitationSpec(const std::string& file) {
  return load(Node::loadFile(file));
}

ExcitationSpec loadExcitationString(const std::string& text, const std::string& file) {
  return load(Node::loadString(text, file));
}

}  // namespace tras::excite
