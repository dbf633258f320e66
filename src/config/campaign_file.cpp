#include "config/campaign_file.hpp"
#include "config/uncertainty_file.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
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
const char* const kDilqrcFields[] = {"Q11",
                                     "Q22",
                                     "Q33",
                                     "R",
                                     "q_i",
                                     "observer_factor",
                                     "Kb",
                                     "log10_Q11_over_R",
                                     "qi_over_Q11",
                                     "observer_pole_factor1",
                                     "observer_pole_factor2",
                                     "observer_pole_factor3",
                                     "kalman_Qn11",
                                     "kalman_Qn22",
                                     "kalman_Qn33",
                                     "kalman_Rn11",
                                     "kalman_Rn22"};
/// The index a field addresses (pole k, Qn kk, Rn kk), -1 for other fields.
int fieldIndex(const std::string& field) {
  if (field.rfind("observer_pole_factor", 0) == 0) return field.back() - '1';
  if (field.rfind("kalman_", 0) == 0) return field.back() - '1';
  return -1;
}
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
    const int f = indexOf(kDilqrcFields, field);
    p.setting = f >= 12  ? (field.compare(7, 2, "Qn") == 0 ? Setting::KalmanQn : Setting::KalmanRn)
                : f >= 9 ? Setting::ObserverPoleFactor
                         : static_cast<Setting>(f);
    p.index = fieldIndex(field);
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
Requirements requirements(const Node& n) {
  n.allowOnly({"safety", "stability", "gain_margin_db", "phase_margin_deg", "settling_time",
               "overshoot", "rise_time", "saturation"});
  Requirements r;
  r.enabled = true;
  if (n.has("safety")) r.safety_export = n["safety"].choice({"export", "none"}) == "export";
  if (n.has("stability")) r.stability = n["stability"].boolean();
  const auto bound = [&](const char* key, std::optional<double>& v, bool positive) {
    if (!n.has(key)) return;
    v = n[key].number();
    if (positive ? !(*v > 0) : !(*v >= 0))
      n[key].fail(positive ? "expected a positive bound" : "expected a non-negative bound");
  };
  bound("gain_margin_db", r.gain_margin_db, false);
  bound("phase_margin_deg", r.phase_margin_deg, false);
  bound("settling_time", r.settling_time, true);
  bound("overshoot", r.overshoot, false);
  bound("rise_time", r.rise_time, true);
  bound("saturation", r.saturation, false);
  if (r.saturation && *r.saturation > 1) n["saturation"].fail("expected a share in [0, 1]");
  if (!r.safety_export && !r.stability && !r.gain_margin_db && !r.phase_margin_deg &&
      !r.settling_time && !r.overshoot && !r.rise_time && !r.saturation)
    n.fail("expected at least one requirement");
  return r;
}

/// A sampled parameter must exist in every campaign scenario's model (or be delay_samples).
void checkModelParameter(const Node& at, const std::string& name,
                         const std::vector<CampaignScenario>& scenarios) {
  if (name == "delay_samples") return;
  for (const auto& s : scenarios) {
    bool ok = false;
    std::string list;
    for (const ParamInfo& p : parameterInfo(s.scenario.model.kind())) {
      ok = ok || name == p.key;
      list += (list.empty() ? "" : ", ") + std::string(p.key);
    }
    if (!ok)
      at.fail("unknown parameter '" + name + "' of the " + s.scenario.model.kind() + " model in " +
              s.scenario.model_file + "; expected delay_samples or one of " + list);
  }
}

