#include "engine/comparison.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/campaign.hpp"
#include "engine/run_record.hpp"
#include "results/names.hpp"
#include "results/tuning_files.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/fresh_dir.hpp"
#include "util/names.hpp"

namespace tras::engine {
namespace fs = std::filesystem;

TunerSpec parseTunerSpec(const std::string& spec, const config::CampaignFile& c,
                         const std::string& what) {
  TunerSpec t;
  t.label = spec;
  std::istringstream in(spec);
  std::string word;
  in >> t.tuner.name;
  if (t.tuner.name.empty()) throw InputError(what, spec, "expected a tuner name");
  bool any = false;
  while (in >> word) {
    const auto eq = word.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == word.size())
      throw InputError(what, spec, "expected options as key=value, got '" + word + "'");
    char* end = nullptr;
    const std::string v = word.substr(eq + 1);
    const double x = std::strtod(v.c_str(), &end);
    if (end != v.c_str() + v.size() || !std::isfinite(x))
      throw InputError(what, spec, "expected a finite number for '" + word.substr(0, eq) + "'");
    t.tuner.options[word.substr(0, eq)] = x;
    any = true;
  }
  if (!any && t.tuner.name == c.tuner.name) t.tuner.options = c.tuner.options;
  // A bad name or option is the spec's fault (--tuner), not the campaign file's.
  config::CampaignFile probe = c;
  probe.tuner = t.tuner;
  try {
    validateTuner(probe);
  } catch (const InputError& e) {
    throw InputError(what, spec, e.expected());
  }
  return t;
}

namespace {
/// Best cost after at most `n` evaluations of a phase (+inf before the first batch).
double bestAt(const std::vector<std::pair<std::size_t, double>>& h, std::size_t n) {
  double b = std::numeric_limits<double>::infinity();
  for (const auto& [e, c] : h)
    if (e <= n) b = c;
  return b;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

ComparisonResult compareTuners(const config::CampaignFile& c, const ComparisonOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.tuners.empty()) throw InputError(c.file, "--tuner", "expected at least one tuner");
  if (o.seeds.empty()) throw InputError(c.file, "--seeds", "expected at least one seed");
  const std::size_t budget = o.budget ? o.budget : c.budget;
  const fs::path parent = fs::path(o.results_root) / c.name;
  if (!o.id.empty() && fs::exists(parent / o.id))
    throw InputError((parent / o.id).string(), "", "comparison directory exists");
  // Validate every tuner before running anything.
  std::vector<config::CampaignFile> files;
  for (const TunerSpec& t : o.tuners) {
    config::CampaignFile cc = c;
    cc.tuner = t.tuner;
    cc.budget = budget;
    cc.assess.enabled = false;
    validateTuner(cc);
    files.push_back(std::move(cc));
  }
  // The default id is a time stamp, made unique by creating its folder (after validation).
  const fs::path dir = parent / (o.id.empty() ? util::createFreshDirectory(
                                                    parent, "compare-" + util::timestamp(), "--out")
                                              : o.id);
  ComparisonResult res;
  res.dir = dir.string();
  // costs[tuner][phase][checkpoint] over seeds
  std::vector<std::map<std::string, std::vector<std::vector<double>>>> costs(o.tuners.size());
  const std::size_t total = o.tuners.size() * o.seeds.size();
  std::size_t done = 0;
  for (std::size_t i = 0; i < o.tuners.size(); ++i) {
    for (std::uint64_t seed : o.seeds) {
      config::CampaignFile cc = files[i];
      cc.seed = seed;
      const std::string run = util::slug(o.tuners[i].label) + "_seed" + std::to_string(seed);
      std::map<std::string, std::vector<std::pair<std::size_t, double>>> hist;
      RunOptions ro;
      ro.results_root = (dir / "runs").string();
      ro.run_id = run;
      ro.threads = o.threads;
      ro.after_batch = [&hist](const BatchReport& r) {
        hist[phaseName(r.phase)].emplace_back(r.evaluations, r.best_cost);
        return true;
      };
      if (o.on_run) o.on_run(run, done, total);
      runCampaign(cc, ro);
      for (const auto& [phase, h] : hist) {
        auto& per = costs[i][phase];
        per.resize(o.checkpoints.size());
        for (std::size_t k = 0; k < o.checkpoints.size(); ++k)
          per[k].push_back(
              bestAt(h, static_cast<std::size_t>(std::llround(o.checkpoints[k] * double(budget)))));
      }
      ++done;
    }
  }
  if (o.on_run) o.on_run("", done, total);

  fs::create_directories(dir);
  std::string md = "### Tuner comparison: " + c.name + ", " + std::to_string(o.seeds.size()) +
                   " seeds, budget " + std::to_string(budget) +
                   " evaluations per phase\n\nBest cost (median [min, max] over seeds) after "
                   "the given number of evaluations.\n\n| tuner | phase |";
  for (double f : o.checkpoints)
    md += " " + std::to_string(static_cast<std::size_t>(std::llround(f * double(budget)))) + " |";
  md += "\n|---|---|";
  for (std::size_t k = 0; k < o.checkpoints.size(); ++k) md += "---:|";
  md += "\n";
  bool unfinished = false;
  for (std::size_t i = 0; i < o.tuners.size(); ++i) {
    for (const auto& [phase, per] : costs[i]) {
      md += "| " + o.tuners[i].label + " | " + phase + " |";
      for (std::size_t k = 0; k < per.size(); ++k) {
        ComparisonRow r;
        r.tuner = o.tuners[i].label, r.phase = phase;
        r.evaluations = static_cast<std::size_t>(std::llround(o.checkpoints[k] * double(budget)));
        r.median = median(per[k]);
        r.min = *std::min_element(per[k].begin(), per[k].end());
        r.max = *std::max_element(per[k].begin(), per[k].end());
        // Seeds whose tuner had not told its first batch by this checkpoint have no cost yet
        // (+inf): "–" when none had, else the statistics of those that had.
        std::vector<double> told;
        for (double v : per[k])
          if (std::isfinite(v)) told.push_back(v);
        char b[128];
        if (told.empty()) {
          std::snprintf(b, sizeof b, " – |");
          unfinished = true;
        } else {
          std::snprintf(b, sizeof b, " %.4g [%.4g, %.4g]%s |", median(told),
                        *std::min_element(told.begin(), told.end()),
                        *std::max_element(told.begin(), told.end()),
                        told.size() < per[k].size() ? (" (" + std::to_string(told.size()) + " of " +
                                                       std::to_string(per[k].size()) + " seeds)")
                                                          .c_str()
                                                    : "");
          unfinished = unfinished || told.size() < per[k].size();
        }
        md += b;
        r.seeds = per[k].size();
        res.rows.push_back(r);
      }
      md += "\n";
    }
  }
  if (unfinished)
    md +=
        "\n– : no seed of the tuner had finished its first batch by that many evaluations (a "
        "tuner has no cost before its first batch is told, e.g. a swarm of 50 before 50 "
        "evaluations); \"(k of n seeds)\": the statistics of the seeds that had.\n";
  std::vector<results::CompareRow> csv;
  for (const auto& r : res.rows)
    csv.push_back({r.tuner, r.phase, r.evaluations, r.median, r.min, r.max, r.seeds});
  results::writeCompareTable(dir / results::file::kCompareCsv, csv);
  util::writeFileAtomic(dir / results::file::kCompareMd, md);
  writeCompareManifest(dir, c);
  res.markdown = md;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace tras::engine
