#include "results/rig_run.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "results/json_util.hpp"
#include "results/names.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::results {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
const char* const kRigJson = file::kRigJson;
const char* const kTimingCsv = file::kTiming;

json statsJson(const TimingStats& s) {
  return {{"p50_us", num(s.p50_us)},
          {"p99_us", num(s.p99_us)},
          {"max_us", num(s.max_us)},
          {"mean_us", num(s.mean_us)},
          {"n", s.n}};
}

TimingStats statsFrom(const json& j, const std::string& f, const char* key) {
  if (!j.contains(key) || !j.at(key).is_object())
    throw InputError(f, key, "an object {p50_us, p99_us, max_us, mean_us, n}");
  const json& o = j.at(key);
  TimingStats s;
  s.p50_us = number(o, "p50_us"), s.p99_us = number(o, "p99_us");
  s.max_us = number(o, "max_us"), s.mean_us = number(o, "mean_us");
  s.n = o.value("n", std::size_t{0});
  return s;
}
}  // namespace

void writeRigSummary(const fs::path& dir, const RigSummary& s) {
  json j;
  j["format"] = kRigFormat;
  j["role"] = s.role;
  j["scenario"] = s.scenario;
  j["gain_file"] = s.gain_file;
  j["controller_kind"] = s.controller_kind;
  j["Ts"] = s.Ts;
  j["samples_planned"] = s.samples_planned;
  j["samples_run"] = s.samples_run;
  j["stop_reason"] = s.stop_reason;
  j["stop_detail"] = s.stop_detail;
  j["realtime"] = {{"sched_fifo", s.sched_fifo},
                   {"priority", s.priority},
                   {"mlockall", s.mlockall},
                   {"note", s.realtime_note}};
  j["period_error"] = statsJson(s.period_error);
  j["wake_late"] = statsJson(s.wake_late);
  j["latency"] = statsJson(s.latency);
  j["compute"] = statsJson(s.compute);
  j["misses"] = s.misses;
  j["lost"] = s.lost;
  j["late"] = s.late;
  j["bad_datagrams"] = s.bad_datagrams;
  j["final_command"] = {s.final_command[0], s.final_command[1]};
  j["stop_datagrams_sent"] = s.stop_datagrams_sent;
  writeJsonFile(dir / kRigJson, j);
}

RigSummary readRigSummary(const fs::path& dir) {
  const fs::path p = dir / kRigJson;
  const json j = readJsonFile(p);
  const std::string f = p.string();
  if (!j.is_object() || j.value("format", "") != kRigFormat)
    throw InputError(f, "format", std::string("'") + std::string(kRigFormat) + "'");
  RigSummary s;
  try {
    s.role = j.at("role").get<std::string>();
    s.scenario = j.at("scenario").get<std::string>();
    s.gain_file = j.at("gain_file").get<std::string>();
    s.controller_kind = j.at("controller_kind").get<std::string>();
    s.Ts = j.at("Ts").get<double>();
    s.samples_planned = j.at("samples_planned").get<std::uint32_t>();
    s.samples_run = j.at("samples_run").get<std::uint32_t>();
    s.stop_reason = j.at("stop_reason").get<std::string>();
    s.stop_detail = j.at("stop_detail").get<std::string>();
    const json& rt = j.at("realtime");
    s.sched_fifo = rt.at("sched_fifo").get<bool>();
    s.priority = rt.at("priority").get<int>();
    s.mlockall = rt.at("mlockall").get<bool>();
    s.realtime_note = rt.at("note").get<std::string>();
    s.misses = j.at("misses").get<std::uint32_t>();
    s.lost = j.at("lost").get<std::uint32_t>();
    s.late = j.at("late").get<std::uint32_t>();
    s.bad_datagrams = j.at("bad_datagrams").get<std::uint32_t>();
    s.final_command = {j.at("final_command").at(0).get<double>(),
                       j.at("final_command").at(1).get<double>()};
    s.stop_datagrams_sent = j.at("stop_datagrams_sent").get<std::uint32_t>();
  } catch (const json::exception& e) {
    throw InputError(f, "", std::string("expected the rig summary's keys (") + e.what() + ")");
  }
  s.period_error = statsFrom(j, f, "period_error");
  s.wake_late = statsFrom(j, f, "wake_late");
  s.latency = statsFrom(j, f, "latency");
  s.compute = statsFrom(j, f, "compute");
  return s;
}

void writeTimingCsv(const fs::path& dir, const std::vector<TimingRow>& rows) {
  std::ostringstream f;
  for (std::size_t i = 0; i < kTimingColumns.size(); ++i) f << (i ? "," : "") << kTimingColumns[i];
  f << "\n";
  char buf[256];
  const std::int64_t t0 = rows.empty() ? 0 : rows.front().scheduled_ns;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TimingRow& r = rows[i];
    const double late = 1e-3 * static_cast<double>(r.wake_ns - r.scheduled_ns);
    std::string period, latency;
    if (i > 0) period = std::to_string(1e-3 * static_cast<double>(r.wake_ns - rows[i - 1].wake_ns));
    if (r.latency_ns >= 0) latency = std::to_string(1e-3 * static_cast<double>(r.latency_ns));
    std::snprintf(buf, sizeof buf, "%u,%.6f,%.3f,%s,%s,%.3f,%d\n", r.k,
                  1e-9 * static_cast<double>(r.scheduled_ns - t0), late, period.c_str(),
                  latency.c_str(), 1e-3 * static_cast<double>(r.compute_ns), r.miss ? 1 : 0);
    f << buf;
  }
  util::writeFileAtomic(dir / kTimingCsv, f.view());
}

void writeColumnsCsv(const fs::path& file, const std::vector<std::string>& names,
                     const std::vector<std::vector<double>>& columns) {
  std::ostringstream f;
  for (std::size_t i = 0; i < names.size(); ++i) f << (i ? "," : "") << names[i];
  f << "\n";
  const std::size_t n = columns.empty() ? 0 : columns.front().size();
  char buf[40];
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      std::snprintf(buf, sizeof buf, "%.10g", columns[c][k]);
      f << (c ? "," : "") << buf;
    }
    f << "\n";
  }
  util::writeFileAtomic(file, f.view());
}

}  // namespace tras::results
