// The bad-input table: every case is an input (files written into a fresh folder), a `tras`
// command line, the expected exit code and a fragment the message must contain. Kinds: YAML
// structure (duplicate and complex keys), implausible model values, memory that cannot fit,
// references that overflow, damaged journals, output folders that would mix runs, writes that
// cannot succeed. Every command runs under a 2 GiB address-space limit (limited_run.hpp): an
// input that would need more must be refused up front (exit 2), never end in std::bad_alloc or
// a signal. The test prints how many cases of each kind passed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/limited_run.hpp"
#include "util/file.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kSrc = TRAS_SOURCE_DIR;

struct Case {
  std::string kind, name;
  std::vector<std::pair<std::string, std::string>> files;  // relative path, content
  std::string args;                                        // "{d}" is the case's folder
  int exit_code;
  std::string fragment;  // in stderr
};

std::string replaceAll(std::string s, const std::string& a, const std::string& b) {
  for (std::size_t p = s.find(a); p != std::string::npos; p = s.find(a, p + b.size()))
    s.replace(p, a.size(), b);
  return s;
}

std::string replaced(std::string s, const std::string& a, const std::string& b) {
  const std::size_t p = s.find(a);
  if (p == std::string::npos)
    ADD_FAILURE() << "base text lacks: " << a;
  else
    s.replace(p, a.size(), b);
  return s;
}

const std::string& modelText() {
  // The table characteristics by absolute path (the copy lives in another folder).
  static const std::string t =
      replaceAll(tras::util::readFile(kSrc + "/scenarios/models/inteco.yaml"), "file: ../data/",
                 "file: " + kSrc + "/scenarios/data/");
  return t;
}
const std::string& paperModelText() {
  static const std::string t = tras::util::readFile(kSrc + "/scenarios/models/paper.yaml");
  return t;
}

std::string scenarioText() {
  return "format: tras-scenario/1\nname: s\nplant: {model: " + kSrc +
         "/scenarios/models/inteco.yaml, integrator: rk4, substeps: 1}\n"
         "Ts: 0.01\nduration: 2\ninitial_state: {alpha_h: 0, alpha_v: 0}\n"
         "reference:\n  horizontal: {type: step, time: 0, initial: 0, final: 0.2}\n"
         "  vertical: {type: step, time: 0, initial: 0, final: 0.1}\n";
}

std::string campaignText() {
  return "format: tras-campaign/1\nname: c\nscenarios:\n  - {file: s.yaml, weight: 1}\n"
         "controller: {base: " +
         kSrc +
         "/scenarios/controllers/dilqrc_paper.yaml}\nmode: decoupled\nsearch:\n"
         "  - {name: horizontal.Q11, lower: 50, upper: 5000, scale: log}\n"
         "  - {name: vertical.Q11, lower: 500, upper: 50000, scale: log}\n"
         "objective: {metric: st_plus_ov, aggregate: sum}\n"
         "tuner: {name: pso, options: {swarm: 4, iterations: 1}}\nbudget: 8\nseed: 1\n";
}

std::string designText() {
  return tras::util::readFile(kSrc + "/scenarios/designs/paper_table3.yaml");
}

const char* kHeader =
    R"({"type":"header","format":"tras-journal/1","campaign":"c","file":"c.yaml","hash":"0","tuner":"pso","seed":1,"budget":8,"mode":"decoupled"})";
std::string evalLine(const std::string& fields) {
  return "{\"type\":\"eval\"" + fields + "}";
}

