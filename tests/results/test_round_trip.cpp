// Every results writer against its reader: what is written is what is read back, NaN and
// infinite values included, and a defective file is an InputError naming it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "config/design_file.hpp"
#include "engine/run_record.hpp"
#include "results/analysis_files.hpp"
#include "results/closed_loop_run.hpp"
#include "results/identification.hpp"
#include "results/journal.hpp"
#include "results/manifest.hpp"
#include "results/names.hpp"
#include "results/open_loop_run.hpp"
#include "results/tables.hpp"
#include "results/tuning_files.hpp"
#include "runtime/sha256.hpp"
#include "util/error.hpp"

namespace tras::results {
namespace {
namespace fs = std::filesystem;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("tras-results-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void writeFile(const fs::path& f, const std::string& text) {
  fs::create_directories(f.parent_path());
  std::ofstream(f, std::ios::binary) << text;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Manifest, ListsWrittenFilesAndNestedRunsNotReportsAndRoundTrips) {
  const fs::path d = freshDir("manifest");
  writeFile(d / "input.yaml", "abc");
  writeFile(d / "a.txt", "x");
  writeFile(d / "sub" / "b.csv", "y");
  writeFile(d / "report.md", "r");
  writeFile(d / "report.html", "r");
  writeFile(d / "figures" / "f.png", "p");
  writeFile(d / "nested" / "run" / "c.csv", "z");
  writeManifest(d / "nested" / "run", newManifest(RunKind::SimulateClosedLoop, "n", {}));
  Manifest m =
      newManifest(RunKind::Tune, "camp", {hashInput("campaign", (d / "input.yaml").string())});
  m.campaign_copy = "input.yaml";
  m.parts = {"assessment"};
  writeManifest(d, m);
  const Manifest r = readManifest(d);
  EXPECT_EQ(r.format, "tras-run/1");
  EXPECT_EQ(r.kind, RunKind::Tune);
  EXPECT_EQ(r.name, "camp");
  EXPECT_EQ(r.campaign_copy, "input.yaml");
  EXPECT_EQ(r.parts, std::vector<std::string>{"assessment"});
  EXPECT_EQ(r.tool_version, m.tool_version);
  EXPECT_EQ(r.created_utc, m.created_utc);
  EXPECT_EQ(r.created_utc.size(), 20u);  // 2026-01-01T00:00:00Z
  EXPECT_EQ(r.files, (std::vector<std::string>{"a.txt", "input.yaml", "sub/b.csv"}));
  EXPECT_EQ(r.runs, std::vector<std::string>{"nested/run"});
  ASSERT_EQ(r.inputs.size(), 1u);
  // FIPS 180-4 example: SHA-256("abc")
  EXPECT_EQ(r.inputs[0].sha256, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(readManifest(d / "nested" / "run").kind, RunKind::SimulateClosedLoop);
  extendManifest(d, {"analysis"}, {hashInput("paper tables", (d / "a.txt").string())});
  const Manifest e = readManifest(d);
  EXPECT_EQ(e.parts, (std::vector<std::string>{"assessment", "analysis"}));
  EXPECT_EQ(e.inputs.size(), 2u);
  for (RunKind k : {RunKind::SimulateOpenLoop, RunKind::SimulateClosedLoop, RunKind::Tune,
                    RunKind::Analyze, RunKind::Identify, RunKind::Compare, RunKind::Rig,
                    RunKind::Plant})
    EXPECT_EQ(parseKind(kindName(k)), k);
}

TEST(Manifest, DefectsAreInputErrors) {
  const fs::path d = freshDir("manifest-bad");
  EXPECT_THROW(readManifest(d), InputError);
  writeFile(d / "manifest.json", "{\"format\": \"tras-run/2\"}");
  try {
    readManifest(d);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "format");
  }
  writeManifest(d, newManifest(RunKind::Analyze, "x", {}));
  std::string t = slurp(d / "manifest.json");
  t.replace(t.find("\"analyze\""), 9, "\"guess\"");
  writeFile(d / "manifest.json", t);
  try {
    readManifest(d);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "kind");
  }
  EXPECT_THROW(hashInput("x", (d / "absent").string()), InputError);
}

TEST(Journal, HeaderAndEvaluationsRoundTripATornLineIgnored) {
  const fs::path d = freshDir("journal");
  const std::string p = (d / "journal.jsonl").string();
  const JournalHeader h{"camp", "camp.yaml", "0123456789abcdef", "pso", "decoupled", 7, 500};
  {
    JournalWriter w(p, true);
    w.write(headerJson(h));
    w.write({{"type", "eval"}, {"status", "ok"}, {"cost", 1.5}});
    w.write({{"type", "eval"}, {"status", "run_failed"}, {"cost", 2.5}});
    w.flush();
  }
  std::ofstream(p, std::ios::app) << "{\"type\": \"ev";  // torn by a kill
  const JournalContents c = readJournal(p);
  const JournalHeader r = parseHeader(c.header, p);
  EXPECT_EQ(r.campaign, h.campaign);
  EXPECT_EQ(r.file, h.file);
  EXPECT_EQ(r.hash, h.hash);
  EXPECT_EQ(r.tuner, h.tuner);
  EXPECT_EQ(r.mode, h.mode);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(r.budget, 500u);
  EXPECT_EQ(c.header.value("format", ""), "tras-journal/1");
  ASSERT_EQ(c.evals.size(), 2u);
  EXPECT_DOUBLE_EQ(c.evals[1].at("cost").get<double>(), 2.5);
  const JournalSummary s = summarizeJournal(p);
  EXPECT_EQ(s.evaluations, 2u);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_EQ(s.header.campaign, "camp");
  EXPECT_THROW(parseHeader(nlohmann::json{{"type", "header"}}, p), InputError);
}

metrics::PlaneMetrics planeMetrics(double k) {
  metrics::PlaneMetrics m;
  m.valid = true, m.risen = true, m.settled = k < 2;
  m.rise_time = 1.25 * k, m.settling_time = 3.5 * k, m.overshoot = 0.125 * k;
  m.undershoot = 0, m.peak = 0.8 + 0.01 * k, m.peak_time = 2 * k, m.steady_state_error = 1e-3;
  m.iae = 1.1 * k, m.ise = 0.3, m.itae = 2.2, m.iac = 7.7, m.tv = 29.5 * k, m.u_max = 1;
  m.sat_fraction = 0.0625;
  return m;
}

sim::ClosedLoopTrace closedTrace() {
  sim::ClosedLoopTrace tr;
  for (int k = 0; k < 3; ++k) {
    const double v = 0.1 * (k + 1);
    tr.t.push_back(0.01 * k);
    tr.r.push_back({0.8, 0.3});
    tr.y_seen.push_back({v, 2 * v});
    model::Output<double> y;
    y << v, 2 * v, 1000 * v, 2000 * v;
    tr.y_meas.push_back(y);
    model::State<double> x;
    x << v, 0, 1, 2 * v, 0, 2;
    tr.x.push_back(x);
    tr.u.push_back(model::Input<double>(1.5 * v, v));
    tr.u_sat.push_back(model::Input<double>(v, v));
    tr.u_plant.push_back(model::Input<double>(v, v));
    sim::Estimates e{};
    e.x_hat[0] = v, e.x_a[1] = -v;
    tr.est.push_back(e);
    tr.flags.push_back(static_cast<unsigned>(k));
  }
  return tr;
}

TEST(ClosedLoopRun, RecordTracesAndManifestRoundTrip) {
  const fs::path d = freshDir("closed");
  writeFile(d / "src" / "s.yaml", "scenario text");
  ClosedLoopRecord r;
  r.scenario = "paper-step", r.controller = "dilqrc_paper", r.controller_kind = "dilqrc";
  r.model = "inteco", r.failed = true, r.failure = "end stop", r.penalty = 1234.5;
  r.settling_band = 0.02, r.settling_measured_final = true;
  r.horizontal = planeMetrics(1), r.vertical = planeMetrics(3);
  r.vertical.iae = kNaN;  // written as null, read as NaN
  r.wall_time_s = 0.25;
  writeClosedLoopRun(d / "run", r, closedTrace(), {{"scenario", (d / "src" / "s.yaml").string()}});
  const ClosedLoopRecord b = readClosedLoopRecord(d / "run");
  EXPECT_EQ(b.scenario, r.scenario);
  EXPECT_EQ(b.controller, r.controller);
  EXPECT_EQ(b.controller_kind, "dilqrc");
  EXPECT_EQ(b.model, r.model);
  EXPECT_TRUE(b.failed);
  EXPECT_EQ(b.failure, r.failure);
  EXPECT_EQ(b.penalty, r.penalty);
  EXPECT_EQ(b.settling_band, 0.02);
  EXPECT_TRUE(b.settling_measured_final);
  EXPECT_EQ(b.wall_time_s, 0.25);
  for (const char* k : {"rise_time_s", "settling_time_s", "overshoot_pct", "peak", "peak_time_s",
                        "iae", "ise", "itae", "iac", "tv", "u_max", "sat_fraction", "settled"})
    EXPECT_EQ(metricValue(b.horizontal, k), metricValue(r.horizontal, k)) << k;
  EXPECT_TRUE(std::isnan(b.vertical.iae));
  EXPECT_EQ(b.vertical.tv, 29.5 * 3);
  EXPECT_FALSE(b.vertical.settled);
  const std::string traces = slurp(d / "run" / "traces.csv");
  EXPECT_EQ(traces.substr(0, traces.find('\n') + 1), csvHeader(kClosedLoopTraceColumns));
  EXPECT_NE(traces.find("\n0.010000,0.8,0.3,0.2,0.4,0.2,0.4,200,400,0.2,"), std::string::npos)
      << traces;
  const std::string csv = slurp(d / "run" / "metrics.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n') + 1), csvHeader(kMetricsCsvColumns));
  const Manifest m = readManifest(d / "run");
  EXPECT_EQ(m.kind, RunKind::SimulateClosedLoop);
  EXPECT_EQ(m.controller_kind, "dilqrc");
  EXPECT_EQ(m.files, (std::vector<std::string>{"inputs/s.yaml", "metrics.csv", "metrics.json",
                                               "traces.csv"}));
  ASSERT_EQ(m.inputs.size(), 1u);
  EXPECT_EQ(m.inputs[0].copy, "inputs/s.yaml");
  EXPECT_EQ(m.inputs[0].sha256, runtime::sha256_hex("scenario text"));
  EXPECT_EQ(slurp(d / "run" / "inputs" / "s.yaml"), "scenario text");
}

TEST(OpenLoopRun, SummaryRangesAndTracesRoundTrip) {
  const fs::path d = freshDir("open");
  sim::Trace tr;
  for (int k = 0; k < 4; ++k) {
    tr.t.push_back(0.1 * k);
    model::State<double> x = model::State<double>::Zero();
    x[0] = k;
    tr.x.push_back(x);
    model::Output<double> y;
    y << 0.5 * k, -0.25 * k, 100.0 * k, 1000 - k;
    tr.y.push_back(y);
    tr.u.push_back(model::Input<double>(0.1, 0.3));
    tr.flags.push_back(0);
  }
  tr.samples_at_limit = {0, 2, 0, 1};
  OpenLoopSummary s;
  s.scenario = "ol", s.model = "inteco", s.model_file = "m.yaml", s.integrator = "rk4";
  s.substeps = 2, s.Ts = 0.1, s.duration = 0.3, s.wall_time_s = 0.5;
  const OpenLoopSummary w = writeOpenLoopRun(d, s, tr, {});
  const OpenLoopSummary r = readOpenLoopSummary(d);
  EXPECT_EQ(r.scenario, "ol");
  EXPECT_EQ(r.integrator, "rk4");
  EXPECT_EQ(r.substeps, 2);
  EXPECT_EQ(r.samples, 4u);
  EXPECT_EQ(r.alpha_h.max, 1.5);
  EXPECT_EQ(r.alpha_v.min, -0.75);
  EXPECT_EQ(r.w_v.final_value, 997);
  EXPECT_EQ(w.w_h.max, r.w_h.max);
  EXPECT_EQ(r.samples_at_limit, (std::array<int, 4>{0, 2, 0, 1}));
  const std::string traces = slurp(d / "traces.csv");
  EXPECT_EQ(traces.substr(0, traces.find('\n') + 1), csvHeader(kOpenLoopTraceColumns));
  EXPECT_EQ(readManifest(d).kind, RunKind::SimulateOpenLoop);
}

TEST(TuningFiles, BestHistoryAndCompareTableRoundTrip) {
  const fs::path d = freshDir("tuning");
  BestRecord b{"camp", "00ff", "pso", "best_controller.yaml", 42, {}, {}};
  b.phases.push_back({"horizontal",
                      {{"horizontal.Q11", 538.933}, {"horizontal.R", 0.1}},
                      {0.25, 0.75},
                      3.0625,
                      5000,
                      100});
  b.phases.push_back({"vertical", {{"vertical.Q11", 1.0 / 3}}, {0.5}, 2.5, 5000, 100});
  b.tuned_on_scenarios.push_back({"step.yaml", "ok", 5.5, {3.25, 0.5, 1.125}, {2.25, 0.25, 0.5}});
  writeBest(d / "best.json", b);
  const BestRecord r = readBest(d / "best.json");
  EXPECT_EQ(r.campaign, b.campaign);
  EXPECT_EQ(r.hash, b.hash);
  EXPECT_EQ(r.seed, 42u);
  ASSERT_EQ(r.phases.size(), 2u);
  EXPECT_EQ(r.phases[0].parameters, b.phases[0].parameters);
  EXPECT_EQ(r.phases[1].parameters.at("vertical.Q11"), 1.0 / 3);
  EXPECT_EQ(r.phases[0].x, b.phases[0].x);
  EXPECT_EQ(r.phases[0].cost, 3.0625);
  EXPECT_EQ(r.phases[0].evaluations, 5000u);
  ASSERT_EQ(r.tuned_on_scenarios.size(), 1u);
  EXPECT_EQ(r.tuned_on_scenarios[0].vertical.st, 2.25);
  EXPECT_EQ(r.tuned_on_scenarios[0].horizontal.iae, 1.125);
  writeFile(d / "bad.json", "{\"phases\": [{\"names\": [\"x\"], \"values\": [1]}]}");
  EXPECT_THROW(readBest(d / "bad.json"), InputError);  // a shape no writer produces

  const std::vector<HistoryRow> h = {{"horizontal", 1, 50, 4.0 / 3, 4.0 / 3},
                                     {"horizontal", 2, 100, 3.5, 1.0 / 7}};
  writeHistory(d / "history.csv", h);
  const auto hr = readHistory(d / "history.csv");
  ASSERT_EQ(hr.size(), 2u);
  EXPECT_EQ(hr[0].phase, "horizontal");
  EXPECT_EQ(hr[1].evaluations, 100u);
  EXPECT_EQ(hr[0].batch_best, 4.0 / 3);  // 17 digits: exact
  EXPECT_EQ(hr[1].best_cost, 1.0 / 7);
  writeFile(d / "h2.csv", "phase,it\nx,1\n");
  EXPECT_THROW(readHistory(d / "h2.csv"), InputError);

  const std::vector<CompareRow> c = {{"pso constriction=1", "vertical", 250, 2.5, 2.25, 3, 5}};
  writeCompareTable(d / "table.csv", c);
  const auto cr = readCompareTable(d / "table.csv");
  ASSERT_EQ(cr.size(), 1u);
  EXPECT_EQ(cr[0].tuner, "pso constriction=1");
  EXPECT_EQ(cr[0].evaluations, 250u);
  EXPECT_EQ(cr[0].min, 2.25);
  EXPECT_EQ(cr[0].seeds, 5u);
}

AssessmentTables sampleTables() {
  AssessmentTables t{
      "paper", "DILQRC", {"CCPIDC (manual): fixed controller x", "DILQRC: tuned"}, {}, {}, {}, {}};
  t.table3.push_back(
      {"horizontal", 3118.053, 5.6496, {32.5557, 387.6473, 7.8642}, 23.4928, 538.933, 0.94});
  t.table3.push_back({"vertical", 2497.428, 0.072, {208.9, 1106.6, 22.1}, 186.28, kNaN, kNaN});
  t.section7.push_back({"horizontal", 0.997, 1.43, 11.12, 14, kNaN, 175});
  t.tables.push_back(
      {"Table 4 - step (paper_step): rise time, settling time, overshoot",
       "paper_step",
       "step",
       {"rt", "st", "ov"},
       {{"DILQRC", "horizontal", false, true, {2.28, 12, 0.16}, {1.22, 1.83, 0.48}},
        {"CCPIDC", "vertical", true, false, {1.9, 4.51, kNaN}, {kNaN, kNaN, kNaN}}}});
  return t;
}

TEST(Tables, DataRoundTripsAndTablesMdIsRenderedFromIt) {
  const fs::path d = freshDir("tables");
  const AssessmentTables t = sampleTables();
  writeTables(d, t);
  const AssessmentTables r = readTables(d);
  EXPECT_EQ(tablesMarkdown(r), tablesMarkdown(t));
  EXPECT_EQ(r.notes, t.notes);
  ASSERT_EQ(r.table3.size(), 2u);
  EXPECT_EQ(r.table3[0].K, t.table3[0].K);
  EXPECT_TRUE(std::isnan(r.table3[1].paper_Q11));
  EXPECT_TRUE(std::isnan(r.section7[0].pm_deg));
  ASSERT_EQ(r.tables.size(), 1u);
  EXPECT_EQ(r.tables[0].rows[1].ours[1], 4.51);
  EXPECT_TRUE(r.tables[0].rows[0].unsettled);
  const std::string md = tablesMarkdown(t);
  EXPECT_EQ(md.substr(0, md.find('\n')), "## paper: tuned DILQRC against the paper");
  EXPECT_NE(md.find("| horizontal | 3118.053 | 5.6496 | 551.9 | [32.5557 387.6473 7.8642] | "
                    "23.4928 | 538.933 | 0.94 | 573.3 |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| vertical | 2497.428 | 0.0720 | 34686.5 | [208.9000 1106.6000 22.1000] | "
                    "186.2800 | – | – | – |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| horizontal | 0.997 | 1.43 | 11.12 | 14 | – | 175 |\n"), std::string::npos);
  EXPECT_NE(md.find("|---|---|---:|---:|---:|---:|---:|---:|\n"
                    "| DILQRC | horizontal | 2.28 | 1.22 | 12.00* | 1.83 | 0.16 | 0.48 |\n"
                    "| CCPIDC (FAILED) | vertical | (1.90) | – | (4.51) | – | (–) | – |\n\n"
                    "> Rows marked FAILED or NOT A RESULT (numbers in parentheses) are not "
                    "results"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("> CCPIDC, vertical: the run failed.\n"), std::string::npos) << md;
  // the flat view for scripts
  const auto j = nlohmann::json::parse(slurp(d / "tables.json"));
  EXPECT_EQ(j["runs"][0]["st"].get<double>(), 12);
  EXPECT_EQ(j["runs"][0]["paper_st"].get<double>(), 1.83);
  EXPECT_EQ(j["table3"][0]["Q11"].get<double>(), 3118.053);
}

// The explanations (why ours differs, measured by the assessment) round-trip and are rendered
// as their own section after the tables: the tables part of tables.md is unchanged.
TEST(Tables, ExplanationsRoundTripAsASeparateSection) {
  const fs::path d = freshDir("tables-explained");
  AssessmentTables t = sampleTables();
  const std::string plain = tablesMarkdown(t);
  Explanations& e = t.explanations;
  e.ratios.push_back({"Table 4 (paper_step)", "horizontal", {"rt", "st"}, {2.28 / 1.22, kNaN}});
  e.ridge.push_back({"horizontal", "as tuned", 3118.053, 5.6496, 3.5, 0});
  e.ridge.push_back({"horizontal", "Q11/R x 2 (Q11 scaled)", 6236.106, 5.6496, 3.75, 0.25});
  e.quantisation.push_back({"paper_step", "horizontal", 4096, 278.98, 60.5, 1 - 60.5 / 278.98});
  e.margins.push_back({"horizontal", 11.12, 10.5, 14, -2.88, 40.0, 38.5, 175, -135});
  e.findings = {"Only Q11/R matters on the ridge."};
  writeTables(d, t);
  const AssessmentTables r = readTables(d);
  const std::string md = tablesMarkdown(r);
  EXPECT_EQ(md, tablesMarkdown(t));
  EXPECT_EQ(md.substr(0, plain.size()), plain);  // the tables as before, then the section
  EXPECT_EQ(md.substr(plain.size(), 64).rfind("## Why ours differs from the paper", 0), 0u)
      << md.substr(plain.size());
  ASSERT_EQ(r.explanations.ratios.size(), 1u);
  EXPECT_DOUBLE_EQ(r.explanations.ratios[0].ratio[0], 2.28 / 1.22);
  EXPECT_TRUE(std::isnan(r.explanations.ratios[0].ratio[1]));
  EXPECT_EQ(r.explanations.ridge[1].delta, 0.25);
  EXPECT_DOUBLE_EQ(r.explanations.quantisation[0].share, 1 - 60.5 / 278.98);
  EXPECT_EQ(r.explanations.margins[0].pm_gap, -135);
  EXPECT_EQ(r.explanations.findings, e.findings);
  EXPECT_NE(md.find("| Table 4 (paper_step) | horizontal | 1.87 | – |  |  |  |  |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| horizontal | Q11/R x 2 (Q11 scaled) | 6236.106 | 5.6496 | 1103.8 | "
                    "3.7500 | +0.25 |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| paper_step | horizontal | 4096 | 278.98 | 60.50 | 78.3 % |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| horizontal | 11.12 | 10.50 | 14 | -2.88 | 40.0 | 38.5 | 175 | -135.0 |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- Only Q11/R matters on the ridge.\n"), std::string::npos);
  // A file without explanations (written before they existed) reads as none.
  auto j = nlohmann::json::parse(slurp(d / "tables.json"));
  j.erase("explanations");
  writeJsonFile(d / "tables.json", j);
  EXPECT_TRUE(readTables(d).explanations.empty());
  EXPECT_EQ(tablesMarkdown(readTables(d)), plain);
}

TEST(Identification, RecordRoundTrips) {
  const fs::path d = freshDir("ident");
  IdentificationRecord r;
  r.config = "c.yaml", r.name = "n", r.description = "d", r.base_model = "b.yaml";
  r.model_file = "m.yaml", r.has_static = true, r.static_degree = 3, r.static_monotone = true;
  r.static_loss = "huber", r.static_in_model = true, r.static_s = 0.5, r.total_s = 2.5;
  r.static_fits.push_back({"tail control_to_speed", 3, {1, 2, 3, 4}, 0.5, 1.5, true, "", {}, 0, 0});
  r.static_fits.push_back({"tail speed_to_thrust",
                           3,
                           {4, 3, 2, 1},
                           0.25,
                           0.75,
                           false,
                           "Eq. 4",
                           {1e-9, 0, 0, 0},
                           0.125,
                           0.375});
  DynamicRecord dy;
  dy.estimates.push_back({"J_v", "kg m^2", 0.03, 0.0275, kNaN, 0.01, kNaN});
  dy.estimates.back().spread = 0.001, dy.estimates.back().at_bound = true;
  dy.delay_h = 2, dy.delay_v = 1, dy.delay_search = {{0, 0, 5.5}, {1, 0, 2.5}, {2, 1, 1.5}};
  dy.horizons_s = {0.1, 1}, dy.horizons_data = "validation", dy.lead_in_s = 1;
  dy.bootstrap_refits = 20, dy.uncertainty_file = "uncertainty.yaml", dy.bootstrap_s = 0.5;
  dy.correlation = {{1, 0.5}, {0.5, 1}};
  dy.warnings = {"w"}, dy.data_warnings = {"dw"};
  dy.cost_initial = 10, dy.cost_final = 1, dy.sigma2 = 0.1, dy.residuals = 800;
  dy.segments = 8, dy.samples_estimation = 400, dy.samples_validation = 100;
  dy.iterations = 33, dy.k_step = 10, dy.termination = "CONVERGENCE";
  dy.estimation_file = "data.csv", dy.Ts = 0.01, dy.segment_s = 0.5;
  dy.wall_s = 1.5, dy.covariance_s = 0.25;
  dy.fit.push_back({"alpha_h", 98.5, 97.25, 96.125, 95.5, 91.5, {99.5, kNaN}});
  dy.fit.push_back({"w_v_rpm", 90, 80, kNaN, kNaN, kNaN, {}});
  r.dynamic = dy;
  writeIdentification(d, r);
  const IdentificationRecord b = readIdentification(d);
  EXPECT_EQ(b.config, r.config);
  EXPECT_EQ(b.static_loss, "huber");
  EXPECT_TRUE(b.static_in_model);
  ASSERT_EQ(b.static_fits.size(), 2u);
  EXPECT_EQ(b.static_fits[0].paper_equation, "");
  EXPECT_EQ(b.static_fits[1].paper_coefficients, r.static_fits[1].paper_coefficients);
  EXPECT_EQ(b.static_fits[1].paper_max_error, 0.375);
  ASSERT_TRUE(b.dynamic);
  const DynamicRecord& e = *b.dynamic;
  EXPECT_TRUE(std::isnan(e.estimates[0].std_error));
  EXPECT_EQ(e.estimates[0].lower, 0.01);
  EXPECT_EQ(e.delay_search, dy.delay_search);
  EXPECT_EQ(e.delay_h, 2);
  EXPECT_EQ(e.delay_v, 1);
  EXPECT_EQ(e.estimates[0].spread, 0.001);
  EXPECT_TRUE(e.estimates[0].at_bound);
  EXPECT_EQ(e.horizons_s, dy.horizons_s);
  EXPECT_EQ(e.horizons_data, "validation");
  EXPECT_EQ(e.bootstrap_refits, 20);
  EXPECT_EQ(e.uncertainty_file, "uncertainty.yaml");
  EXPECT_EQ(e.bootstrap_s, 0.5);
  EXPECT_EQ(e.fit[0].estimation_free_pct, 91.5);
  ASSERT_EQ(e.fit[0].horizon_pct.size(), 2u);
  EXPECT_EQ(e.fit[0].horizon_pct[0], 99.5);
  EXPECT_TRUE(std::isnan(e.fit[0].horizon_pct[1]));
  EXPECT_EQ(e.correlation, dy.correlation);
  EXPECT_EQ(e.residuals, 800u);
  EXPECT_EQ(e.termination, "CONVERGENCE");
  EXPECT_EQ(e.segment_s, 0.5);
  ASSERT_EQ(e.fit.size(), 2u);
  EXPECT_EQ(e.fit[0].k_step_validation_pct, 95.5);
  EXPECT_TRUE(std::isnan(e.fit[1].validation_pct));
  EXPECT_EQ(b.total_s, 2.5);
}

TEST(Analysis, WrittenAnalysisReadsBackWithInfiniteMarginsAsNull) {
  const fs::path d = freshDir("analysis");
  const config::DesignFile df =
      config::loadDesignFile(std::string(TRAS_SOURCE_DIR) + "/scenarios/designs/paper_table3.yaml");
  const nlohmann::json j = engine::analyzeDesign(df, d, true);
  const std::optional<AnalysisRecord> a = readAnalysis(d);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->name, df.name);
  ASSERT_EQ(a->planes.size(), 2u);
  for (const auto& [key, p] : a->planes) {
    const auto& pj = j["planes"][key];
    EXPECT_EQ(p.bandwidth, pj["bandwidth"].get<double>()) << key;
    const auto& gm = pj["margins"]["gain_margin_db"];
    if (gm.is_null())
      EXPECT_TRUE(std::isinf(p.gm_db));
    else
      EXPECT_EQ(p.gm_db, gm.get<double>());
    EXPECT_EQ(
        p.paper.bw,
        paperSection7(key == "horizontal" ? model::Plane::Horizontal : model::Plane::Vertical).bw);
  }
  const std::string csv = slurp(d / "horizontal_freqresp.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n') + 1), csvHeader(kFreqRespColumns));
  EXPECT_FALSE(readAnalysis(freshDir("analysis-none")));
}

}  // namespace
}  // namespace tras::results
