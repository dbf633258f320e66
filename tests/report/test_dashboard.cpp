// The campaign dashboard (report/dashboard.hpp): its data from a synthetic tune run (journal with
// failed and infeasible evaluations, per-scenario costs, best.json, best/ runs, front.json,
// tables.json), the page's self-containment, and the page in headless Chromium: the script runs
// without an error, every view has its marks (one per journal row), hovering and brushing work.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include <nlohmann/json.hpp>

#include "report/dashboard.hpp"
#include "report/report.hpp"
#include "results/tables.hpp"
#include "results/tuning_files.hpp"
#include "tests/report/chromium.hpp"
#include "tests/report/fixtures.hpp"
#include "util/error.hpp"

namespace tras::report {
namespace {
using namespace tras::report::test;
using nlohmann::json;

constexpr int kEvals = 12;  // 8 horizontal (#3 failed, #5 infeasible), 4 vertical (#10 failed)

bool failedEval(int i) {
  return i == 3 || i == 10;
}

/// A tune run: manifest, journal, best.json, best/<scenario>/ runs; front.json and tables.json
/// on request.
fs::path writeTuneRun(const std::string& name, bool front, bool tables) {
  const fs::path d = freshDir(name) / "paper_pso" / "r1";
  fs::create_directories(d);
  writeFile(d / "paper_pso.yaml", "format: tras-campaign/1\nname: paper_pso\n");
  std::string j =
      "{\"type\":\"header\",\"format\":\"tras-journal/1\",\"campaign\":\"paper_pso\","
      "\"file\":\"paper_pso.yaml\",\"hash\":\"0123456789abcdef\",\"tuner\":\"pso\","
      "\"seed\":7,\"budget\":8,\"mode\":\"decoupled\"}\n";
  for (int i = 0; i < kEvals; ++i) {
    const bool h = i < 8;
    json e = {{"type", "eval"},
              {"index", i},
              {"phase", h ? "horizontal" : "vertical"},
              {"iteration", static_cast<unsigned>(h ? i / 4 : (i - 8) / 2)}};
    const double cost = h ? 5.0 - 0.4 * i : 3.0 - 0.2 * (i - 8);
    if (h) {
      e["x"] = {0.1 * i, 0.2};
      e["parameters"] = {{"horizontal.Q11", std::pow(10.0, 1 + 0.5 * i)},
                         {"horizontal.R", 0.1 * (i + 1)}};
    } else {
      e["x"] = {0.1 * i};
      e["parameters"] = {{"vertical.Q11", 100.0 + 50 * (i - 8)}};
    }
    const bool fail = failedEval(i);
    e["status"] = fail ? (h ? "run_failed" : "design_failed") : "ok";
    if (fail) e["failure"] = "diverged at t = 1.5 s";
    e["cost"] = fail ? json(nullptr) : json(cost);
    e["violation"] = fail ? 7.0 : i == 5 ? 0.3 : 0.0;
    e["violated"] = fail     ? json::array({"stability"})
                    : i == 5 ? json::array({"overshoot"})
                             : json::array();
    e["scenarios"] = json::array();
    e["scenarios"].push_back({{"file", "paper_step.yaml"},
                              {"status", fail ? "run_failed" : "ok"},
                              {"cost", fail ? json(nullptr) : json(0.4 * cost)}});
    e["scenarios"].push_back({{"file", "paper_square.yaml"},
                              {"status", fail ? "run_failed" : "ok"},
                              {"cost", fail ? json(nullptr) : json(0.6 * cost)}});
    j += e.dump() + "\n";
  }
  writeFile(d / "journal.jsonl", j);
  results::BestRecord best{"paper_pso", "0123456789abcdef", "pso", "best_controller.yaml", 7, {},
                           {}};
  results::BestPhase ph{
      "horizontal", {{"horizontal.Q11", 1e4}, {"horizontal.R", 0.8}}, {0.7, 0.2}, 2.2, 8, 2};
  ph.requirements = true;
  ph.feasible_evaluations = 6;
  ph.violated_counts = {{"overshoot", 1}, {"stability", 1}};
  ph.most_violated = "overshoot";
  best.phases.push_back(ph);
  best.tuned_on_scenarios.push_back({"paper_step.yaml", "ok", 1.5, {1, 2, 3}, {4, 5, 6}});
  best.tuned_on_scenarios.push_back({"paper_square.yaml", "run_failed", 1000, {}, {}});
  results::writeBest(d / "best.json", best);
  writeClosedRun(d / "best" / "paper_step", "paper-step", "best", "dilqrc", 1.0, false);
  writeClosedRun(d / "best" / "paper_square", "paper-square", "best", "dilqrc", 1.5, false);
  if (front)
    writeFile(d / "front.json",
              "{\"format\":\"tras-front/1\",\"objectives\":[\"st_ov\",\"iac\"],"
              "\"parameters\":[\"q11\",\"r\"],\"points\":["
              "{\"x\":[10,1],\"f\":[1.0,9.0],\"violation\":0.0},"
              "{\"x\":[20,1],\"f\":[2.0,6.0],\"violation\":0.0},"
              "{\"x\":[30,1],\"f\":[3.0,4.0],\"violation\":0.0},"
              "{\"x\":[40,1],\"f\":[4.0,3.5],\"violation\":0.2},"
              "{\"x\":[50,1],\"f\":[6.0,3.0],\"violation\":0.0}],"
              "\"picked\":2,\"pick_rule\":\"knee\"}\n");
  if (tables) {
    results::AssessmentTables t{"paper_pso", "DILQRC", {"DILQRC: tuned"}, {}, {}, {}};
    results::MetricRow ok{"DILQRC", "horizontal", false, false, {1.25}, {1.22}};
    results::MetricRow bad{"CCPIDC", "horizontal", true, false, {9.0}, {1.0}};
    bad.failure = "diverged";
    t.tables.push_back({"Table 4", "paper_step", "step", {"rt"}, {ok, bad}});
    results::writeTables(d, t);
  }
  writeManifest(d, results::RunKind::Tune, "paper_pso");
  return d;
}

TEST(Dashboard, DataComesFromTheRunFilesColumnWise) {
  const fs::path d = writeTuneRun("dash-data", true, true);
  const json j = json::parse(dashboardData(d.string()));
  EXPECT_EQ(j["format"], "tras-dashboard/1");
  EXPECT_EQ(j["tuner"], "pso");
  EXPECT_EQ(j["seed"], 7);
  const json& e = j["evals"];
  ASSERT_EQ(e["n"], kEvals);
  EXPECT_EQ(j["parameters"], (json{"horizontal.Q11", "horizontal.R", "vertical.Q11"}));
  EXPECT_EQ(j["phases"], (json{"horizontal", "vertical"}));
  EXPECT_EQ(j["scenarios"], (json{"paper_step.yaml", "paper_square.yaml"}));
  for (int i = 0; i < kEvals; ++i) {
    ASSERT_EQ(e["cost"][i].is_null(), failedEval(i)) << i;
    if (!failedEval(i)) {
      const double cost = i < 8 ? 5.0 - 0.4 * i : 3.0 - 0.2 * (i - 8);
      EXPECT_NEAR(e["cost"][i].get<double>(), cost, 1e-5 * cost);
      EXPECT_NEAR(e["scenario_cost"][1][i].get<double>(), 0.6 * cost, 1e-5 * cost);
    }
    // every column has one entry per evaluation; a phase's other parameters are null
    EXPECT_EQ(e["params"][2][i].is_null(), i < 8) << i;
    EXPECT_EQ(e["params"][0][i].is_null(), i >= 8) << i;
  }
  EXPECT_NEAR(e["params"][0][4].get<double>(), 1000.0, 1e-6);
  EXPECT_NEAR(e["violation"][5].get<double>(), 0.3, 1e-12);
  EXPECT_EQ(j["requirement_names"], (json{"stability", "overshoot"}));
  EXPECT_EQ(e["violated"][5], json::array({1}));
  EXPECT_EQ(e["failure"]["3"], "diverged at t = 1.5 s");
  EXPECT_EQ(j["statuses"], (json{"ok", "run_failed", "design_failed"}));
  // best.json, the front, tables.json
  EXPECT_EQ(j["best"]["tuned"][1]["status"], "run_failed");
  EXPECT_EQ(j["best"]["phases"][0]["most_violated"], "overshoot");
  EXPECT_EQ(j["front"]["points"].size(), 5u);
  EXPECT_EQ(j["front"]["picked"], 2);
  EXPECT_NEAR(j["front"]["points"][3]["violation"].get<double>(), 0.2, 1e-12);
  ASSERT_EQ(j["tables"].size(), 1u);
  EXPECT_EQ(j["tables"][0]["rows"][0]["result"], true);
  EXPECT_EQ(j["tables"][0]["rows"][1]["result"], false);
  EXPECT_NE(j["tables"][0]["rows"][1]["why"].get<std::string>().find("diverged"),
            std::string::npos);
  // best/ runs: 1001 samples downsampled by 2 (first and last kept)
  ASSERT_EQ(j["runs"].size(), 2u);
  const json& r = j["runs"][0];
  EXPECT_EQ(r["label"], "best/paper_square");
  EXPECT_EQ(r["samples"], 1001);
  ASSERT_EQ(r["t"].size(), 501u);
  EXPECT_LE(r["t"].size(), kDashboardTracePoints);
  EXPECT_NEAR(r["t"][1].get<double>(), 0.02, 1e-12);
  EXPECT_NEAR(r["t"][500].get<double>(), 10.0, 1e-12);
  EXPECT_NEAR(r["alpha_h"][100].get<double>(), alphaH(2.0, 1.5), 1e-6);
  EXPECT_NEAR(r["u_h"][0].get<double>(), 1.0, 1e-12);  // at the plant (saturated)
  EXPECT_NEAR(r["horizontal"]["sat_fraction"].get<double>(), 0.04, 1e-12);
  EXPECT_EQ(r["horizontal"]["verdict"], "");
  EXPECT_TRUE(j["notes"].empty()) << j["notes"].dump();
}

TEST(Dashboard, PageIsSelfContainedAndWrittenWithTheReport) {
  const fs::path d = writeTuneRun("dash-page", false, false);
  ReportOptions o;
  o.figures = false;
  const ReportResult r = writeReport(d.string(), o);
  ASSERT_EQ(r.dashboard, (d / "dashboard.html").string());
  EXPECT_NE(slurp(d / "report.md").find("[dashboard.html](dashboard.html)"), std::string::npos);
  const std::string html = slurp(d / "dashboard.html");
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("id=\"dash-data\""), std::string::npos);
  EXPECT_LT(html.size(), 200000u);
  // the listing of the run leaves the dashboard out, as the report
  const results::Manifest m = results::readManifest(d);
  for (const auto& f : m.files) EXPECT_NE(f, "dashboard.html");
}

TEST(Dashboard, BadFrontIsANoteAndOtherRunsAreRefused) {
  const fs::path d = writeTuneRun("dash-bad", false, false);
  writeFile(d / "front.json",
            "{\"format\":\"tras-front/1\",\"objectives\":[\"a\",\"b\"],"
            "\"parameters\":[],\"points\":[{\"f\":[1]}]}");
  const DashboardResult r = writeDashboard(d.string());
  EXPECT_EQ(r.evaluations, static_cast<std::size_t>(kEvals));
  EXPECT_EQ(r.front_points, 0u);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("points[0].f"), std::string::npos) << r.notes[0];
  EXPECT_NE(r.notes[0].find("expected 2 objective values"), std::string::npos) << r.notes[0];
  const fs::path c = freshDir("dash-closed") / "run";
  writeClosedRun(c, "paper-step", "x", "dilqrc", 1.0);
  EXPECT_THROW(writeDashboard(c.string()), InputError);
  EXPECT_THROW(writeDashboard((c / "nope").string()), InputError);
}

