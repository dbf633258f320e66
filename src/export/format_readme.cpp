// The README written next to the exported files: what was exported (controller, blocks, signals,
// offsets, limits, analysis, safety verdict, files), then the bring-up text and, for a DILQRC,
// the Simulink block mapping (docs/rig-bringup.md, docs/simulink-dilqrc.md, compiled in).
#include <cstdio>
#include <sstream>

#include "export/docs_text.hpp"
#include "export/format_detail.hpp"

namespace tras::exporter {
namespace {
using runtime::json::formatNumber;

std::string list(const std::vector<double>& v) {
  std::string s;
  for (double d : v) s += (s.empty() ? "" : ", ") + formatNumber(d);
  return "[" + s + "]";
}

std::string names(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string suffixOf(const std::string& block) {
  return block == "horizontal" ? "_h" : block == "vertical" ? "_v" : "";
}

}  // namespace

std::string toReadme(const GainSet& s, const std::string& stem,
                     const std::vector<std::string>& formats) {
  const runtime::GainFile& g = s.gains;
  std::ostringstream o;
  o << "# " << stem << ": controller gains for the TRAS rig\n\n"
    << "Written by `tras export` (" << s.provenance.tool << ") on " << s.provenance.created_utc
    << ". Controller `" << g.name << "`: " << g.controller << " (" << g.structure
    << "), sample time Ts = " << formatNumber(g.Ts) << " s; gain file checksum "
    << detail::checksumOf(s) << ".\n\n";
  if (!g.description.empty()) o << g.description << "\n\n";
  o << "Files here:\n";
  for (const std::string& f : formats) {
    o << "- `" << stem << "." << f << "`: ";
    if (f == "json")
      o << "the gain file the rig loads (`runtime::loadInto`; `tras verify` checks it)\n";
    else if (f == "mat")
      o << "MATLAB/Octave variables (the gains, and for a DILQRC the design section)\n";
    else if (f == "m")
      o << "the same as a script; for a DILQRC it also builds the closed-loop and controller "
           "matrices and, with the Control System Toolbox or Octave's control package, `ss` "
           "objects\n";
    else
      o << "C header (constants only), C99 or C++\n";
  }
  o << "\n## This controller\n\n";
  if (g.controller == "dilqrc") {
    o << "| block (suffix) | command | measured outputs y | tracked (e = r − y(tracked)) | u0 | y0 "
         "| u_min, u_max | Kb |\n|---|---|---|---|---|---|---|---|\n";
    for (const runtime::DilqrcBlock& b : g.blocks) {
      std::vector<double> tracked;
      for (int t : b.tracked) tracked.push_back(t + 1.0);
      const std::vector<std::string> out = detail::outputNames(b);
      std::string tr;
      for (int t : b.tracked) tr += (tr.empty() ? "" : ", ") + out[static_cast<std::size_t>(t)];
      o << "| " << b.name << " (`" << suffixOf(b.name) << "`) | " << names(detail::inputNames(b))
        << " | " << names(out) << " | " << tr << " | " << list(b.u0) << " | " << list(b.y0) << " | "
        << list(b.u_min) << ", " << list(b.u_max) << " | " << formatNumber(b.Kb) << " |\n";
    }
    o << "\nObserver states (deviation from x0): ";
    for (const runtime::DilqrcBlock& b : g.blocks)
      o << b.name << " " << names(detail::stateNames(b.name)) << ", x0 = " << list(b.x0) << "; ";
    o << "\n";
    for (std::size_t i = 0; i < s.design.size(); ++i)
      o << "Design plant of " << s.design[i].name << ": " << s.design[i].plant_source << ".\n";
  } else {
    const runtime::CcpidcGains& c = g.ccpidc;
    o << "CCPIDC on y = [alpha_h, alpha_v] (rad), commands u = [u_h, u_v]; offsets u0 = "
      << list({c.u0[0], c.u0[1]}) << ", limits u_min = " << list({c.u_min[0], c.u_min[1]})
      << ", u_max = " << list({c.u_max[0], c.u_max[1]})
      << ", back-calculation Kb = " << list({c.kb[0], c.kb[1]})
      << ". Semantics: `src/runtime/ccpidc.hpp`.\n";
  }
  o << "\nLinear analysis on the design model. Margins with the loop broken at the plant input: "
       "**sampled** = the discrete loop the rig runs (what the safety checks read), "
       "**continuous** = the continuous-time design model's loop (what `tras analyze` and the "
       "paper's section 7 show):\n";
  char buf[320];
  for (const LoopAnalysis& a : s.analysis) {
    if (a.has_margins)
      std::snprintf(buf, sizeof buf,
                    "- %s: spectral radius %.6f, gain margin %.2f dB, phase margin %.1f deg "
                    "(sampled); continuous: gain margin %.2f dB, phase margin %.1f deg\n",
                    a.name.c_str(), a.spectral_radius, a.gain_margin_db, a.phase_margin_deg,
                    a.gain_margin_db_continuous, a.phase_margin_deg_continuous);
    else
      std::snprintf(buf, sizeof buf, "- %s: spectral radius %.6f (MIMO loop: no margins)\n",
                    a.name.c_str(), a.spectral_radius);
    o << buf;
  }
  if (s.analysis.empty()) o << "- none (no model was given for the check)\n";
  if (s.safety_passed) {
    o << "\nSafety checks: passed.\n";
  } else {
    o << "\n**Safety checks FAILED; exported with --force:**\n";
    for (const std::string& v : s.violations) o << "- " << v << "\n";
  }
  o << "\n---\n\n" << detail::kRigBringupDoc;
  if (g.controller == "dilqrc") o << "\n---\n\n" << detail::kSimulinkDilqrcDoc;
  return o.str();
}

}  // namespace tras::exporter
