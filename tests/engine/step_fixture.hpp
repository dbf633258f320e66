#pragma once
// A temporary folder per test program holding a step scenario on the inteco model (the paper's
// step experiment, shortened): the campaign tests write their campaign files next to it.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace tras::test {

struct StepScenario {
  std::string name;      ///< file stem and scenario name, e.g. "step10"
  double duration = 10;  ///< s
  const char* integrator = "dp5";
  double final_h = 0.8, final_v = 0.3;  ///< rad
  bool quantised = true;                ///< 4096 encoder counts per turn
};

/// Creates (once per process) temp_directory_path()/<prefix>_<pid> with `s.name`.yaml in it.
inline std::filesystem::path stepScenarioDir(const std::string& prefix, const StepScenario& s) {
  namespace fs = std::filesystem;
  fs::path p = fs::temp_directory_path() / (prefix + "_" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  std::ofstream(p / (s.name + ".yaml"))
      << "format: tras-scenario/1\nname: " << s.name << "\nplant: {model: " << TRAS_SOURCE_DIR
      << "/scenarios/models/inteco.yaml, integrator: " << s.integrator
      << ", substeps: 1}\nTs: 0.01\nduration: " << s.duration
      << "\ninitial_state: {alpha_h: 0, alpha_v: 0}\nreference:\n"
      << "  horizontal: {type: step, time: 0, initial: 0, final: " << s.final_h << "}\n"
      << "  vertical: {type: step, time: 0, initial: 0, final: " << s.final_v << "}\n"
      << (s.quantised ? "quantisation: {encoder_counts_per_turn: 4096}\n" : "")
      << "actuator: {u_h: [-1, 1], u_v: [-1, 1]}\n"
         "failure: {at_end_stop: true, max_rotor_rpm: 12000}\n"
         "metrics: {settling_band: 0.05, settling: reference}\n";
  return p;
}

}  // namespace tras::test