Uncertainty uncertainty(const Node& n, const std::string& file,
                        const std::vector<CampaignScenario>& scenarios, std::uint64_t seed) {
  n.allowOnly(
      {"models", "seed", "aggregate", "level", "parameters", "normal", "file", "nominal_campaign"});
  Uncertainty u;
  u.seed = seed;
  const int m = n["models"].integer();
  if (m < 1 || m > 100000) n["models"].fail("expected a number of models in [1, 100000]");
  u.models = static_cast<std::size_t>(m);
  if (n.has("seed")) {
    const int s = n["seed"].integer();
    if (s < 0) n["seed"].fail("expected a non-negative seed");
    u.seed = static_cast<std::uint64_t>(s);
  }
  if (n.has("aggregate")) {
    const std::string a = n["aggregate"].choice({"mean", "worst", "cvar"});
    u.aggregate = a == "mean"    ? Uncertainty::Aggregate::Mean
                  : a == "worst" ? Uncertainty::Aggregate::Worst
                                 : Uncertainty::Aggregate::Cvar;
  }
  if (n.has("level")) {
    if (u.aggregate != Uncertainty::Aggregate::Cvar)
      n["level"].fail("expected level only with aggregate: cvar");
    u.level = n["level"].number();
    if (!(u.level > 0 && u.level < 1)) n["level"].fail("expected a CVaR level in (0, 1)");
  }
  std::set<std::string> seen;
  if (n.has("parameters")) {
    const Node ps = n["parameters"];
    if (!ps.isSequence() || ps.size() == 0)
      ps.fail("expected a non-empty list of {name, range: [lo, hi]} or {name, relative: r}");
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const Node p = ps.at(i);
      p.allowOnly({"name", "range", "relative"});
      UncertainParameter up;
      up.name = p["name"].string();
      checkModelParameter(p["name"], up.name, scenarios);
      if (!seen.insert(up.name).second) p["name"].fail("parameter '" + up.name + "' sampled twice");
      if (p.has("range") == p.has("relative"))
        p.fail("expected exactly one of range: [lo, hi] or relative: r");
      if (p.has("range")) {
        const Node r = p["range"];
        if (!r.isSequence() || r.size() != 2) r.fail("expected [lo, hi]");
        up.lower = r.at(0).number(), up.upper = r.at(1).number();
        if (!(up.lower <= up.upper)) r.fail("expected lo <= hi");
        if (up.name == "delay_samples" &&
            (up.lower < 0 || up.lower != std::floor(up.lower) || up.upper != std::floor(up.upper)))
          r.fail("expected whole, non-negative numbers of samples");
      } else {
        if (up.name == "delay_samples") p["relative"].fail("expected range: for delay_samples");
        const double r = p["relative"].number();
        if (!(r >= 0 && r < 1)) p["relative"].fail("expected a relative half-width in [0, 1)");
        up.relative = true, up.lower = 1 - r, up.upper = 1 + r;
      }
      u.parameters.push_back(std::move(up));
    }
  }
  if (n.has("normal")) {
    const Node nm = n["normal"];
    nm.allowOnly({"names", "mean", "covariance"});
    const Node names = nm["names"];
    if (!names.isSequence() || names.size() == 0) names.fail("expected a list of parameter names");
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string name = names.at(i).string();
      if (name == "delay_samples") names.at(i).fail("expected a model parameter (delay: range)");
      checkModelParameter(names.at(i), name, scenarios);
      if (!seen.insert(name).second) names.at(i).fail("parameter '" + name + "' sampled twice");
      u.normal.names.push_back(name);
    }
    const std::size_t k = u.normal.names.size();
    if (nm.has("mean")) {
      const Node mean = nm["mean"];
      if (!mean.isSequence() || mean.size() != k)
        mean.fail("expected " + std::to_string(k) + " numbers");
      for (std::size_t i = 0; i < k; ++i) u.normal.mean.push_back(mean.at(i).number());
    }
    const Node cov = nm["covariance"];
    if (!cov.isSequence() || cov.size() != k)
      cov.fail("expected a " + std::to_string(k) + " x " + std::to_string(k) + " matrix");
    for (std::size_t i = 0; i < k; ++i) {
      const Node row = cov.at(i);
      if (!row.isSequence() || row.size() != k)
        row.fail("expected a row of " + std::to_string(k) + " numbers");
      std::vector<double> r;
      for (std::size_t j = 0; j < k; ++j) r.push_back(row.at(j).number());
      u.normal.covariance.push_back(std::move(r));
    }
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (u.normal.covariance[i][j] != u.normal.covariance[j][i])
          cov.fail("expected a symmetric matrix");
  }
  if (n.has("file")) {
    if (n.has("normal")) n["file"].fail("expected either file: or normal:, not both");
    u.normal.file = existingFile(n["file"], file, "uncertainty");
    const UncertaintyFile uf = loadUncertaintyFile(u.normal.file);
    for (std::size_t i = 0; i < uf.parameters.size(); ++i) {
      const std::string& name = uf.parameters[i];
      if (!isSpeedMap(name)) checkModelParameter(n["file"], name, scenarios);
      if (!seen.insert(name).second)
        n["file"].fail("parameter '" + name + "' is sampled twice (in parameters: and the file)");
      u.normal.names.push_back(name);
      u.normal.mean.push_back(uf.nominal[i]);
      std::vector<double> row;
      for (Eigen::Index j = 0; j < uf.covariance.cols(); ++j)
        row.push_back(uf.covariance(static_cast<Eigen::Index>(i), j));
      u.normal.covariance.push_back(std::move(row));
    }
  }
  if (u.parameters.empty() && u.normal.names.empty())
    n.fail("expected parameters: or normal: (what to sample)");
  if (n.has("nominal_campaign"))
    u.nominal_campaign = existingFile(n["nominal_campaign"], file, "campaign");
  return u;
}

