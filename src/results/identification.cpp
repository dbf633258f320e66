#include "results/identification.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "results/json_util.hpp"
#include "results/names.hpp"
#include "util/error.hpp"

namespace tras::results {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
json staticJson(const StaticFitRecord& f) {
  json e{{"name", f.name}, {"degree", f.degree},       {"coefficients", f.coefficients},
         {"rms", f.rms},   {"max_error", f.max_error}, {"monotone", f.monotone}};
  if (!f.paper_equation.empty())
    e["paper"] = {{"equation", f.paper_equation},
                  {"coefficients", f.paper_coefficients},
                  {"rms", f.paper_rms},
                  {"max_error", f.paper_max_error}};
  return e;
}

StaticFitRecord staticFrom(const json& e) {
  StaticFitRecord f;
  f.name = e.at("name").get<std::string>();
  f.degree = e.at("degree").get<int>();
  f.coefficients = e.at("coefficients").get<std::vector<double>>();
  f.rms = number(e, "rms"), f.max_error = number(e, "max_error");
  f.monotone = e.at("monotone").get<bool>();
  if (e.contains("paper")) {
    const json& p = e["paper"];
    f.paper_equation = p.at("equation").get<std::string>();
    f.paper_coefficients = p.at("coefficients").get<std::vector<double>>();
    f.paper_rms = number(p, "rms"), f.paper_max_error = number(p, "max_error");
  }
  return f;
}

json dynamicJson(const DynamicRecord& d) {
  json je = json::array();
  for (const auto& e : d.estimates)
    je.push_back({{"key", e.key},
                  {"unit", e.unit},
                  {"initial", e.initial},
                  {"value", e.value},
                  {"std_error", num(e.std_error)},
                  {"lower", num(e.lower)},
                  {"upper", num(e.upper)},
                  {"spread", num(e.spread)},
                  {"at_bound", e.at_bound}});
  json jd;
  jd["estimates"] = je;
  jd["delay_samples_h"] = d.delay_h;
  jd["delay_samples_v"] = d.delay_v;
  jd["delay_search"] = json::array();
  for (const auto& t : d.delay_search)
    jd["delay_search"].push_back({{"delay_h", t.h}, {"delay_v", t.v}, {"cost", t.cost}});
  jd["correlation"] = d.correlation;
  jd["warnings"] = d.warnings;
  jd["data_warnings"] = d.data_warnings;
  jd["data_alignment"] = d.data_alignment;
  jd["cost"] = {{"initial", d.cost_initial},
                {"final", d.cost_final},
                {"sigma2", d.sigma2},
                {"residuals", d.residuals}};
  jd["iterations"] = d.iterations;
  jd["termination"] = d.termination;
  jd["segments"] = d.segments;
  jd["segment_s"] = d.segment_s;
  jd["estimation_file"] = d.estimation_file;
  jd["samples"] = {
      {"estimation", d.samples_estimation}, {"validation", d.samples_validation}, {"Ts", d.Ts}};
  json jf = json::object();
  for (const auto& f : d.fit) {
    jf[f.output] = {{"estimation_pct", f.estimation_pct},
                    {"k_step_estimation_pct", f.k_step_estimation_pct},
                    {"estimation_free_run_pct", num(f.estimation_free_pct)},
                    {"horizon_pct", json::array()}};
    for (double v : f.horizon_pct) jf[f.output]["horizon_pct"].push_back(num(v));
    if (std::isfinite(f.validation_pct))
      jf[f.output]["validation_pct"] = f.validation_pct,
      jf[f.output]["k_step_validation_pct"] = f.k_step_validation_pct;
  }
  jd["fit"] = jf;
  jd["k_step"] = d.k_step;
  jd["wall_s"] = d.wall_s;
  jd["covariance_s"] = d.covariance_s;
  jd["delay_search_s"] = d.delay_search_s;
  jd["final_s"] = d.final_s;
  jd["bootstrap_s"] = d.bootstrap_s;
  jd["lead_in_s"] = d.lead_in_s;
  jd["horizons_s"] = d.horizons_s;
  jd["horizons_data"] = d.horizons_data;
  jd["bootstrap_refits"] = d.bootstrap_refits;
  jd["uncertainty_file"] = d.uncertainty_file;
  return jd;
}

DynamicRecord dynamicFrom(const json& jd) {
  DynamicRecord d;
  for (const json& e : jd.at("estimates")) {
    ParameterEstimate pe{e.at("key").get<std::string>(),
                         e.at("unit").get<std::string>(),
                         number(e, "initial"),
                         number(e, "value"),
                         number(e, "std_error"),
                         number(e, "lower"),
                         number(e, "upper")};
    if (e.contains("spread")) pe.spread = number(e, "spread");
    if (e.contains("at_bound")) pe.at_bound = e.at("at_bound").get<bool>();
    d.estimates.push_back(pe);
  }
  // Runs before per-input delays wrote one delay for both inputs.
  if (jd.contains("delay_samples")) {
    d.delay_h = d.delay_v = jd.at("delay_samples").get<int>();
  } else {
    d.delay_h = jd.at("delay_samples_h").get<int>();
    d.delay_v = jd.at("delay_samples_v").get<int>();
  }
  for (const json& e : jd.at("delay_search")) {
    if (e.contains("delay")) {
      const int dl = e.at("delay").get<int>();
      d.delay_search.push_back({dl, dl, number(e, "cost")});
    } else {
      d.delay_search.push_back(
          {e.at("delay_h").get<int>(), e.at("delay_v").get<int>(), number(e, "cost")});
    }
  }
  d.correlation = jd.at("correlation").get<std::vector<std::vector<double>>>();
  d.warnings = jd.at("warnings").get<std::vector<std::string>>();
  d.data_warnings = jd.at("data_warnings").get<std::vector<std::string>>();
  if (jd.contains("data_alignment"))
    d.data_alignment = jd.at("data_alignment").get<std::vector<std::string>>();
  const json& c = jd.at("cost");
  d.cost_initial = number(c, "initial"), d.cost_final = number(c, "final");
  d.sigma2 = number(c, "sigma2"), d.residuals = c.at("residuals").get<std::size_t>();
  d.iterations = jd.at("iterations").get<int>();
  d.termination = jd.at("termination").get<std::string>();
  d.segments = jd.at("segments").get<std::size_t>();
  d.segment_s = number(jd, "segment_s");
  d.estimation_file = jd.at("estimation_file").get<std::string>();
  const json& s = jd.at("samples");
  d.samples_estimation = s.at("estimation").get<std::size_t>();
  d.samples_validation = s.at("validation").get<std::size_t>();
  d.Ts = number(s, "Ts");
  for (const char* y : kOutputNames)
    if (jd.at("fit").contains(y)) {
      const json& f = jd["fit"][y];
      OutputFit of;
      of.output = y;
      of.estimation_pct = number(f, "estimation_pct");
      of.k_step_estimation_pct = number(f, "k_step_estimation_pct");
      of.validation_pct = number(f, "validation_pct");
      of.k_step_validation_pct = number(f, "k_step_validation_pct");
      if (f.contains("estimation_free_run_pct"))
        of.estimation_free_pct = number(f, "estimation_free_run_pct");
      if (f.contains("horizon_pct"))
        for (const json& v : f.at("horizon_pct"))
          of.horizon_pct.push_back(v.is_null() ? std::nan("") : v.get<double>());
      d.fit.push_back(std::move(of));
    }
  d.k_step = jd.at("k_step").get<int>();
  d.wall_s = number(jd, "wall_s"), d.covariance_s = number(jd, "covariance_s");
  auto opt = [&](const char* k, double& v) {
    if (jd.contains(k)) v = number(jd, k);
  };
  opt("delay_search_s", d.delay_search_s), opt("final_s", d.final_s);
  opt("bootstrap_s", d.bootstrap_s), opt("lead_in_s", d.lead_in_s);
  if (jd.contains("horizons_s")) d.horizons_s = jd.at("horizons_s").get<std::vector<double>>();
  if (jd.contains("horizons_data")) d.horizons_data = jd.at("horizons_data").get<std::string>();
  if (jd.contains("bootstrap_refits")) d.bootstrap_refits = jd.at("bootstrap_refits").get<int>();
  if (jd.contains("uncertainty_file"))
    d.uncertainty_file = jd.at("uncertainty_file").get<std::string>();
  return d;
}
}  // namespace

