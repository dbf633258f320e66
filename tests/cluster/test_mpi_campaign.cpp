// `mpirun -n R tras tune` on loopback: the journal, best and history of 2 and 3 ranks are the
// bytes of one process; a worker killed (SIGKILL) under a batch stops the run with a non-zero
// exit, the journal holding whole batches only and the resume command printed; resuming with
// another number of ranks ends where one uninterrupted process ends; a worker that hangs (alive,
// silent) is timed out by rank 0 the same way; robust campaigns and
// `tras compare` distribute the same way. Skipped in a build without MPI.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;
const std::string kSrc = TRAS_SOURCE_DIR;

fs::path workDir() {
  static const fs::path p = [] {
    fs::path d = fs::temp_directory_path() / ("tras_mpi_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return p;
}

/// A tiny campaign: the paper's PSO on the 12 s step, swarm 6 × 4 iterations per plane;
/// `robust`: on 3 sampled models.
fs::path campaign(const std::string& name, bool robust = false) {
  const fs::path f = workDir() / (name + ".yaml");
  std::ofstream o(f);
  o << "format: tras-campaign/1\nname: " << name << "\nscenarios:\n  - {file: " << kSrc
    << "/scenarios/paper_step_tuning.yaml, weight: 1}\ncontroller:\n  base: " << kSrc
    << "/scenarios/controllers/dilqrc_paper.yaml\nmode: decoupled\nsearch:\n"
       "  - {name: horizontal.Q11, lower: 53.8933, upper: 5389.33, scale: log}\n"
       "  - {name: horizontal.R,   lower: 0.094,   upper: 9.4,     scale: log}\n"
       "  - {name: vertical.Q11,   lower: 609.730, upper: 60973.0, scale: log}\n"
       "  - {name: vertical.R,     lower: 0.016,   upper: 1.6,     scale: log}\n"
       "objective: {metric: st_plus_ov, aggregate: sum, failure_penalty: 1000}\n";
  if (robust)
    o << "uncertainty:\n  models: 3\n  seed: 11\n  aggregate: cvar\n  level: 0.75\n"
         "  parameters:\n    - {name: J_v, relative: 0.2}\n"
         "    - {name: delay_samples, range: [0, 2]}\n";
  o << "tuner:\n  name: pso\n  options: {swarm: 6, iterations: 4, w: 1, w_damp: 0.99, c1: 2, "
       "c2: 2, vclamp: 0.1}\nbudget: 24\nseed: 1\nthreads: 1\n";
  return f;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `prefix tras args` in the work folder; the exit status, output in `log`.
int run(const std::string& prefix, const std::string& args, const fs::path& log) {
  const std::string cmd = "cd '" + workDir().string() + "' && " + prefix + " " + TRAS_BINARY + " " +
                          args + " > '" + log.string() + "' 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

#ifdef TRAS_WITH_MPI
std::string mpirun(int ranks, const std::string& env = "") {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);  // CI runs as root
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  // The kill test: OpenMPI sends the other ranks SIGTERM, then SIGKILL after
  // odls_base_sigkill_timeout (1 s by default); rank 0 notices SIGTERM only between its own
  // slices, which on a loaded CI machine can take longer, so the grace is raised for the test
  // (docs/mpi.md says the same for users). mpirun waits the whole grace before it ends, so
  // 4 s, not more.
  std::string forward;  // every NAME=value of env exported to the ranks
  std::istringstream words(env);
  for (std::string w; words >> w;) forward += " -x " + w.substr(0, w.find('='));
  return env + " " + TRAS_MPIEXEC + " --oversubscribe -n " + std::to_string(ranks) +
         (env.empty() ? "" : " --mca odls_base_sigkill_timeout 4" + forward);
}
/// Whether this machine can launch a 2-rank job at all (`mpirun … -n 2 true`): a container
/// without the shared memory or network OpenMPI needs fails here, before any tras code runs —
/// that is the environment, not the workbench, so the tests skip with mpirun's own words.
const std::string& launchProblem() {
  static const std::string problem = [] {
    const fs::path log = workDir() / "probe.log";
    const std::string cmd = mpirun(2) + " true > '" + log.string() + "' 2>&1";
    const int st = std::system(cmd.c_str());
    return st == 0 ? std::string() : "mpirun cannot launch a 2-rank job here: " + slurp(log);
  }();
  return problem;
}
#define REQUIRE_MPI()                                            \
  if (!launchProblem().empty()) GTEST_SKIP() << launchProblem(); \
  (void)0
#else
std::string mpirun(int, const std::string& = "") {
  return "";
}
#define REQUIRE_MPI() GTEST_SKIP() << "built without MPI (TRAS_WITH_MPI off)"
#endif

/// Removes the work folder after the last test.
class Cleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(workDir()); }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);

const char* kRunFiles[] = {"journal.jsonl", "best.json", "history.csv", "best_controller.yaml"};

TEST(MpiCampaign, TwoAndThreeRanksWriteTheBytesOfOneProcess) {
  REQUIRE_MPI();
  const fs::path c = campaign("ranks");
  const fs::path log = workDir() / "ranks.log";
  const std::string common = "tune " + c.filename().string() + " --quiet --no-report ";
  ASSERT_EQ(run("", common + "--out one --run r --threads 2", log), 0) << slurp(log);
  for (int r : {2, 3}) {
    std::string out = "r";  // (GCC 12 warns on "r" + to_string: a false -Wrestrict)
    out += std::to_string(r);
    ASSERT_EQ(run(mpirun(r), common + "--out " + out + " --run r --threads 1", log), 0)
        << slurp(log);
    for (const char* f : kRunFiles)
      EXPECT_EQ(slurp(workDir() / out / "ranks" / "r" / f),
                slurp(workDir() / "one" / "ranks" / "r" / f))
          << r << " ranks, " << f;
  }
  // 1 + 2 phases × 24 evaluations
  std::istringstream j(slurp(workDir() / "r3" / "ranks" / "r" / "journal.jsonl"));
  std::size_t lines = 0;
  for (std::string l; std::getline(j, l);) ++lines;
  EXPECT_EQ(lines, 49u);
}

TEST(MpiCampaign, KilledWorkerStopsCleanlyAndResumesOnOtherRanks) {
  REQUIRE_MPI();
  const fs::path c = campaign("kill");
  const fs::path log = workDir() / "kill.log";
  const std::string common = "tune " + c.filename().string() + " --quiet --no-report --run k ";
  ASSERT_EQ(run("", common + "--out ref", log), 0) << slurp(log);
  // The last of 3 ranks kills itself when the third batch arrives.
  const int rc = run(mpirun(3, "TRAS_MPI_TEST_KILL_AFTER=2"), common + "--out cut", log);
  const std::string said = slurp(log);
  EXPECT_NE(rc, 0) << said;
  EXPECT_NE(said.find("the journal holds every complete batch; resume with"), std::string::npos)
      << said;
  EXPECT_NE(said.find("tras tune kill.yaml --out cut --run k --resume --no-report"),
            std::string::npos)
      << said;
  // Whole batches only: the header and two batches of 6.
  const std::string cut = slurp(workDir() / "cut" / "kill" / "k" / "journal.jsonl");
  const std::string ref = slurp(workDir() / "ref" / "kill" / "k" / "journal.jsonl");
  std::size_t lines = 0;
  for (char ch : cut) lines += ch == '\n';
  EXPECT_EQ(lines, 13u) << cut;
  EXPECT_EQ(ref.compare(0, cut.size(), cut), 0) << "the cut journal is a prefix of the full one";
  // Resume on 2 ranks, then the end is the uninterrupted run's.
  ASSERT_EQ(run(mpirun(2), common + "--out cut --resume --threads 1", log), 0) << slurp(log);
  for (const char* f : kRunFiles)
    EXPECT_EQ(slurp(workDir() / "cut" / "kill" / "k" / f),
              slurp(workDir() / "ref" / "kill" / "k" / f))
        << f;
}

TEST(MpiCampaign, HungWorkerIsTimedOutAndTheRunResumes) {
  REQUIRE_MPI();
  const fs::path c = campaign("hang");
  const fs::path log = workDir() / "hang.log";
  const std::string common = "tune " + c.filename().string() + " --quiet --no-report --run h ";
  ASSERT_EQ(run("", common + "--out ref", log), 0) << slurp(log);
  // The last of 3 ranks stops answering (alive) when the third batch arrives; rank 0 waits 3 s.
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = run(mpirun(3, "TRAS_MPI_TEST_HANG_AFTER=2 TRAS_MPI_REPLY_TIMEOUT=3"),
                     common + "--out cut", log);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string said = slurp(log);
  EXPECT_NE(rc, 0) << said;
  EXPECT_LT(took, 60.0) << "the job must end, not wait for the hung rank";
  EXPECT_NE(said.find("rank 2 sent no reply within 3 s"), std::string::npos) << said;
  EXPECT_NE(said.find("tras tune hang.yaml --out cut --run h --resume --no-report"),
            std::string::npos)
      << said;
  const std::string cut = slurp(workDir() / "cut" / "hang" / "h" / "journal.jsonl");
  std::size_t lines = 0;
  for (char ch : cut) lines += ch == '\n';
  EXPECT_EQ(lines, 13u) << cut;  // the header and two whole batches of 6
  ASSERT_EQ(run("", common + "--out cut --resume", log), 0) << slurp(log);
  for (const char* f : kRunFiles)
    EXPECT_EQ(slurp(workDir() / "cut" / "hang" / "h" / f),
              slurp(workDir() / "ref" / "hang" / "h" / f))
        << f;
}

TEST(MpiCampaign, RobustCampaignAndCompareDistributeTheSameWay) {
  REQUIRE_MPI();
  const fs::path c = campaign("robust", /*robust=*/true);
  const fs::path log = workDir() / "robust.log";
  const std::string common = "tune " + c.filename().string() + " --quiet --no-report --run r ";
  ASSERT_EQ(run("", common + "--out one", log), 0) << slurp(log);
  ASSERT_EQ(run(mpirun(3), common + "--out three", log), 0) << slurp(log);
  for (const char* f : {"journal.jsonl", "best.json", "robust.json", "robust.csv"}) {
    EXPECT_FALSE(slurp(workDir() / "one" / "robust" / "r" / f).empty()) << f;
    EXPECT_EQ(slurp(workDir() / "three" / "robust" / "r" / f),
              slurp(workDir() / "one" / "robust" / "r" / f))
        << f;
  }
  const std::string cmp = "compare " + campaign("cmp").filename().string() +
                          " --tuner pso --tuner random --seeds 2 --budget 12 --quiet --id k ";
  ASSERT_EQ(run("", cmp + "--out cmp1", log), 0) << slurp(log);
  ASSERT_EQ(run(mpirun(2), cmp + "--out cmp2", log), 0) << slurp(log);
  EXPECT_EQ(slurp(workDir() / "cmp2" / "cmp" / "k" / "table.csv"),
            slurp(workDir() / "cmp1" / "cmp" / "k" / "table.csv"));
  EXPECT_FALSE(slurp(workDir() / "cmp1" / "cmp" / "k" / "table.csv").empty());
}

}  // namespace
