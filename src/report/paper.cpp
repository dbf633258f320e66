#include "report/paper.hpp"

#include <algorithm>

namespace tras::report {

std::string paperExperiment(const std::string& scenario) {
  std::string s = scenario;
  std::replace(s.begin(), s.end(), '-', '_');
  for (const char* e : {"step", "square", "disturbance"})
    if (s == std::string("paper_") + e) return e;
  return "";
}

std::optional<PaperTable> paperTable(const std::string& experiment, const std::string& kind) {
  const bool d = kind == "dilqrc";
  if (!d && kind != "ccpidc") return std::nullopt;
  // Values as printed (Table 4: RT, ST, OV; Tables 5-7: IAE, IAC, TV).
  if (experiment == "step") {
    PaperTable t{"step", "Tables 4 and 5", {}};
    if (d)
      t.rows = {{"rise_time_s", 1.22, 2.16},   {"settling_time_s", 1.83, 2.60},
                {"overshoot_pct", 0.48, 1.24}, {"iae", 0.89, 0.52},
                {"iac", 6.34, 10.81},          {"tv", 145.52, 16.93}};
    else
      t.rows = {{"rise_time_s", 2.02, 1.08},    {"settling_time_s", 3.42, 8.90},
                {"overshoot_pct", 0.00, 62.09}, {"iae", 1.96, 0.97},
                {"iac", 7.29, 10.86},           {"tv", 201.52, 87.58}};
    return t;
  }
  if (experiment == "square") {
    PaperTable t{"square", "Table 6", {}};
    if (d)
      t.rows = {{"iae", 11.25, 7.93}, {"iac", 22.66, 25.15}, {"tv", 756.96, 66.44}};
    else
      t.rows = {{"iae", 15.76, 10.49}, {"iac", 25.09, 24.64}, {"tv", 2050.10, 725.29}};
    return t;
  }
  if (experiment == "disturbance") {
    PaperTable t{"disturbance", "Table 7", {}};
    if (d)
      t.rows = {{"iae", 1.16, 0.86}, {"iac", 8.60, 9.37}, {"tv", 199.71, 21.81}};
    else
      t.rows = {{"iae", 2.20, 1.31}, {"iac", 7.49, 8.22}, {"tv", 416.03, 126.60}};
    return t;
  }
  return std::nullopt;
}

}  // namespace tras::report