/// objectives: and pick: (after mode and uncertainty are known).
void frontObjectives(const Node& root, CampaignFile& c) {
  using M = FrontObjective::Metric;
  static const std::vector<std::pair<std::string, M>> metrics = {
      {"st_ov", M::StOv}, {"st", M::St}, {"ov", M::Ov},
      {"iae", M::Iae},    {"tv", M::Tv}, {"iac", M::Iac}};
  const Node o = root["objectives"];
  if (!o.isSequence() || o.size() < 2 || o.size() > 3)
    o.fail("expected a list of 2 or 3 objectives (st_ov, st, ov, iae, tv, iac)");
  if (c.mode != CampaignMode::Joint)
    (root.has("mode") ? root["mode"] : o)
        .fail("expected mode: joint with objectives: (one front over all parameters)");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < o.size(); ++i) {
    FrontObjective f;
    f.name = o.at(i).string();
    std::string metric = f.name;
    if (const auto colon = f.name.find(':'); colon != std::string::npos) {
      metric = f.name.substr(0, colon);
      const std::string models = f.name.substr(colon + 1);
      if (models != "mean" && models != "worst")
        o.at(i).fail("expected <metric>:mean or <metric>:worst, got '" + f.name + "'");
      if (c.uncertainty.models == 0)
        o.at(i).fail("expected uncertainty: (sampled models) for '" + f.name + "'");
      f.models = models == "mean" ? FrontObjective::Models::Mean : FrontObjective::Models::Worst;
    }
    const auto it = std::find_if(metrics.begin(), metrics.end(),
                                 [&](const auto& m) { return m.first == metric; });
    if (it == metrics.end())
      o.at(i).fail(
          "expected one of st_ov, st, ov, iae, tv, iac (optionally :mean or :worst), "
          "got '" +
          f.name + "'");
    f.metric = it->second;
    if (!seen.insert(f.name).second) o.at(i).fail("duplicate objective '" + f.name + "'");
    c.objectives.push_back(std::move(f));
  }
  if (!root.has("pick")) return;
  const Node p = root["pick"];
  if (p.isScalar()) {
    (void)p.choice({"knee"});
    return;
  }
  p.allowOnly({"weights"});
  c.pick.weights = p["weights"].numbers();
  double sum = 0;
  for (double w : c.pick.weights) {
    if (w < 0) p["weights"].fail("expected non-negative weights");
    sum += w;
  }
  if (c.pick.weights.size() != c.objectives.size() || !(sum > 0))
    p["weights"].fail("expected " + std::to_string(c.objectives.size()) +
                      " non-negative weights (one per objective), not all zero");
}

}  // namespace