void writeIdentification(const fs::path& dir, const IdentificationRecord& r) {
  json j;
  j["format"] = kIdentificationFormat;
  j["config"] = r.config;
  j["name"] = r.name;
  j["description"] = r.description;
  j["base_model"] = r.base_model;
  j["model_file"] = r.model_file;
  if (r.has_static) {
    j["static_options"] = {{"degree", r.static_degree},
                           {"monotone", r.static_monotone},
                           {"loss", r.static_loss},
                           {"use_in_model", r.static_in_model}};
    json js = json::array();
    for (const auto& f : r.static_fits) js.push_back(staticJson(f));
    j["static"] = js;
    j["timings"]["static_s"] = r.static_s;
  }
  if (r.dynamic) {
    j["dynamic"] = dynamicJson(*r.dynamic);
    j["timings"]["dynamic_fit_s"] = r.dynamic->wall_s;
    j["timings"]["covariance_s"] = r.dynamic->covariance_s;
  }
  j["warnings"] = r.warnings;
  j["timings"]["total_s"] = r.total_s;
  writeJsonFile(dir / file::kIdentification, j);
}

IdentificationRecord readIdentification(const fs::path& dir) {
  const fs::path p = dir / file::kIdentification;
  const json j = readJsonFile(p);
  IdentificationRecord r;
  try {
    if (j.at("format").get<std::string>() != kIdentificationFormat)
      throw InputError(p.string(), "format", "expected " + std::string(kIdentificationFormat));
    r.config = j.at("config").get<std::string>();
    r.name = j.at("name").get<std::string>();
    r.description = j.at("description").get<std::string>();
    r.base_model = j.at("base_model").get<std::string>();
    r.model_file = j.at("model_file").get<std::string>();
    r.has_static = j.contains("static");
    if (r.has_static) {
      const json& o = j.at("static_options");
      r.static_degree = o.at("degree").get<int>();
      r.static_monotone = o.at("monotone").get<bool>();
      r.static_loss = o.at("loss").get<std::string>();
      r.static_in_model = o.at("use_in_model").get<bool>();
      for (const json& e : j["static"]) r.static_fits.push_back(staticFrom(e));
      r.static_s = number(j.at("timings"), "static_s");
    }
    if (j.contains("dynamic")) r.dynamic = dynamicFrom(j["dynamic"]);
    r.warnings = j.at("warnings").get<std::vector<std::string>>();
    r.total_s = number(j.at("timings"), "total_s");
  } catch (const json::exception& e) {
    throw InputError(p.string(), "",
                     std::string("expected identification.json's keys (") + e.what() + ")");
  }
  return r;
}

}  // namespace tras::results
