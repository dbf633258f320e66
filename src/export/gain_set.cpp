#include "export/gain_set.hpp"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "config/design_file.hpp"
#include "config/scenario.hpp"
#include "control/analysis.hpp"
#include "control/c2d.hpp"
#include "engine/gains.hpp"
#include "model/linear.hpp"
#include "model/trim.hpp"
#include "runtime/sha256.hpp"
#include "util/error.hpp"
#include "util/file.hpp"
#include "util/time.hpp"

namespace tras::exporter {
namespace {
namespace fs = std::filesystem;

std::string readText(const std::string& path) {
  return util::readFile(path, "cannot read file");
}

SourceFile hashed(const std::string& role, const std::string& path) {
  return {role, path, runtime::sha256_hex(readText(path))};
}

template <int NX, int NU, int NY>
runtime::DilqrcBlock toBlock(const std::string& name, const runtime::DilqrcGains<NX, NU, NY>& g) {
  runtime::DilqrcBlock b;
  b.name = name;
  b.nx = NX, b.nu = NU, b.ny = NY;
  for (const auto& row : g.K) b.K.insert(b.K.end(), row.begin(), row.end());
  for (const auto& row : g.Ke) b.Ke.insert(b.Ke.end(), row.begin(), row.end());
  for (const auto& row : g.F) b.F.insert(b.F.end(), row.begin(), row.end());
  for (const auto& row : g.Gu) b.Gu.insert(b.Gu.end(), row.begin(), row.end());
  for (const auto& row : g.Gy) b.Gy.insert(b.Gy.end(), row.begin(), row.end());
  b.u0.assign(g.u0.begin(), g.u0.end());
  b.y0.assign(g.y0.begin(), g.y0.end());
  b.x0.assign(g.x0.begin(), g.x0.end());
  b.u_min.assign(g.u_min.begin(), g.u_min.end());
  b.u_max.assign(g.u_max.begin(), g.u_max.end());
  b.tracked.assign(g.tracked.begin(), g.tracked.end());
  b.Kb = g.Kb;
  b.Ts = g.Ts;
  return b;
}

std::vector<std::complex<double>> eigs(const Eigen::MatrixXd& A) {
  const Eigen::VectorXcd e = A.eigenvalues();
  return {e.data(), e.data() + e.size()};
}

double spectralRadius(const std::vector<std::complex<double>>& z) {
  double r = 0;
  for (const auto& v : z) r = std::max(r, std::abs(v));
  return r;
}

void checkSafety(GainSet& s) {
  const SafetyThresholds& t = s.thresholds;
  char buf[256];
  for (const LoopAnalysis& a : s.analysis) {
    if (!(a.spectral_radius < t.max_spectral_radius)) {
      std::snprintf(buf, sizeof buf,
                    "%s: sampled closed loop on the design model has spectral radius %.6g "
                    "(must be < %.6g)",
                    a.name.c_str(), a.spectral_radius, t.max_spectral_radius);
      s.violations.push_back(buf);
    }
    if (!a.has_margins) continue;
    if (!(a.gain_margin_db >= t.min_gain_margin_db)) {
      std::snprintf(buf, sizeof buf, "%s: gain margin %.4g dB below the threshold %.4g dB",
                    a.name.c_str(), a.gain_margin_db, t.min_gain_margin_db);
      s.violations.push_back(buf);
    }
    if (!(a.phase_margin_deg >= t.min_phase_margin_deg)) {
      std::snprintf(buf, sizeof buf, "%s: phase margin %.4g deg below the threshold %.4g deg",
                    a.name.c_str(), a.phase_margin_deg, t.min_phase_margin_deg);
      s.violations.push_back(buf);
    }
  }
  if (s.analysis.empty())
    s.violations.push_back(
        "ccpidc: a CCPIDC controller file has no design model and none was given (--model), so "
        "the closed loop was not checked");
  s.safety_passed = s.violations.empty();
}

/// The CCPIDC on the model's hover linearisation, sampled: plant ZOH at Ts, controller as
/// runtime::Ccpidc executes it unsaturated with r = 0. State [x (6); I (2); D (4); x_prev (2)].
LoopAnalysis ccpidcAnalysis(const runtime::CcpidcGains& g, const std::string& model_file) {
  const config::LoadedModel lm = config::loadModelFile(model_file);
  Eigen::MatrixXd A, B, C;
  std::visit(
      [&](const auto& m) {
        model::TrimPoint t;
        try {
          t = model::trim(m, 0.0, 0.0);
        } catch (const ModelError& e) {
          throw InputError(model_file, "",
                           std::string("no hover trim for the CCPIDC check: ") + e.what());
        }
        const model::Linearization L = model::linearize(m, t.x, t.u);
        A = L.A, B = L.B, C = L.C.topRows(2);
      },
      lm.model);
  const control::DiscreteStateSpace d =
      control::c2d(A, B, C, Eigen::MatrixXd::Zero(2, 2), g.Ts, control::Method::Zoh);
  const Eigen::MatrixXd M = ccpidcClosedLoop(g, d.A, d.B, C);
  LoopAnalysis a;
  a.name = "ccpidc";
  a.eig_sampled = eigs(M);
  a.spectral_radius = spectralRadius(a.eig_sampled);
  return a;
}

/// Model files a design file refers to (`plant: {model: FILE}` per plane or coupled).
std::vector<std::string> modelFiles(const std::string& design_file) {
  std::vector<std::string> out;
  try {
    const YAML::Node root = YAML::LoadFile(design_file);
    for (const char* key : {"horizontal", "vertical", "coupled"}) {
      const YAML::Node n = root[key];
      if (!n || !n["plant"] || !n["plant"]["model"]) continue;
      const fs::path p =
          fs::path(design_file).parent_path() / n["plant"]["model"].as<std::string>();
      const std::string s = p.lexically_normal().string();
      if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
    }
  } catch (const YAML::Exception&) {
    // loadControllerFile already validated the design; nothing more to record.
  }
  return out;
}

/// The campaign file copy in a run directory, named by the journal header ("" if none).
fs::path campaignCopy(const fs::path& dir) {
  std::ifstream in(dir / "journal.jsonl");
  std::string first;
  if (!in || !std::getline(in, first)) return {};
  try {
    const fs::path copy = dir / nlohmann::json::parse(first).value("file", "");
    return fs::is_regular_file(copy) ? copy : fs::path();
  } catch (const nlohmann::json::exception&) {
    return {};
  }
}

/// The campaign's scenario files that can be found. Their paths are relative to where the
/// campaign file was; look next to the copy, else next to scenarios/campaigns/<file> if that
/// file has the same bytes as the copy.
std::vector<std::string> campaignScenarios(const fs::path& dir) {
  std::vector<std::string> out;
  const fs::path copy = campaignCopy(dir);
  if (copy.empty()) return out;
  std::vector<fs::path> bases{dir};
  const fs::path original = fs::path("scenarios/campaigns") / copy.filename();
  if (fs::exists(original) && readText(original.string()) == readText(copy.string()))
    bases.push_back(original.parent_path());
  try {
    const YAML::Node root = YAML::LoadFile(copy.string());
    for (const auto& sc : root["scenarios"]) {
      const std::string rel = sc["file"].as<std::string>();
      for (const fs::path& b : bases) {
        const fs::path f = (b / rel).lexically_normal();
        if (fs::is_regular_file(f)) {
          out.push_back(f.string());
          break;
        }
      }
    }
  } catch (const YAML::Exception&) {
  }
  return out;
}

}  // namespace

Eigen::MatrixXd ccpidcClosedLoop(const runtime::CcpidcGains& g, const Eigen::MatrixXd& Ad,
                                 const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& C) {
  const runtime::PidTerm* terms[4] = {&g.h_to_uh, &g.v_to_uv, &g.h_to_uv, &g.v_to_uh};
  constexpr int in[4] = {0, 1, 0, 1}, to[4] = {0, 1, 1, 0};
  const int nx = static_cast<int>(Ad.rows());
  const int n = nx + 8;
  Eigen::MatrixXd M(n, n);
  for (int col = 0; col < n; ++col) {
    const Eigen::VectorXd z = Eigen::VectorXd::Unit(n, col);
    const Eigen::VectorXd x = z.head(nx);
    const Eigen::Vector2d y = C * x;
    const Eigen::Vector2d e = -y, xd = -y;  // r = 0: error and -measurement coincide
    Eigen::Vector2d u = z.segment(nx, 2), integrand = Eigen::Vector2d::Zero();
    Eigen::VectorXd next(n);
    for (int p = 0; p < 4; ++p) {
      const runtime::PidTerm& t = *terms[p];
      const double dn =
          (t.tf * z[nx + 2 + p] + t.kd * (xd[in[p]] - z[nx + 6 + in[p]])) / (t.tf + g.Ts);
      next[nx + 2 + p] = dn;
      u[to[p]] += t.kp * e[in[p]] + dn;
      integrand[to[p]] += t.ki * e[in[p]];
    }
    next.head(nx) = Ad * x + Bd * u;
    next.segment(nx, 2) = z.segment(nx, 2) + g.Ts * integrand;
    next.segment(nx + 6, 2) = xd;
    M.col(col) = next;
  }
  return M;
}

GainSet fromControllerFile(const config::ControllerFile& c, const ExportOptions& o) {
  GainSet s;
  s.thresholds = o.thresholds;
  runtime::GainFile& g = s.gains;
  g.schema_version = runtime::kGainSchemaVersion;
  g.name = c.name;
  g.description = c.description;
  g.Ts = c.Ts;
  s.provenance.created_utc = o.created_utc.empty() ? util::isoUtc() : o.created_utc;
  s.provenance.files.push_back(hashed("controller", c.file));
  if (c.kind == config::ControllerFile::Kind::Ccpidc) {
    g.controller = "ccpidc";
    g.structure = "cross_coupled";
    g.ccpidc = c.ccpidc;
    if (!o.ccpidc_model.empty()) {
      s.analysis.push_back(ccpidcAnalysis(c.ccpidc, o.ccpidc_model));
      s.provenance.files.push_back(hashed("model", o.ccpidc_model));
      s.provenance.plant_sources.push_back("model " + o.ccpidc_model +
                                           " linearised at the hover trim (0, 0), ZOH at Ts");
    }
  } else {
    g.controller = "dilqrc";
    const config::DilqrcSettings& d = c.dilqrc;
    s.provenance.files.push_back(hashed("design", d.design_file));
    for (const std::string& m : modelFiles(d.design_file))
      if (fs::exists(m)) s.provenance.files.push_back(hashed("model", m));
    if (d.design.coupled) {
      g.structure = "coupled";
      const config::CoupledDesignEntry& e = *d.design.coupled;
      const control::CoupledDesign cd = config::designCoupled(d.design);
      const engine::CoupledTrim trim{e.x0, e.u0, e.y0};
      const engine::CoupledRuntime rt{d.Kb_h, {d.u_min[0], d.u_min[1]}, {d.u_max[0], d.u_max[1]}};
      if (cd.spec.C.rows() == 2)
        g.blocks.push_back(toBlock("coupled", engine::runtimeGainsCoupled<2>(cd, trim, rt, c.Ts)));
      else
        g.blocks.push_back(toBlock("coupled", engine::runtimeGainsCoupled<4>(cd, trim, rt, c.Ts)));
      s.provenance.plant_sources.push_back(e.plant_source);
      LoopAnalysis a;
      a.name = "coupled";
      a.eig_continuous = eigs(cd.closed_loop.A);
      a.eig_sampled = eigs(cd.sampled.A);
      a.spectral_radius = spectralRadius(a.eig_sampled);
      s.analysis.push_back(a);
    } else {
      g.structure = "decoupled";
      const std::vector<control::PlaneDesign> designs = config::designAll(d.design);
      for (std::size_t p = 0; p < 2; ++p) {
        const config::PlaneDesignEntry& e = d.design.planes[p];
        const control::PlaneDesign& pd = designs[p];
        engine::PlaneTrim trim;
        if (e.x0.size() == 3) trim.x0 = e.x0;
        trim.u0 = e.u0;
        trim.y0 = e.y0;
        const engine::PlaneRuntime rt{p == 0 ? d.Kb_h : d.Kb_v, d.u_min[p], d.u_max[p]};
        const std::string name = p == 0 ? "horizontal" : "vertical";
        if (pd.spec.C.rows() == 1)
          g.blocks.push_back(toBlock(name, engine::runtimeGains<1>(pd, trim, rt, c.Ts)));
        else
          g.blocks.push_back(toBlock(name, engine::runtimeGains<2>(pd, trim, rt, c.Ts)));
        s.provenance.plant_sources.push_back(e.plant_source);
        const control::PlaneAnalysis pa = control::analyzePlane(pd);
        LoopAnalysis a;
        a.name = name;
        a.eig_continuous = eigs(pd.closed_loop.A);
        a.eig_sampled = eigs(pd.sampled.A);
        a.spectral_radius = spectralRadius(a.eig_sampled);
        a.has_margins = true;
        a.gain_margin_db = pa.margins_sampled.gain_margin_db;
        a.gm_frequency = pa.margins_sampled.gm_frequency;
        a.phase_margin_deg = pa.margins_sampled.phase_margin_deg;
        a.pm_frequency = pa.margins_sampled.pm_frequency;
        a.gain_margin_db_continuous = pa.margins.gain_margin_db;
        a.phase_margin_deg_continuous = pa.margins.phase_margin_deg;
        s.analysis.push_back(a);
      }
    }
  }
  checkSafety(s);
  g.forced = !s.safety_passed && o.force;
  if (!s.safety_passed && !o.force) {
    std::string why;
    for (const std::string& v : s.violations) why += "\n  " + v;
    throw InputError(c.file, "safety",
                     "refusing to export gains that fail the safety checks (use --force to export "
                     "anyway; it is recorded in the file):" +
                         why);
  }
  return s;
}

GainSet fromSource(const std::string& source, const ExportOptions& o) {
  if (!fs::is_directory(source)) return fromControllerFile(config::loadControllerFile(source), o);
  const fs::path dir(source);
  const fs::path ctrl = dir / "best_controller.yaml";
  if (!fs::exists(ctrl))
    throw InputError(source, "", "expected a campaign run directory with best_controller.yaml");
  const config::ControllerFile cf = config::loadControllerFile(ctrl.string());
  const std::vector<std::string> scenarios = campaignScenarios(dir);
  ExportOptions eo = o;
  if (cf.kind == config::ControllerFile::Kind::Ccpidc && eo.ccpidc_model.empty() &&
      !scenarios.empty())
    eo.ccpidc_model = config::loadScenario(scenarios[0]).model_file;
  GainSet s = fromControllerFile(cf, eo);
  Provenance& p = s.provenance;
  p.run_id = fs::absolute(dir).lexically_normal().filename().string();
  if (p.run_id.empty()) p.run_id = fs::absolute(dir).lexically_normal().parent_path().filename();
  const fs::path journal = dir / "journal.jsonl";
  if (!fs::exists(journal)) return s;
  std::ifstream in(journal);
  std::string first;
  std::getline(in, first);
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(first);
  } catch (const nlohmann::json::exception&) {
    throw InputError(journal.string(), "line 1", "expected the journal header (JSON)");
  }
  p.campaign = header.value("campaign", "");
  p.campaign_fnv1a64 = header.value("hash", "");
  const fs::path copy = dir / header.value("file", "");
  if (!fs::is_regular_file(copy)) return s;
  p.files.push_back(hashed("campaign", copy.string()));
  std::vector<std::string> models;
  for (const std::string& f : scenarios) {
    p.files.push_back(hashed("scenario", f));
    const std::string m = config::loadScenario(f).model_file;
    if (std::find(models.begin(), models.end(), m) == models.end()) models.push_back(m);
  }
  for (const std::string& m : models) p.files.push_back(hashed("simulation model", m));
  return s;
}

}  // namespace tras::exporter
