// `tras tune CAMPAIGN`: runs a tuning campaign (engine::runCampaign) into
// <out>/<campaign>/<run>/, with a one-line progress display on a terminal, a summary table per
// phase, resume of an interrupted run and a clean stop on Ctrl-C or a lost MPI rank (exit 130).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/format.hpp"
#include "cluster/session.hpp"
#include "engine/assessment.hpp"
#include "engine/campaign.hpp"
#include "util/error.hpp"
#include "util/fresh_dir.hpp"
#include "util/time.hpp"

namespace tras::cli {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string campaign;
  std::string run_id;
  std::string out = "results";
  int threads = -1;
  bool resume = false;
  bool quiet = false;
  bool no_assess = false;
  bool no_report = false;
};

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onSigint(int) {
  g_interrupted.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
}

/// Installs onSigint for its lifetime and restores the previous handler.
class SigintGuard {
 public:
  SigintGuard() {
    g_interrupted.store(false);
    previous_ = std::signal(SIGINT, onSigint);
  }
  ~SigintGuard() { std::signal(SIGINT, previous_ == SIG_ERR ? SIG_DFL : previous_); }
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

 private:
  void (*previous_)(int) = SIG_DFL;
};

/// Test hook (documented in `tras tune --help`): with TRAS_TEST_INTERRUPT_AFTER_EVALS=N in the
/// environment, the process raises SIGINT at itself after the first batch that ran (not
/// replayed) and brought the run to >= N evaluations: the same path as a Ctrl-C at that moment,
/// deterministic however fast the machine. 0 or unparsable: off.
std::size_t interruptAfterEvals() {
  const char* e = std::getenv("TRAS_TEST_INTERRUPT_AFTER_EVALS");
  if (!e) return 0;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(e, &end, 10);
  return end != e && *end == '\0' ? static_cast<std::size_t>(n) : 0;
}

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string duration(double s) {
  if (!(s >= 0) || s > 1e7) return "?";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

/// Per phase bookkeeping fed by the after_batch callback.
struct PhaseStats {
  engine::Phase phase;
  std::size_t evaluations = 0;  ///< last reported
  std::size_t replayed = 0;
  double wall = 0;  ///< seconds spent in its batches
};

class Progress {
 public:
  Progress(const config::CampaignFile& c, bool show) : budget_(c.budget), show_(show) {
    for (const auto& p : engine::phasePlan(c)) phases_.push_back({p.phase});
    last_ = rate_start_ = Clock::now();
  }

  bool onBatch(const engine::BatchReport& r) {
    if (interrupt_after_ > 0 && !r.replayed && r.total_evaluations >= interrupt_after_) {
      interrupt_after_ = 0;
      std::raise(SIGINT);
    }
    const auto now = Clock::now();
    PhaseStats* ps = find(r.phase);
    if (ps) {
      if (r.replayed) ps->replayed += r.evaluations - ps->evaluations;
      ps->evaluations = r.evaluations;
      ps->wall += seconds(last_, now);
    }
    last_ = now;
    if (r.replayed) {
      rate_start_ = now;  // the rate counts evaluations run now
      run_base_ = r.total_evaluations;
    }
    if (show_) print(r, now);
    return !g_interrupted.load();
  }

  void finish() {
    if (printed_) std::fputc('\n', stderr);
    printed_ = false;
  }

  const PhaseStats* stats(engine::Phase p) const {
    for (const auto& s : phases_)
      if (s.phase == p) return &s;
    return nullptr;
  }

 private:
  PhaseStats* find(engine::Phase p) {
    for (auto& s : phases_)
      if (s.phase == p) return &s;
    return nullptr;
  }

  void print(const engine::BatchReport& r, Clock::time_point now) {
    const double dt = seconds(rate_start_, now);
    const std::size_t ran = r.total_evaluations - run_base_;
    const double rate = dt > 0 && ran > 0 ? ran / dt : 0;
    // Remaining: the rest of this phase's budget and the whole budget of later phases.
    std::size_t remaining = budget_ > r.evaluations ? budget_ - r.evaluations : 0;
    bool later = false;
    for (const auto& s : phases_) {
      if (later) remaining += budget_;
      if (s.phase == r.phase) later = true;
    }
    const std::string eta = r.replayed ? "replaying" : rate > 0 ? duration(remaining / rate) : "?";
    std::fprintf(stderr,
                 "\r%-10s  iteration %4zu  evaluations %6zu/%zu  best %12.6g  %7.1f eval/s  ETA "
                 "%s\033[K",
                 engine::phaseName(r.phase), r.iteration, r.evaluations, budget_, r.best_cost, rate,
                 eta.c_str());
    std::fflush(stderr);
    printed_ = true;
  }

  std::size_t budget_;
  std::size_t interrupt_after_ = interruptAfterEvals();
  bool show_;
  bool printed_ = false;
  std::vector<PhaseStats> phases_;
  Clock::time_point last_, rate_start_;
  std::size_t run_base_ = 0;
};

void printSummary(const config::CampaignFile& c, const engine::CampaignResult& res,
                  const Progress& prog) {
  std::printf(
      "campaign %s: tuner %s, seed %llu, budget %zu per phase, %zu evaluations run, %zu "
      "replayed, %.2f s wall\n",
      c.name.c_str(), c.tuner.name.c_str(), static_cast<unsigned long long>(c.seed), c.budget,
      res.evaluations, res.replayed, res.seconds);
  std::printf("  %-10s %14s %10s %10s %10s %9s\n", "phase", "best cost", "evals run", "replayed",
              "wall [s]", "eval/s");
  for (const auto& p : res.phases) {
    const PhaseStats* s = prog.stats(p.phase);
    const std::size_t replayed = s ? std::min(s->replayed, p.evaluations) : 0;
    const std::size_t ran = p.evaluations - replayed;
    const double wall = s ? s->wall : 0;
    std::printf("  %-10s %14.6g %10zu %10zu %10.2f %9.1f\n", engine::phaseName(p.phase), p.cost,
                ran, replayed, wall, wall > 0 ? ran / wall : 0.0);
    if (p.values.empty()) std::printf("      (no best found)\n");
    for (std::size_t k = 0; k < p.values.size() && k < p.names.size(); ++k)
      std::printf("      %-32s = %.10g\n", p.names[k].c_str(), p.values[k]);
    if (p.front_size > 0)
      std::printf("      Pareto front: %zu points (front.json, front.csv); best = the picked one\n",
                  p.front_size);
    if (p.constrained)
      std::printf("      requirements: %s (violation %.6g; %zu of %zu evaluations feasible)\n",
                  p.feasible ? "met" : "NOT MET", p.violation, p.feasible_evaluations,
                  p.evaluations);
  }
  if (c.uncertainty.models > 0)
    std::printf("  robust: %zu sampled models; spread over them in robust.json, robust.csv\n",
                c.uncertainty.models);
  for (const std::string& w : res.warnings) std::printf("  WARNING: %s\n", w.c_str());
  std::printf("  run directory: %s\n", res.run_dir.c_str());
  std::printf("  wrote %s, journal.jsonl, history.csv, best.json, best_controller.yaml, best/\n",
              fs::path(c.file).filename().string().c_str());
}

/// Quotes a shell word when it needs it (the printed command must run as printed).
std::string shellWord(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-./=:,+@%") == std::string::npos)
    return w;
  std::string q = "'";
  for (char ch : w) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

/// The command that continues an interrupted run: every option that locates it (--out, --run)
/// and those that change what it does (--threads is left out: results do not depend on it).
std::string resumeCommand(const Options& o, const std::string& run_dir) {
  std::string cmd = "tras tune " + shellWord(o.campaign);
  if (o.out != "results") cmd += " --out " + shellWord(o.out);
  cmd += " --run " + shellWord(fs::path(run_dir).filename().string()) + " --resume";
  if (o.no_assess) cmd += " --no-assess";
  if (o.no_report) cmd += " --no-report";
  return cmd;
}

int tuneRun(const Options& o, std::string& run_dir_out);

/// tuneRun; a rank of an MPI job lost under a batch stops the run like Ctrl-C: the journal
/// holds every complete batch, the resume command is printed.
int tune(const Options& o) {
  std::string run_dir;
  try {
    return tuneRun(o, run_dir);
  } catch (const cluster::RankLost& e) {
    std::fprintf(stderr, "\nerror: %s\n", e.what());
    if (!run_dir.empty())
      std::fprintf(stderr,
                   "the journal holds every complete batch; resume with (under mpirun with any "
                   "number of ranks, or without): %s\n",
                   resumeCommand(o, run_dir).c_str());
    return 130;
  }
}

int tuneRun(const Options& o, std::string& run_dir_out) {
  requirePlainName(o.run_id, "--run", /*allow_empty=*/true);
  const config::CampaignFile c = engine::loadCampaign(o.campaign);
  const bool show = !o.quiet && isatty(STDERR_FILENO);
  Progress prog(c, show);

  engine::RunOptions ro;
  ro.results_root = o.out;
  // The id known here (a lost MPI rank prints it): by default the time stamp, made unique by
  // creating its folder (runs started in the same second get -2, -3, ...).
  ro.run_id = o.run_id.empty() && !o.resume
                  ? util::createFreshDirectory(fs::path(o.out) / c.name, util::timestamp(), "--out")
                  : o.run_id;
  run_dir_out = (fs::path(o.out) / c.name / ro.run_id).string();
  ro.resume = o.resume;
  ro.threads = o.threads;
  ro.after_batch = [&prog](const engine::BatchReport& r) { return prog.onBatch(r); };

  engine::CampaignResult res;
  {
    SigintGuard guard;
    try {
      res = engine::runCampaign(c, ro);
    } catch (...) {
      prog.finish();
      throw;
    }
    prog.finish();
  }
  if (!res.completed) {
    std::fprintf(stderr, "interrupted; resume with: %s\n", resumeCommand(o, res.run_dir).c_str());
    return 130;
  }
  if (!o.quiet) printSummary(c, res, prog);
  if (!c.assess.enabled || o.no_assess) {
    if (!o.no_report) writeRunReport(res.run_dir, o.quiet);
    return 0;
  }

  // Assessment: baselines (tuned here if they are campaigns), evaluation, paper tables.
  engine::AssessOptions ao;
  ao.threads = o.threads;
  ao.resume = o.resume;
  ao.after_batch = [show](const engine::BatchReport& r) {
    if (show) {
      std::fprintf(stderr, "\rbaseline %-10s iteration %4zu  evaluations %6zu  best %12.6g\033[K",
                   engine::phaseName(r.phase), r.iteration, r.evaluations, r.best_cost);
      std::fflush(stderr);
    }
    return !g_interrupted.load();
  };
  engine::AssessmentResult ar;
  {
    SigintGuard guard;
    ar = engine::assess(c, res, ao);
    if (show) std::fputs("\r\033[K", stderr);
  }
  if (ar.interrupted) {
    std::fprintf(stderr, "interrupted; resume with: %s\n", resumeCommand(o, res.run_dir).c_str());
    return 130;
  }
  if (!o.quiet) {
    std::printf("\n%s", ar.tables_markdown.c_str());
    std::printf(
        "assessment: %zu runs, %.2f s wall; wrote tables.md, tables.json, evaluation/, "
        "analysis/%s in %s\n",
        ar.runs.size(), ar.seconds, c.assess.baselines.empty() ? "" : ", baselines/",
        res.run_dir.c_str());
  }
  if (!o.no_report) writeRunReport(res.run_dir, o.quiet);
  return 0;
}

}  // namespace

void addTuneCommand(CLI::App& app, std::function<int()>& run) {
  static Options o;
  auto* c = app.add_subcommand(
      "tune",
      "Run a tuning campaign. A campaign file (format tras-campaign/1, examples in\n"
      "scenarios/campaigns/) names the scenarios, the base controller, the searched parameters\n"
      "and their bounds, the objective, the tuner with its options, the evaluation budget and\n"
      "the seed. Decoupled campaigns tune the horizontal plane and then the vertical one; joint\n"
      "campaigns search all parameters at once. Progress is shown on a terminal; at the end a\n"
      "summary per phase (best cost and parameters, evaluations, wall time) is printed.");
  c->footer(
      "Results: <out>/<campaign name>/<run id>/ holds\n"
      "  <campaign file>       a copy of the campaign file\n"
      "  journal.jsonl         every evaluation (parameters, per-scenario metrics, cost),\n"
      "                        flushed after every batch\n"
      "  history.csv           per batch: phase, iteration, evaluations, batch best, best cost\n"
      "  best.json             per phase the best parameters and cost, the tuned parameter set\n"
      "  best_controller.yaml  the tuned controller (+ best_design.yaml for DILQRC)\n"
      "  best/<scenario>/      its simulation on each campaign scenario (traces, metrics)\n"
      "A campaign with an `assess:` section (e.g. scenarios/campaigns/paper.yaml, the default\n"
      "campaign) then tunes its baseline campaigns into baselines/, runs the tuned controller\n"
      "and the baselines on the assessment scenarios (evaluation/<scenario>/<controller>/),\n"
      "analyses the tuned design (analysis/) and prints the paper's Tables 3-7 next to ours\n"
      "(tables.md, tables.json); --no-assess skips it.\n"
      "At the end report.md and report.html (figures: responses, controls, convergence,\n"
      "observer study, Bode) are written into the run directory; --no-report skips them.\n"
      "The run id defaults to a timestamp (YYYYmmdd-HHMMSS; -2, -3, ... for runs started in\n"
      "the same second); an existing run id is refused unless --resume is given.\n"
      "Resume: --run ID --resume continues that run: the journal must have been written for the\n"
      "same bytes of the campaign file and of every file it reads (scenarios, models, base\n"
      "controller, design; else exit 2); every complete batch in it is replayed into the\n"
      "tuner, a partial batch is dropped, and the run continues. The result equals that of an\n"
      "uninterrupted run. Ctrl-C stops after the current batch, leaving a consistent journal,\n"
      "prints the resume command and exits 130.\n"
      "MPI: mpirun -n R tras tune ... spreads every batch over R ranks (each on its --threads);\n"
      "rank 0 writes every file, the results are identical to one process, a lost rank stops\n"
      "the run with the resume command printed (exit 130; docs/mpi.md).\n"
      "Test hook: TRAS_TEST_INTERRUPT_AFTER_EVALS=N makes the run interrupt itself (as Ctrl-C)\n"
      "after the first batch it runs that brings the run to N evaluations or more.\n"
      "Exit codes: 0 done, 2 bad input (campaign file, unknown tuner, run exists, journal\n"
      "mismatch, run in use by another tras process: the run folder is locked while a tune or\n"
      "resume writes it), 3 an output could not be written (disk full), 1 internal error,\n"
      "130 interrupted.");
  c->add_option("CAMPAIGN", o.campaign, "campaign file (e.g. scenarios/campaigns/paper_pso.yaml)")
      ->required();
  c->add_option("--run", o.run_id,
                "run id (default: the local time YYYYmmdd-HHMMSS, -2, -3, ... within one second); "
                "required with --resume");
  c->add_flag("--resume", o.resume, "continue the run given by --run from its journal");
  c->add_option("--threads", o.threads, "worker threads (0: all cores; default: the campaign's)")
      ->check(threadCount());
  c->add_option("--out", o.out, "results root (default results)");
  c->add_flag("--quiet,-q", o.quiet, "print nothing but errors");
  c->add_flag("--no-assess", o.no_assess,
              "skip the campaign's assess section (baselines, evaluation, paper tables)");
  c->add_flag("--no-report", o.no_report, "skip report.md/report.html and the figures");
  c->callback([&run] { run = [] { return tune(o); }; });
}

}  // namespace tras::cli
