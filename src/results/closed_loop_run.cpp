#include "results/closed_loop_run.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "results/json_util.hpp"
#include "results/names.hpp"
#include "util/atomic_file.hpp"
#include "results/verdict.hpp"
#include "util/error.hpp"

namespace tras::results {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
// metrics.json names of the PlaneMetrics fields, in the file's order.
struct Field {
  const char* name;
  double metrics::PlaneMetrics::*member;
};
constexpr Field kFields[] = {{"rise_time_s", &metrics::PlaneMetrics::rise_time},
                             {"settling_time_s", &metrics::PlaneMetrics::settling_time},
                             {"overshoot_pct", &metrics::PlaneMetrics::overshoot},
                             {"undershoot_pct", &metrics::PlaneMetrics::undershoot},
                             {"peak", &metrics::PlaneMetrics::peak},
                             {"peak_time_s", &metrics::PlaneMetrics::peak_time},
                             {"steady_state_error", &metrics::PlaneMetrics::steady_state_error},
                             {"iae", &metrics::PlaneMetrics::iae},
                             {"ise", &metrics::PlaneMetrics::ise},
                             {"itae", &metrics::PlaneMetrics::itae},
                             {"iac", &metrics::PlaneMetrics::iac},
                             {"tv", &metrics::PlaneMetrics::tv},
                             {"u_max", &metrics::PlaneMetrics::u_max},
                             {"sat_fraction", &metrics::PlaneMetrics::sat_fraction}};

metrics::PlaneMetrics planeFrom(const json& j, const std::string& file, const char* plane) {
  if (!j.is_object()) throw InputError(file, plane, "expected the plane's metrics object");
  metrics::PlaneMetrics m;
  for (const Field& f : kFields) {
    if (!j.contains(f.name))
      throw InputError(file, std::string(plane) + "." + f.name, "expected this metric");
    m.*f.member = number(j, f.name);
  }
  m.valid = j.value("valid", false);
  m.failure = j.value("failure", "");
  m.risen = j.value("risen", false);
  m.settled = j.value("settled", false);
  return m;
}

void writeMetricsCsv(const fs::path& file, const ClosedLoopRecord& r) {
  std::ostringstream f;
  f << csvHeader(kMetricsCsvColumns);
  for (int p = 0; p < 2; ++p) {
    const auto& m = p == 0 ? r.horizontal : r.vertical;
    f << kPlaneNames[p] << ',' << m.rise_time << ',' << m.settling_time << ',' << m.overshoot << ','
      << m.iae << ',' << m.ise << ',' << m.itae << ',' << m.iac << ',' << m.tv << ',' << m.u_max
      << ',' << m.sat_fraction << ',' << m.settled << "\n";
  }
  util::writeFileAtomic(file, f.view());
}
}  // namespace

json metricsJson(const metrics::PlaneMetrics& m) {
  json j = {{"valid", m.valid}, {"failure", m.failure}, {"risen", m.risen}, {"settled", m.settled}};
  for (const Field& f : kFields) j[f.name] = m.*f.member;
  j["cost_st_plus_ov"] = metrics::cost(m);
  return j;
}

double metricValue(const metrics::PlaneMetrics& m, std::string_view name) {
  for (const Field& f : kFields)
    if (name == f.name) return m.*f.member;
  if (name == "settled") return m.settled ? 1.0 : 0.0;
  return std::numeric_limits<double>::quiet_NaN();
}

void writeClosedLoopTraces(const fs::path& file, const sim::ClosedLoopTrace& tr) {
  std::ostringstream f;
  f << csvHeader(kClosedLoopTraceColumns);
  char buf[1024];
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    const auto& x = tr.x[k];
    const auto& e = tr.est[k];
    const auto& ym = tr.y_meas[k];
    std::snprintf(buf, sizeof buf,
                  "%.6f,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                  "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                  "%.10g,%.10g,%.10g,%.10g,%u\n",
                  tr.t[k], tr.r[k][0], tr.r[k][1], tr.y_seen[k][0], tr.y_seen[k][1], ym[0], ym[1],
                  ym[2], ym[3], x[0], x[1], x[2], x[3], x[4], x[5], tr.u[k][0], tr.u[k][1],
                  tr.u_sat[k][0], tr.u_sat[k][1], tr.u_plant[k][0], tr.u_plant[k][1], e.x_hat[0],
                  e.x_hat[1], e.x_hat[2], e.x_hat[3], e.x_hat[4], e.x_hat[5], e.x_a[0], e.x_a[1],
                  tr.flags[k]);
    f << buf;
  }
  util::writeFileAtomic(file, f.view());
}

void writeClosedLoopRun(const fs::path& dir, const ClosedLoopRecord& r,
                        const sim::ClosedLoopTrace& tr,
                        const std::vector<std::pair<std::string, std::string>>& inputs) {
  fs::create_directories(dir / file::kInputs);
  writeClosedLoopTraces(dir / file::kTraces, tr);
  json j;
  j["scenario"] = r.scenario;
  j["controller"] = r.controller;
  j["controller_kind"] = r.controller_kind;
  j["model"] = r.model;
  j["failed"] = r.failed;
  j["failure"] = r.failure;
  j["penalty"] = r.penalty;
  j["settling_band"] = r.settling_band;
  j["settling_convention"] = r.settling_measured_final ? "measured_final" : "reference";
  j["horizontal"] = metricsJson(r.horizontal);
  j["vertical"] = metricsJson(r.vertical);
  j["horizontal"]["iae_standing_still"] = standingStillIae(tr, 0);
  j["vertical"]["iae_standing_still"] = standingStillIae(tr, 1);
  j["wall_time_s"] = r.wall_time_s;
  writeJsonFile(dir / file::kMetricsJson, j);
  writeMetricsCsv(dir / file::kMetricsCsv, r);
  Manifest m = newManifest(RunKind::SimulateClosedLoop, r.scenario, recordInputs(inputs, dir));
  m.controller_kind = r.controller_kind;
  writeManifest(dir, std::move(m));
}

ClosedLoopRecord readClosedLoopRecord(const fs::path& dir) {
  const fs::path p = dir / file::kMetricsJson;
  const json j = readJsonFile(p);
  const std::string f = p.string();
  if (!j.is_object()) throw InputError(f, "", "expected a JSON object");
  ClosedLoopRecord r;
  try {
    r.scenario = j.at("scenario").get<std::string>();
    r.controller = j.at("controller").get<std::string>();
    r.controller_kind = j.at("controller_kind").get<std::string>();
    r.model = j.at("model").get<std::string>();
    r.failed = j.at("failed").get<bool>();
    r.failure = j.at("failure").get<std::string>();
    r.penalty = j.at("penalty").get<double>();
    r.settling_band = j.at("settling_band").get<double>();
    r.settling_measured_final = j.at("settling_convention").get<std::string>() == "measured_final";
    r.wall_time_s = j.value("wall_time_s", 0.0);
  } catch (const json::exception& e) {
    throw InputError(f, "", std::string("expected the closed-loop run's keys (") + e.what() + ")");
  }
  r.horizontal = planeFrom(j.value("horizontal", json()), f, "horizontal");
  r.vertical = planeFrom(j.value("vertical", json()), f, "vertical");
  for (int p = 0; p < 2; ++p) {
    const json& pj = j.at(kPlaneNames[p]);
    if (pj.contains("iae_standing_still")) r.still_iae[p] = number(pj, "iae_standing_still");
  }
  return r;
}

}  // namespace tras::results
