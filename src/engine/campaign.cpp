#include "engine/campaign.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "engine/batch.hpp"
#include "engine/problem.hpp"
#include "engine/requirement_status.hpp"
#include "engine/robust_spread.hpp"
#include "engine/run_record.hpp"
#include "results/front.hpp"
#include "results/journal.hpp"
#include "results/names.hpp"
#include "results/tuning_files.hpp"
#include "tuners/pagmo_multi.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/file.hpp"
#include "util/format.hpp"
#include "util/fresh_dir.hpp"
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
  s.constrained = requirementSet(c.requirements).any();
  return s;
}

/// The names of the requirements a score violates.
json violatedJson(const RequirementScore& r) {
  json v = json::array();
  for (std::size_t i = 0; i < kRequirements; ++i)
    if (r.amount[i] > 0) v.push_back(requirementName(static_cast<Requirement>(i)));
  return v;
}

json planeJson(const PlaneSummary& p) {
  return {{"st", p.st}, {"ov", p.ov}, {"iae", p.iae}};
}

json evalLine(const config::CampaignFile& c, std::size_t index, const TuningProblem& problem,
              std::size_t iteration, const tuners::Point& x, const std::vector<double>& values,
              const CandidateScore& s) {
  json params = json::object();
  for (std::size_t k = 0; k < problem.parameters().size(); ++k)
    params[problem.parameters()[k].name] = values[k];
  json sc = json::array();
  const std::size_t S = c.scenarios.size();
  for (std::size_t j = 0; j < s.scenarios.size(); ++j) {
    const ScenarioScore& r = s.scenarios[j];
    json o = {{"file", fs::path(c.scenarios[j % S].file).filename().string()},
              {"status", statusName(r.status)},
              {"cost", r.cost},
              {"horizontal", planeJson(r.horizontal)},
              {"vertical", planeJson(r.vertical)}};
    if (c.uncertainty.models > 0) o["model"] = j / S;
    sc.push_back(std::move(o));
  }
  json line = {{"type", "eval"},
               {"index", index},
               {"phase", phaseName(problem.phase())},
               {"iteration", iteration},
               {"x", x},
               {"parameters", params},
               {"status", statusName(s.status)},
               {"scenarios", sc},
               {"cost", s.cost}};
  if (!s.failure.empty()) line["failure"] = s.failure;
  if (c.requirements.enabled) {
    line["violation"] = s.violation;
    line["violated"] = violatedJson(s.requirements);
  }
  if (!s.model_costs.empty()) line["model_costs"] = s.model_costs;
  if (!s.objectives.empty()) {
    json f = json::array();
    for (double v : s.objectives) f.push_back(std::isfinite(v) ? json(v) : json(nullptr));
    line["objectives"] = f;
  }
  return line;
}

void writeText(const fs::path& p, const std::string& text) {
  util::writeFileAtomic(p, text);
}

struct HistoryRow {
  Phase phase;
  std::size_t iteration, evaluations;
  double batch_best, best;
};

void writeHistory(const fs::path& dir, const std::vector<HistoryRow>& rows) {
  std::vector<results::HistoryRow> out;
  for (const auto& r : rows)
    out.push_back({phaseName(r.phase), r.iteration, r.evaluations, r.batch_best, r.best});
  results::writeHistory(dir / results::file::kHistory, out);
}

}  // namespace

std::string PhaseResult::mostViolated() const {
  std::string name;
  std::size_t n = 0;
  for (const auto& [k, v] : violated_counts)
    if (v > n) name = k, n = v;
  return name.empty() ? ""
                      : name + " (" + std::to_string(n) + " of " + std::to_string(evaluations) +
                            " evaluations)";
}

