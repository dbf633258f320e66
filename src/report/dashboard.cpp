// writeDashboard: the page around the data — sections for the views, the JSON blob in a
// <script type="application/json"> (every '<' escaped, so no text in it can end the element),
// then the inline style and script (dashboard_assets). Written atomically.
#include "report/dashboard.hpp"

#include <string>

#include <nlohmann/json.hpp>

#include "report/context.hpp"
#include "report/dashboard_assets.hpp"
#include "report/document.hpp"
#include "results/manifest.hpp"
#include "results/names.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace tras::report {
namespace {
namespace rf = results::file;

/// JSON text safe inside a <script> element: '<' as \u003c (only strings can hold one).
std::string scriptSafe(const std::string& json) {
  std::string s;
  s.reserve(json.size());
  for (char c : json) {
    if (c == '<')
      s += "\\u003c";
    else
      s += c;
  }
  return s;
}

struct View {
  const char* id;
  const char* title;
  const char* about;
};
constexpr View kViews[] = {
    {"history", "History", "Cost of every evaluation in run order, per phase, best so far."},
    {"parcoords", "Parallel coordinates", "Every evaluation across its parameters and cost."},
    {"slices", "Slices", "Cost against each parameter."},
    {"breakdown", "Cost per scenario", "The best evaluation of each phase (and the hovered one)."},
    {"feasibility", "Feasibility", "Feasible, infeasible and failed evaluations."},
    {"front", "Pareto front", "front.json: the non-dominated points, the picked one ringed."},
    {"responses", "Tuned responses", "Reference, output and control of the tuned controller."},
    {"tables", "Assessment", "tables.json: rows that are no result are marked."},
};

std::string page(const std::string& title, const std::string& data) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                  htmlEscape(title) + "</title>\n<style>\n" + detail::kDashboardStyle +
                  "</style>\n</head>\n<body>\n<h1>" + htmlEscape(title) +
                  "</h1>\n<p id=\"meta\"></p>\n<ul id=\"notes\" class=\"notes\"></ul>\n"
                  "<div class=\"controls\"><label><input type=\"checkbox\" id=\"logscale\"> "
                  "log-scale cost</label> <span id=\"filter\"></span> <span class=\"msg\">"
                  "Hover a mark for its parameters.</span></div>\n";
  for (const View& v : kViews)
    h += std::string("<section id=\"view-") + v.id + "\">\n<h2>" + v.title +
         "</h2>\n<p class=\"msg\">" + v.about + "</p>\n<div id=\"" + v.id +
         "\"></div>\n</section>\n";
  h += "<div id=\"tip\"></div>\n<pre id=\"dash-status\">DASH-PENDING (the script did not "
       "run)</pre>\n"
       "<script type=\"application/json\" id=\"dash-data\">" +
       scriptSafe(data) + "</script>\n<script>\n" + detail::kDashboardScript +
       "</script>\n</body>\n</html>\n";
  return h;
}

}  // namespace

DashboardResult writeDashboard(const std::string& run_dir) {
  const fs::path dir(run_dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(run_dir, "", "expected a tune run directory, which does not exist");
  if (!results::hasManifest(dir) || results::readManifest(dir).kind != results::RunKind::Tune)
    throw InputError(run_dir, rf::kManifest,
                     "expected a tune run (manifest kind \"tune\"): the dashboard shows a "
                     "campaign's evaluations");
  const std::string data = dashboardData(run_dir);
  const nlohmann::json d = nlohmann::json::parse(data);  // for the counts reported
  DashboardResult r;
  r.file = (dir / rf::kDashboardHtml).string();
  if (d.contains("evals")) r.evaluations = d["evals"].value("n", std::size_t{0});
  if (d["front"].is_object()) r.front_points = d["front"]["points"].size();
  if (d.contains("runs")) r.runs = d["runs"].size();
  for (const auto& n : d["notes"]) r.notes.push_back(n.get<std::string>());
  const std::string title = "Dashboard: campaign " + d.value("campaign", std::string()) + ", run " +
                            d.value("run", std::string());
  util::writeFileAtomic(r.file, page(title, data));
  return r;
}

}  // namespace tras::report