CampaignFile loadCampaignFile(const std::string& file) {
  const Node root = Node::loadFile(file);
  root.expectFormat("tras-campaign/1");
  root.allowOnly({"format", "name", "description", "scenarios", "controller", "mode", "search",
                  "objective", "tuner", "budget", "seed", "threads", "requirements", "uncertainty",
                  "assess", "objectives", "pick"});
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
      using OK = control::ObserverSpec::Kind;
      const OK kind = spec.observer.kind;
      const char* has = kind == OK::Kalman  ? "a Kalman filter"
                        : kind == OK::Poles ? "explicit poles"
                                            : "observer: {factor: F}";
      if (p.setting == Setting::ObserverPoleFactor) {
        if (kind != OK::Poles)
          se.at(i)["name"].fail("parameter '" + p.name +
                                "' needs explicit observer poles in the base design's " + pname +
                                " plane, which has " + has);
        const auto np = static_cast<int>(spec.observer.poles.size());
        if (p.index >= np)
          se.at(i)["name"].fail("parameter '" + p.name + "': the " + pname + " observer has " +
                                std::to_string(np) + " poles");
        const std::complex<double> z = spec.observer.poles[p.index];
        for (std::size_t j = 0; j < i; ++j) {
          const SearchParameter& q = c.search[j];
          if (q.setting == Setting::ObserverPoleFactor && q.plane == p.plane && z.imag() != 0 &&
              spec.observer.poles[q.index] == std::conj(z))
            se.at(i)["name"].fail("parameter '" + p.name + "': its pole is the conjugate of " +
                                  q.name + "'s, which already scales both (pairs stay conjugate)");
        }
      }
      if (p.setting == Setting::KalmanQn || p.setting == Setting::KalmanRn) {
        if (kind != OK::Kalman)
          se.at(i)["name"].fail("parameter '" + p.name +
                                "' needs a Kalman observer in the base design's " + pname +
                                " plane, which has " + has);
        const Eigen::MatrixXd& M =
            p.setting == Setting::KalmanQn ? spec.observer.Qn : spec.observer.Rn;
        if (p.index >= M.rows())
          se.at(i)["name"].fail("parameter '" + p.name + "': the " + pname + " Kalman " +
                                (p.setting == Setting::KalmanQn ? "Qn" : "Rn") + " is " +
                                std::to_string(M.rows()) + " x " + std::to_string(M.cols()));
      }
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
      // One batch of candidates is scored at once (~2 kB per candidate and scenario, all kept
      // until the tuner has seen them): a batch beyond 1e5 is refused before it is allocated.
      for (const char* big : {"swarm", "population", "batch"}) {
        const std::string b(big);
        const bool named = k == b || (k.size() > b.size() && k.compare(k.size() - b.size() - 1,
                                                                       b.size() + 1, "." + b) == 0);
        if (named && c.tuner.options[k] > 100000)
          o[k].fail("expected at most 100000 candidates per batch; " + o[k].raw().Scalar() +
                    " would need about " +
                    std::to_string(static_cast<long long>(c.tuner.options[k] * 2e3 / 1e9)) +
                    " GB per scenario");
      }
    }
  }

  const int budget = root["budget"].integer();
  if (budget <= 0) root["budget"].fail("expected a positive number of evaluations");
  // Each evaluation is a journal line of ~1 kB per scenario and is kept for the report.
  if (budget > 10000000)
    root["budget"].fail("expected at most 1e7 evaluations (" + std::to_string(budget) +
                        " would write about " + std::to_string(budget / 1000000) +
                        " GB of journal per scenario)");
  c.budget = static_cast<std::size_t>(budget);
  if (root.has("seed")) {
    const int s = root["seed"].integer();
    if (s < 0) root["seed"].fail("expected a non-negative seed");
    c.seed = static_cast<std::uint64_t>(s);
  }
  if (root.has("threads")) {
    c.threads = root["threads"].integer();
    if (c.threads < 0) root["threads"].fail("expected a non-negative thread count (0: all cores)");
    // Every worker holds its own closed-loop buffers; more threads than this is a typo.
    if (c.threads > 1024)
      root["threads"].fail("expected at most 1024 threads (0: all cores), got " +
                           std::to_string(c.threads));
  }
  if (root.has("requirements")) c.requirements = requirements(root["requirements"]);
  if (root.has("uncertainty"))
    c.uncertainty = uncertainty(root["uncertainty"], file, c.scenarios, c.seed);
  if (root.has("assess")) c.assess = assessment(root["assess"], file);
  if (root.has("objectives")) frontObjectives(root, c);
  if (root.has("pick") && !root.has("objectives"))
    root["pick"].fail("expected objectives: as well (pick chooses a point of the Pareto front)");
  return c;
}

}  // namespace tras::config