// After the dashboard's own script: hover the first failed history mark and the first front
// point, brush the first parameter axis over its upper part, then report what the page shows.
const char* kProbe = R"(<script>
window.__errors = [];
window.addEventListener('error', function (e) { window.__errors.push(String(e.message || e.type)); }, true);
var __ce = console.error; console.error = function () { window.__errors.push('console.error'); __ce.apply(console, arguments); };
window.addEventListener('load', function () {
  var out = [];
  try {
    var m = document.querySelector('#history .mk.fail');
    m.dispatchEvent(new MouseEvent('mouseover', {bubbles: true, clientX: 50, clientY: 50}));
    var tip = document.getElementById('tip');
    out.push('tip=' + (tip.style.display === 'block' && tip.textContent.indexOf('diverged') >= 0 ? 1 : 0));
    out.push('hover_bars=' + document.querySelectorAll('#breakdown .bar').length);
    out.push('hov=' + document.querySelectorAll('.hov').length);
    var fp = document.querySelector('#front .fp');
    if (fp) {
      fp.dispatchEvent(new MouseEvent('mouseover', {bubbles: true, clientX: 50, clientY: 50}));
      out.push('front_tip=' + (tip.textContent.indexOf('front point') >= 0 ? 1 : 0));
    }
    var b = document.querySelector('#parcoords .brush[data-k="0"]');
    var r = b.getBoundingClientRect();
    b.dispatchEvent(new MouseEvent('mousedown', {bubbles: true, clientX: r.left + 5, clientY: r.top + 1}));
    document.dispatchEvent(new MouseEvent('mouseup', {bubbles: true, clientX: r.left + 5, clientY: r.top + r.height * 0.5}));
    out.push('dim=' + document.querySelectorAll('#parcoords .ln.dim').length);
    out.push('filter=[' + document.getElementById('filter').textContent + ']');
    var lg = document.getElementById('logscale');
    lg.checked = true;
    lg.dispatchEvent(new Event('change'));
    out.push('log_history=' + document.querySelectorAll('#history .mk').length);
    out.push('log_axis=' + (document.querySelector('#history svg').textContent.indexOf('cost (log)') >= 0 ? 1 : 0));
  } catch (e) { window.__errors.push('probe: ' + e.message); }
  var p = document.createElement('pre');
  p.id = 'probe';
  p.textContent = 'PROBE errors=' + window.__errors.length + ' ' + out.join(' ') + ' [' + window.__errors.join('; ') + ']';
  document.body.appendChild(p);
});
</script>)";