std::vector<Case> cases() {
  std::vector<Case> v;
  const std::string M = modelText(), P = paperModelText();
  // --- YAML structure: a repeated key is refused with both lines; complex keys name the key.
  const char* inteco_keys[] = {"inv_I_h", "inv_I_v", "l_t", "l_m", "D_h",  "E_h",  "J_v", "k_fh",
                               "k_fv",    "g_c",     "g_s", "k_c", "k_hv", "c_vh", "a_h", "a_v"};
  for (const char* k : inteco_keys) {
    const std::string line = "  " + std::string(k) + ": {value: ";
    const std::size_t p = M.find(line);
    if (p == std::string::npos) continue;
    const std::size_t e = M.find('\n', p);
    const std::string dup = M.substr(p, e - p + 1);
    v.push_back({"yaml duplicate key",
                 std::string("parameters.") + k,
                 {{"m.yaml", M.substr(0, e + 1) + dup + M.substr(e + 1)}},
                 "model show {d}/m.yaml",
                 2,
                 std::string("parameters.") + k + ": duplicate key"});
  }
  for (const char* top : {"format: tras-model/1\n", "model: inteco\n"})
    v.push_back({"yaml duplicate key",
                 std::string("top ") + top,
                 {{"m.yaml", M + top}},
                 "model show {d}/m.yaml",
                 2,
                 "duplicate key"});
  for (const std::string& k :
       {std::string("name: t\n"), std::string("Ts: 0.01\n"), std::string("duration: 2\n")})
    v.push_back({"yaml duplicate key",
                 "scenario " + k,
                 {{"s.yaml", scenarioText() + k}},
                 "simulate {d}/s.yaml --out {d}/o --quiet",
                 2,
                 "duplicate key"});
  for (const std::string& k :
       {std::string("budget: 8\n"), std::string("seed: 3\n"), std::string("name: x\n")})
    v.push_back({"yaml duplicate key",
                 "campaign " + k,
                 {{"s.yaml", scenarioText()}, {"c.yaml", campaignText() + k}},
                 "tune {d}/c.yaml --out {d}/o --quiet",
                 2,
                 "duplicate key"});
  v.push_back({"yaml duplicate key",
               "design R twice",
               {{"d.yaml", replaced(designText(), "  R: 0.94\n", "  R: 0.94\n  R: 0.5\n")}},
               "analyze {d}/d.yaml --out {d}/o",
               2,
               "horizontal.R: duplicate key"});
  v.push_back({"yaml duplicate key",
               "nested flow map",
               {{"s.yaml", replaced(scenarioText(), "initial_state: {alpha_h: 0, alpha_v: 0}",
                                    "initial_state: {alpha_h: 0, alpha_h: 1}")}},
               "simulate {d}/s.yaml --out {d}/o --quiet",
               2,
               "initial_state.alpha_h: duplicate key"});
  for (const std::string& ck : {std::string("? [a, b]\n: 1\n"), std::string("? {x: 1}\n: 2\n"),
                                std::string("[1, 2]: 3\n"), std::string("{a: 1}: 4\n")}) {
    v.push_back({"yaml complex key",
                 "model " + ck,
                 {{"m.yaml", M + ck}},
                 "model show {d}/m.yaml",
                 2,
                 "complex key"});
    v.push_back({"yaml complex key",
                 "scenario " + ck,
                 {{"s.yaml", scenarioText() + ck}},
                 "simulate {d}/s.yaml --out {d}/o --quiet",
                 2,
                 "complex key"});
    v.push_back({"yaml complex key",
                 "campaign " + ck,
                 {{"s.yaml", scenarioText()}, {"c.yaml", campaignText() + ck}},
                 "tune {d}/c.yaml --out {d}/o --quiet",
                 2,
                 "complex key"});
    v.push_back({"yaml complex key",
                 "design " + ck,
                 {{"d.yaml", designText() + ck}},
                 "analyze {d}/d.yaml --out {d}/o",
                 2,
                 "complex key"});
  }
  // --- Implausible physical values (every parameter of both models, both ends).
  for (const char* k : inteco_keys)
    for (const char* bad : {"1e308", "1e-300", "-1e30", "1e12"}) {
      const std::string line = "  " + std::string(k) + ": {value: ";
      const std::size_t p = M.find(line);
      if (p == std::string::npos) continue;
      const std::size_t e = M.find(',', p);
      std::string t = M;
      t.replace(p + line.size(), e - p - line.size(), bad);
      // 1e-300 for a term that may be 0 is still implausible (not 0).
      v.push_back({"implausible model value",
                   std::string(k) + " = " + bad,
                   {{"m.yaml", t}},
                   "model show {d}/m.yaml",
                   2,
                   std::string("parameters.") + k + ".value"});
    }
  const char* paper_keys[] = {"A1",  "B1",  "C1",  "g",   "I_h", "I_v", "J_h",
                              "J_v", "k_h", "k_v", "l_m", "l_t", "a1",  "a2"};
  for (const char* k : paper_keys)
    for (const char* bad : {"1e308", "1e-300"}) {
      const std::string line = "  " + std::string(k) + ": {value: ";
      const std::size_t p = P.find(line);
      if (p == std::string::npos) continue;
      const std::size_t e = P.find(',', p);
      std::string t = P;
      t.replace(p + line.size(), e - p - line.size(), bad);
      v.push_back({"implausible model value",
                   std::string("paper ") + k + " = " + bad,
                   {{"m.yaml", t}},
                   "model show {d}/m.yaml",
                   2,
                   "implausible value"});
    }
  for (const char* k : {"1e-20", "1e40"})
    for (const char* key : inteco_keys) {
      const std::string line = "  " + std::string(key) + ": {value: ";
      const std::size_t p = M.find(line);
      if (p == std::string::npos) continue;
      std::string t = M;
      t.replace(p + line.size(), M.find(',', p) - p - line.size(), k);
      v.push_back({"implausible model value",
                   std::string(key) + " = " + k,
                   {{"m.yaml", t}},
                   "model show {d}/m.yaml",
                   2,
                   "implausible value"});
    }
  // --- Every parameter of both models: a wrong unit, a missing entry, a repeated entry.
  for (const std::string* text : {&M, &P}) {
    const bool paper = text == &P;
    for (const char* key :
         paper ? std::vector<const char*>(std::begin(paper_keys), std::end(paper_keys))
               : std::vector<const char*>(std::begin(inteco_keys), std::end(inteco_keys))) {
      const std::string line = "  " + std::string(key) + ": {value: ";
      const std::size_t p = text->find(line);
      if (p == std::string::npos) continue;
      const std::size_t u = text->find("unit: ", p) + 6, ue = text->find('}', u);
      std::string wrong = *text;
      wrong.replace(u, ue - u, "furlong");
      v.push_back({"model file field",
                   std::string(paper ? "paper " : "") + key + " unit",
                   {{"m.yaml", wrong}},
                   "model show {d}/m.yaml",
                   2,
                   "expected unit"});
      std::string missing = *text;
      missing.erase(p, text->find('\n', p) - p + 1);
      v.push_back({"model file field",
                   std::string(paper ? "paper " : "") + key + " missing",
                   {{"m.yaml", missing}},
                   "model show {d}/m.yaml",
                   2,
                   "missing required key"});
      if (paper) {
        const std::size_t e = text->find('\n', p);
        v.push_back({"yaml duplicate key",
                     std::string("paper ") + key,
                     {{"m.yaml",
                       text->substr(0, e + 1) + text->substr(p, e - p + 1) + text->substr(e + 1)}},
                     "model show {d}/m.yaml",
                     2,
                     "duplicate key"});
      }
    }
  }
  // Complex keys where a map of names is read: parameters, reference, the campaign's tuner.
  for (const std::string& ck :
       {std::string("? [a, b]\n    : 1\n"), std::string("? {x: 1}\n    : 2\n")}) {
    v.push_back({"yaml complex key",
                 "in parameters",
                 {{"m.yaml", replaced(M, "parameters:\n",
                                      "parameters:\n  " + replaceAll(ck, "    :", "  :"))}},
                 "model show {d}/m.yaml",
                 2,
                 "complex key"});
    v.push_back({"yaml complex key",
                 "in reference",
                 {{"s.yaml", replaced(scenarioText(), "reference:\n",
                                      "reference:\n  " + replaceAll(ck, "    :", "  :"))}},
                 "simulate {d}/s.yaml --out {d}/o --quiet",
                 2,
                 "complex key"});
  }
  // --- What cannot fit in memory is refused up front with the number needed.
  // 99000 s (9.9e6 samples) and 5001 s were accepted and ended in std::bad_alloc under the
  // 2 GiB limit (~3.5 kB a sample with the report): at most 5e5 samples.
  for (const char* d : {"1000000", "200000", "1e9", "99000", "5001"})
    v.push_back({"memory",
                 std::string("duration ") + d,
                 {{"s.yaml", replaced(scenarioText(), "duration: 2\n",
                                      std::string("duration: ") + d + "\n")}},
                 "simulate {d}/s.yaml --out {d}/o --quiet",
                 2,
                 "GB of traces"});
  v.push_back({"memory",
               "Ts 1e-6 over 100 s",
               {{"s.yaml", replaced(replaced(scenarioText(), "Ts: 0.01\n", "Ts: 0.000001\n"),
                                    "duration: 2\n", "duration: 100\n")}},
               "simulate {d}/s.yaml --out {d}/o --quiet",
               2,
               "samples would need"});
  for (const char* b : {"1000000000", "20000000"})
    v.push_back(
        {"memory",
         std::string("budget ") + b,
         {{"s.yaml", scenarioText()},
          {"c.yaml", replaced(campaignText(), "budget: 8\n", std::string("budget: ") + b + "\n")}},
         "tune {d}/c.yaml --out {d}/o --quiet",
         2,
         "at most 1e7 evaluations"});
  for (const char* sw : {"swarm: 1000000", "swarm: 200000"})
    v.push_back({"memory",
                 sw,
                 {{"s.yaml", scenarioText()}, {"c.yaml", replaced(campaignText(), "swarm: 4", sw)}},
                 "tune {d}/c.yaml --out {d}/o --quiet",
                 2,
                 "at most 100000 candidates"});
  for (const char* th : {"threads: 100000", "threads: 5000"})
    v.push_back({"memory",
                 th,
                 {{"s.yaml", scenarioText()}, {"c.yaml", campaignText() + th + "\n"}},
                 "tune {d}/c.yaml --out {d}/o --quiet",
                 2,
                 "at most 1024 threads"});
  // --- References that overflow to inf within the run.
  for (const char* r : {"{type: ramp, slope: 1e308}", "{type: ramp, slope: -1e308, start: 0}",
                        "{type: ramp, slope: 1e307, initial: 1.7e308}",
                        "{type: sine, amplitude: 1e308, frequency_hz: 0.1, offset: 1e308}"})
    v.push_back(
        {"reference overflow",
         r,
         {{"s.yaml", replaced(scenarioText(), "{type: step, time: 0, initial: 0, final: 0.2}", r)}},
         "simulate {d}/s.yaml --out {d}/o --quiet",
         2,
         "overflows to infinity"});
  // --- Damaged journals: exit 2 naming the line and the field (never nlohmann's text).
  const std::string ok_eval =
      ",\"index\":0,\"phase\":\"horizontal\",\"iteration\":0,\"x\":[0.5],\"status\":\"ok\","
      "\"cost\":1";
  struct J {
    const char* name;
    std::string fields;
    const char* field;
  };
  const std::vector<J> js = {
      {"cost a string", replaceAll(ok_eval, "\"cost\":1", "\"cost\":\"abc\""), "line 2: cost"},
      {"cost missing", replaceAll(ok_eval, ",\"cost\":1", ""), "line 2: cost"},
      {"cost an object", replaceAll(ok_eval, "\"cost\":1", "\"cost\":{}"), "line 2: cost"},
      {"x missing", replaceAll(ok_eval, ",\"x\":[0.5]", ""), "line 2: x"},
      {"x a number", replaceAll(ok_eval, "\"x\":[0.5]", "\"x\":0.5"), "line 2: x"},
      {"x with a string", replaceAll(ok_eval, "\"x\":[0.5]", "\"x\":[\"a\"]"), "line 2: x"},
      {"phase missing", replaceAll(ok_eval, ",\"phase\":\"horizontal\"", ""), "line 2: phase"},
      {"phase a number", replaceAll(ok_eval, "\"phase\":\"horizontal\"", "\"phase\":3"),
       "line 2: phase"},
      {"iteration negative", replaceAll(ok_eval, "\"iteration\":0", "\"iteration\":-1"),
       "line 2: iteration"},
      {"iteration a string", replaceAll(ok_eval, "\"iteration\":0", "\"iteration\":\"0\""),
       "line 2: iteration"},
      {"iteration missing", replaceAll(ok_eval, ",\"iteration\":0", ""), "line 2: iteration"},
      {"status a number", replaceAll(ok_eval, "\"status\":\"ok\"", "\"status\":1"),
       "line 2: status"},
  };
  for (const J& j : js)
    v.push_back({"journal",
                 j.name,
                 {{"s.yaml", scenarioText()},
                  {"c.yaml", campaignText()},
                  {"o/c/r1/journal.jsonl", std::string(kHeader) + "\n" + evalLine(j.fields) + "\n" +
                                               evalLine(ok_eval) + "\n"}},
                 "tune {d}/c.yaml --out {d}/o --run r1 --resume --quiet",
                 2,
                 j.field});
  v.push_back({"journal",
               "type a number",
               {{"s.yaml", scenarioText()},
                {"c.yaml", campaignText()},
                {"o/c/r1/journal.jsonl", std::string(kHeader) + "\n{\"type\":5}\n{}\n"}},
               "tune {d}/c.yaml --out {d}/o --run r1 --resume --quiet",
               2,
               "line 2: type"});
  v.push_back({"journal",
               "no journal (killed before it existed)",
               {{"s.yaml", scenarioText()}, {"c.yaml", campaignText()}, {"o/c/r1/c.yaml", "x"}},
               "tune {d}/c.yaml --out {d}/o --run r1 --resume --quiet",
               2,
               "stopped before its first evaluation"});
  v.push_back({"journal",
               "resume of a run that does not exist",
               {{"s.yaml", scenarioText()}, {"c.yaml", campaignText()}},
               "tune {d}/c.yaml --out {d}/o --run nope --resume --quiet",
               2,
               "no such run"});
  // --- Output folders: never a file, never mixed with another run.
  v.push_back({"output folder",
               "simulate --out is a file",
               {{"s.yaml", scenarioText()}, {"o", "a file"}},
               "simulate {d}/s.yaml --controller " + kSrc +
                   "/scenarios/controllers/dilqrc_paper.yaml --out {d}/o --quiet --no-report",
               2,
               "exists and is not a folder"});
  v.push_back({"output folder",
               "tune --out is a file",
               {{"s.yaml", scenarioText()}, {"c.yaml", campaignText()}, {"o", "a file"}},
               "tune {d}/c.yaml --out {d}/o --quiet",
               2,
               "exists and is not a folder"});
  v.push_back({"output folder",
               "analyze --out is a file",
               {{"d.yaml", designText()}, {"o", "x"}},
               "analyze {d}/d.yaml --out {d}/o",
               2,
               "exists and is not a folder"});
  v.push_back({"output folder",
               "simulate into a folder with foreign files",
               {{"s.yaml", scenarioText()}, {"o/notes.txt", "mine"}},
               "simulate {d}/s.yaml --controller " + kSrc +
                   "/scenarios/controllers/dilqrc_paper.yaml --out {d}/o --quiet --no-report",
               2,
               "pass --force"});
  v.push_back({"output folder",
               "--force does not delete a folder that is not a run",
               {{"s.yaml", scenarioText()}, {"o/notes.txt", "mine"}},
               "simulate {d}/s.yaml --controller " + kSrc +
                   "/scenarios/controllers/dilqrc_paper.yaml --out {d}/o --quiet --no-report "
                   "--force",
               2,
               "not a tras run folder"});
  v.push_back(
      {"output folder",
       "analyze into an earlier run",
       {{"d.yaml", designText()},
        {"o/manifest.json", tras::util::readFile(kSrc + "/tests/cli/fixtures/manifest.json")}},
       "analyze {d}/d.yaml --out {d}/o",
       2,
       "holds a simulate-open-loop run"});
  v.push_back(
      {"output folder",
       "export --out is a file",
       {{"o", "x"}},
       "export " + kSrc + "/scenarios/controllers/dilqrc_paper.yaml --format json --out {d}/o",
       2,
       "exists and is not a folder"});
  v.push_back({"output folder",
               "tune --out below a file",
               {{"s.yaml", scenarioText()}, {"c.yaml", campaignText()}, {"o", "a file"}},
               "tune {d}/c.yaml --out {d}/o/sub --quiet",
               2,
               "is not a folder"});
  v.push_back({"output folder",
               "simulate --out below a file",
               {{"s.yaml", scenarioText()}, {"o", "a file"}},
               "simulate {d}/s.yaml --controller " + kSrc +
                   "/scenarios/controllers/dilqrc_paper.yaml --out {d}/o/sub --quiet --no-report",
               2,
               "is not a folder"});
  v.push_back({"output folder",
               "identify --out is a file",
               {{"o", "a file"}},
               "identify " + kSrc + "/scenarios/identify/static_tables.yaml --quiet --out {d}/o",
               2,
               "exists and is not a folder"});
  // --- Controller and identification files: repeated and complex keys too.
  const std::string ctl = tras::util::readFile(kSrc + "/scenarios/controllers/ccpidc_manual.yaml");
  const std::string sim_ctl = "simulate {d}/s.yaml --controller {d}/ctl.yaml --out {d}/o --quiet";
  for (const char* line :
       {"name: again\n", "Ts: 0.02\n", "controller: ccpidc\n", "derivative_on: error\n",
        "saturation: {u_h: [-1, 1], u_v: [-1, 1]}\n", "offset: {u_h: 0, u_v: 0}\n"})
    v.push_back({"yaml duplicate key",
                 std::string("controller ") + line,
                 {{"s.yaml", scenarioText()}, {"ctl.yaml", ctl + line}},
                 sim_ctl,
                 2,
                 "duplicate key"});
  for (const char* term : {"h_to_uh", "v_to_uv", "h_to_uv", "v_to_uh"})
    v.push_back({"yaml duplicate key",
                 std::string("controller pid.") + term,
                 {{"s.yaml", scenarioText()},
                  {"ctl.yaml",
                   replaced(ctl, "pid:",
                            std::string("pid:\n  ") + term + ": {kp: 9, ki: 0, kd: 0, tf: 0.05}")}},
                 sim_ctl,
                 2,
                 std::string("pid.") + term + ": duplicate key"});
  v.push_back({"yaml complex key",
               "controller",
               {{"s.yaml", scenarioText()}, {"ctl.yaml", ctl + "? [kp, ki]\n: 1\n"}},
               sim_ctl,
               2,
               "complex key"});
  const std::string idc =
      replaceAll(tras::util::readFile(kSrc + "/scenarios/identify/static_tables.yaml"), ": ../",
                 ": " + kSrc + "/scenarios/");
  for (const char* line : {"name: x\n", "model: m.yaml\n"})
    v.push_back({"yaml duplicate key",
                 std::string("identify ") + line,
                 {{"i.yaml", idc + line}},
                 "identify {d}/i.yaml --quiet --out {d}/o",
                 2,
                 "duplicate key"});
  v.push_back({"yaml duplicate key",
               "identify static.degree",
               {{"i.yaml", replaced(idc, "  degree: 5\n", "  degree: 5\n  degree: 3\n")}},
               "identify {d}/i.yaml --quiet --out {d}/o",
               2,
               "static.degree: duplicate key"});
  v.push_back({"yaml complex key",
               "identify",
               {{"i.yaml", idc + "? {a: 1}\n: 2\n"}},
               "identify {d}/i.yaml --quiet --out {d}/o",
               2,
               "complex key"});
  // --- R floor: R = 1e-12 is a valid (cheap-control) weight; 0 and 1e-17 are not.
  v.push_back({"design weights",
               "R = 1e-12 accepted",
               {{"d.yaml", replaced(designText(), "  R: 0.94\n", "  R: 1e-12\n")}},
               "analyze {d}/d.yaml --out {d}/o",
               0,
               ""});
  for (const char* r : {"0", "1e-17", "-1"})
    v.push_back(
        {"design weights",
         std::string("R = ") + r,
         {{"d.yaml", replaced(designText(), "  R: 0.94\n", std::string("  R: ") + r + "\n")}},
         "analyze {d}/d.yaml --out {d}/o",
         2,
         "positive definite"});
  return v;
}

}  // namespace

