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
#include "control/c2d.hpp"
#include "engine/controller.hpp"
#include "engine/loop_analysis.hpp"
#include "results/journal.hpp"
#include "results/names.hpp"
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

void checkSafety(GainSet& s) {
  for (const engine::Violation& v : engine::checkLoops(s.analysis, s.thresholds))
    s.violations.push_back(v.message);
  if (s.analysis.empty())
    s.violations.push_back(
        "ccpidc: a CCPIDC controller file has no design model and none was given (--model), so "
        "the closed loop was not checked");
  s.safety_passed = s.violations.empty();
}

/// The CCPIDC on the model file's hover linearisation (engine::analyzeCcpidc).
LoopAnalysis ccpidcAnalysis(const runtime::CcpidcGains& g, const std::string& model_file) {
  const config::LoadedModel lm = config::loadModelFile(model_file);
  try {
    return engine::analyzeCcpidc(g, lm.model);
  } catch (const ModelError& e) {
    throw InputError(model_file, "",
                     std::string("no hover trim for the CCPIDC check: ") + e.what());
  }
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
  const fs::path journal = dir / results::file::kJournal;
  if (!fs::exists(journal)) return {};
  const std::string j = journal.string();
  const fs::path copy = dir / results::parseHeader(results::readJournal(j).header, j).file;
  return fs::is_regular_file(copy) ? copy : fs::path();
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

const char* observerKind(control::ObserverSpec::Kind k) {
  switch (k) {
    case control::ObserverSpec::Kind::Factor:
      return "factor";
    case control::ObserverSpec::Kind::Poles:
      return "poles";
    case control::ObserverSpec::Kind::Kalman:
      break;
  }
  return "kalman";
}

/// The runtime's tabulated Γ_S for the saturation patterns 1 .. 2^NU − 1 (empty if the block's
/// gains are not valid for the runtime step).
template <int NX, int NU, int NY>
std::vector<Eigen::MatrixXd> runtimeGammas(const runtime::DilqrcBlock& b) {
  runtime::DilqrcGains<NX, NU, NY> g;
  if (!runtime::toGains(b, g, "block").ok) return {};
  const runtime::Dilqrc<NX, NU, NY> c(g);
  std::vector<Eigen::MatrixXd> out;
  for (std::uint32_t p = 1; p < c.kPatterns; ++p) {
    Eigen::MatrixXd m(NU, NU);
    for (int i = 0; i < NU; ++i)
      for (int j = 0; j < NU; ++j)
        m(i, j) = c.gamma(p)[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    out.push_back(m);
  }
  return out;
}

std::vector<Eigen::MatrixXd> runtimeGammas(const runtime::DilqrcBlock& b) {
  if (b.nx == 3 && b.nu == 1 && b.ny == 1) return runtimeGammas<3, 1, 1>(b);
  if (b.nx == 3 && b.nu == 1 && b.ny == 2) return runtimeGammas<3, 1, 2>(b);
  if (b.nx == 6 && b.nu == 2 && b.ny == 2) return runtimeGammas<6, 2, 2>(b);
  if (b.nx == 6 && b.nu == 2 && b.ny == 4) return runtimeGammas<6, 2, 4>(b);
  return {};
}

/// What the plane and the coupled design share: the model, its ZOH at the block's Ts, the
/// observer and the runtime's integrator gains.
PlaneDesign designOf(const runtime::DilqrcBlock& b, const std::string& plant_source,
                     const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                     const Eigen::MatrixXd& D, const control::ObserverSpec& obs,
                     const Eigen::MatrixXd& L) {
  PlaneDesign p;
  p.name = b.name;
  p.plant_source = plant_source;
  p.A = A, p.B = B, p.C = C;
  p.D = D.size() ? D : Eigen::MatrixXd::Zero(C.rows(), B.cols());
  p.L = L;
  p.observer = observerKind(obs.kind);
  if (obs.kind == control::ObserverSpec::Kind::Factor) p.observer_factor = obs.factor;
  if (obs.kind == control::ObserverSpec::Kind::Poles) p.observer_poles = obs.poles;
  if (obs.kind == control::ObserverSpec::Kind::Kalman) p.Qn = obs.Qn, p.Rn = obs.Rn;
  // As the engine's sampled loop: c2d of (A, B, C) by ZOH (D does not enter Ad, Bd).
  const control::DiscreteStateSpace d = control::c2d(A, B, C, Eigen::MatrixXd(), b.Ts);
  p.Ad = d.A, p.Bd = d.B, p.Cd = d.C, p.Dd = p.D;
  p.Gamma_S = runtimeGammas(b);
  return p;
}

const char* integralKind(control::IntegralWeight w) {
  return w == control::IntegralWeight::Paper ? "paper" : "explicit";
}

/// The designs behind the built blocks (same order).
std::vector<PlaneDesign> designsOf(const engine::BuiltController& built,
                                   const std::vector<std::string>& plant_sources) {
  std::vector<PlaneDesign> out;
  const auto source = [&](std::size_t i) {
    return i < plant_sources.size() ? plant_sources[i] : std::string();
  };
  if (built.coupled) {
    const control::CoupledDesign& d = *built.coupled;
    const control::CoupledDesignSpec& s = d.spec;
    PlaneDesign p =
        designOf(built.blocks.at(0), source(0), s.A, s.B, s.C, Eigen::MatrixXd(), s.observer, d.L);
    p.Q = s.Q, p.R = s.R;
    const Eigen::Index m = s.B.cols();
    p.Qi = d.Q_aug.bottomRightCorner(m, m);
    p.integral = integralKind(s.integral);
    out.push_back(std::move(p));
    return out;
  }
  for (std::size_t i = 0; i < built.designs.size() && i < built.blocks.size(); ++i) {
    const control::PlaneDesign& d = built.designs[i];
    const control::PlaneDesignSpec& s = d.spec;
    PlaneDesign p = designOf(built.blocks[i], source(i), s.A, s.B, s.C, s.D, s.observer, d.L);
    p.Q = s.Q;
    p.R = Eigen::MatrixXd::Constant(1, 1, s.R);
    p.Qi = d.Q_aug.bottomRightCorner(1, 1);
    p.integral = integralKind(s.integral);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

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
    // The engine's own builder: the blocks are the gains the engine simulates.
    const engine::BuiltController built = engine::buildController(c, /*with_blocks=*/true);
    g.structure = d.design.coupled ? "coupled" : "decoupled";
    g.blocks = built.blocks;
    s.analysis = engine::analyzeLoops(built);
    if (d.design.coupled) s.provenance.plant_sources.push_back(d.design.coupled->plant_source);
    for (const config::PlaneDesignEntry& e : d.design.planes)
      s.provenance.plant_sources.push_back(e.plant_source);
    s.design = designsOf(built, s.provenance.plant_sources);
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
  const fs::path ctrl = dir / results::file::kBestController;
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
  const fs::path journal = dir / results::file::kJournal;
  if (!fs::exists(journal)) return s;
  const results::JournalHeader header =
      results::parseHeader(results::readJournal(journal.string()).header, journal.string());
  p.campaign = header.campaign;
  p.campaign_fnv1a64 = header.hash;
  const fs::path copy = dir / header.file;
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
