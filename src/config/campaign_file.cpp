#include "config/campaign_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "config/node.hpp"
#include "util/error.hpp"
#include "util/file.hpp"

namespace tras::config {
namespace {

const char* const kPlanes[] = {"horizontal", "vertical"};
const char* const kDilqrcFields[] = {
    "Q11", "Q22", "Q33", "R", "q_i", "observer_factor", "Kb", "log10_Q11_over_R", "qi_over_Q11"};
const char* const kPids[] = {"h_to_uh", "v_to_uv", "h_to_uv", "v_to_uh"};
const char* const kPidFields[] = {"kp", "ki", "kd", "tf"};

/// Index of `word` in a list of names (the name was validated before).
template <std::size_t N>
int indexOf(const char* const (&names)[N], const std::string& word) {
  for (std::size_t i = 0; i < N; ++i)
    if (word == names[i]) return static_cast<int>(i);
  return 0;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

SearchParameter parameter(const Node& n, ControllerFile::Kind kind) {
  n.allowOnly({"name", "lower", "upper", "scale"});
  SearchParameter p;
  p.name = n["name"].string();
  const std::vector<std::string> valid = parameterNames(kind);
  bool ok = false;
  for (const auto& v : valid) ok = ok || v == p.name;
  if (!ok) n["name"].fail("unknown parameter '" + p.name + "'; expected one of " + joined(valid));
  const auto dot = p.name.find('.');
  const std::string head = p.name.substr(0, dot), field = p.name.substr(dot + 1);
  if (kind == ControllerFile::Kind::Dilqrc) {
    p.plane = head == "horizontal" ? model::Plane::Horizontal : model::Plane::Vertical;
    p.setting = static_cast<Setting>(indexOf(kDilqrcFields, field));
  } else {
    p.pid = indexOf(kPids, head);
    p.plane = (head == "h_to_uh" || head == "v_to_uh") ? model::Plane::Horizontal
                                                       : model::Plane::Vertical;
    p.setting = static_cast<Setting>(static_cast<int>(Setting::Kp) + indexOf(kPidFields, field));
  }
  // number() already refuses non-finite values ("expected a finite number").
  p.lower = n["lower"].number();
  p.upper = n["upper"].number();
  if (!(p.lower < p.upper))
    n["upper"].fail("expected upper > lower (got lower " + std::to_string(p.lower) + ", upper " +
                    std::to_string(p.upper) + ")");
  if (n.has("scale"))
    p.scale =
        n["scale"].choice({"linear", "log"}) == "log" ? SearchScale::Log : SearchScale::Linear;
  if (p.scale == SearchScale::Log && !(p.lower > 0))
    n["lower"].fail("expected lower > 0 for scale: log (searched in log10 space)");
  return p;
}

Objective objective(const Node& n) {
  n.allowOnly({"metric", "aggregate", "failure_penalty", "unsettled_penalty"});
  Objective o;
  if (n.has("metric")) {
    const Node m = n["metric"];
    if (m.isScalar()) {
      m.choice({"st_plus_ov"});
    } else {
      m.allowOnly({"weighted"});
      const Node w = m["weighted"];
      w.allowOnly({"iae", "st", "ov", "tv", "iac"});
      o.metric = Objective::Metric::Weighted;
      auto get = [&](const char* k, double& v) {
        if (!w.has(k)) return;
        v = w[k].number();
        if (!(v >= 0)) w[k].fail("expected a non-negative weight");
      };
      get("iae", o.w_iae), get("st", o.w_st), get("ov", o.w_ov), get("tv", o.w_tv);
      get("iac", o.w_iac);
      if (o.w_iae + o.w_st + o.w_ov + o.w_tv + o.w_iac <= 0)
        w.fail("expected at least one positive weight");
    }
  }
  if (n.has("aggregate")) {
    const std::string a = n["aggregate"].choice({"sum", "mean", "max"});
    o.aggregate = a == "sum"    ? Objective::Aggregate::Sum
                  : a == "mean" ? Objective::Aggregate::Mean
                                : Objective::Aggregate::Max;
  }
  if (n.has("failure_penalty")) {
    o.failure_penalty = n["failure_penalty"].number();
    if (!(o.failure_penalty > 0)) n["failure_penalty"].fail("expected a positive penalty");
  }
  if (n.has("unsettled_penalty")) {
    o.unsettled_penalty = n["unsettled_penalty"].number();
    if (!(o.unsettled_penalty >= 0)) n["unsettled_penalty"].fail("expected a non-negative penalty");
  }
  return o;
}

}  // namespace

std::vector<std::string> parameterNames(ControllerFile::Kind kind) {
  std::vector<std::string> v;
  if (kind == ControllerFile::Kind::Dilqrc) {
    for (const char* p : kPlanes)
      for (const char* f : kDilqrcFields) v.push_back(std::string(p) + "." + f);
  } else {
    for (const char* p : kPids)
      for (const char* f : kPidFields) v.push_back(std::string(p) + "." + f);
  }
  return v;
}

namespace {
std::string existingFile(const Node& n, const std::string& file, const char* what) {
  const std::string path = resolvePath(file, n.string());
  if (!std::filesystem::is_regular_file(path))
    n.fail(std::string("expected an existing ") + what + " file, '" + path + "' not found");
  return path;
}

Assessment assessment(const Node& a, const std::string& file) {
  a.allowOnly({"label", "paper_label", "scenarios", "baselines", "observer_study", "paper"});
  Assessment r;
  r.enabled = true;
  if (a.has("label")) r.label = a["label"].string();
  if (a.has("paper_label")) r.paper = a["paper_label"].string();
  const Node sc = a["scenarios"];
  if (!sc.isSequence() || sc.size() == 0) sc.fail("expected a non-empty list of {file, paper}");
  for (std::size_t i = 0; i < sc.size(); ++i) {
    const Node s = sc.at(i);
    s.allowOnly({"file", "paper"});
    AssessScenario as;
    as.file = existingFile(s["file"], file, "scenario");
    if (s.has("paper")) as.paper = s["paper"].string();
    as.scenario = loadScenario(as.file);
    if (as.scenario.open_loop) s["file"].fail("expected a closed-loop scenario (reference:)");
    r.scenarios.push_back(std::move(as));
  }
  if (a.has("baselines")) {
    const Node bl = a["baselines"];
    if (!bl.isSequence()) bl.fail("expected a list of {label, controller | campaign, paper}");
    for (std::size_t i = 0; i < bl.size(); ++i) {
      const Node b = bl.at(i);
      b.allowOnly({"label", "controller", "campaign", "paper"});
      AssessBaseline ab;
      ab.label = b["label"].string();
      if (b.has("controller") == b.has("campaign"))
        b.fail("expected exactly one of controller: FILE or campaign: FILE");
      if (b.has("controller"))
        ab.controller_file = existingFile(b["controller"], file, "controller");
      else
        ab.campaign_file = existingFile(b["campaign"], file, "campaign");
      if (b.has("paper")) ab.paper = b["paper"].string();
      for (const auto& other : r.baselines)
        if (other.label == ab.label || ab.label == r.label)
          b["label"].fail("expected a label not used by another controller");
      r.baselines.push_back(std::move(ab));
    }
  }
  if (a.has("observer_study")) {
    const Node o = a["observer_study"];
    o.allowOnly({"scenario", "fast", "slow", "plane"});
    if (o.has("plane")) r.observer_plane = o["plane"].choice({"horizontal", "vertical", "both"});
    r.observer_scenario = existingFile(o["scenario"], file, "scenario");
    r.observer_study = loadScenario(r.observer_scenario);
    if (r.observer_study.open_loop) o["scenario"].fail("expected a closed-loop scenario");
    if (o.has("fast")) r.observer_fast = o["fast"].number();
    if (o.has("slow")) r.observer_slow = o["slow"].number();
    if (!(r.observer_fast > 0) || !(r.observer_slow > 0))
      o.fail("expected positive observer factors fast and slow");
  }
  if (a.has("paper")) r.paper_file = existingFile(a["paper"], file, "paper tables");
  return r;
}
}  // namespace

CampaignFile loadCampaignFile(const std::string& file) {
  const Node root = Node::loadFile(file);
  root.expectFormat("tras-campaign/1");
  root.allowOnly({"format", "name", "description", "scenarios", "controller", "mode", "search",
                  "objective", "tuner", "budget", "seed", "threads", "assess"});
  if (root["format"].string() != "tras-campaign/1") root["format"].fail("expected tras-campaign/1");
  CampaignFile c;
  c.file = file;
  c.text = util::readFile(file);
  c.name = root.has("name") ? root["name"].string() : std::filesystem::path(file).stem().string();
  if (c.name.empty() || c.name.find_first_of("/\\ ") != std::string::npos)
    root["name"].fail("expected a non-empty name without spaces or slashes");
  if (root.has("description")) c.description = root["description"].string();

  const Node sc = root["scenarios"];
  if (!sc.isSequence() || sc.size() == 0) sc.fail("expected a non-empty list of {file, weight}");
  for (std::size_t i = 0; i < sc.size(); ++i) {
    const Node s = sc.at(i);
    s.allowOnly({"file", "weight"});
    CampaignScenario cs;
    cs.file = resolvePath(file, s["file"].string());
    if (!std::filesystem::is_regular_file(cs.file))
      s["file"].fail("expected an existing scenario file, '" + cs.file + "' not found");
    if (s.has("weight")) {
      cs.weight = s["weight"].number();
      if (!(cs.weight > 0)) s["weight"].fail("expected a positive weight");
    }
    cs.scenario = loadScenario(cs.file);
    if (cs.scenario.open_loop) s["file"].fail("expected a closed-loop scenario (reference:)");
    c.scenarios.push_back(std::move(cs));
  }

  const Node ctl = root["controller"];
  ctl.allowOnly({"base"});
  c.controller_file = resolvePath(file, ctl["base"].string());
  if (!std::filesystem::is_regular_file(c.controller_file))
    ctl["base"].fail("expected an existing controller file, '" + c.controller_file + "' not found");
  c.base = loadControllerFile(c.controller_file);
  if (c.base.kind == ControllerFile::Kind::Dilqrc) {
    if (c.base.dilqrc.design.coupled)
      ctl["base"].fail("expected a per-plane DILQRC design (coupled designs are not tunable yet)");
  }

  if (root.has("mode"))
    c.mode = root["mode"].choice({"decoupled", "joint"}) == "joint" ? CampaignMode::Joint
                                                                    : CampaignMode::Decoupled;

  const Node se = root["search"];
  if (!se.isSequence() || se.size() == 0)
    se.fail("expected a non-empty list of {name, lower, upper, scale}");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < se.size(); ++i) {
    SearchParameter p = parameter(se.at(i), c.base.kind);
    if (!seen.insert(p.name).second) se.at(i)["name"].fail("duplicate parameter '" + p.name + "'");
    c.search.push_back(std::move(p));
  }
  for (const char* pl : kPlanes) {
    const std::string p = pl;
    if (seen.count(p + ".Q11") && seen.count(p + ".log10_Q11_over_R"))
      se.fail("expected either " + p + ".Q11 or " + p + ".log10_Q11_over_R, not both");
    if (seen.count(p + ".q_i") && seen.count(p + ".qi_over_Q11"))
      se.fail("expected either " + p + ".q_i or " + p + ".qi_over_Q11, not both");
  }
  if (c.base.kind == ControllerFile::Kind::Dilqrc)
    for (std::size_t i = 0; i < c.search.size(); ++i) {
      const SearchParameter& p = c.search[i];
      const int plane = static_cast<int>(p.plane);
      const control::PlaneDesignSpec& spec = c.base.dilqrc.design.planes[plane].spec;
      const int n = static_cast<int>(spec.Q.rows());
      const std::string pname = kPlanes[plane];
      if ((p.setting == Setting::Q22 && n < 2) || (p.setting == Setting::Q33 && n < 3))
        se.fail("parameter '" + p.name + "' does not exist: the " + pname + " plant has " +
                std::to_string(n) + " states");
      // Searching a factor on another observer kind would silently replace that observer.
      if (p.setting == Setting::ObserverFactor &&
          spec.observer.kind != control::ObserverSpec::Kind::Factor)
        se.at(i)["name"].fail(
            "parameter '" + p.name + "' needs observer: {factor: F} in the base design's " + pname +
            " plane, which has " +
            (spec.observer.kind == control::ObserverSpec::Kind::Kalman ? "a Kalman filter"
                                                                       : "explicit poles") +
            " (searching the factor would replace it)");
    }

  if (root.has("objective")) c.objective = objective(root["objective"]);

  const Node t = root["tuner"];
  t.allowOnly({"name", "options"});
  c.tuner.name = t["name"].string();
  if (t.has("options")) {
    const Node o = t["options"];
    if (!o.isMap()) o.fail("expected a map of option: number");
    for (const auto& kv : o.raw()) {
      const std::string k = kv.first.as<std::string>();
      c.tuner.options[k] = o[k].number();
    }
  }

  const int budget = root["budget"].integer();
  if (budget <= 0) root["budget"].fail("expected a positive number of evaluations");
  c.budget = static_cast<std::size_t>(budget);
  if (root.has("seed")) {
    const int s = root["seed"].integer();
    if (s < 0) root["seed"].fail("expected a non-negative seed");
    c.seed = static_cast<std::uint64_t>(s);
  }
  if (root.has("threads")) {
    c.threads = root["threads"].integer();
    if (c.threads < 0) root["threads"].fail("expected a non-negative thread count (0: all cores)");
  }
  if (root.has("assess")) c.assess = assessment(root["assess"], file);
  return c;
}

}  // namespace tras::config