struct Opened {
  std::string dom, log;
  std::map<std::string, std::string> status, probe;  // key=value of #dash-status and #probe
};

std::map<std::string, std::string> keyValues(const std::string& text) {
  std::map<std::string, std::string> kv;
  static const std::regex re("([a-z_]+)=([^ ]+)");
  for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it)
    kv[(*it)[1]] = (*it)[2];
  return kv;
}

Opened openDashboard(const std::string& exe, const fs::path& d) {
  std::string html = slurp(d / "dashboard.html");
  const auto head = html.find("<head>");
  EXPECT_NE(head, std::string::npos);
  html.insert(head + 6, kProbe);
  writeFile(d / "probe.html", html);
  Opened o;
  const int rc =
      runChromium(exe, d, "--enable-logging=stderr --v=0 --virtual-time-budget=3000 --dump-dom",
                  "file://" + (d / "probe.html").string(), d / "dom.html", d / "log.txt");
  o.log = slurp(d / "log.txt");
  EXPECT_EQ(rc, 0) << o.log;
  o.dom = slurp(d / "dom.html");
  std::smatch m;
  if (std::regex_search(o.dom, m, std::regex("id=\"dash-status\">DASH-OK ([^<]*)")))
    o.status = keyValues(m[1]);
  else
    ADD_FAILURE() << "no DASH-OK status: " << o.dom.substr(o.dom.find("dash-status"), 300);
  if (std::regex_search(o.dom, m, std::regex("id=\"probe\">PROBE ([^<]*)")))
    o.probe = keyValues(m[1]);
  else
    ADD_FAILURE() << "no probe output";
  return o;
}

