// `tras plant` + `tras rig` as two processes on loopback (~3 s at 100 Hz each case): the run
// finishes with few deadline misses, matches the engine's simulation of the same scenario, and
// stops safely when the plant is killed (reason "timeout", zero commands) or the rig is
// interrupted (exit 130, the plant told). RUN_SERIAL: timing tests must not share the CPUs
// with the rest of the suite.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "config/controller_file.hpp"
#include "config/scenario.hpp"
#include "engine/controller.hpp"
#include "engine/evaluate.hpp"
#include "report/table.hpp"
#include "tests/export/export_test_util.hpp"

extern char** environ;

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

const std::string kScenario = std::string(TRAS_SOURCE_DIR) + "/scenarios/rig_rehearsal.yaml";

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, TRAS_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  return pid;
}

int waitExit(pid_t pid) {
  int st = 0;
  if (waitpid(pid, &st, 0) != pid) return -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

json readJson(const fs::path& p) {
  return json::parse(tras::test::readFile(p));
}

struct Pair {
  fs::path dir, gains, plant_out, rig_out;
  std::string port;
};

Pair setUp(const std::string& name) {
  Pair p;
  p.dir = tras::test::tempDir("rig_" + name);
  p.gains = p.dir / "dilqrc_paper.json";
  tras::test::writeFile(p.gains,
                        tras::exporter::toJson(tras::test::gainSetOf("dilqrc_paper", true)));
  p.plant_out = p.dir / "plant";
  p.rig_out = p.dir / "rig";
  static int n = 0;
  p.port = std::to_string(20000 + (::getpid() * 7 + n++) % 20000);
  return p;
}

pid_t startPlant(const Pair& p) {
  return spawn({"tras", "plant", kScenario, "--listen", "127.0.0.1:" + p.port, "--out",
                p.plant_out.string(), "--no-report", "--quiet", "--connect-timeout", "20",
                "--timeout", "0.5"});
}
pid_t startRig(const Pair& p, const std::string& timeout = "0.5") {
  return spawn({"tras", "rig", p.gains.string(), kScenario, "--plant", "127.0.0.1:" + p.port,
                "--out", p.rig_out.string(), "--no-report", "--quiet", "--connect-timeout", "10",
                "--timeout", timeout});
}

void printTiming(const char* who, const json& j) {
  std::printf(
      "[ RIG ] %-5s period error p50/p99/max %.1f/%.1f/%.1f us, latency %.1f/%.1f/%.1f "
      "us, misses %d of %d, SCHED_FIFO %s, mlockall %s\n",
      who, j["period_error"]["p50_us"].get<double>(), j["period_error"]["p99_us"].get<double>(),
      j["period_error"]["max_us"].get<double>(), j["latency"]["p50_us"].get<double>(),
      j["latency"]["p99_us"].get<double>(), j["latency"]["max_us"].get<double>(),
      j["misses"].get<int>(), j["samples_planned"].get<int>(),
      j["realtime"]["sched_fifo"].get<bool>() ? "yes" : "no",
      j["realtime"]["mlockall"].get<bool>() ? "yes" : "no");
}

TEST(Loopback, RunsInRealTimeAndMatchesTheEngine) {
  const Pair p = setUp("run");
  const pid_t plant = startPlant(p);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const pid_t rig = startRig(p);
  const int rig_exit = waitExit(rig), plant_exit = waitExit(plant);
  ASSERT_EQ(rig_exit, 0);
  ASSERT_EQ(plant_exit, 0);
  const json r = readJson(p.rig_out / "rig.json"), q = readJson(p.plant_out / "rig.json");
  printTiming("rig", r);
  printTiming("plant", q);
  EXPECT_EQ(r["stop_reason"], "finished");
  EXPECT_EQ(q["stop_reason"], "finished");
  EXPECT_EQ(r["samples_run"].get<int>() + r["lost"].get<int>(), 301);
  EXPECT_EQ(q["samples_run"], 301);
  // A loaded machine misses periods: this one (2 cores, seven sessions compiling) stalled a
  // process for ~100 ms about once a run, 10 samples each; at most 8 % (24 of 301) here.
  EXPECT_LE(r["misses"].get<int>(), 24);
  EXPECT_LE(q["misses"].get<int>(), 24);
  EXPECT_GT(q["latency"]["n"].get<int>(), 280);
  EXPECT_LT(q["latency"]["p50_us"].get<double>(), 5000.0);  // well inside the 10 ms period
  for (const char* f : {"manifest.json", "timing.csv", "traces.csv", "inputs/dilqrc_paper.json"})
    EXPECT_TRUE(fs::exists(p.rig_out / f)) << f;
  EXPECT_NE(tras::test::readFile(p.rig_out / "manifest.json").find("\"rig\""), std::string::npos);
  EXPECT_NE(tras::test::readFile(p.plant_out / "manifest.json").find("\"plant\""),
            std::string::npos);

  // The engine's simulation of the same scenario and controller. The plant integrates each
  // sample with the scenario's integrator under the command that answered it (zero-order hold,
  // as the engine), so with every command in its period the traces agree to the CSV's 10
  // digits (5e-11 measured). A command that missed its period was replaced by the previous one
  // (extra delay of a sample, or of ten when a loaded machine stalls a process for 100 ms), so
  // the trajectories then part: only the end point is compared, within 0.05 rad (the loop
  // still tracks; the timeouts above are 0.5 s so that such a stall does not stop the run).
  const auto s = tras::config::loadScenario(kScenario);
  const auto cf = tras::config::loadControllerFile(tras::test::controllerPath("dilqrc_paper"));
  const auto ev = tras::engine::evaluate(s, tras::engine::buildController(cf).controller);
  const auto tr = tras::report::readTable((p.plant_out / "traces.csv").string());
  ASSERT_TRUE(tr.has_value());
  const auto ah = tr->numbers("alpha_h"), av = tr->numbers("alpha_v");
  const auto uh = tr->numbers("u_h_plant");
  ASSERT_EQ(ah.size(), ev.trace.t.size());
  double da = 0, du = 0;
  for (std::size_t k = 0; k < ah.size(); ++k) {
    da = std::max(
        {da, std::abs(ah[k] - ev.trace.y_seen[k][0]), std::abs(av[k] - ev.trace.y_seen[k][1])});
    du = std::max(du, std::abs(uh[k] - ev.trace.u_plant[k][0]));
  }
  const bool clean = q["late"].get<int>() == 0;
  std::printf("[ RIG ] max |plant - engine|: angles %.3g rad, u_h %.3g (%s)\n", da, du,
              clean ? "every command in its period" : "with late commands");
  if (clean) {
    EXPECT_LE(da, 1e-8);
  } else {
    EXPECT_NEAR(ah.back(), ev.trace.y_seen.back()[0], 0.05);
    EXPECT_NEAR(av.back(), ev.trace.y_seen.back()[1], 0.05);
  }
  fs::remove_all(p.dir);
}

TEST(Loopback, KilledPlantStopsTheRigSafely) {
  const Pair p = setUp("kill");
  const pid_t plant = startPlant(p);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const pid_t rig = startRig(p, "0.1");  // the default: 10 samples without a measurement
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));
  ASSERT_EQ(kill(plant, SIGKILL), 0);
  EXPECT_EQ(waitExit(plant), 128 + SIGKILL);
  EXPECT_EQ(waitExit(rig), 4);  // stopped early
  const json r = readJson(p.rig_out / "rig.json");
  EXPECT_EQ(r["stop_reason"], "timeout");
  EXPECT_EQ(r["final_command"][0].get<double>(), 0.0);
  EXPECT_EQ(r["final_command"][1].get<double>(), 0.0);
  EXPECT_EQ(r["stop_datagrams_sent"], 3);
  EXPECT_GT(r["samples_run"].get<int>(), 50);
  EXPECT_LT(r["samples_run"].get<int>(), 250);
  fs::remove_all(p.dir);
}

