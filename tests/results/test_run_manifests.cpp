// Every `tras` command that writes a run directory writes a valid manifest: the files it lists
// exist, every file it wrote is listed (reports and figures aside, nested runs by their own
// manifests), the inputs carry the SHA-256 of the files read and their copies hold those bytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "results/manifest.hpp"
#include "results/names.hpp"
#include "runtime/sha256.hpp"

namespace tras::results {
namespace {
namespace fs = std::filesystem;
const fs::path kSrc = TRAS_SOURCE_DIR;

int tras(const std::string& args, const fs::path& log) {
  const std::string cmd = "cd '" + kSrc.string() + "' && " + TRAS_BINARY + " " + args + " > '" +
                          log.string() + "' 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

fs::path outDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("tras-manifest-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  return d;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Checks `dir`'s manifest and those of its nested runs; returns the number of runs checked.
int checkRun(const fs::path& dir, const std::string& where) {
  SCOPED_TRACE(where + ": " + dir.string());
  const Manifest m = readManifest(dir);
  EXPECT_EQ(m.format, "tras-run/1");
  EXPECT_NE(m.tool_version.find("tras-workbench"), std::string::npos);
  for (const auto& f : m.files) EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  std::size_t found = 0;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::path rel = fs::relative(it->path(), dir);
    const std::string first = rel.begin()->string();
    if (first == file::kFigures || first == file::kReportMd || first == file::kReportHtml ||
        first == file::kManifest) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_directory() && hasManifest(it->path())) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    if (rel.filename().string().starts_with(".")) continue;  // the run lock, temporaries
    ++found;
    EXPECT_NE(std::find(m.files.begin(), m.files.end(), rel.generic_string()), m.files.end())
        << rel << " is not listed";
  }
  EXPECT_EQ(found, m.files.size());
  EXPECT_FALSE(m.inputs.empty());
  for (const auto& i : m.inputs) {
    const fs::path p = fs::path(i.path).is_absolute() ? fs::path(i.path) : kSrc / i.path;
    EXPECT_EQ(i.sha256, runtime::sha256_hex(slurp(p))) << i.path;
    if (!i.copy.empty()) EXPECT_EQ(runtime::sha256_hex(slurp(dir / i.copy)), i.sha256) << i.copy;
  }
  int n = 1;
  for (const auto& r : m.runs) n += checkRun(dir / r, where);
  return n;
}

TEST(RunManifests, SimulateOpenAndClosedLoopAndAnalyze) {
  const fs::path o = outDir("sim");
  ASSERT_EQ(tras("simulate scenarios/openloop_default.yaml --quiet --out " + (o / "open").string(),
                 o.string() + ".1.log"),
            0);
  EXPECT_EQ(readManifest(o / "open").kind, RunKind::SimulateOpenLoop);
  EXPECT_EQ(checkRun(o / "open", "open loop"), 1);
  ASSERT_EQ(tras("simulate scenarios/paper_step.yaml --controller "
                 "scenarios/controllers/dilqrc_paper.yaml --quiet --no-report --out " +
                     (o / "closed").string(),
                 o.string() + ".2.log"),
            0);
  const Manifest c = readManifest(o / "closed");
  EXPECT_EQ(c.kind, RunKind::SimulateClosedLoop);
  EXPECT_EQ(c.controller_kind, "dilqrc");
  std::vector<std::string> roles;
  for (const auto& i : c.inputs) roles.push_back(i.role);
  EXPECT_EQ(roles, (std::vector<std::string>{"scenario", "model", "controller", "design"}));
  checkRun(o / "closed", "closed loop");
  ASSERT_EQ(
      tras("analyze scenarios/designs/paper_table3.yaml --json --out " + (o / "analyze").string(),
           o.string() + ".3.log"),
      0);
  EXPECT_EQ(readManifest(o / "analyze").kind, RunKind::Analyze);
  checkRun(o / "analyze", "analyze");
}

TEST(RunManifests, IdentifyStaticFits) {
  const fs::path o = outDir("identify");
  ASSERT_EQ(
      tras("identify scenarios/identify/static_tables.yaml --quiet --no-report --out " + o.string(),
           o.string() + ".log"),
      0)
      << slurp(o.string() + ".log");
  const Manifest m = readManifest(o);
  EXPECT_EQ(m.kind, RunKind::Identify);
  EXPECT_NE(std::find(m.files.begin(), m.files.end(), "identification.json"), m.files.end());
  EXPECT_FALSE(fs::exists(o / "report.md"));  // the identification writes data, no Markdown
  checkRun(o, "identify");
}

TEST(RunManifests, TuneWithAssessmentAndCompare) {
  const fs::path o = outDir("tune");
  ASSERT_EQ(
      tras("tune scenarios/campaigns/paper.yaml --run r1 --quiet --no-report --out " + o.string(),
           o.string() + ".log"),
      0)
      << slurp(o.string() + ".log");
  const fs::path run = o / "paper" / "r1";
  const Manifest m = readManifest(run);
  EXPECT_EQ(m.kind, RunKind::Tune);
  EXPECT_EQ(m.campaign_copy, "paper.yaml");
  EXPECT_EQ(m.parts, std::vector<std::string>{"assessment"});
  EXPECT_EQ(m.inputs[0].role, "campaign");
  // best/, evaluation/ (3 scenarios x 3 controllers + 2 observer runs), the baseline campaign
  const int runs = checkRun(run, "tune");
  EXPECT_GE(runs, 1 + 1 + 11 + 1);
  const Manifest b = readManifest(run / "baselines" / "ccpidc_pso" / "run");
  EXPECT_EQ(b.kind, RunKind::Tune);
  EXPECT_EQ(readManifest(run / "evaluation" / "paper_step" / "dilqrc").controller_kind, "dilqrc");

  ASSERT_EQ(tras("compare scenarios/campaigns/paper_pso.yaml --tuner random --seeds 1 --budget 100 "
                 "--quiet --id c1 --out " +
                     o.string(),
                 o.string() + ".c.log"),
            0)
      << slurp(o.string() + ".c.log");
  const fs::path cmp = o / "paper_pso" / "c1";
  EXPECT_EQ(readManifest(cmp).kind, RunKind::Compare);
  EXPECT_GE(checkRun(cmp, "compare"), 2);
}

}  // namespace
}  // namespace tras::results
