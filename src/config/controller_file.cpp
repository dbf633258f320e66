#include "config/controller_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "config/node.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::config {
namespace {

void readLimits(const Node& n, double* lo, double* hi) {
  n.allowOnly({"u_h", "u_v"});
  for (int j = 0; j < 2; ++j) {
    const char* k = j == 0 ? "u_h" : "u_v";
    if (!n.has(k)) continue;
    const auto v = n[k].numbers();
    if (v.size() != 2 || !(v[0] < v[1]))
      n[k].fail("expected [lo, hi] with lo < hi (absolute normalised input)");
    lo[j] = v[0], hi[j] = v[1];
  }
}

runtime::PidTerm readPid(const Node& n) {
  n.allowOnly({"kp", "ki", "kd", "tf"});
  runtime::PidTerm p;
  auto get = [&](const char* k, double& v) {
    if (n.has(k)) v = n[k].number();
  };
  get("kp", p.kp), get("ki", p.ki), get("kd", p.kd), get("tf", p.tf);
  if (!(p.tf >= 0)) n["tf"].fail("expected a non-negative derivative filter time constant (s)");
  return p;
}

}  // namespace

ControllerFile loadControllerFile(const std::string& file) {
  const Node root = Node::loadFile(file);
  root.expectFormat("tras-controller/1");
  ControllerFile c;
  c.file = file;
  c.name = root.has("name") ? root["name"].string() : std::filesystem::path(file).stem().string();
  if (root.has("name") && (c.name.empty() || c.name.find_first_of("/\\ ") != std::string::npos))
    root["name"].fail("expected a non-empty name without spaces or slashes");
  if (root.has("description")) c.description = root["description"].string();
  const std::string kind = root["controller"].choice({"dilqrc", "ccpidc"});
  if (kind == "dilqrc") {
    root.allowOnly(
        {"format", "name", "description", "controller", "design", "anti_windup", "saturation"});
    c.kind = ControllerFile::Kind::Dilqrc;
    DilqrcSettings& d = c.dilqrc;
    d.design_file = resolvePath(file, root["design"].string());
    if (!std::filesystem::is_regular_file(d.design_file))
      root["design"].fail("expected an existing design file, '" + d.design_file + "' not found");
    d.design = loadDesignFile(d.design_file);
    if (d.design.coupled) {
      c.Ts = d.design.coupled->spec.Ts;
    } else {
      if (d.design.planes.size() != 2)
        root["design"].fail(
            "expected a design with both planes (horizontal and vertical) or a coupled one");
      c.Ts = d.design.planes[0].spec.Ts;
      if (std::abs(d.design.planes[1].spec.Ts - c.Ts) > 1e-12)
        root["design"].fail("expected the same Ts for both planes");
    }
    if (root.has("anti_windup")) {
      const Node a = root["anti_windup"];
      a.allowOnly({"Kb", "Kb_h", "Kb_v"});
      if (a.has("Kb")) d.Kb_h = d.Kb_v = a["Kb"].number();
      if (a.has("Kb_h")) d.Kb_h = a["Kb_h"].number();
      if (a.has("Kb_v")) d.Kb_v = a["Kb_v"].number();
      if (!(d.Kb_h >= 0) || !(d.Kb_v >= 0))
        a.fail("expected non-negative back-calculation gains (0 disables anti-windup)");
      if (d.design.coupled && d.Kb_h != d.Kb_v)
        a.fail("expected one back-calculation gain Kb for a coupled design");
    }
    if (root.has("saturation")) readLimits(root["saturation"], d.u_min, d.u_max);
    return c;
  }
  root.allowOnly({"format", "name", "description", "controller", "Ts", "pid", "derivative_on",
                  "anti_windup", "saturation", "offset"});
  c.kind = ControllerFile::Kind::Ccpidc;
  runtime::CcpidcGains& g = c.ccpidc;
  c.Ts = root["Ts"].number();
  if (!(c.Ts > 0)) root["Ts"].fail("expected a positive sample time (s)");
  g.Ts = c.Ts;
  const Node pid = root["pid"];
  pid.allowOnly({"h_to_uh", "v_to_uv", "h_to_uv", "v_to_uh"});
  g.h_to_uh = readPid(pid["h_to_uh"]);
  g.v_to_uv = readPid(pid["v_to_uv"]);
  if (pid.has("h_to_uv")) g.h_to_uv = readPid(pid["h_to_uv"]);
  if (pid.has("v_to_uh")) g.v_to_uh = readPid(pid["v_to_uh"]);
  if (root.has("derivative_on"))
    g.derivative_on = root["derivative_on"].choice({"error", "measurement"}) == "error"
                          ? runtime::DerivativeOn::Error
                          : runtime::DerivativeOn::Measurement;
  if (root.has("anti_windup")) {
    const Node a = root["anti_windup"];
    a.allowOnly({"kind", "Kb"});
    const std::string k = a["kind"].choice({"back_calculation", "clamping", "none"});
    g.anti_windup = k == "back_calculation" ? runtime::AntiWindup::BackCalculation
                    : k == "clamping"       ? runtime::AntiWindup::Clamping
                                            : runtime::AntiWindup::None;
    if (a.has("Kb")) {
      const auto kb = a["Kb"].numbers();
      if (kb.size() != 2) a["Kb"].fail("expected [Kb_h, Kb_v]");
      for (std::size_t j = 0; j < 2; ++j)
        if (!(kb[j] >= 0 && c.Ts * kb[j] < 2))
          a["Kb"].at(j).fail("expected a back-calculation gain with 0 <= Kb < 2 / Ts = " +
                             std::to_string(2 / c.Ts));
      g.kb = {kb[0], kb[1]};
    }
  }
  if (root.has("saturation")) {
    double lo[2] = {g.u_min[0], g.u_min[1]}, hi[2] = {g.u_max[0], g.u_max[1]};
    readLimits(root["saturation"], lo, hi);
    g.u_min = {lo[0], lo[1]}, g.u_max = {hi[0], hi[1]};
  }
  if (root.has("offset")) {
    const Node o = root["offset"];
    o.allowOnly({"u_h", "u_v"});
    if (o.has("u_h")) g.u0[0] = o["u_h"].number();
    if (o.has("u_v")) g.u0[1] = o["u_v"].number();
  }
  if (!g.valid())
    root.fail("expected valid CCPIDC gains (finite, Ts > 0, u_min < u_max, Ts*Kb < 2)");
  return c;
}