TEST(Loopback, InterruptedRigExits130AndTellsThePlant) {
  const Pair p = setUp("intr");
  const pid_t plant = startPlant(p);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const pid_t rig = startRig(p);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  ASSERT_EQ(kill(rig, SIGINT), 0);
  EXPECT_EQ(waitExit(rig), 130);
  EXPECT_EQ(waitExit(plant), 4);
  const json r = readJson(p.rig_out / "rig.json"), q = readJson(p.plant_out / "rig.json");
  EXPECT_EQ(r["stop_reason"], "interrupted");
  EXPECT_EQ(q["stop_reason"], "peer_stopped");
  EXPECT_NE(q["stop_detail"].get<std::string>().find("interrupted"), std::string::npos);
  EXPECT_EQ(q["final_command"][0].get<double>(), 0.0);
  EXPECT_EQ(q["final_command"][1].get<double>(), 0.0);
  fs::remove_all(p.dir);
}

TEST(Loopback, CtrlCWhileWaitingForThePlantExits130AtOnce) {
  const Pair p = setUp("wait");  // no plant on this port
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t rig = startRig(p);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  ASSERT_EQ(kill(rig, SIGINT), 0);
  EXPECT_EQ(waitExit(rig), 130);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 5.0);  // not the 10 s connect timeout
  EXPECT_EQ(readJson(p.rig_out / "rig.json")["stop_reason"], "interrupted");
  fs::remove_all(p.dir);
}

}  // namespace
