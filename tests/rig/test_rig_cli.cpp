// `tras rig` / `tras plant` refusals: each case its exit code and message fragment (bad
// addresses, an open-loop scenario, a forged or mismatched gain file, a port in use), and a rig
// without a plant stops with "timeout" after its connect timeout, zero commands.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "rig/udp.hpp"
#include "tests/export/export_test_util.hpp"
#include "util/file.hpp"

namespace {
namespace fs = std::filesystem;
const std::string kSrc = TRAS_SOURCE_DIR;
const std::string kScenario = kSrc + "/scenarios/rig_rehearsal.yaml";

int runTras(const std::string& args, std::string& err) {
  const fs::path log = fs::temp_directory_path() / ("tras_rig_err_" + std::to_string(getpid()));
  const std::string cmd =
      std::string(TRAS_BINARY) + " " + args + " > /dev/null 2> '" + log.string() + "'";
  const int st = std::system(cmd.c_str());
  err = tras::util::tryReadFile(log.string()).value_or("");
  fs::remove(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

struct Case {
  const char* name;
  std::string args;
  int exit_code;
  const char* fragment;
};

TEST(RigCli, RefusalsNameWhatIsWrong) {
  const fs::path d = tras::test::tempDir("rig_cli");
  const std::string gains = (d / "g.json").string();
  const std::string text = tras::exporter::toJson(tras::test::gainSetOf("dilqrc_paper", true));
  tras::test::writeFile(gains, text);
  // Forged: the checksum no longer matches the content.
  nlohmann::json j = nlohmann::json::parse(text);
  std::string sum = j.at("checksum").at("value").get<std::string>();
  sum[0] = sum[0] == '0' ? '1' : '0';
  j["checksum"]["value"] = sum;
  tras::test::writeFile(d / "forged.json", j.dump());
  // Another sample time than the scenario's.
  std::string s20 = tras::util::readFile(kScenario);
  s20.replace(s20.find("Ts: 0.01"), 8, "Ts: 0.02");
  s20 = std::string(s20).replace(s20.find("model: models/"), 14,
                                 "model: " + kSrc + "/scenarios/models/");
  tras::test::writeFile(d / "ts20.yaml", s20);
  const std::string open = kSrc + "/scenarios/openloop_default.yaml";
  const std::string out = " --no-report --quiet --force --out " + (d / "out").string();
  const Case cases[] = {
      {"plant not on loopback", "rig " + gains + " " + kScenario + " --plant 10.0.0.1:47800" + out,
       2, "loopback"},
      {"plant address malformed", "rig " + gains + " " + kScenario + " --plant localhost" + out, 2,
       "HOST:PORT"},
      {"plant port out of range",
       "rig " + gains + " " + kScenario + " --plant 127.0.0.1:70000" + out, 2, "HOST:PORT"},
      {"rig on an open-loop scenario", "rig " + gains + " " + open + out, 2, "closed-loop"},
      {"forged gain file", "rig " + (d / "forged.json").string() + " " + kScenario + out, 2,
       "refused"},
      {"gain file Ts differs", "rig " + gains + " " + (d / "ts20.yaml").string() + out, 2, "Ts"},
      {"plant on an open-loop scenario", "plant " + open + out, 2, "closed-loop"},
      {"plant listen not on loopback", "plant " + kScenario + " --listen 0.0.0.0:47800" + out, 2,
       "loopback"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::string err;
    EXPECT_EQ(runTras(c.args, err), c.exit_code) << err;
    EXPECT_NE(err.find(c.fragment), std::string::npos) << err;
  }
  fs::remove_all(d);
}

TEST(RigCli, PortInUseIsBadInput) {
  sockaddr_in a = tras::rig::parseLoopback("127.0.0.1:0", "test");
  tras::rig::UdpSocket held(a);
  const fs::path d = tras::test::tempDir("rig_cli_port");
  std::string err;
  EXPECT_EQ(runTras("plant " + kScenario + " --listen 127.0.0.1:" + std::to_string(held.port()) +
                        " --quiet --no-report --out " + (d / "p").string(),
                    err),
            2);
  EXPECT_NE(err.find("free UDP port"), std::string::npos) << err;
  fs::remove_all(d);
}

TEST(RigCli, NoPlantIsATimeoutWithZeroCommands) {
  const fs::path d = tras::test::tempDir("rig_cli_none");
  const std::string gains = (d / "g.json").string();
  tras::test::writeFile(gains, tras::exporter::toJson(tras::test::gainSetOf("dilqrc_paper", true)));
  sockaddr_in a = tras::rig::parseLoopback("127.0.0.1:0", "test");
  tras::rig::UdpSocket silent(a);  // a port where nobody answers
  std::string err;
  EXPECT_EQ(runTras("rig " + gains + " " + kScenario +
                        " --plant 127.0.0.1:" + std::to_string(silent.port()) +
                        " --connect-timeout 0.3 --quiet --no-report --out " + (d / "r").string(),
                    err),
            4)
      << err;
  const auto j = nlohmann::json::parse(tras::test::readFile(d / "r" / "rig.json"));
  EXPECT_EQ(j["stop_reason"], "timeout");
  EXPECT_EQ(j["samples_run"], 0);
  EXPECT_EQ(j["final_command"][0].get<double>(), 0.0);
  fs::remove_all(d);
}

}  // namespace