TEST(BadInput, EveryCaseExitsAsPromisedWithItsMessage) {
  const fs::path root = fs::temp_directory_path() / ("tras_bad_" + std::to_string(getpid()));
  std::map<std::string, std::pair<int, int>> per_kind;  // passed, total
  int i = 0;
  for (const Case& c : cases()) {
    const fs::path d = root / std::to_string(i++);
    fs::remove_all(d);
    fs::create_directories(d);
    for (const auto& [rel, text] : c.files) {
      fs::create_directories((d / rel).parent_path());
      std::ofstream(d / rel) << text;
    }
    std::string err;
    const int rc = tras::test::runTrasLimited(replaceAll(c.args, "{d}", d.string()), err);
    const bool ok = rc == c.exit_code && err.find(c.fragment) != std::string::npos &&
                    err.find("internal error") == std::string::npos &&
                    err.find("[json.exception") == std::string::npos;
    EXPECT_TRUE(ok) << c.kind << " / " << c.name << ": exit " << rc << " (expected " << c.exit_code
                    << "), stderr: " << err << "expected fragment: " << c.fragment;
    auto& k = per_kind[c.kind];
    k.first += ok, k.second += 1;
  }
  int total = 0;
  for (const auto& [kind, n] : per_kind) {
    std::printf("  %-26s %3d / %3d handled\n", kind.c_str(), n.first, n.second);
    total += n.second;
  }
  std::printf("  %-26s %3d cases\n", "total", total);
  fs::remove_all(root);
}
