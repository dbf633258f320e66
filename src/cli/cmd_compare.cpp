// `tras compare CAMPAIGN`: several tuners x seeds on one campaign at the same budget; a table
// of the best cost (median, min, max over seeds) against evaluations.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/format.hpp"
#include "engine/campaign.hpp"
#include "engine/comparison.hpp"
#include "util/error.hpp"

namespace tras::cli {
namespace {

struct Options {
  std::string campaign, out = "results", id;
  std::vector<std::string> tuners;
  int seeds = 5;
  std::size_t budget = 0;
  int threads = -1;
  bool quiet = false;
};

const std::vector<std::string> kDefaultTuners = {
    "pso",        "pso constriction=1 w=1 w_damp=1 c1=2.05 c2=2.05",
    "direct-l",   "crs2",
    "isres",      "esch",
    "neldermead", "bobyqa",
    "hybrid",     "lhs",
    "random",     "pagmo:cmaes",
    "pagmo:sade", "pagmo:pso_gen"};

int compare(const Options& o) {
  const config::CampaignFile c = engine::loadCampaign(o.campaign);
  engine::ComparisonOptions co;
  co.results_root = o.out;
  co.id = o.id;
  co.budget = o.budget;
  co.threads = o.threads;
  for (const auto& t : o.tuners.empty() ? kDefaultTuners : o.tuners)
    co.tuners.push_back(engine::parseTunerSpec(t, c, "--tuner"));
  for (int s = 1; s <= o.seeds; ++s) co.seeds.push_back(static_cast<std::uint64_t>(s));
  const bool show = !o.quiet && isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  co.on_run = [show, t0](const std::string& run, std::size_t done, std::size_t total) {
    if (!show) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char eta[48] = "";
    if (done > 0 && done < total)
      std::snprintf(eta, sizeof eta, ", ETA %.0f s",
                    el / static_cast<double>(done) * static_cast<double>(total - done));
    std::fprintf(stderr, "\r%zu/%zu runs done, %.0f s%s%s%s\033[K", done, total, el, eta,
                 run.empty() ? "" : ", now ", run.c_str());
    if (run.empty()) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
  const engine::ComparisonResult r = engine::compareTuners(c, co);
  if (!o.quiet)
    std::printf("%s\n%.1f s wall; wrote %s/{table.md, table.csv, runs/}\n", r.markdown.c_str(),
                r.seconds, r.dir.c_str());
  return 0;
}

}  // namespace

void addCompareCommand(CLI::App& app, std::function<int()>& run) {
  static Options o;
  auto* c = app.add_subcommand(
      "compare",
      "Compare tuners on one campaign: every tuner runs the campaign with seeds 1..N at the same\n"
      "budget (evaluations per phase); the table gives, per tuner and phase, the best cost\n"
      "(median [min, max] over seeds) after 10 %, 25 %, 50 % and 100 % of the budget. The\n"
      "campaign's assess section is not run.");
  c->footer(
      "Tuner specs: a name as `tras tune` accepts (pso, hybrid, hybrid:<local>, random, lhs,\n"
      "direct-l, crs2, isres, esch, mlsl, neldermead, subplex, bobyqa, cobyla, praxis or an NLopt\n"
      "name, pagmo:cmaes, pagmo:xnes, pagmo:de, pagmo:sade, pagmo:de1220, pagmo:pso_gen,\n"
      "pagmo:sga), optionally followed by options: --tuner \"pso constriction=1 c1=2.05 "
      "c2=2.05\".\n"
      "Without options the campaign's tuner options apply when the name is the campaign's.\n"
      "Default tuners: pso, pso with constriction, direct-l, crs2, isres, esch, neldermead,\n"
      "bobyqa, hybrid, lhs, random, pagmo:cmaes, pagmo:sade, pagmo:pso_gen.\n"
      "Results: <out>/<campaign>/<id>/table.md, table.csv, runs/<campaign>/<tuner>_seed<k>/.\n"
      "Exit codes: 0 done, 2 bad input (campaign, tuner spec), 3 an output could not be written,\n"
      "1 internal error.");
  c->add_option("CAMPAIGN", o.campaign, "campaign file (e.g. scenarios/campaigns/paper.yaml)")
      ->required();
  c->add_option("--tuner", o.tuners, "tuner spec (repeatable; default: the list below)");
  c->add_option("--seeds", o.seeds, "seeds 1..N per tuner (default 5)")->check(positiveCount());
  c->add_option("--budget", o.budget, "evaluations per phase (default: the campaign's)")
      ->check(positiveCount());
  c->add_option("--threads", o.threads, "worker threads (0: all cores)")->check(threadCount());
  c->add_option("--out", o.out, "results root (default results)");
  c->add_option("--id", o.id, "comparison id (default compare-<timestamp>)");
  c->add_flag("--quiet,-q", o.quiet, "print nothing but errors");
  c->callback([&run] { run = [] { return compare(o); }; });
}

}  // namespace tras::cli