void validateTuner(const config::CampaignFile& c) {
  for (const PhasePlan& p : phasePlan(c)) {
    const tuners::Box box = searchBox(c, p.params);
    tuners::Settings s = settingsOf(c);
    s.options.clear();
    const auto make = [&](const tuners::Settings& st) {
      if (c.objectives.empty())
        (void)tuners::makeTuner(c.tuner.name, box, st);
      else
        (void)tuners::PagmoMultiTuner(c.tuner.name, box, c.objectives.size(), st);
    };
    try {
      make(s);
    } catch (const std::exception& e) {
      throw InputError(c.file, "tuner.name", e.what());  // names the tuner and the valid ones
    }
    try {
      make(settingsOf(c));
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
    const model::Plane plane =
        ph == Phase::Horizontal ? model::Plane::Horizontal : model::Plane::Vertical;
    for (std::size_t i = 0; i < c.search.size(); ++i)
      if (c.search[i].plane == plane) p.params.push_back(i);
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
  return results::hex64(results::fnv1a64(all));
}
}  // namespace

namespace {

/// The run's journal: opened fresh (header written) or for resume (header hash checked); while
/// resuming, complete batches are replayed from it, and at the first batch that is not complete
/// it is cut back to that batch's first line and appended to from there.
class RunJournal {
 public:
  RunJournal(const fs::path& path, const json& header, bool resume) : path_(path) {
    if (!resume) {
      // The header appears whole or not at all (a kill here leaves no torn journal).
      util::writeFileAtomic(path_, header.dump() + "\n");
      writer_ = std::make_unique<results::JournalWriter>(path_.string(), false);
      return;
    }
    if (!fs::exists(path_)) throw InputError(path_.string(), "", "no journal to resume");
    old_ = results::readJournal(path_.string());
    // What a replay reads of every evaluation (readJournal checked the types of those present).
    for (std::size_t k = 0; k < old_.evals.size(); ++k)
      for (const char* field : {"phase", "iteration", "x"})
        if (old_.evals[k].value("type", "") == "eval" && !old_.evals[k].contains(field))
          throw InputError(path_.string(), "line " + std::to_string(k + 2) + ": " + field,
                           "missing (a damaged or hand-edited journal)");
    const std::string hash = header.value("hash", "");
    if (old_.header.value("hash", "") != hash)
      throw InputError(path_.string(), "hash",
                       "the journal was written for different campaign inputs (the campaign, "
                       "scenario, model, controller or design files changed; hash " +
                           old_.header.value("hash", "?") + ", the campaign now has " + hash + ")");
    replaying_ = true;
  }

  /// The costs of `batch` (phase, tuner iteration) if the journal holds it complete; its
  /// violations and violated requirement names into the arguments.
  std::optional<std::vector<double>> replay(Phase phase, std::size_t it,
                                            const std::vector<tuners::Point>& batch,
                                            std::vector<double>& violations,
                                            std::vector<std::vector<std::string>>& violated,
                                            std::vector<std::vector<double>>& objectives) {
    if (!replaying_) return std::nullopt;
    std::size_t n = 0;
    while (cursor_ + n < old_.evals.size() && n < batch.size() &&
           old_.evals[cursor_ + n].value("phase", "") == phaseName(phase) &&
           old_.evals[cursor_ + n].value("iteration", std::size_t(-1)) == it)
      ++n;
    if (n != batch.size()) {
      cut();
      return std::nullopt;
    }
    std::vector<double> costs(n);
    violations.assign(n, 0.0);
    violated.assign(n, {});
    objectives.assign(n, {});
    for (std::size_t k = 0; k < n; ++k) {
      const json& e = old_.evals[cursor_ + k];
      if (e.contains("objectives") && e.at("objectives").is_array())
        for (const json& v : e.at("objectives"))
          objectives[k].push_back(v.is_number() ? v.get<double>()
                                                : std::numeric_limits<double>::infinity());
      violations[k] = e.value("violation", 0.0);
      if (e.contains("violated")) violated[k] = e.at("violated").get<std::vector<std::string>>();
      if (e.at("x").get<std::vector<double>>() != batch[k])
        throw InputError(path_.string(), "line " + std::to_string(cursor_ + k + 2),
                         "the journal's candidate differs from the tuner's (journal "
                         "written by different code?)");
      // readJournal checked the fields; a null cost was non-finite when written.
      costs[k] =
          e["cost"].is_null() ? std::numeric_limits<double>::infinity() : e["cost"].get<double>();
    }
    cursor_ += n;
    return costs;
  }

  void append(const json& line) { writer_->write(line); }
  void flush() { writer_->flush(); }
  /// End of the run: a journal still replaying drops what follows the last batch.
  void finish() {
    if (replaying_) cut();
    writer_->flush();
  }

 private:
  void cut() {
    replaying_ = false;
    fs::resize_file(path_, cursor_ < old_.offsets.size() ? old_.offsets[cursor_] : old_.end);
    writer_ = std::make_unique<results::JournalWriter>(path_.string(), false);
  }

  fs::path path_;
  results::JournalContents old_;
  std::unique_ptr<results::JournalWriter> writer_;
  bool replaying_ = false;
  std::size_t cursor_ = 0;  // next journal record to replay
};

json journalHeader(const config::CampaignFile& c, const std::string& hash) {
  return results::headerJson({c.name, fs::path(c.file).filename().string(), hash, c.tuner.name,
                              c.mode == config::CampaignMode::Joint ? "joint" : "decoupled",
                              static_cast<std::uint64_t>(c.seed),
                              static_cast<std::size_t>(c.budget)});
}

/// The run directory, locked (created for a fresh run, with the campaign file's copy). The lock
/// is taken before the journal is looked at, so of two runs started with one id at the same
/// moment exactly one runs, and a resume never appends beside another process.
std::pair<fs::path, std::shared_ptr<const util::DirLock>> openRunDir(const config::CampaignFile& c,
                                                                     const RunOptions& o) {
  if (o.resume && o.run_id.empty())
    throw InputError(c.file, "", "resume needs the run id of the run to continue");
  const fs::path root(o.results_root);
  std::error_code ec;
  if (fs::exists(root, ec) && !fs::is_directory(root, ec))
    throw InputError(root.string(), "--out", "exists and is not a folder (the results root)");
  const fs::path dir =
      root / c.name /
      (o.run_id.empty() ? util::createFreshDirectory(root / c.name, util::timestamp(), "--out")
                        : o.run_id);
  const fs::path journal = dir / results::file::kJournal;
  if (o.resume) {
    if (!fs::is_directory(dir, ec))
      throw InputError(dir.string(), "--run", "no such run to resume");
  } else {
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
      throw InputError(dir.string(), "--run", "exists and is not a folder");
    util::createDirectories(dir, "--out");
  }
  auto lock = util::DirLock::acquire(dir);
  if (o.resume) {
    if (!fs::exists(journal, ec))
      throw InputError(journal.string(), "",
                       "no journal to resume: the run was stopped before its first evaluation "
                       "was recorded (nothing to continue); start it afresh with the same --run "
                       "and without --resume");
  } else {
    if (fs::exists(journal, ec))
      throw InputError(journal.string(), "",
                       "a run with this id exists; resume it or choose another run id");
    // A folder left by a run killed before its journal existed holds only the campaign copy
    // (and the lock): it is reused.
    writeText(dir / fs::path(c.file).filename(), c.text);
  }
  return {dir, std::move(lock)};
}

/// requirements.json: which requirements bind on the tuned controller (engine/requirement_status).
void writeRequirementStatus(const fs::path& dir, const ControllerSpec& tuned,
                            const CampaignContext& ctx, const CampaignResult& res,
                            const std::vector<TunedRun>& runs) {
  std::vector<LoopAnalysis> loops;
  try {
    if (tuned.kind == ControllerSpec::Kind::Ccpidc) {
      if (ctx.ccpidc_model) loops.push_back(analyzeCcpidc(tuned.ccpidc, *ctx.ccpidc_model));
    } else {
      loops = analyzeSampledLoops(buildController(tuned));
    }
  } catch (const std::exception&) {
    // no analysis (no hover trim): the loop requirements show no value (not met)
  }
  std::map<std::string, std::size_t> violated;
  std::size_t evaluations = 0, feasible = 0;
  std::vector<std::string> planes;  // the phases' planes (a joint phase: both)
  bool joint = false;
  for (const auto& p : res.phases) {
    for (const auto& [k, n] : p.violated_counts) violated[k] += n;
    evaluations += p.evaluations, feasible += p.feasible_evaluations;
    joint = joint || p.phase == Phase::Joint;
    planes.push_back(phaseName(p.phase));
  }
  if (joint) planes.clear();
  results::writeRequirementsRecord(dir, requirementStatus(ctx.requirements, loops, runs, planes,
                                                          violated, evaluations, feasible));
}

/// best_controller.yaml (+ best_design.yaml), best.json and best/<scenario>/ of a finished run.
void writeBestFiles(const config::CampaignFile& c, const fs::path& dir, const std::string& hash,
                    const CampaignResult& res, const ControllerSpec& tuned,
                    const CampaignContext& ctx) {
  config::writeControllerFile(res.tuned, (dir / results::file::kBestController).string());
  results::BestRecord best{c.name,
                           hash,
                           c.tuner.name,
                           results::file::kBestController,
                           static_cast<std::uint64_t>(c.seed),
                           {},
                           {}};
  for (const auto& p : res.phases) {
    results::BestPhase bp;
    bp.phase = phaseName(p.phase);
    bp.x = p.x;
    bp.cost = p.cost;
    bp.evaluations = p.evaluations;
    bp.iterations = p.iterations;
    if (p.constrained) {
      bp.requirements = true;
      bp.feasible = p.feasible;
      bp.violation = p.violation;
      bp.feasible_evaluations = p.feasible_evaluations;
      bp.violated_counts = p.violated_counts;
      bp.most_violated = p.feasible ? "" : p.mostViolated();
    }
    for (std::size_t k = 0; k < p.values.size(); ++k) bp.parameters[p.names[k]] = p.values[k];
    best.phases.push_back(std::move(bp));
  }
  // The tuned controller on every scenario, both planes, on the nominal models (a robust
  // campaign's spread over its sampled models is in robust.json).
  config::CampaignFile nominal = c;
  nominal.uncertainty.models = 0;
  const CandidateScore fin = ctx.models == 0
                                 ? scoreCandidate(tuned, ctx, Phase::Joint)
                                 : scoreCandidate(tuned, prepareContext(nominal), Phase::Joint);
  auto plane = [](const PlaneSummary& s) {
    return results::ScenarioOutcome::Plane{s.st, s.ov, s.iae};
  };
  for (std::size_t j = 0; j < fin.scenarios.size(); ++j)
    best.tuned_on_scenarios.push_back({fs::path(c.scenarios[j].file).filename().string(),
                                       statusName(fin.scenarios[j].status), fin.scenarios[j].cost,
                                       plane(fin.scenarios[j].horizontal),
                                       plane(fin.scenarios[j].vertical)});
  results::writeBest(dir / results::file::kBest, best);
  // ... and its full simulation on each campaign scenario: best/<scenario stem>/.
  config::ControllerFile bc = res.tuned;
  bc.file = (dir / results::file::kBestController).string();
  if (bc.kind == config::ControllerFile::Kind::Dilqrc)
    bc.dilqrc.design_file = (dir / "best_design.yaml").string();
  std::string why;
  const std::optional<AnyController> built = designCandidate(tuned, &why);
  if (!built) {  // every candidate of a phase failed its design: nothing to simulate
    fs::create_directories(dir / "best");
    writeText(dir / "best" / "NOT_SIMULATED.txt",
              "The best candidate has no valid design: " + why + "\n");
    return;
  }
  // The tuned design's linear analysis (margins continuous and sampled, Bode data) for the
  // report of any campaign (an assessment writes the same files again).
  if (bc.kind == config::ControllerFile::Kind::Dilqrc && !bc.dilqrc.design.planes.empty())
    (void)analyzeDesign(bc.dilqrc.design, dir / results::file::kAnalysisDir, true);
  std::vector<TunedRun> runs;
  for (const auto& s : c.scenarios) {
    const auto t0 = std::chrono::steady_clock::now();
    const Evaluation ev = evaluate(s.scenario, *built, /*record_full=*/true);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    writeClosedLoopRun(dir / "best" / fs::path(s.file).stem(), s.scenario, bc, ev, wall);
    runs.push_back({fs::path(s.file).stem().string(), ev.horizontal, ev.vertical, ev.failed});
  }
  if (ctx.requirements.any()) writeRequirementStatus(dir, tuned, ctx, res, runs);
}

/// A phase's search: the campaign's tuner, or with objectives: a multi-objective tuner whose
/// best is the point picked from its front (best() meanwhile: the best scalar cost, Deb's order).
class PhaseSearch {
 public:
  PhaseSearch(const config::CampaignFile& c, const tuners::Box& box) {
    if (c.objectives.empty())
      single_ = tuners::makeTuner(c.tuner.name, box, settingsOf(c));
    else
      multi_ = std::make_unique<tuners::PagmoMultiTuner>(c.tuner.name, box, c.objectives.size(),
                                                         settingsOf(c));
  }
  bool done() const { return single_ ? single_->done() : multi_->done(); }
  std::vector<tuners::Point> ask() { return single_ ? single_->ask() : multi_->ask(); }
  std::size_t iteration() const { return single_ ? single_->iteration() : multi_->iteration(); }
  std::size_t evaluations() const {
    return single_ ? single_->evaluations() : multi_->evaluations();
  }
  void tell(const std::vector<double>& costs, const std::vector<double>& violations,
            const std::vector<std::vector<double>>& objectives, bool constrained) {
    if (single_) {
      constrained ? single_->tell(costs, violations) : single_->tell(costs);
      return;
    }
    const std::vector<tuners::Point> batch = multi_->ask();
    for (std::size_t k = 0; k < costs.size(); ++k) {
      const double c = std::isfinite(costs[k]) ? costs[k] : std::numeric_limits<double>::infinity();
      costs_.push_back(c);
      if (std::isfinite(c) &&
          (!best_.found() || tuners::better(c, violations[k], best_.cost, best_.violation)))
        best_ = {batch[k], c, violations[k]};
    }
    multi_->tell(objectives, constrained ? violations : std::vector<double>{});
  }
  tuners::Best best() const { return single_ ? single_->best() : best_; }
  const tuners::PagmoMultiTuner* multi() const { return multi_.get(); }
  /// Multi-objective: the point at index i of the multi tuner's points, as a Best.
  tuners::Best point(std::size_t i) const {
    return {multi_->points()[i], costs_[i], multi_->violations()[i]};
  }

 private:
  std::unique_ptr<tuners::Tuner> single_;
  std::unique_ptr<tuners::PagmoMultiTuner> multi_;
  std::vector<double> costs_;
  tuners::Best best_;
};

/// The front of a finished multi-objective phase (front.json, front.csv) and its pick.
std::size_t writeFrontFiles(const fs::path& dir, const config::CampaignFile& c,
                            const TuningProblem& problem, const tuners::PagmoMultiTuner& t) {
  results::FrontRecord f;
  for (const auto& o : c.objectives) f.objectives.push_back(o.name);
  for (const auto& p : problem.parameters()) f.parameters.push_back(p.name);
  std::vector<tuners::Objectives> values;
  const std::vector<std::size_t> front = t.front();
  for (std::size_t i : front) {
    f.points.push_back({problem.physical(t.points()[i]), t.values()[i], t.violations()[i]});
    values.push_back(t.values()[i]);
  }
  f.picked = tuners::pickPoint(values, c.pick.weights);
  f.pick_rule = c.pick.weights.empty() ? "knee" : "weights";
  f.weights = c.pick.weights;
  results::writeFront(dir, f);
  return front.empty() ? t.points().size() : front[f.picked];
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

CampaignResult runCampaign(const config::CampaignFile& c, const RunOptions& o) {
  const auto t_start = std::chrono::steady_clock::now();
  const int threads = o.threads >= 0 ? o.threads : c.threads;
  const auto ctx = std::make_shared<const CampaignContext>(prepareContext(c));  // refuses first
  const auto opened = openRunDir(c, o);
  const fs::path dir = opened.first;
  const std::string hash = inputsHash(c);
  RunJournal journal(dir / results::file::kJournal, journalHeader(c, hash), o.resume);
  if (!o.resume) writeTuneManifest(dir, c);

  CampaignResult res;
  res.run_dir = dir.string();
  res.lock = opened.second;
  std::vector<HistoryRow> history;
  std::size_t index = 0;
  ControllerSpec current = controllerSpec(c.base);
  for (const PhasePlan& plan : phasePlan(c)) {
    const TuningProblem problem(c, ctx, plan.phase, plan.params, current);
    PhaseSearch search(c, problem.box());
    PhaseSearch* const tuner = &search;
    const bool constrained = c.requirements.enabled;
    PhaseResult pr;
    pr.phase = plan.phase;
    pr.constrained = constrained;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    while (!tuner->done()) {
      const std::vector<tuners::Point> batch = tuner->ask();
      const std::size_t it = tuner->iteration();
      std::vector<double> violations;
      std::vector<std::vector<std::string>> violated;
      std::vector<std::vector<double>> objectives;
      std::optional<std::vector<double>> costs =
          journal.replay(plan.phase, it, batch, violations, violated, objectives);
      const bool replayed = costs.has_value();
      if (replayed) {
        index += batch.size(), res.replayed += batch.size();
      } else {
        const std::vector<CandidateScore> scores = problem.batchCost(batch, threads);
        costs.emplace(batch.size());
        violations.assign(batch.size(), 0.0);
        violated.assign(batch.size(), {});
        objectives.assign(batch.size(), {});
        for (std::size_t k = 0; k < batch.size(); ++k) {
          objectives[k] = scores[k].objectives;
          const json line =
              evalLine(c, index++, problem, it, batch[k], problem.physical(batch[k]), scores[k]);
          journal.append(line);
          (*costs)[k] = scores[k].cost;
          violations[k] = scores[k].violation;
          if (line.contains("violated"))
            violated[k] = line.at("violated").get<std::vector<std::string>>();
        }
        journal.flush();
        res.evaluations += batch.size();
      }
      for (std::size_t k = 0; k < costs->size(); ++k) {
        lo = std::min(lo, (*costs)[k]), hi = std::max(hi, (*costs)[k]);
        if (violations[k] == 0) ++pr.feasible_evaluations;
        for (const std::string& v : violated[k]) ++pr.violated_counts[v];
      }
      tuner->tell(*costs, violations, objectives, constrained);
      double bb = costs->empty() ? 0 : (*costs)[0];
      for (double v : *costs) bb = std::min(bb, v);
      history.push_back(
          {plan.phase, tuner->iteration(), tuner->evaluations(), bb, tuner->best().cost});
      const BatchReport rep{plan.phase, tuner->iteration(), tuner->evaluations(),
                            index,      tuner->best().cost, replayed};
      if (o.after_batch && !o.after_batch(rep)) {
        writeHistory(dir, history);
        writeTuneManifest(dir, c);
        res.tuned = withSettings(c.base, current);
        res.seconds = secondsSince(t_start);
        return res;
      }
    }
    for (const auto& p : problem.parameters()) pr.names.push_back(p.name);
    tuners::Best b = tuner->best();
    if (const tuners::PagmoMultiTuner* mt = tuner->multi()) {
      const std::size_t picked = writeFrontFiles(dir, c, problem, *mt);
      pr.front_size = mt->front().size();
      if (picked < mt->points().size()) b = tuner->point(picked);
    }
    pr.cost = b.cost;
    pr.violation = b.violation;
    pr.feasible = b.found() && b.feasible();
    pr.evaluations = tuner->evaluations();
    pr.iterations = tuner->iteration();
    if (pr.evaluations > 1 && lo == hi)
      res.warnings.push_back(std::string(phaseName(plan.phase)) + " phase: all " +
                             std::to_string(pr.evaluations) + " candidates scored the same (" +
                             util::messageNumber(lo) +
                             "): the search parameters do not change the cost (a plane that "
                             "never settles or always fails?)");
    if (constrained && !pr.feasible)
      res.warnings.push_back(
          std::string(phaseName(plan.phase)) +
          " phase: no feasible candidate found; most often violated: " + pr.mostViolated());
    if (b.found()) {
      pr.x = b.x;
      pr.values = problem.physical(b.x);
      current = problem.candidate(pr.values);
    }
    res.phases.push_back(std::move(pr));
  }
  journal.finish();
  writeHistory(dir, history);

  res.tuned = withSettings(c.base, current);
  res.tuned.name = c.base.name + "_" + c.name;
  res.tuned.description = "tuned by campaign " + c.name + " from " + c.base.name;
  if (res.tuned.kind == config::ControllerFile::Kind::Dilqrc) {
    config::DesignFile& d = res.tuned.dilqrc.design;
    d.description = "tuned by campaign " + c.name + " from design " + d.name;
    d.name = "best_design";
  }
  writeBestFiles(c, dir, hash, res, current, *ctx);
  res.tuned_spec = current;
  if (ctx->models > 0) {  // robust: the spread over the models, base / nominal best / robust
    std::vector<std::pair<std::string, ControllerSpec>> ctrls{{"base", controllerSpec(c.base)}};
    if (!c.uncertainty.nominal_campaign.empty()) {
      const config::CampaignFile nc = loadCampaign(c.uncertainty.nominal_campaign);
      RunOptions no;
      no.results_root = (dir / "nominal").string();
      no.run_id = "run";
      no.threads = threads;
      no.resume = fs::exists(dir / "nominal" / nc.name / "run" / results::file::kJournal);
      ctrls.emplace_back("nominal", runCampaign(nc, no).tuned_spec);
    }
    ctrls.emplace_back("robust", current);
    writeRobustSpread(dir, c, *ctx, ctrls, threads);
  }
  writeTuneManifest(dir, c);
  res.completed = true;
  res.seconds = secondsSince(t_start);
  return res;
}

}  // namespace tras::engine