namespace {

YAML::Node pair(double a, double b) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.push_back(a);
  n.push_back(b);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node pidNode(const runtime::PidTerm& t) {
  YAML::Node n;
  n["kp"] = t.kp, n["ki"] = t.ki, n["kd"] = t.kd, n["tf"] = t.tf;
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node ccpidcNode(YAML::Node root, const runtime::CcpidcGains& g, double Ts) {
  root["controller"] = "ccpidc";
  root["Ts"] = Ts;
  root["pid"]["h_to_uh"] = pidNode(g.h_to_uh);
  root["pid"]["v_to_uv"] = pidNode(g.v_to_uv);
  root["pid"]["h_to_uv"] = pidNode(g.h_to_uv);
  root["pid"]["v_to_uh"] = pidNode(g.v_to_uh);
  root["derivative_on"] = g.derivative_on == runtime::DerivativeOn::Error ? "error" : "measurement";
  YAML::Node aw;
  aw["kind"] = g.anti_windup == runtime::AntiWindup::BackCalculation ? "back_calculation"
               : g.anti_windup == runtime::AntiWindup::Clamping      ? "clamping"
                                                                     : "none";
  aw["Kb"] = pair(g.kb[0], g.kb[1]);
  aw.SetStyle(YAML::EmitterStyle::Flow);
  root["anti_windup"] = aw;
  root["saturation"]["u_h"] = pair(g.u_min[0], g.u_max[0]);
  root["saturation"]["u_v"] = pair(g.u_min[1], g.u_max[1]);
  YAML::Node off;
  off["u_h"] = g.u0[0], off["u_v"] = g.u0[1];
  off.SetStyle(YAML::EmitterStyle::Flow);
  root["offset"] = off;
  return root;
}

std::string emit(const YAML::Node& n, const std::string& comment) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << n;
  return "# " + comment + "\n" + e.c_str() + "\n";
}

void writeText(const std::string& path, const std::string& text) {
  util::writeFileAtomic(path, text);
}

}  // namespace

std::string controllerFileYaml(const ControllerFile& c, const std::string& design_ref,
                               const std::string& comment) {
  YAML::Node root;
  root["format"] = "tras-controller/1";
  root["name"] = c.name;
  if (!c.description.empty()) root["description"] = c.description;
  if (c.kind == ControllerFile::Kind::Ccpidc)
    return emit(ccpidcNode(root, c.ccpidc, c.Ts), comment);
  const DilqrcSettings& d = c.dilqrc;
  root["controller"] = "dilqrc";
  root["design"] = design_ref;
  YAML::Node aw;
  aw["Kb_h"] = d.Kb_h, aw["Kb_v"] = d.Kb_v;
  if (d.design.coupled) aw = YAML::Node(), aw["Kb"] = d.Kb_h;
  aw.SetStyle(YAML::EmitterStyle::Flow);
  root["anti_windup"] = aw;
  root["saturation"]["u_h"] = pair(d.u_min[0], d.u_max[0]);
  root["saturation"]["u_v"] = pair(d.u_min[1], d.u_max[1]);
  return emit(root, comment);
}

void writeControllerFile(const ControllerFile& c, const std::string& path,
                         const std::string& design_name) {
  if (c.kind == ControllerFile::Kind::Dilqrc) {
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    const std::string dpath = (dir / design_name).string();
    // Model paths relative to the written file's folder: the folder stays valid when moved
    // together with the files it names.
    const std::string from = std::filesystem::path(c.dilqrc.design_file).filename().string();
    writeText(dpath, designFileYaml(c.dilqrc.design, "Design written by tras (from " + from + ")",
                                    dir.empty() ? std::filesystem::path(".") : dir));
  }
  writeText(path, controllerFileYaml(c, design_name, "Controller written by tras"));
}

}  // namespace tras::config
