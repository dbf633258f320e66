#include "results/open_loop_run.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "results/json_util.hpp"
#include "results/manifest.hpp"
#include "results/names.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::results {
namespace fs = std::filesystem;
using nlohmann::json;

const std::array<const char*, 4> kLimitNames = {"azimuth end stop", "pitch end stop",
                                                "tail rotor speed bound", "main rotor speed bound"};

void Range::add(double v) {
  min = std::min(min, v), max = std::max(max, v);
  final_value = v;
}

namespace {
json rangeJson(const Range& r) {
  return {{"min", r.min}, {"max", r.max}, {"final", r.final_value}};
}
Range rangeFrom(const json& j, const std::string& file, const char* key) {
  if (!j.contains(key) || !j[key].is_object())
    throw InputError(file, key, "expected {min, max, final}");
  return {number(j[key], "min"), number(j[key], "max"), number(j[key], "final")};
}
}  // namespace

void writeOpenLoopTraces(const fs::path& file, const sim::Trace& tr) {
  std::ostringstream f;
  f << csvHeader(kOpenLoopTraceColumns);
  char buf[512];
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    const auto& x = tr.x[k];
    const auto& y = tr.y[k];
    std::snprintf(
        buf, sizeof buf,
        "%.6f,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%u\n",
        tr.t[k], tr.u[k][0], tr.u[k][1], y[0], y[1], y[2], y[3], x[0], x[1], x[2], x[3], x[4], x[5],
        tr.flags[k]);
    f << buf;
  }
  util::writeFileAtomic(file, f.view());
}

OpenLoopSummary writeOpenLoopRun(const fs::path& dir, OpenLoopSummary s, const sim::Trace& tr,
                                 const std::vector<std::pair<std::string, std::string>>& inputs) {
  fs::create_directories(dir / file::kInputs);
  writeOpenLoopTraces(dir / file::kTraces, tr);
  for (const auto& y : tr.y)
    s.alpha_h.add(y[0]), s.alpha_v.add(y[1]), s.w_h.add(y[2]), s.w_v.add(y[3]);
  s.samples = tr.t.size();
  s.failed = tr.failed;
  s.failure = tr.failure;
  s.samples_at_limit = tr.samples_at_limit;
  json j;
  j["scenario"] = s.scenario;
  j["model"] = s.model;
  j["model_file"] = s.model_file;
  j["integrator"] = s.integrator;
  j["substeps"] = s.substeps;
  j["Ts"] = s.Ts;
  j["duration"] = s.duration;
  j["samples"] = s.samples;
  j["failed"] = s.failed;
  if (s.failed) j["failure"] = s.failure;
  j["alpha_h_rad"] = rangeJson(s.alpha_h), j["alpha_v_rad"] = rangeJson(s.alpha_v);
  j["w_h_rpm"] = rangeJson(s.w_h), j["w_v_rpm"] = rangeJson(s.w_v);
  for (int b = 0; b < 4; ++b) j["samples_at_limit"][kLimitNames[b]] = s.samples_at_limit[b];
  j["wall_time_s"] = s.wall_time_s;
  writeJsonFile(dir / file::kSummary, j);
  writeManifest(dir, newManifest(RunKind::SimulateOpenLoop, s.scenario, recordInputs(inputs, dir)));
  return s;
}

OpenLoopSummary readOpenLoopSummary(const fs::path& dir) {
  const fs::path p = dir / file::kSummary;
  const std::string f = p.string();
  const json j = readJsonFile(p);
  OpenLoopSummary s;
  try {
    s.scenario = j.at("scenario").get<std::string>();
    s.model = j.at("model").get<std::string>();
    s.model_file = j.at("model_file").get<std::string>();
    s.integrator = j.at("integrator").get<std::string>();
    s.substeps = j.at("substeps").get<int>();
    s.Ts = j.at("Ts").get<double>();
    s.duration = j.at("duration").get<double>();
    s.samples = j.at("samples").get<std::size_t>();
    s.failed = j.at("failed").get<bool>();
    s.failure = j.value("failure", "");
    s.wall_time_s = j.value("wall_time_s", 0.0);
    for (int b = 0; b < 4; ++b)
      s.samples_at_limit[b] = j.at("samples_at_limit").at(kLimitNames[b]).get<int>();
  } catch (const json::exception& e) {
    throw InputError(f, "",
                     std::string("expected the open-loop summary's keys (") + e.what() + ")");
  }
  s.alpha_h = rangeFrom(j, f, "alpha_h_rad"), s.alpha_v = rangeFrom(j, f, "alpha_v_rad");
  s.w_h = rangeFrom(j, f, "w_h_rpm"), s.w_v = rangeFrom(j, f, "w_v_rpm");
  return s;
}

}  // namespace tras::results
