#pragma once
// Tuning campaigns: phases of batch ask/tell between a tuner and the parallel batch evaluator,
// recorded in results/<campaign>/<run>/:
//   <campaign file>      a copy of the campaign file's bytes
//   journal.jsonl        header, then per evaluation {"type": "eval", "index" (run-wide),
//                        "phase", "iteration" (batch of the phase), "x" (tuner coordinates),
//                        "parameters" (physical), "status", "failure"?, "scenarios": [{"file",
//                        "status", "cost", "horizontal": {"st", "ov", "iae"}, "vertical": ...}],
//                        "cost"}; flushed after every batch
//   history.csv          phase, iteration, evaluations, batch_best, best_cost
//   best.json            per phase the best parameters and cost, the tuned parameter set
//   best_controller.yaml the tuned controller (+ best_design.yaml for DILQRC), written from the
//                        tuned values by config::writeControllerFile (model paths absolute)
//   best/<scenario>/     the tuned controller's simulation on each campaign scenario (traces,
//                        metrics, as tras simulate writes them)
//   front.json, front.csv  multi-objective campaigns (objectives:): the Pareto front over every
//                        evaluation (results/front.hpp) and the picked point, which is the
//                        best; the journal's eval lines carry "objectives": [...] then
// MULTI-OBJECTIVE: a candidate's objective vector (engine::frontObjectives) is told to
// tuners::PagmoMultiTuner (nsga2, moead) beside its violation; cost stays the scalar objective
// (journal, history). Resume replays the journal's objectives like the costs.
// Phases: decoupled mode tunes the horizontal parameters (cost: horizontal plane) and then the
// vertical ones (cost: vertical plane) on a base whose horizontal part is the tuned one; a phase
// without parameters is skipped. Joint mode is one phase over all parameters (cost: both).
//
// RESUME (RunOptions::resume with the run id): the journal's header hash must equal the
// campaign file's (else InputError); each phase's tuner is rebuilt and every batch found
// complete in the journal is replayed through tell() (its x checked against the tuner's ask);
// the journal is cut after the last complete batch and the run continues. The result, and the
// journal's evaluation lines, equal an uninterrupted run's.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "config/campaign_file.hpp"
#include "engine/campaign_candidate.hpp"
#include "util/dir_lock.hpp"

namespace tras::engine {

/// loadCampaignFile + the tuner check (makeTuner on each phase's box): an unknown tuner name
/// is an InputError at key "tuner.name", bad options at "tuner.options".
config::CampaignFile loadCampaign(const std::string& file);
void validateTuner(const config::CampaignFile& c);

/// The phases of a campaign: the phase and its parameter indices into c.search.
struct PhasePlan {
  Phase phase;
  std::vector<std::size_t> params;
};
std::vector<PhasePlan> phasePlan(const config::CampaignFile& c);

struct BatchReport {
  Phase phase;
  std::size_t iteration = 0;          ///< batches told in this phase
  std::size_t evaluations = 0;        ///< of this phase
  std::size_t total_evaluations = 0;  ///< of the run
  double best_cost = 0;               ///< of this phase so far
  bool replayed = false;              ///< taken from the journal
};

struct RunOptions {
  std::string results_root = "results";
  std::string run_id;  ///< empty: a timestamp (YYYYmmdd-HHMMSS); required for resume
  bool resume = false;
  int threads = -1;  ///< < 0: the campaign's; 0: all cores
  /// Called after every batch; returning false stops the run there (a consistent journal, no
  /// best files; completed = false). Test hook for interruption, and progress display.
  std::function<bool(const BatchReport&)> after_batch;
};

struct PhaseResult {
  Phase phase;
  std::vector<std::string> names;
  std::vector<double> x, values;  ///< best, tuner coordinates and physical; empty if none
  double cost = 0;
  std::size_t evaluations = 0, iterations = 0;
  // Requirements (constrained = the campaign has some): the best's feasibility, its total
  // violation, how many evaluations were feasible and how often each requirement failed.
  bool constrained = false, feasible = true;
  double violation = 0;
  std::size_t feasible_evaluations = 0;
  std::map<std::string, std::size_t> violated_counts;
  /// Multi-objective (objectives:): the points of front.json; the best is its picked point.
  std::size_t front_size = 0;
  /// The requirement violated by the most evaluations, with its count ("" if none).
  std::string mostViolated() const;
};

struct CampaignResult {
  std::string run_dir;
  /// The run directory's lock (util::DirLock), held while this result (or a copy) lives: keep
  /// it through the assessment, which writes into the same directory.
  std::shared_ptr<const util::DirLock> lock;
  bool completed = false;
  std::vector<PhaseResult> phases;
  config::ControllerFile tuned;  ///< base with every phase's best applied
  ControllerSpec tuned_spec;     ///< the same as a spec (what the engine evaluates)
  std::size_t evaluations = 0;   ///< evaluations run now (not replayed)
  std::size_t replayed = 0;      ///< taken from the journal
  double seconds = 0;            ///< wall time of this call
  /// No feasible candidate in a constrained phase; all candidates of a phase scored the same.
  std::vector<std::string> warnings;
};

CampaignResult runCampaign(const config::CampaignFile& c, const RunOptions& o = {});

}  // namespace tras::engine
