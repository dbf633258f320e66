// Property test of resume (issue 18): a run killed at any journal line resumes to the
// uninterrupted run's result. For three tuners (pso, NLopt crs2 — stochastic, batches of one —
// and hybrid PSO + BOBYQA) an uninterrupted decoupled campaign is run once; then its journal is
// cut after k evaluation lines (k drawn with a fixed seed over the whole run, both phases), in
// half the cases followed by a torn prefix of line k + 1 (a kill mid-write), and the run is
// resumed in a fresh run folder. history.csv, best.json and the journal's evaluation lines must
// equal the uninterrupted run's byte for byte.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/campaign.hpp"
#include "results/names.hpp"
#include "step_fixture.hpp"
#include "util/file.hpp"

namespace fs = std::filesystem;
using namespace tras;

namespace {

fs::path tmpDir() {
  static const fs::path d =
      test::stepScenarioDir("tras_resume_property", {"step3", 3, "rk4", 0.6, 0.2, true});
  return d;
}

std::string campaignFile(const std::string& tuner, const std::string& options) {
  const fs::path p = tmpDir() / ("prop_" + tuner + ".yaml");
  std::ofstream(p) << "format: tras-campaign/1\nname: prop_" << tuner
                   << "\nscenarios:\n  - {file: step3.yaml, weight: 1}\n"
                      "controller: {base: "
                   << TRAS_SOURCE_DIR
                   << "/scenarios/controllers/dilqrc_paper.yaml}\nmode: decoupled\n"
                      "search:\n"
                      "  - {name: horizontal.Q11, lower: 50, upper: 5000, scale: log}\n"
                      "  - {name: horizontal.R, lower: 0.1, upper: 10, scale: log}\n"
                      "  - {name: vertical.Q11, lower: 500, upper: 50000, scale: log}\n"
                      "  - {name: vertical.R, lower: 0.02, upper: 2, scale: log}\n"
                      "objective: {metric: st_plus_ov, aggregate: sum}\n"
                      "tuner: {name: "
                   << tuner << ", options: {" << options
                   << "}}\nbudget: 16\nseed: 11\nthreads: 2\n";
  return p.string();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::size_t a = 0;
  for (std::size_t b = text.find('\n'); b != std::string::npos; a = b + 1, b = text.find('\n', a))
    v.push_back(text.substr(a, b - a + 1));
  return v;
}

std::string slurp(const fs::path& p) {
  return util::tryReadFile(p.string()).value_or("<missing>");
}

struct Rng {
  std::uint64_t s;
  std::size_t below(std::size_t n) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<std::size_t>((s >> 33) % n);
  }
};

void checkResumeAtRandomLines(const std::string& tuner, const std::string& options, int cuts) {
  const auto c = engine::loadCampaign(campaignFile(tuner, options));
  engine::RunOptions o;
  o.results_root = (tmpDir() / "results").string();
  o.run_id = "full";
  const auto full = engine::runCampaign(c, o);
  ASSERT_TRUE(full.completed);
  const fs::path fdir = full.run_dir;
  const std::string campaign_copy = fs::path(c.file).filename().string();
  const std::vector<std::string> journal = lines(slurp(fdir / results::file::kJournal));
  ASSERT_GT(journal.size(), 8u) << tuner;  // header + evaluations of both phases
  const std::size_t evals = journal.size() - 1;
  Rng r{0x5eed0000u + evals};
  std::string tried;
  for (int i = 0; i < cuts; ++i) {
    const std::size_t k = r.below(evals);  // evaluation lines kept (0: the header alone)
    const bool torn = i % 2 == 1;
    const std::string id = "cut" + std::to_string(i);
    const fs::path dir = fdir.parent_path() / id;
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(fdir / campaign_copy, dir / campaign_copy);
    std::string text;
    for (std::size_t l = 0; l <= k; ++l) text += journal[l];
    if (torn) text += journal[k + 1].substr(0, 1 + r.below(journal[k + 1].size() - 1));
    std::ofstream(dir / results::file::kJournal, std::ios::binary) << text;

    engine::RunOptions ro = o;
    ro.run_id = id;
    ro.resume = true;
    const auto resumed = engine::runCampaign(c, ro);
    const std::string what = tuner + " cut after " + std::to_string(k) + " of " +
                             std::to_string(evals) + " evaluations" + (torn ? " + torn line" : "");
    ASSERT_TRUE(resumed.completed) << what;
    tried += " " + std::to_string(k) + (torn ? "+torn" : "") + " (replayed " +
             std::to_string(resumed.replayed) + ")";
    EXPECT_LE(resumed.replayed, k) << what;
    EXPECT_EQ(resumed.replayed + resumed.evaluations, evals) << what;
    EXPECT_EQ(slurp(dir / results::file::kHistory), slurp(fdir / results::file::kHistory)) << what;
    EXPECT_EQ(slurp(dir / results::file::kBest), slurp(fdir / results::file::kBest)) << what;
    EXPECT_EQ(lines(slurp(dir / results::file::kJournal)), journal) << what;
  }
  std::printf("  %s: %zu evaluations; cut after%s\n", tuner.c_str(), evals, tried.c_str());
}

}  // namespace

TEST(ResumeProperty, PsoResumedAtRandomJournalLinesEqualsTheUninterruptedRun) {
  checkResumeAtRandomLines("pso", "swarm: 4", 6);
}

TEST(ResumeProperty, NloptCrs2ResumedAtRandomJournalLinesEqualsTheUninterruptedRun) {
  checkResumeAtRandomLines("crs2", "population: 6", 6);
}

TEST(ResumeProperty, HybridResumedAtRandomJournalLinesEqualsTheUninterruptedRun) {
  checkResumeAtRandomLines("hybrid", "pso.swarm: 4", 6);
}