TEST(DashboardHtml, OpensInHeadlessChromiumWithEveryView) {
  const std::string exe = chromium();
  if (exe.empty())
    GTEST_SKIP() << "chromium is not installed (Debian: apt-get install chromium; .ci/run "
                    "installs it): the dashboard was not opened";
  // 1. A campaign without assessment and without front.
  {
    const fs::path d = writeTuneRun("dash-html-plain", false, false);
    writeDashboard(d.string());
    const Opened o = openDashboard(exe, d);
    EXPECT_EQ(o.log.find(":CONSOLE"), std::string::npos) << o.log;
    EXPECT_EQ(o.probe.at("errors"), "0") << o.dom.substr(o.dom.find("PROBE"), 400);
    const auto& s = o.status;
    EXPECT_EQ(s.at("evaluations"), "12");
    EXPECT_EQ(s.at("history"), "12");      // one mark per journal row
    EXPECT_EQ(s.at("best_lines"), "2");    // per phase
    EXPECT_EQ(s.at("parcoords"), "12");    // one line per journal row
    EXPECT_EQ(s.at("axes"), "3");          // one brushable axis per parameter
    EXPECT_EQ(s.at("slices"), "3");        // one plot per parameter
    EXPECT_EQ(s.at("slice_marks"), "20");  // 8 + 8 horizontal, 4 vertical
    EXPECT_EQ(s.at("bars"), "4");          // best of each phase x 2 scenarios
    EXPECT_EQ(s.at("feasibility"), "3");   // feasible, infeasible, failed
    EXPECT_EQ(s.at("front"), "0");
    EXPECT_EQ(s.at("runs"), "2");
    EXPECT_EQ(s.at("traces"), "4");  // 2 runs x 2 planes
    EXPECT_EQ(s.at("tables"), "0");  // no tables.json
    // failed and infeasible evaluations drawn distinctly (in the DOM as classes)
    const auto h0 = o.dom.find("id=\"history\""), h1 = o.dom.find("id=\"view-parcoords\"");
    ASSERT_LT(h0, h1);
    const std::string hist = o.dom.substr(h0, h1 - h0);
    std::size_t fails = 0, infeas = 0;
    for (auto p = hist.find("class=\"mk fail"); p != std::string::npos;
         p = hist.find("class=\"mk fail", p + 1))
      ++fails;
    for (auto p = hist.find("class=\"mk infeas"); p != std::string::npos;
         p = hist.find("class=\"mk infeas", p + 1))
      ++infeas;
    EXPECT_EQ(fails, 2u);
    EXPECT_EQ(infeas, 1u);
    EXPECT_NE(o.dom.find("No front.json in this run"), std::string::npos);
    EXPECT_NE(o.dom.find("No assessment (tables.json) in this run"), std::string::npos);
    // interaction: hover a failed point (tooltip with its failure, its breakdown added, marked
    // in every view), brush the Q11 axis over its upper half (log axis: 10^1 .. 10^4.5)
    EXPECT_EQ(o.probe.at("tip"), "1");
    EXPECT_EQ(o.probe.at("hover_bars"), "6");
    EXPECT_EQ(o.probe.at("hov"), "4");  // history, parcoords, one slice per horizontal param
    const int dim = std::stoi(o.probe.at("dim"));
    EXPECT_GT(dim, 4);  // the vertical phase (no Q11) and the low-Q11 ones
    EXPECT_LT(dim, 12);
    EXPECT_EQ(o.probe.at("filter"), "[" + std::to_string(12 - dim));  // "[K of 12 ..."
    // the log-scale toggle redraws the cost axes with every mark
    EXPECT_EQ(o.probe.at("log_history"), "12");
    EXPECT_EQ(o.probe.at("log_axis"), "1");
  }
  // 2. A campaign with a front and an assessment.
  {
    const fs::path d = writeTuneRun("dash-html-front", true, true);
    writeDashboard(d.string());
    const Opened o = openDashboard(exe, d);
    EXPECT_EQ(o.log.find(":CONSOLE"), std::string::npos) << o.log;
    EXPECT_EQ(o.probe.at("errors"), "0") << o.dom.substr(o.dom.find("PROBE"), 400);
    EXPECT_EQ(o.status.at("front"), "5");
    EXPECT_EQ(o.status.at("picked"), "1");
    EXPECT_EQ(o.status.at("tables"), "1");
    EXPECT_EQ(o.probe.at("front_tip"), "1");
    EXPECT_NE(o.dom.find("class=\"fp infeas\""), std::string::npos);
    EXPECT_NE(o.dom.find("not a result"), std::string::npos);
  }
}

}  // namespace
}  // namespace tras::report
