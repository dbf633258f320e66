// The `tras` command end to end: exit codes (0 ok, 2 bad input), outputs on disk.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "util/file.hpp"

namespace fs = std::filesystem;

namespace {
int run(const std::string& args) {
  const std::string cmd = std::string(TRAS_BINARY) + " " + args + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
const std::string kSrc = TRAS_SOURCE_DIR;

// Runs `tras args`; returns the exit code and puts stderr into `err`.
int runErr(const std::string& args, std::string& err) {
  const fs::path log = fs::temp_directory_path() / ("tras_cli_err_" + std::to_string(getpid()));
  const std::string cmd =
      std::string(TRAS_BINARY) + " " + args + " > /dev/null 2> '" + log.string() + "'";
  const int st = std::system(cmd.c_str());
  std::ifstream f(log);
  std::stringstream ss;
  ss << f.rdbuf();
  err = ss.str();
  fs::remove(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string slurp(const fs::path& p) {
  return tras::util::tryReadFile(p.string()).value_or("");
}

// A temp dir with a 10 s step scenario and a tiny decoupled PSO campaign (swarm 8 x 3
// iterations per plane) using `tuner`; returns the campaign file.
fs::path tinyCampaign(const std::string& tuner) {
  const fs::path d = fs::temp_directory_path() / ("tras_cli_tune_" + std::to_string(getpid()));
  fs::create_directories(d);
  std::ofstream(d / "step10.yaml")
      << "format: tras-scenario/1\nname: step10\n"
         "plant: {model: "
      << kSrc
      << "/scenarios/models/inteco.yaml, integrator: dp5, substeps: 1}\n"
         "Ts: 0.01\nduration: 10\n"
         "initial_state: {alpha_h: 0, alpha_v: 0}\n"
         "reference:\n"
         "  horizontal: {type: step, time: 0, initial: 0, final: 0.8}\n"
         "  vertical: {type: step, time: 0, initial: 0, final: 0.3}\n"
         "quantisation: {encoder_counts_per_turn: 4096}\n"
         "actuator: {u_h: [-1, 1], u_v: [-1, 1]}\n"
         "failure: {at_end_stop: true, max_rotor_rpm: 12000}\n"
         "metrics: {settling_band: 0.05, settling: reference}\n";
  const fs::path file = d / ("tiny_" + tuner + ".yaml");
  std::ofstream(file) << "format: tras-campaign/1\nname: tiny_" << tuner
                      << "\nscenarios:\n  - {file: step10.yaml, weight: 1}\n"
                         "controller: {base: "
                      << kSrc
                      << "/scenarios/controllers/dilqrc_paper.yaml}\n"
                         "mode: decoupled\n"
                         "search:\n"
                         "  - {name: horizontal.Q11, lower: 50, upper: 5000, scale: log}\n"
                         "  - {name: horizontal.R, lower: 0.1, upper: 10, scale: log}\n"
                         "  - {name: vertical.Q11, lower: 500, upper: 50000, scale: log}\n"
                         "  - {name: vertical.R, lower: 0.02, upper: 2, scale: log}\n"
                         "objective: {metric: st_plus_ov, aggregate: sum}\n"
                         "tuner: {name: "
                      << tuner
                      << ", options: {swarm: 8, iterations: 3}}\n"
                         "budget: 24\nseed: 7\nthreads: 2\n";
  return file;
}
}  // namespace

TEST(Cli, HelpSucceeds) {
  EXPECT_EQ(run("--help"), 0);
  EXPECT_EQ(run("simulate --help"), 0);
  EXPECT_EQ(run("tune --help"), 0);
}

TEST(Cli, UnknownSubcommandIsBadInput) {
  EXPECT_EQ(run("fly"), 2);
}

TEST(Cli, MissingFileIsBadInput) {
  EXPECT_EQ(run("model show /nonexistent.yaml"), 2);
}

TEST(Cli, ModelShowAndLinearize) {
  EXPECT_EQ(run("model show " + kSrc + "/scenarios/models/inteco.yaml"), 0);
  EXPECT_EQ(run("linearize " + kSrc + "/scenarios/models/paper.yaml --json"), 0);
  EXPECT_EQ(run("linearize eq11"), 0);
  // An unreachable trim point is a bad request, not a crash.
  EXPECT_EQ(run("linearize " + kSrc + "/scenarios/models/paper.yaml --at 0,3"), 2);
}

TEST(Cli, SimulateWritesTracesAndSummary) {
  const fs::path out = fs::temp_directory_path() / "tras_cli_sim";
  fs::remove_all(out);
  ASSERT_EQ(
      run("simulate " + kSrc + "/scenarios/openloop_default.yaml --quiet --out " + out.string()),
      0);
  std::ifstream f(out / "traces.csv");
  std::string line;
  int rows = 0;
  std::getline(f, line);
  EXPECT_EQ(line.rfind("t,u_h,u_v,alpha_h,alpha_v,w_h_rpm,w_v_rpm", 0), 0u);
  while (std::getline(f, line)) ++rows;
  EXPECT_EQ(rows, 3001);  // 30 s at 10 ms, both ends
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "inputs" / "openloop_default.yaml"));
  EXPECT_TRUE(fs::exists(out / "inputs" / "inteco.yaml"));
}

TEST(Cli, ClosedLoopWithoutControllerIsBadInput) {
  EXPECT_EQ(run("simulate " + kSrc + "/scenarios/paper_step.yaml --quiet --out " +
                (fs::temp_directory_path() / "tras_cli_noctl").string()),
            2);
}

TEST(Cli, ControllerSampleTimeMismatchIsBadInput) {
  const fs::path ctl = fs::temp_directory_path() / "tras_cli_ts002.yaml";
  std::ofstream(ctl)
      << "format: tras-controller/1\nname: ts002\ncontroller: ccpidc\nTs: 0.02\n"
         "pid:\n  h_to_uh: {kp: 1, ki: 0, kd: 0}\n  v_to_uv: {kp: 1, ki: 0, kd: 0}\n";
  EXPECT_EQ(run("simulate " + kSrc + "/scenarios/paper_step.yaml --controller " + ctl.string() +
                " --quiet --out " + (fs::temp_directory_path() / "tras_cli_ts002").string()),
            2);
}

TEST(Cli, OpenLoopWithControllerIsBadInput) {
  EXPECT_EQ(run("simulate " + kSrc + "/scenarios/openloop_default.yaml --controller " + kSrc +
                "/scenarios/controllers/dilqrc_paper.yaml --quiet --out " +
                (fs::temp_directory_path() / "tras_cli_olctl").string()),
            2);
}

TEST(Cli, SimulateClosedLoopWritesTracesMetricsInputs) {
  const fs::path out = fs::temp_directory_path() / "tras_cli_closed";
  fs::remove_all(out);
  ASSERT_EQ(run("simulate " + kSrc + "/scenarios/paper_step.yaml --controller " + kSrc +
                "/scenarios/controllers/dilqrc_paper.yaml --quiet --out " + out.string()),
            0);
  std::ifstream f(out / "traces.csv");
  std::string line;
  int rows = 0;
  std::getline(f, line);
  EXPECT_EQ(line.rfind("t,r_h,r_v,alpha_h,alpha_v", 0), 0u) << line;
  while (std::getline(f, line)) ++rows;
  EXPECT_EQ(rows, 3001);  // 30 s at 10 ms, both ends
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_TRUE(fs::exists(out / "metrics.csv"));
  for (const char* in :
       {"paper_step.yaml", "inteco.yaml", "dilqrc_paper.yaml", "paper_table3.yaml"})
    EXPECT_TRUE(fs::exists(out / "inputs" / in)) << in;
}

TEST(Cli, TuneWritesRunRefusesExistingRunAndResumes) {
  const fs::path campaign = tinyCampaign("pso");
  const fs::path out = campaign.parent_path() / "results";
  fs::remove_all(out);
  const std::string base = "tune " + campaign.string() + " --quiet --out " + out.string();
  ASSERT_EQ(run(base + " --run t1"), 0);
  const fs::path dir = out / "tiny_pso" / "t1";
  for (const char* f :
       {"tiny_pso.yaml", "journal.jsonl", "history.csv", "best.json", "best_controller.yaml"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string best = slurp(dir / "best.json");
  EXPECT_NE(best.find("\"phases\""), std::string::npos);

  EXPECT_EQ(run(base + " --run t1"), 2);  // the run exists
  EXPECT_EQ(slurp(dir / "best.json"), best);

  EXPECT_EQ(run(base + " --run t1 --resume"), 0);  // everything replayed
  EXPECT_EQ(slurp(dir / "best.json"), best);

  EXPECT_EQ(run(base + " --run nosuchrun --resume"), 2);  // no journal
}

// Runs without --run are named by the time stamp (local YYYYmmdd-HHMMSS). With an earlier run
// already holding the stamp of this second and the next few, a run without --run must still
// start (as <stamp>-2), not stop with "a run with this id exists".
TEST(Cli, TuneWithoutRunIdNeverCollides) {
  const fs::path campaign = tinyCampaign("pso");
  const fs::path out = campaign.parent_path() / "results_stamped";
  fs::remove_all(out);
  const fs::path runs = out / "tiny_pso";
  const std::time_t now = std::time(nullptr);
  for (int dt = 0; dt < 4; ++dt) {  // the seconds the runs below can start in
    const std::time_t t = now + dt;
    std::tm tm{};
    localtime_r(&t, &tm);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
    fs::create_directories(runs / stamp);
    std::ofstream(runs / stamp / "journal.jsonl") << "{}\n";  // an earlier run's journal
  }
  const std::string base =
      "tune " + campaign.string() + " --quiet --no-report --out " + out.string();
  for (int i = 0; i < 2; ++i) ASSERT_EQ(run(base), 0) << "run " << i;
  std::size_t fresh = 0;
  for (const auto& e : fs::directory_iterator(runs)) {
    const std::string name = e.path().filename().string();
    if (name.find('-', 9) == std::string::npos) continue;     // one of the four stamps
    EXPECT_EQ(name.substr(name.size() - 2, 1), "-") << name;  // <stamp>-2 or <stamp>-3
    EXPECT_TRUE(fs::exists(e.path() / "journal.jsonl")) << name;
    ++fresh;
  }
  EXPECT_EQ(fresh, 2u);
}

// A run id or export name that could leave --out is refused before anything is written (exit 2,
// the message names the option); plain names with dots are fine.
TEST(Cli, RunIdAndExportNameStayInsideOut) {
  const fs::path campaign = tinyCampaign("pso");
  const fs::path root = campaign.parent_path() / "escape";
  fs::remove_all(root);
  const fs::path out = root / "a" / "b";
  struct Case {
    std::string args;
    int code;
    std::string fragment;
  };
  const std::string tune = "tune " + campaign.string() + " --quiet --out " + out.string();
  const std::string exp = "export " + kSrc + "/scenarios/controllers/dilqrc_paper.yaml --out " +
                          out.string() + " --format json";
  const Case cases[] = {
      {tune + " --run ../../x", 2, "--run: expected a plain name"},
      {tune + " --run ..", 2, "--run: expected a plain name"},
      {tune + " --run a/b", 2, "got 'a/b'"},
      {tune + " --run /tmp/x", 2, "--run"},
      {tune + " --run 'a\\b'", 2, "--run"},
      {exp + " --name ../../x", 2, "--name: expected a plain name"},
      {exp + " --name sub/x", 2, "got 'sub/x'"},
      {exp + " --name ..", 2, "--name"},
      {exp + " --name /tmp/x", 2, "--name"},
  };
  for (const Case& c : cases) {
    std::string err;
    EXPECT_EQ(runErr(c.args, err), c.code) << c.args;
    EXPECT_NE(err.find(c.fragment), std::string::npos) << c.args << "\n" << err;
  }
  EXPECT_FALSE(fs::exists(root)) << "nothing may be written";
  std::string err;
  EXPECT_EQ(runErr(exp + " --name g.v1", err), 0) << err;
  EXPECT_TRUE(fs::exists(out / "g.v1.json"));
}

TEST(Cli, TuneUnknownTunerIsBadInput) {
  const fs::path campaign = tinyCampaign("no_such_tuner");
  const fs::path out = campaign.parent_path() / "results";
  EXPECT_EQ(run("tune " + campaign.string() + " --quiet --out " + out.string() + " --run t1"), 2);
  EXPECT_FALSE(fs::exists(out / "tiny_no_such_tuner" / "t1"));
}

TEST(Cli, TuneMissingCampaignIsBadInput) {
  EXPECT_EQ(run("tune /nonexistent_campaign.yaml --quiet"), 2);
}

// The deployment path end to end: tune → export all four formats → verify accepts them and
// refuses tampered copies; the safety thresholds refuse (exit 2) unless --force; the report is
// written at the end of `tune` unless --no-report, with the campaign dashboard.
TEST(Cli, TuneExportVerifyRoundTrip) {
  const fs::path campaign = tinyCampaign("pso");
  const fs::path out = campaign.parent_path() / "results_export";
  fs::remove_all(out);
  ASSERT_EQ(run("tune " + campaign.string() + " --quiet --out " + out.string() + " --run e1"), 0);
  const fs::path run_dir = out / "tiny_pso" / "e1";
  EXPECT_TRUE(fs::exists(run_dir / "report.md"));
  EXPECT_TRUE(fs::exists(run_dir / "report.html"));
  ASSERT_EQ(
      run("tune " + campaign.string() + " --quiet --no-report --out " + out.string() + " --run e2"),
      0);
  EXPECT_FALSE(fs::exists(out / "tiny_pso" / "e2" / "report.html"));
  // the campaign dashboard: beside the report, and alone with `report --dashboard` (only tune
  // runs: another run's folder is bad input)
  EXPECT_TRUE(fs::exists(run_dir / "dashboard.html"));
  EXPECT_FALSE(fs::exists(out / "tiny_pso" / "e2" / "dashboard.html"));
  ASSERT_EQ(run("report " + (out / "tiny_pso" / "e2").string() + " --dashboard --quiet"), 0);
  EXPECT_TRUE(fs::exists(out / "tiny_pso" / "e2" / "dashboard.html"));
  EXPECT_FALSE(fs::exists(out / "tiny_pso" / "e2" / "report.html"));
  EXPECT_EQ(run("report " + (run_dir / "best" / "step10").string() + " --dashboard --quiet"), 2);

  const fs::path gains = out / "gains";
  ASSERT_EQ(
      run("export " + run_dir.string() + " --format json,mat,m,h --name g --out " + gains.string()),
      0);
  EXPECT_TRUE(fs::exists(gains / "g.README.md"));  // bring-up notes next to the files
  for (const char* ext : {".json", ".mat", ".m", ".h"}) {
    ASSERT_TRUE(fs::exists(gains / (std::string("g") + ext))) << ext;
    EXPECT_EQ(run("verify " + (gains / (std::string("g") + ext)).string()), 0) << ext;
  }
  // A tampered copy of the JSON (one digit of the sample time) and of the .m script.
  std::string json = slurp(gains / "g.json");
  const auto ts = json.find("0.01");
  ASSERT_NE(ts, std::string::npos);
  json.replace(ts, 4, "0.02");
  fs::create_directories(out / "tampered");
  std::ofstream(out / "tampered" / "g.json") << json;
  EXPECT_EQ(run("verify " + (out / "tampered" / "g.json").string()), 2);
  std::string m = slurp(gains / "g.m");
  const auto k = m.find("K_h = ");
  ASSERT_NE(k, std::string::npos);
  const auto digit = m.find_first_of("123456789", k + 6);
  m[digit] = m[digit] == '9' ? '8' : static_cast<char>(m[digit] + 1);
  std::ofstream(out / "tampered" / "g.m") << m;
  EXPECT_EQ(run("verify " + (out / "tampered" / "g.m").string()), 2);

  // Margins below an (unreachable) threshold: refused, unless forced.
  EXPECT_EQ(run("export " + run_dir.string() + " --min-pm 89 --format json --name s --out " +
                gains.string()),
            2);
  EXPECT_FALSE(fs::exists(gains / "s.json"));
  EXPECT_EQ(run("export " + run_dir.string() +
                " --min-pm 89 --force --format json --name s --out " + gains.string()),
            0);
  EXPECT_NE(slurp(gains / "s.json").find("\"forced\""), std::string::npos);
}

TEST(Cli, CompareBadTunerSpecIsBadInput) {
  const fs::path campaign = tinyCampaign("pso");
  const fs::path out = campaign.parent_path() / "results_compare";
  EXPECT_EQ(run("compare " + campaign.string() + " --quiet --out " + out.string() +
                " --tuner \"pso swarm\""),
            2);
  EXPECT_EQ(run("compare " + campaign.string() + " --quiet --out " + out.string() +
                " --tuner no_such_tuner"),
            2);
  EXPECT_EQ(run("compare " + campaign.string() + " --quiet --seeds 2 --out " + out.string() +
                " --id ok --tuner lhs"),
            0);
  EXPECT_TRUE(fs::exists(out / "tiny_pso" / "ok" / "table.md"));
}

namespace {
// Runs `tras args` with every file limited to `limit_kb` kB (RLIMIT_FSIZE; SIGXFSZ ignored, so
// a write past it fails with EFBIG as a full disk fails with ENOSPC); stdout+stderr in `out`.
int runFileLimited(const std::string& args, int limit_kb, std::string& out) {
  const fs::path log = fs::temp_directory_path() / ("tras_cli_full_" + std::to_string(getpid()));
  // The output goes through a pipe to a `cat` outside the limit (a file opened by the limited
  // shell could not hold it either).
  const std::string cmd = "bash -c '(trap \"\" XFSZ; ulimit -f " + std::to_string(limit_kb) +
                          "; exec " + TRAS_BINARY + " " + args + ") 2>&1 | cat > " + log.string() +
                          "; exit ${PIPESTATUS[0]}'";
  const int st = std::system(cmd.c_str());
  out = slurp(log);
  fs::remove(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
// A closed-loop scenario file in a temp dir: the 10 s step of tinyCampaign with `reference` (the
// two plane lines), `initial` and `extra` lines; returns its path.
fs::path stepScenario(const std::string& name, const std::string& reference,
                      const std::string& initial = "{alpha_h: 0, alpha_v: 0}",
                      const std::string& extra = "") {
  const fs::path d = fs::temp_directory_path() / ("tras_cli_rough_" + std::to_string(getpid()));
  fs::create_directories(d);
  const fs::path f = d / (name + ".yaml");
  std::ofstream(f) << "format: tras-scenario/1\nname: " << name << "\nplant: {model: " << kSrc
                   << "/scenarios/models/inteco.yaml, integrator: dp5, substeps: 1}\n"
                      "Ts: 0.01\nduration: 10\ninitial_state: "
                   << initial << "\nreference:\n"
                   << reference << extra;
  return f;
}
const std::string kSteps =
    "  horizontal: {type: step, time: 0, initial: 0, final: 0.8}\n"
    "  vertical: {type: step, time: 0, initial: 0, final: 0.3}\n";
struct Rough {
  std::string args;
  int code;
  std::vector<std::string> fragments;
};
void expectAll(const std::vector<Rough>& cases) {
  for (const Rough& c : cases) {
    std::string err;
    EXPECT_EQ(runErr(c.args, err), c.code) << c.args << "\n" << err;
    for (const auto& f : c.fragments)
      EXPECT_NE(err.find(f), std::string::npos) << c.args << "\nwanted: " << f << "\ngot: " << err;
  }
}
}  // namespace

// A reference or initial angle beyond the model's end stops is refused when the scenario loads
// (exit 2), with a hint when the number reads as degrees; one within the stops runs.
TEST(Cli, ReferencesBeyondEndStopsAreRefusedAtLoad) {
  const std::string ctl = " --controller " + kSrc + "/scenarios/controllers/dilqrc_paper.yaml";
  const fs::path deg = stepScenario("deg",
                                    "  horizontal: {type: step, time: 0, initial: 0, final: 45}\n"
                                    "  vertical: {type: step, time: 0, initial: 0, final: 0.3}\n");
  const fs::path pitch =
      stepScenario("pitch",
                   "  horizontal: {type: constant, value: 0}\n"
                   "  vertical: {type: sine, amplitude: 2, frequency_hz: 0.1}\n");
  const fs::path init = stepScenario("init", kSteps, "{alpha_h: 0, alpha_v: 30}");
  expectAll({
      {"simulate " + deg.string() + ctl + " --quiet --no-report --out /tmp/tras_x_deg",
       2,
       {"reference.horizontal", "end stops (-6, 6) rad", "got 45", "degrees? 45 deg = 0.7854 rad"}},
      {"simulate " + pitch.string() + ctl + " --quiet --no-report --out /tmp/tras_x_pitch",
       2,
       {"reference.vertical", "pitch end stops", "at t = "}},
      {"simulate " + init.string() + ctl + " --quiet --no-report --out /tmp/tras_x_init",
       2,
       {"initial_state.alpha_v", "got 30", "degrees? 30 deg"}},
  });
  EXPECT_FALSE(fs::exists("/tmp/tras_x_deg"));
}

// A simulated run that fails (here the hand-tuned CCPIDC's 51 % pitch overshoot from a 1.2 rad
// step reaches the pitch stop) writes its files and exits 4; a run that works exits 0.
TEST(Cli, FailedRunExitsFour) {
  const fs::path sc = stepScenario("tostop",
                                   "  horizontal: {type: constant, value: 0}\n"
                                   "  vertical: {type: step, time: 0, initial: 0, final: 1.2}\n",
                                   "{alpha_h: 0, alpha_v: 0}", "failure: {at_end_stop: true}\n");
  const fs::path out = sc.parent_path() / "tostop_run";
  fs::remove_all(out);
  std::string err;
  const std::string args = "simulate " + sc.string() + " --controller " + kSrc +
                           "/scenarios/controllers/ccpidc_manual.yaml --no-report --out " +
                           out.string();
  const std::string cmd = std::string(TRAS_BINARY) + " " + args + " --force 2>&1";
  EXPECT_EQ(runErr(args + " --quiet", err), 4) << err;
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_NE(slurp(out / "metrics.json").find("\"failed\": true"), std::string::npos);
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) text += buf;
  EXPECT_EQ(WEXITSTATUS(pclose(p)), 4);
  EXPECT_NE(text.find("RUN FAILED"), std::string::npos) << text;
  const fs::path ok = stepScenario("fine", kSteps);
  EXPECT_EQ(run("simulate " + ok.string() + " --controller " + kSrc +
                "/scenarios/controllers/dilqrc_paper.yaml --quiet --no-report --out " +
                (sc.parent_path() / "fine_run").string()),
            0);
}

// A loader given another kind of tras file says which kind it is and which was expected.
TEST(Cli, WrongKindOfFileNamesBothFormats) {
  const std::string m = kSrc + "/scenarios/models/inteco.yaml";
  const std::string s = kSrc + "/scenarios/paper_step.yaml";
  expectAll({
      {"tune " + m + " --quiet",
       2,
       {"expected 'tras-campaign/1' (a tuning campaign file)",
        "this is a plant model file ('tras-model/1')"}},
      {"simulate " + m + " --quiet", 2, {"expected 'tras-scenario/1'", "a plant model file"}},
      {"analyze " + s, 2, {"expected 'tras-design/1'", "this is a scenario file"}},
      {"simulate " + s + " --controller " + m + " --quiet --no-report --out /tmp/tras_x_k",
       2,
       {"expected 'tras-controller/1'", "this is a plant model file"}},
      {"model show " + s, 2, {"expected 'tras-model/1'", "this is a scenario file"}},
  });
}

// Command-line slips: a mistyped subcommand names the nearest one, --threads -1 says what is
// allowed (no 300-digit bound), an unknown tuner on compare is blamed on --tuner once.
TEST(Cli, CommandLineSlipsAreExplained) {
  const fs::path campaign = tinyCampaign("pso");
  const std::string out = " --out " + (campaign.parent_path() / "slips").string();
  expectAll({
      {"simulte x.yaml", 2, {"simulte", "did you mean 'simulate'"}},
      {"tunee x.yaml", 2, {"did you mean 'tune'"}},
      {"tune " + campaign.string() + " --threads -1 --quiet" + out,
       2,
       {"--threads", "0 (all cores) or a positive count"}},
      {"compare " + campaign.string() + " --threads -1 --quiet" + out,
       2,
       {"--threads", "0 (all cores) or a positive count"}},
      {"compare " + campaign.string() + " --tuner optuna --quiet" + out, 2, {"--tuner", "optuna"}},
  });
  std::string err;
  runErr("tune " + campaign.string() + " --threads -1 --quiet" + out, err);
  EXPECT_LT(err.size(), 300u) << err;
  runErr("compare " + campaign.string() + " --tuner optuna --quiet" + out, err);
  EXPECT_EQ(err.find(campaign.string()), std::string::npos) << "not the campaign's fault: " << err;
  const auto first = err.find("optuna");
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(err.find("unknown tuner", err.find("unknown tuner") + 1), std::string::npos)
      << "said once: " << err;
}

// quantisation: {encoder_counts_per_turn: 0} means none (what the scenario files' comment says);
// a negative count is refused.
TEST(Cli, ZeroEncoderCountsMeanNoQuantisation) {
  const std::string ctl = " --controller " + kSrc + "/scenarios/controllers/dilqrc_paper.yaml";
  const fs::path zero = stepScenario("q0", kSteps, "{alpha_h: 0, alpha_v: 0}",
                                     "quantisation: {encoder_counts_per_turn: 0}\n");
  const fs::path neg = stepScenario("qneg", kSteps, "{alpha_h: 0, alpha_v: 0}",
                                    "quantisation: {encoder_counts_per_turn: -4}\n");
  const fs::path none = stepScenario("qnone", kSteps);
  const fs::path d = zero.parent_path();
  std::string err;
  ASSERT_EQ(runErr("simulate " + zero.string() + ctl + " --quiet --no-report --out " +
                       (d / "q0_run").string(),
                   err),
            0)
      << err;
  ASSERT_EQ(run("simulate " + none.string() + ctl + " --quiet --no-report --out " +
                (d / "qnone_run").string()),
            0);
  // Same traces as without a quantisation section (names aside).
  EXPECT_EQ(slurp(d / "q0_run" / "traces.csv"), slurp(d / "qnone_run" / "traces.csv"));
  expectAll({{"simulate " + neg.string() + ctl + " --quiet --no-report --out /tmp/tras_x_q",
              2,
              {"encoder_counts_per_turn", "or 0 for none"}}});
}

// tras compare: a checkpoint before a tuner's first batch (here 10 % of 24 evaluations = 2, the
// swarm is 8) is "–" with the reason under the table, never "inf [inf, inf]".
TEST(Cli, CompareShowsUnfinishedCheckpointsAsDash) {
  const fs::path campaign = tinyCampaign("pso");
  const fs::path out = campaign.parent_path() / "results_compare_dash";
  fs::remove_all(out);
  ASSERT_EQ(run("compare " + campaign.string() + " --quiet --seeds 1 --out " + out.string() +
                " --id d --tuner pso"),
            0);
  const std::string md = slurp(out / "tiny_pso" / "d" / "table.md");
  EXPECT_EQ(md.find("inf"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find(" – |"), std::string::npos) << md;
  EXPECT_NE(md.find("had finished its first batch"), std::string::npos) << md;
}

namespace {
// stdout of `tras args` and the exit code.
int runOut(const std::string& args, std::string& out) {
  FILE* p = popen((std::string(TRAS_BINARY) + " " + args + " 2>/dev/null").c_str(), "r");
  if (!p) return -1;
  out.clear();
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
}  // namespace

// A full disk: every command that writes fails with exit 3 naming the file, prints no "wrote",
// and leaves no truncated file under a final name (export wrote four 0-byte files before).
TEST(Cli, AFullDiskIsExit3AndLeavesNoTruncatedFiles) {
  const fs::path out =
      fs::temp_directory_path() / ("tras_cli_full_out_" + std::to_string(getpid()));
  fs::remove_all(out);
  std::string log;
  EXPECT_EQ(runFileLimited("export " + kSrc + "/scenarios/controllers/dilqrc_paper.yaml --out " +
                               out.string() + " --format json,mat,m,h --name g",
                           0, log),
            3)
      << log;
  EXPECT_EQ(log.find("wrote"), std::string::npos) << log;
  EXPECT_NE(log.find("cannot write the file"), std::string::npos) << log;
  for (const char* ext : {".json", ".mat", ".m", ".h"})
    EXPECT_FALSE(fs::exists(out / (std::string("g") + ext))) << ext;
  // The .mat writer (matio) under a limit it meets part-way: refused, not a short file.
  EXPECT_EQ(runFileLimited("export " + kSrc + "/scenarios/controllers/dilqrc_paper.yaml --out " +
                               out.string() + " --format mat --name g",
                           1, log),
            3)
      << log;
  EXPECT_FALSE(fs::exists(out / "g.mat"));
  // simulate: traces of 3001 rows do not fit in 1 kB.
  const fs::path sim = out / "sim";
  EXPECT_EQ(runFileLimited("simulate " + kSrc + "/scenarios/openloop_default.yaml --quiet --out " +
                               sim.string(),
                           1, log),
            3)
      << log;
  EXPECT_NE(log.find("traces.csv: cannot write the file"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(sim / "traces.csv"));
  EXPECT_FALSE(fs::exists(sim / "manifest.json"));
  fs::remove_all(out);
}

// A folder is one run: a second simulate into it is refused unless --force, which replaces the
// earlier run completely (an open-loop run over a closed-loop one keeps no metrics or report).
TEST(Cli, SimulateNeverMixesRuns) {
  const fs::path out = fs::temp_directory_path() / ("tras_cli_mix_" + std::to_string(getpid()));
  fs::remove_all(out);
  const std::string closed = "simulate " + kSrc + "/scenarios/paper_step.yaml --controller " +
                             kSrc + "/scenarios/controllers/dilqrc_paper.yaml --quiet --out " +
                             out.string();
  const std::string open = "simulate " + kSrc +
                           "/scenarios/openloop_default.yaml --quiet --no-report --out " +
                           out.string();
  ASSERT_EQ(run(closed), 0);
  ASSERT_TRUE(fs::exists(out / "metrics.json"));
  std::string err;
  EXPECT_EQ(runErr(open, err), 2);
  EXPECT_NE(err.find("holds a simulate-closed-loop run ('paper-step'"), std::string::npos) << err;
  EXPECT_NE(err.find("pass --force"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(out / "metrics.json"));  // untouched
  ASSERT_EQ(run(open + " --force"), 0);
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  for (const char* stale : {"metrics.json", "metrics.csv", "report.html", "report.md"})
    EXPECT_FALSE(fs::exists(out / stale)) << stale;
  for (const auto& e : fs::directory_iterator(out / "inputs"))
    EXPECT_TRUE(e.path().filename() == "openloop_default.yaml" ||
                e.path().filename() == "inteco.yaml")
        << e.path();
  const std::string manifest = slurp(out / "manifest.json");
  EXPECT_NE(manifest.find("simulate-open-loop"), std::string::npos);
  EXPECT_EQ(manifest.find(".tras.lock"), std::string::npos);  // the lock is not a run file
  fs::remove_all(out);
}

// Two tunes of one run id started together: exactly one runs, the other is refused (exit 2:
// the run is in use, or exists); a concurrent resume is refused while the run is locked.
TEST(Cli, ConcurrentTunesOfOneRunIdRunOnce) {
  const fs::path campaign = tinyCampaign("pso");
  const fs::path out = campaign.parent_path() / "results_race";
  fs::remove_all(out);
  const std::string base = std::string(TRAS_BINARY) + " tune " + campaign.string() +
                           " --quiet --no-report --out " + out.string() + " --run same";
  const fs::path e1 = out.parent_path() / "race1.err", e2 = out.parent_path() / "race2.err";
  const std::string both = "(" + base + " 2> " + e1.string() + "; echo $? > " + e1.string() +
                           ".rc) & (" + base + " 2> " + e2.string() + "; echo $? > " + e2.string() +
                           ".rc) & wait";
  ASSERT_EQ(std::system(("bash -c '" + both + "'").c_str()), 0);
  const int rc1 = std::stoi(slurp(e1.string() + ".rc")),
            rc2 = std::stoi(slurp(e2.string() + ".rc"));
  EXPECT_EQ(std::min(rc1, rc2), 0) << slurp(e1) << slurp(e2);
  EXPECT_EQ(std::max(rc1, rc2), 2) << slurp(e1) << slurp(e2);
  const std::string loser = rc1 == 2 ? slurp(e1) : slurp(e2);
  EXPECT_TRUE(loser.find("in use by another tras process") != std::string::npos ||
              loser.find("a run with this id exists") != std::string::npos)
      << loser;
  // The journal is one run's: a header and 2 x 24 evaluations (two planes), each line once.
  const std::string journal = slurp(out / "tiny_pso" / "same" / "journal.jsonl");
  EXPECT_EQ(std::count(journal.begin(), journal.end(), '\n'), 49);
  fs::remove_all(out);
}

// Ctrl-C: the printed resume command names --out (it failed without it) and runs as printed.
TEST(Cli, InterruptedTunePrintsAResumeCommandWithOut) {
  const fs::path campaign = tinyCampaign("pso");
  const fs::path out = campaign.parent_path() / "results_sigint";
  fs::remove_all(out);
  const fs::path err = out.parent_path() / "sigint.err";
  // SIGINT after the first batch (the campaign runs 6 batches of 4-8): the test hook raises it
  // in the process itself, so the run is interrupted however fast the machine is.
  const std::string journal = (out / "tiny_pso" / "i1" / "journal.jsonl").string();
  const std::string script = "TRAS_TEST_INTERRUPT_AFTER_EVALS=1 " + std::string(TRAS_BINARY) +
                             " tune " + campaign.string() +
                             " --quiet --no-report --threads 1 --out " + out.string() +
                             " --run i1 2> " + err.string() + "; echo $? > " + err.string() + ".rc";
  std::system(("bash -c '" + script + "'").c_str());
  const std::string msg = slurp(err);
  const int rc = std::stoi(slurp(err.string() + ".rc"));
  EXPECT_EQ(rc, 130) << msg;
  EXPECT_FALSE(fs::exists(out / "tiny_pso" / "i1" / "best.json"));
  const std::string text = slurp(journal);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 8) << text;  // header + one batch
  const std::string expect = "resume with: tras tune " + campaign.string() + " --out " +
                             out.string() + " --run i1 --resume --no-report";
  ASSERT_NE(msg.find(expect), std::string::npos) << msg;
  // ... and the command, as printed, finishes the run.
  const std::string cmd = msg.substr(msg.find(expect) + std::string("resume with: tras").size(),
                                     expect.size() - std::string("resume with: tras").size());
  EXPECT_EQ(run(cmd + " --quiet"), 0) << cmd;
  EXPECT_TRUE(fs::exists(out / "tiny_pso" / "i1" / "best.json"));
  fs::remove_all(out);
}

// A run killed before its journal existed (a folder with only the campaign copy): --resume
// explains, and a fresh run with the same id reuses the folder.
TEST(Cli, ARunKilledBeforeItsJournalIsExplainedAndReused) {
  const fs::path campaign = tinyCampaign("pso");
  const fs::path out = campaign.parent_path() / "results_early";
  fs::remove_all(out);
  fs::create_directories(out / "tiny_pso" / "k1");
  fs::copy_file(campaign, out / "tiny_pso" / "k1" / "tiny_pso.yaml");
  const std::string base =
      "tune " + campaign.string() + " --quiet --no-report --out " + out.string() + " --run k1";
  std::string err;
  EXPECT_EQ(runErr(base + " --resume", err), 2);
  EXPECT_NE(err.find("start it afresh with the same --run"), std::string::npos) << err;
  EXPECT_EQ(run(base), 0);
  EXPECT_TRUE(fs::exists(out / "tiny_pso" / "k1" / "best.json"));
  // best_design.yaml names its models relative to the run folder (the folder is portable).
  const std::string design = slurp(out / "tiny_pso" / "k1" / "best_design.yaml");
  EXPECT_EQ(design.find(kSrc), std::string::npos) << design;
  fs::remove_all(out);
}

// A static-only identification into the folder of an earlier (dynamic) one: refused, and with
// --force the earlier run's fit CSVs and replay are gone (they described another fit).
TEST(Cli, IdentifyNeverKeepsAnEarlierRunsFits) {
  const fs::path out = fs::temp_directory_path() / ("tras_cli_ident_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  fs::copy_file(kSrc + "/tests/cli/fixtures/manifest.json", out / "manifest.json");
  for (const char* f : {"fit_estimation.csv", "fit_validation.csv", "replay.yaml"})
    std::ofstream(out / f) << "stale\n";
  const std::string cmd = "identify " + kSrc +
                          "/scenarios/identify/static_tables.yaml --quiet --no-report --out " +
                          out.string();
  std::string err;
  EXPECT_EQ(runErr(cmd, err), 2);
  EXPECT_NE(err.find("pass --force"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(out / "fit_estimation.csv"));
  ASSERT_EQ(runErr(cmd + " --force", err), 0) << err;
  EXPECT_TRUE(fs::exists(out / "static_fit.csv"));
  for (const char* f : {"fit_estimation.csv", "fit_validation.csv", "replay.yaml"})
    EXPECT_FALSE(fs::exists(out / f)) << f;
  fs::remove_all(out);
}

// tras analyze --out writes analysis.json (what tras report reads); the paper's section 7
// column only for designs on the paper's printed plants.
TEST(Cli, AnalyzeWritesAnalysisJsonAndPaperColumnOnlyForPaperPlants) {
  const fs::path d = fs::temp_directory_path() / ("tras_cli_analyze_" + std::to_string(getpid()));
  fs::remove_all(d);
  std::string out;
  ASSERT_EQ(runOut("analyze " + kSrc + "/scenarios/designs/paper_table3.yaml --out " +
                       (d / "paper").string(),
                   out),
            0);
  EXPECT_NE(out.find("paper s.7"), std::string::npos) << out;
  // margins labelled: the continuous design-model loop and the sampled loop the rig runs
  EXPECT_NE(out.find("continuous loop at the plant input:"), std::string::npos) << out;
  EXPECT_NE(out.find("sampled loop, as the rig runs (Ts 0.01):"), std::string::npos) << out;
  EXPECT_NE(out.find("gain margin [dB] (c)"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(d / "paper" / "analysis.json"));
  EXPECT_NE(slurp(d / "paper" / "analysis.json").find("\"planes\""), std::string::npos);
  ASSERT_EQ(runOut("analyze " + kSrc + "/scenarios/designs/inteco_hover.yaml --out " +
                       (d / "hover").string(),
                   out),
            0)
      << out;
  EXPECT_EQ(out.find("paper s.7"), std::string::npos) << out;
  EXPECT_EQ(out.find("paper's estimates"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(d / "hover" / "analysis.json"));
  EXPECT_EQ(run("report " + (d / "hover").string() + " --no-figures --quiet"), 0);
  // the report likewise: continuous and sampled margins, no paper columns for this design
  const std::string md = slurp(d / "hover" / "report.md");
  EXPECT_NE(md.find("| GM continuous [dB] | PM continuous [deg] | GM sampled [dB] |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("paper GM"), std::string::npos) << md;
  // export's printout labels its margins too
  ASSERT_EQ(runOut("export " + kSrc + "/scenarios/controllers/dilqrc_paper.yaml --out " +
                       (d / "gains").string() + " --format json --force",
                   out),
            0)
      << out;
  EXPECT_NE(out.find("(sampled: the discrete loop the rig runs)"), std::string::npos) << out;
  EXPECT_NE(out.find("continuous design-model loop: GM"), std::string::npos) << out;
}
