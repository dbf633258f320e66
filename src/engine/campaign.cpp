#include "engine/campaign.hpp"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/node.hpp"
#include "engine/batch.hpp"
#include "engine/journal.hpp"
#include "engine/run_files.hpp"
#include "util/error.hpp"
#include "util/file.hpp"
#include "util/names.hpp"

namespace tras::engine {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

tuners::Settings settingsOf(const config::CampaignFile& c) {
  tuners::Settings s;
  s.budget = c.budget;
  s.seed = c.seed;
  s.options = c.tuner.options;
  return s;
}

json planeJson(const PlaneSummary& p) {
  return {{"st", p.st}, {"ov", p.ov}, {"iae", p.iae}};
}

json evalLine(const config::CampaignFile& c, std::size_t index, const PhasePlan& plan,
              std::size_t iteration, const tuners::Point& x, const std::vector<double>& values,
              const CandidateScore& s) {
  json params = json::object();
  for (std::size_t k = 0; k < plan.params.size(); ++k)
    params[c.search[plan.params[k]].name] = values[k];
  json sc = json::array();
  for (std::size_t j = 0; j < s.scenarios.size(); ++j) {
    const ScenarioScore& r = s.scenarios[j];
    json o = {{"file", fs::path(c.scenarios[j].file).filename().string()},
              {"status", statusName(r.status)},
              {"cost", r.cost},
              {"horizontal", planeJson(r.horizontal)},
              {"vertical", planeJson(r.vertical)}};
    sc.push_back(std::move(o));
  }
  json line = {{"type", "eval"},
               {"index", index},
               {"phase", phaseName(plan.phase)},
               {"iteration", iteration},
               {"x", x},
               {"parameters", params},
               {"status", statusName(s.status)},
               {"scenarios", sc},
               {"cost", s.cost}};
  if (!s.failure.empty()) line["failure"] = s.failure;
  return line;
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw InputError(p.string(), "", "cannot write the file");
}

struct HistoryRow {
  Phase phase;
  std::size_t iteration, evaluations;
  double batch_best, best;
};

void writeHistory(const fs::path& dir, const std::vector<HistoryRow>& rows) {
  std::ostringstream s;
  s.precision(17);
  s << "phase,iteration,evaluations,batch_best,best_cost\n";
  for (const auto& r : rows)
    s << phaseName(r.phase) << ',' << r.iteration << ',' << r.evaluations << ',' << r.batch_best
      << ',' << r.best << '\n';
  writeText(dir / "history.csv", s.str());
}

std::vector<double> physical(const config::CampaignFile& c, const PhasePlan& plan,
                             const tuners::Point& x) {
  std::vector<double> v(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) v[k] = physicalValue(c.search[plan.params[k]], x[k]);
  return v;
}

// ---- YAML writers ----------------------------------------------------------------------------

YAML::Node seq(std::initializer_list<double> v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (double x : v) n.push_back(x);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node weightNode(const Eigen::MatrixXd& W) {
  YAML::Node n(YAML::NodeType::Sequence);
  const bool diag = W.isDiagonal(0.0);
  for (Eigen::Index i = 0; i < W.rows(); ++i) {
    if (diag) {
      n.push_back(W(i, i));
    } else {
      YAML::Node row(YAML::NodeType::Sequence);
      for (Eigen::Index j = 0; j < W.cols(); ++j) row.push_back(W(i, j));
      row.SetStyle(YAML::EmitterStyle::Flow);
      n.push_back(row);
    }
  }
  if (diag) n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

std::string emit(const YAML::Node& n, const std::string& comment) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << n;
  return "# " + comment + "\n" + e.c_str() + "\n";
}

YAML::Node pidNode(const runtime::PidTerm& t) {
  YAML::Node n;
  n["kp"] = t.kp, n["ki"] = t.ki, n["kd"] = t.kd, n["tf"] = t.tf;
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

}  // namespace

void writeControllerFile(const config::ControllerFile& c, const std::string& path,
                         const std::string& design_name) {
  YAML::Node root;
  root["format"] = "tras-controller/1";
  root["name"] = c.name;
  if (!c.description.empty()) root["description"] = c.description;
  YAML::Node sat;
  if (c.kind == config::ControllerFile::Kind::Dilqrc) {
    const config::DilqrcSettings& d = c.dilqrc;
    // The design: the base file's YAML with the tuned values written from memory.
    YAML::Node des = YAML::LoadFile(d.design_file);
    des["name"] = fs::path(design_name).stem().string();
    des["description"] = "tuned from " + d.design.name + ": " + c.description;
    for (const auto& e : d.design.planes) {
      YAML::Node p = des[e.key];
      if (p["plant"] && p["plant"]["model"])
        p["plant"]["model"] =
            fs::absolute(config::resolvePath(d.design_file, p["plant"]["model"].as<std::string>()))
                .lexically_normal()
                .string();
      p["Q"] = weightNode(e.spec.Q);
      p["R"] = e.spec.R;
      YAML::Node in;
      if (e.spec.integral == control::IntegralWeight::Paper) {
        in["convention"] = "paper";
      } else {
        in["convention"] = "explicit";
        in["q_i"] = e.spec.q_i;
      }
      in.SetStyle(YAML::EmitterStyle::Flow);
      p["integral"] = in;
      if (e.spec.observer.kind == control::ObserverSpec::Kind::Factor) {
        YAML::Node ob;
        ob["factor"] = e.spec.observer.factor;
        ob.SetStyle(YAML::EmitterStyle::Flow);
        p["observer"] = ob;
      }
      p["Ts"] = e.spec.Ts;
    }
    const fs::path dpath = fs::path(path).parent_path() / design_name;
    writeText(dpath,
              emit(des, "Tuned design written by a tras campaign (from " + d.design_file + ")"));
    root["controller"] = "dilqrc";
    root["design"] = design_name;
    YAML::Node aw;
    aw["Kb_h"] = d.Kb_h, aw["Kb_v"] = d.Kb_v;
    aw.SetStyle(YAML::EmitterStyle::Flow);
    root["anti_windup"] = aw;
    sat["u_h"] = seq({d.u_min[0], d.u_max[0]});
    sat["u_v"] = seq({d.u_min[1], d.u_max[1]});
  } else {
    const runtime::CcpidcGains& g = c.ccpidc;
    root["controller"] = "ccpidc";
    root["Ts"] = c.Ts;
    YAML::Node pid;
    pid["h_to_uh"] = pidNode(g.h_to_uh), pid["v_to_uv"] = pidNode(g.v_to_uv);
    pid["h_to_uv"] = pidNode(g.h_to_uv), pid["v_to_uh"] = pidNode(g.v_to_uh);
    root["pid"] = pid;
    root["derivative_on"] =
        g.derivative_on == runtime::DerivativeOn::Error ? "error" : "measurement";
    YAML::Node aw;
    aw["kind"] = g.anti_windup == runtime::AntiWindup::BackCalculation ? "back_calculation"
                 : g.anti_windup == runtime::AntiWindup::Clamping      ? "clamping"
                                                                       : "none";
    aw["Kb"] = seq({g.kb[0], g.kb[1]});
    aw.SetStyle(YAML::EmitterStyle::Flow);
    root["anti_windup"] = aw;
    sat["u_h"] = seq({g.u_min[0], g.u_max[0]});
    sat["u_v"] = seq({g.u_min[1], g.u_max[1]});
    YAML::Node off;
    off["u_h"] = g.u0[0], off["u_v"] = g.u0[1];
    off.SetStyle(YAML::EmitterStyle::Flow);
    root["offset"] = off;
  }
  root["saturation"] = sat;
  writeText(path, emit(root, "Tuned controller written by a tras campaign"));
}

void validateTuner(const config::CampaignFile& c) {
  for (const PhasePlan& p : phasePlan(c)) {
    const tuners::Box box = searchBox(c, p.params);
    tuners::Settings s = settingsOf(c);
    s.options.clear();
    try {
      (void)tuners::makeTuner(c.tuner.name, box, s);
    } catch (const std::exception& e) {
      throw InputError(c.file, "tuner.name",
                       "unknown tuner '" + c.tuner.name + "' (" + e.what() + ")");
    }
    try {
      (void)tuners::makeTuner(c.tuner.name, box, settingsOf(c));
    } catch (const std::exception& e) {
      throw InputError(c.file, "tuner.options", e.what());
    }
  }
}

config::CampaignFile loadCampaign(const std::string& file) {
  config::CampaignFile c = config::loadCampaignFile(file);
  validateTuner(c);
  return c;
}

std::vector<PhasePlan> phasePlan(const config::CampaignFile& c) {
  std::vector<PhasePlan> out;
  if (c.mode == config::CampaignMode::Joint) {
    PhasePlan p{Phase::Joint, {}};
    for (std::size_t i = 0; i < c.search.size(); ++i) p.params.push_back(i);
    out.push_back(std::move(p));
    return out;
  }
  for (Phase ph : {Phase::Horizontal, Phase::Vertical}) {
    PhasePlan p{ph, {}};
    for (std::size_t i = 0; i < c.search.size(); ++i)
      if (c.search[i].plane == phaseName(ph)) p.params.push_back(i);
    if (!p.params.empty()) out.push_back(std::move(p));
  }
  return out;
}

namespace {
/// The journal's identity of a campaign: its file's bytes and those of every file it reads
/// (scenarios, their model files, the base controller and its design), so that a resume
/// against changed inputs is refused, not silently mixed.
std::string inputsHash(const config::CampaignFile& c) {
  std::string all = c.text;
  const auto add = [&all](const std::string& file) {
    if (file.empty()) return;
    all += '\0' + file + '\0' + util::tryReadFile(file).value_or("");
  };
  for (const auto& s : c.scenarios) add(s.file), add(s.scenario.model_file);
  add(c.controller_file);
  if (c.base.kind == config::ControllerFile::Kind::Dilqrc) add(c.base.dilqrc.design_file);
  return hex64(fnv1a64(all));
}
}  // namespace

CampaignResult runCampaign(const config::CampaignFile& c, const RunOptions& o) {
  const auto t_start = std::chrono::steady_clock::now();
  const int threads = o.threads >= 0 ? o.threads : c.threads;
  if (o.resume && o.run_id.empty())
    throw InputError(c.file, "", "resume needs the run id of the run to continue");
  const fs::path dir =
      fs::path(o.results_root) / c.name / (o.run_id.empty() ? util::timestamp() : o.run_id);
  const fs::path jpath = dir / "journal.jsonl";
  const std::string hash = inputsHash(c);

  JournalContents old;
  if (o.resume) {
    if (!fs::exists(jpath)) throw InputError(jpath.string(), "", "no journal to resume");
    old = readJournal(jpath.string());
    if (old.header.value("hash", "") != hash)
      throw InputError(jpath.string(), "hash",
                       "the journal was written for different campaign inputs (the campaign, "
                       "scenario, model, controller or design files changed; hash " +
                           old.header.value("hash", "?") + ", " + c.file + " has " + hash + ")");
  } else {
    if (fs::exists(jpath))
      throw InputError(jpath.string(), "",
                       "a run with this id exists; resume it or choose another run id");
    fs::create_directories(dir);
    writeText(dir / fs::path(c.file).filename(), c.text);
  }
  std::unique_ptr<JournalWriter> writer;
  if (!o.resume) {
    writer = std::make_unique<JournalWriter>(jpath.string(), true);
    writer->write({{"type", "header"},
                   {"format", "tras-journal/1"},
                   {"campaign", c.name},
                   {"file", fs::path(c.file).filename().string()},
                   {"hash", hash},
                   {"tuner", c.tuner.name},
                   {"seed", c.seed},
                   {"budget", c.budget},
                   {"mode", c.mode == config::CampaignMode::Joint ? "joint" : "decoupled"}});
    writer->flush();
  }

  const CampaignContext ctx = prepareContext(c);
  CampaignResult res;
  res.run_dir = dir.string();
  std::vector<HistoryRow> history;
  std::size_t cursor = 0;  // next journal record to replay
  bool replaying = o.resume;
  std::size_t index = 0;
  config::ControllerFile current = c.base;

  auto stopReplay = [&] {
    replaying = false;
    const std::uintmax_t cut = cursor < old.offsets.size() ? old.offsets[cursor] : old.end;
    fs::resize_file(jpath, cut);
    writer = std::make_unique<JournalWriter>(jpath.string(), false);
  };

  for (const PhasePlan& plan : phasePlan(c)) {
    const std::unique_ptr<tuners::Tuner> tuner =
        tuners::makeTuner(c.tuner.name, searchBox(c, plan.params), settingsOf(c));
    while (!tuner->done()) {
      const std::vector<tuners::Point> batch = tuner->ask();
      const std::size_t it = tuner->iteration();
      std::vector<double> costs(batch.size());
      bool replayed = false;
      if (replaying) {
        std::size_t n = 0;
        while (cursor + n < old.evals.size() && n < batch.size() &&
               old.evals[cursor + n].value("phase", "") == phaseName(plan.phase) &&
               old.evals[cursor + n].value("iteration", std::size_t(-1)) == it)
          ++n;
        if (n == batch.size()) {
          for (std::size_t k = 0; k < n; ++k) {
            const json& e = old.evals[cursor + k];
            if (e.at("x").get<std::vector<double>>() != batch[k])
              throw InputError(jpath.string(), "line " + std::to_string(cursor + k + 2),
                               "the journal's candidate differs from the tuner's (journal "
                               "written by different code?)");
            costs[k] = e.at("cost").get<double>();
          }
          cursor += n, index += n, res.replayed += n;
          replayed = true;
        } else {
          stopReplay();
        }
      }
      if (!replayed) {
        std::vector<config::ControllerFile> cands;
        std::vector<std::vector<double>> values;
        for (const auto& x : batch) {
          values.push_back(physical(c, plan, x));
          cands.push_back(applyParameters(c, current, plan.params, values.back()));
        }
        const std::vector<CandidateScore> scores = evaluateBatch(cands, ctx, plan.phase, threads);
        for (std::size_t k = 0; k < batch.size(); ++k) {
          writer->write(evalLine(c, index++, plan, it, batch[k], values[k], scores[k]));
          costs[k] = scores[k].cost;
        }
        writer->flush();
        res.evaluations += batch.size();
      }
      tuner->tell(costs);
      double bb = costs.empty() ? 0 : costs[0];
      for (double v : costs) bb = std::min(bb, v);
      history.push_back(
          {plan.phase, tuner->iteration(), tuner->evaluations(), bb, tuner->best().cost});
      if (o.after_batch) {
        const BatchReport rep{plan.phase, tuner->iteration(), tuner->evaluations(),
                              index,      tuner->best().cost, replayed};
        if (!o.after_batch(rep)) {
          writeHistory(dir, history);
          res.tuned = current;
          res.seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
          return res;
        }
      }
    }
    PhaseResult pr;
    pr.phase = plan.phase;
    for (std::size_t i : plan.params) pr.names.push_back(c.search[i].name);
    const tuners::Best b = tuner->best();
    pr.cost = b.cost;
    pr.evaluations = tuner->evaluations();
    pr.iterations = tuner->iteration();
    if (b.found()) {
      pr.x = b.x;
      pr.values = physical(c, plan, b.x);
      current = applyParameters(c, current, plan.params, pr.values);
    }
    res.phases.push_back(std::move(pr));
  }
  if (replaying) stopReplay();  // drop anything after the last batch (none in a sane journal)
  writer->flush();
  writeHistory(dir, history);

  // Best files.
  res.tuned = current;
  res.tuned.name = c.base.name + "_" + c.name;
  res.tuned.description = "tuned by campaign " + c.name + " from " + c.base.name;
  if (res.tuned.kind == config::ControllerFile::Kind::Dilqrc)
    res.tuned.dilqrc.design.name = "best_design";
  writeControllerFile(res.tuned, (dir / "best_controller.yaml").string());
  json best = {{"campaign", c.name},
               {"hash", hash},
               {"tuner", c.tuner.name},
               {"seed", c.seed},
               {"controller", "best_controller.yaml"}};
  json phases = json::array(), all = json::object();
  for (const auto& p : res.phases) {
    json params = json::object();
    for (std::size_t k = 0; k < p.values.size(); ++k) {
      params[p.names[k]] = p.values[k];
      all[p.names[k]] = p.values[k];
    }
    phases.push_back({{"phase", phaseName(p.phase)},
                      {"parameters", params},
                      {"x", p.x},
                      {"cost", p.cost},
                      {"evaluations", p.evaluations},
                      {"iterations", p.iterations}});
  }
  best["phases"] = phases;
  best["parameters"] = all;
  // The tuned controller on every scenario, both planes.
  const CandidateScore fin = scoreCandidate(res.tuned, ctx, Phase::Joint);
  json fs_ = json::array();
  for (std::size_t j = 0; j < fin.scenarios.size(); ++j)
    fs_.push_back({{"file", fs::path(c.scenarios[j].file).filename().string()},
                   {"status", statusName(fin.scenarios[j].status)},
                   {"cost_both_planes", fin.scenarios[j].cost},
                   {"horizontal", planeJson(fin.scenarios[j].horizontal)},
                   {"vertical", planeJson(fin.scenarios[j].vertical)}});
  best["tuned_on_scenarios"] = fs_;
  writeText(dir / "best.json", best.dump(2) + "\n");
  // ... and its full simulation on each campaign scenario: best/<scenario stem>/.
  {
    config::ControllerFile bc = res.tuned;
    bc.file = (dir / "best_controller.yaml").string();
    if (bc.kind == config::ControllerFile::Kind::Dilqrc)
      bc.dilqrc.design_file = (dir / "best_design.yaml").string();
    std::string why;
    const std::optional<AnyController> built = designCandidate(bc, &why);
    if (!built) {  // every candidate of a phase failed its design: nothing to simulate
      fs::create_directories(dir / "best");
      writeText(dir / "best" / "NOT_SIMULATED.txt",
                "The best candidate has no valid design: " + why + "\n");
    }
    for (const auto& s : c.scenarios) {
      if (!built) break;
      const AnyController& ctl = *built;
      const auto t0 = std::chrono::steady_clock::now();
      const Evaluation ev = evaluate(s.scenario, ctl, /*record_full=*/true);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      writeClosedLoopRun(dir / "best" / fs::path(s.file).stem(), s.scenario, bc, ev, wall);
    }
  }
  res.completed = true;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}

}  // namespace tras::engine
