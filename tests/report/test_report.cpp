// writeReport on synthetic run directories of every layout: figures are valid PNG/SVG, their
// data files hold the run's values, the tables hold the metrics, the paper comparison, the
// margins read off a frequency response match the analytic values, and without gnuplot the
// tables are still written.
#include <gtest/gtest.h>

#include "report/document.hpp"
#include "report/freqresp.hpp"
#include "report/gnuplot.hpp"
#include "report/paper.hpp"
#include "report/report.hpp"
#include "report/table.hpp"
#include "results/campaign_checks.hpp"
#include "results/identification.hpp"
#include "results/tables.hpp"
#include "results/tuning_files.hpp"
#include "tests/report/fixtures.hpp"
#include "tests/report/images.hpp"
#include "util/error.hpp"

namespace tras::report {
namespace {
using namespace tras::report::test;

bool haveGnuplot() {
  return findGnuplot("").found;
}

void expectValidImages(const FigureFile& f, int width, int height) {
  ASSERT_EQ(f.images.size(), 2u) << f.name;
  for (const auto& im : f.images) {
    if (fs::path(im).extension() == ".png") {
      const Image png = decodePng(im);
      ASSERT_TRUE(png.error.empty()) << im << ": " << png.error;
      EXPECT_EQ(png.width, width) << im;
      EXPECT_EQ(png.height, height) << im;
      const Stats st = luminance(png);
      EXPECT_GT(st.variance, 100.0) << im << " looks blank";
      EXPECT_GT(st.dark_fraction, 0.005) << im;
    } else {
      const std::string svg = slurp(im);
      EXPECT_EQ(checkSvg(svg), "") << im;
      EXPECT_NE(svg.find("width=\"" + std::to_string(width)), std::string::npos) << im;
      EXPECT_NE(svg.find("<path"), std::string::npos) << im;
    }
  }
}

const FigureFile* figure(const ReportResult& r, const std::string& name) {
  for (const auto& f : r.figures)
    if (f.name == name) return &f;
  return nullptr;
}

TEST(Report, ClosedLoopRunFiguresAreValidAndHoldTheRunsValues) {
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed (Debian: gnuplot-nox)";
  const fs::path d = freshDir("closed");
  writeClosedRun(d, "paper-step", "dilqrc_paper", "dilqrc", 1.0, true, 0.002);
  const ReportResult r = writeReport(d.string());
  ASSERT_EQ(r.kinds, std::vector<std::string>{"closed-loop"});
  EXPECT_TRUE(r.gnuplot_found);
  const FigureFile* resp = figure(r, "response");
  const FigureFile* ctrl = figure(r, "control");
  ASSERT_TRUE(resp && ctrl);
  expectValidImages(*resp, 1000, 780);
  expectValidImages(*ctrl, 1000, 780);
  EXPECT_TRUE(fs::exists(d / "figures" / "response.gp"));

  // The data file: reference, measured and output per plane; values as in traces.csv.
  const auto blocks = readDat(d / "figures" / "response.dat");
  const Block* ref = findBlock(blocks, 1, "reference r_h");
  const Block* ah = findBlock(blocks, 1, "dilqrc_paper: α_h");
  const Block* av = findBlock(blocks, 2, "dilqrc_paper: α_v");
  const Block* meas = findBlock(blocks, 2, "measured (noise, quantisation)");
  ASSERT_TRUE(ref && ah && av && meas);
  ASSERT_EQ(ah->x.size(), 1001u);
  EXPECT_DOUBLE_EQ(ref->y[500], 0.8);
  for (int k : {0, 100, 250, 1000}) {
    EXPECT_NEAR(ah->x[k], 0.01 * k, 1e-9);
    EXPECT_NEAR(ah->y[k], alphaH(0.01 * k, 1.0), 1e-9) << k;
    EXPECT_NEAR(av->y[k], alphaV(0.01 * k, 1.0), 1e-9) << k;
    EXPECT_NEAR(meas->y[k], alphaV(0.01 * k, 1.0) + 0.002 * std::sin(0.37 * k), 1e-9) << k;
  }
  const auto cb = readDat(d / "figures" / "control.dat");
  const Block* u = findBlock(cb, 1, "dilqrc_paper: u_h (unsaturated)");
  const Block* us = findBlock(cb, 1, "dilqrc_paper: u_h saturated");
  ASSERT_TRUE(u && us);
  EXPECT_NEAR(u->y[10], uH(0.1), 1e-9);
  EXPECT_NEAR(us->y[10], 1.0, 1e-12);  // 1.5 e^-0.1 = 1.357 saturated
  EXPECT_NEAR(us->y[600], uH(6.0), 1e-9);

  // The HTML embeds the figures and references nothing outside.
  const std::string html = slurp(d / "report.html");
  EXPECT_NE(html.find("<img src=\"data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("src=\"figures/"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  const std::string md = slurp(d / "report.md");
  EXPECT_NE(md.find("![Angle responses: paper-step with dilqrc_paper](figures/response.png)"),
            std::string::npos);
  EXPECT_TRUE(isGeneratedReport((d / "report.md").string()));
}

// A run directory given by a relative path (as `tras simulate` and `tras tune` pass it): gnuplot
// runs inside figures/ and its log path must not be resolved from there.
TEST(Report, RelativeRunDirectoryGetsItsFigures) {
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed (Debian: gnuplot-nox)";
  const fs::path d = freshDir("relative");
  writeClosedRun(d, "paper-step", "dilqrc_paper", "dilqrc", 1.0, true, 0.002);
  const fs::path here = fs::current_path();
  fs::current_path(d.parent_path());
  const ReportResult r = writeReport(d.filename().string());
  fs::current_path(here);
  const FigureFile* resp = figure(r, "response");
  ASSERT_TRUE(resp);
  EXPECT_FALSE(resp->images.empty());
  EXPECT_TRUE(fs::exists(d / "figures" / "response.png"));
  for (const auto& n : r.notes) EXPECT_EQ(n.find("gnuplot failed"), std::string::npos) << n;
}

TEST(Report, ClosedLoopTablesAndPaperComparisonWithoutFigures) {
  const fs::path d = freshDir("closed-tables");
  writeClosedRun(d, "paper-step", "dilqrc_paper", "dilqrc", 1.5);
  ReportOptions o;
  o.figures = false;
  const ReportResult r = writeReport(d.string(), o);
  EXPECT_TRUE(r.figures.empty());
  EXPECT_FALSE(fs::exists(d / "figures"));
  const std::string md = slurp(d / "report.md");
  // metrics row: RT = 2.197 * 1.5 = 3.2955 -> 3.30, ST = 4.494 -> 4.49, IAE 1.20
  EXPECT_NE(md.find("| dilqrc_paper | horizontal | 3.30 | 4.49 | 0.00 | 1.20 |"), std::string::npos)
      << md;
  // comparison with Table 4: the paper's DILQRC horizontal RT 1.22 -> +170 %
  EXPECT_NE(md.find("Tables 4 and 5"), std::string::npos);
  EXPECT_NE(md.find("| horizontal | RT [s] | 3.30 | 1.22 | +170 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| vertical | TV | 0.90 | 16.93 | -95 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Figures were not requested"), std::string::npos);
  // the inputs are listed and shown
  EXPECT_NE(md.find("`inputs/dilqrc_paper.yaml`"), std::string::npos);
  EXPECT_NE(md.find("controller: dilqrc"), std::string::npos);
}

TEST(Report, WithoutGnuplotTheReportSaysSoAndKeepsTablesAndScripts) {
  const fs::path d = freshDir("nognuplot");
  writeClosedRun(d, "paper-square", "ccpidc_manual", "ccpidc", 1.0);
  ReportOptions o;
  o.gnuplot = "/nonexistent/gnuplot";
  const ReportResult r = writeReport(d.string(), o);
  EXPECT_FALSE(r.gnuplot_found);
  EXPECT_TRUE(r.figures.empty());
  const std::string md = slurp(d / "report.md");
  EXPECT_NE(md.find("gnuplot was not found"), std::string::npos);
  EXPECT_NE(md.find("Table 6"), std::string::npos);  // CCPIDC square wave
  EXPECT_NE(md.find("| horizontal | IAE | 0.80 | 15.76 |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(d / "figures" / "response.gp"));  // scripts to run later
  EXPECT_TRUE(fs::exists(d / "figures" / "response.dat"));
  EXPECT_FALSE(fs::exists(d / "figures" / "response.png"));
  const std::string html = slurp(d / "report.html");
  EXPECT_NE(html.find("gnuplot was not found"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">15.76</td>"), std::string::npos);
}

TEST(Report, MarksReadOffAFrequencyResponseMatchTheAnalyticLoop) {
  // L = 2 / (s (s+1) (s+2)): phase crossover at sqrt(2) with |L| = 1/3 -> GM = 20 log10 3.
  const fs::path d = freshDir("marks");
  writeFreqResp(d / "horizontal_freqresp.csv", 2.0);
  const auto t = readTable((d / "horizontal_freqresp.csv").string());
  ASSERT_TRUE(t);
  const Marks m = marksFromResponse(*t);
  EXPECT_NEAR(m.gm_w, std::sqrt(2.0), 2e-3);
  EXPECT_NEAR(m.gm_db, 20 * std::log10(3.0), 0.02);
  // gain crossover: bisection on |L(jw)| = 1
  double lo = 0.1, hi = 2;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::abs(loopL(mid, 2.0)) > 1 ? lo : hi) = mid;
  }
  const double wc = 0.5 * (lo + hi);
  const double pm = 90 - (std::atan(wc) + std::atan(wc / 2)) * 180 / M_PI;
  EXPECT_NEAR(m.pm_w, wc, 2e-3 * wc);
  EXPECT_NEAR(m.pm_deg, pm, 0.1);
  // bandwidth: |T(jw)| = 1/sqrt(2) (DC gain 1), bisection above the resonance
  lo = 0.1, hi = 10;
  auto T = [](double w) {
    const auto L = loopL(w, 2.0);
    return std::abs(L / (1.0 + L));
  };
  // first crossing of -3 dB from below: scan then bisect
  double w0 = 0.01;
  while (20 * std::log10(T(w0 * 1.01)) >= 20 * std::log10(T(0.01)) - 3) w0 *= 1.01;
  lo = w0, hi = w0 * 1.01;
  const double target = 20 * std::log10(T(0.01)) - 3;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (20 * std::log10(T(mid)) >= target ? lo : hi) = mid;
  }
  EXPECT_NEAR(m.bw, 0.5 * (lo + hi), 3e-3 * lo);

  // In a report without analysis.json the same numbers are in the table and on the figure.
  writeFreqResp(d / "vertical_freqresp.csv", 1.0);  // k = 1: GM = 20 log10 6
  writeManifest(d, results::RunKind::Analyze, "marks");
  ReportOptions o;
  o.figures = false;
  const ReportResult r = writeReport(d.string(), o);
  EXPECT_EQ(r.kinds, std::vector<std::string>{"analysis"});
  const std::string md = slurp(d / "report.md");
  EXPECT_NE(md.find("analysis.json` is missing"), std::string::npos);
  char gm[64];
  std::snprintf(gm, sizeof gm, "| 9.54 at 1.41 rad/s |");
  EXPECT_NE(md.find(gm), std::string::npos) << md;
  EXPECT_NE(md.find("| 15.56 at 1.41 rad/s |"), std::string::npos) << md;  // 20 log10 6
}

TEST(Report, CampaignRunOverlaysControllersTunersAndRendersTheTables) {
  const bool gp = haveGnuplot();
  const fs::path d = freshDir("campaign") / "paper_pso" / "r1";
  fs::create_directories(d);
  writeFile(d / "paper_pso.yaml", "format: tras-campaign/1\nname: paper_pso\n");
  writeFile(d / "best_controller.yaml", "format: tras-controller/1\ncontroller: dilqrc\n");
  {
    std::ofstream h(d / "history.csv"), h2(d / "comparison" / "history_nlopt_seed2.csv");
    fs::create_directories(d / "comparison");
    h2.open(d / "comparison" / "history_nlopt_seed2.csv");
    h << "phase,iteration,evaluations,batch_best,best_cost\n";
    h2 << "phase,iteration,evaluations,batch_best,best_cost\n";
    for (const char* ph : {"horizontal", "vertical"})
      for (int i = 1; i <= 40; ++i) {
        h << ph << "," << i << "," << 50 * i << ",9," << 3 + 1.0 / i << "\n";
        h2 << ph << "," << i << "," << 20 * i << ",9," << 2.5 + 2.0 / i << "\n";
      }
  }
  writeFile(d / "journal.jsonl",
            "{\"type\":\"header\",\"format\":\"tras-journal/1\",\"campaign\":\"paper_pso\","
            "\"file\":\"paper_pso.yaml\",\"hash\":\"0123456789abcdef\",\"tuner\":\"pso\","
            "\"seed\":1,\"budget\":100,\"mode\":\"decoupled\"}\n"
            "{\"type\":\"eval\",\"status\":\"ok\",\"cost\":3.1}\n"
            "{\"type\":\"eval\",\"status\":\"failed\",\"cost\":1000}\n");
  results::BestRecord best{"paper_pso", "0123456789abcdef", "pso", "best_controller.yaml", 1, {},
                           {}};
  best.phases.push_back({"horizontal",
                         {{"horizontal.Q11", 538.933}, {"horizontal.R", 0.94}},
                         {0.1, 0.2},
                         3.025,
                         2000,
                         40});
  results::writeBest(d / "best.json", best);
  results::AssessmentTables tables{
      "paper_pso", "DILQRC", {"DILQRC: tuned by this campaign"}, {}, {}, {}, {}};
  tables.tables.push_back({"Table 4 (lead)",
                           "paper_step",
                           "step",
                           {"rt"},
                           {{"DILQRC", "horizontal", false, false, {1.25}, {1.22}}}});
  results::writeTables(d, tables);
  writeClosedRun(d / "evaluation" / "paper_step" / "ccpidc_tuned", "paper-step", "ccpidc_tuned",
                 "ccpidc", 2.0, false);
  writeClosedRun(d / "evaluation" / "paper_step" / "dilqrc_tuned", "paper-step", "dilqrc_tuned",
                 "dilqrc", 1.0, false);
  writeClosedRun(d / "evaluation" / "observer" / "slow", "paper-noisy-sine", "slow", "dilqrc", 1.2,
                 false, 0.01);
  writeClosedRun(d / "evaluation" / "observer" / "fast", "paper-noisy-sine", "fast", "dilqrc", 0.8,
                 false, 0.01);
  fs::create_directories(d / "analysis");
  writeFreqResp(d / "analysis" / "horizontal_freqresp.csv", 2.0);
  writeFreqResp(d / "analysis" / "vertical_freqresp.csv", 1.0);
  writeFile(d / "analysis" / "analysis.json",
            "{\"design_file\":\"x.yaml\",\"name\":\"tuned\",\"planes\":{\"horizontal\":{"
            "\"bandwidth\":1.234,\"margins\":{\"gain_margin_db\":9.5424,\"gm_frequency\":1.41421,"
            "\"phase_margin_deg\":32.6,\"pm_frequency\":0.7494},\"paper\":{\"bandwidth\":1.43,"
            "\"gain_margin_db\":14,\"phase_margin_deg\":175},\"plant\":\"printed Eq. 11\","
            "\"sampled\":{\"margins\":{\"gain_margin_db\":8.25,\"gm_frequency\":1.3,"
            "\"phase_margin_deg\":30.5,\"pm_frequency\":0.75}}}}}\n");

  writeManifest(d, results::RunKind::Tune, "paper_pso");

  const ReportResult r = writeReport(d.string());
  EXPECT_EQ(r.kinds, (std::vector<std::string>{"campaign", "analysis"}));
  const std::string md = slurp(d / "report.md");
  // tables.json rendered: the same rows as the tables.md that results renders from it
  const std::string row = "| DILQRC | horizontal | 1.25 | 1.22 |";
  EXPECT_NE(results::tablesMarkdown(tables).find(row), std::string::npos);
  EXPECT_NE(md.find("#### Table 4 (lead)\n\n| controller | plane | RT [s] | paper |\n"
                    "|---|---|---:|---:|\n" +
                    row + "\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- DILQRC: tuned by this campaign\n"), std::string::npos);
  EXPECT_NE(md.find("| failed evaluations | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| horizontal | horizontal.Q11 | 538.933 | 3.025 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| history | horizontal | 40 | 2000 | 3.025 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| comparison/history_nlopt_seed2 | vertical | 40 | 800 | 2.55 |"),
            std::string::npos)
      << md;
  // analysis.json values win over the sampled response: continuous, sampled, the paper's
  // beside (a printed plant); the vertical plane has no record: no sampled or paper values
  EXPECT_NE(md.find("| horizontal | 1.234 | 9.54 at 1.41 rad/s | 32.60 at 0.749 rad/s | 8.25 at "
                    "1.3 rad/s | 30.50 at 0.75 rad/s | 1.43 | 14 | 175 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find(" | n/a | n/a | – | – | – |"), std::string::npos) << md;
  // the lead's tables.md replaces the built-in comparison in campaigns
  EXPECT_EQ(md.find("Tables 4 and 5"), std::string::npos);
  EXPECT_NE(md.find("| campaign file (copy) | `paper_pso.yaml` |"), std::string::npos) << md;
  const std::string html = slurp(d / "report.html");
  EXPECT_NE(html.find("<h4>Table 4 (lead)</h4>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">1.25</td>"), std::string::npos);
  if (!gp) GTEST_SKIP() << "gnuplot is not installed: figures not checked";

  // Fig. 2: both histories overlaid per phase
  const auto conv = readDat(d / "figures" / "convergence.dat");
  // legends name the run, not the file; x = evaluations
  const Block* h = findBlock(conv, 2, "this campaign");
  const Block* n = findBlock(conv, 2, "nlopt_seed2");
  ASSERT_TRUE(h && n);
  EXPECT_DOUBLE_EQ(h->x[9], 500);
  EXPECT_NEAR(h->y[9], 3.1, 1e-12);
  EXPECT_NEAR(n->y[3], 3.0, 1e-12);
  // DILQRC vs CCPIDC overlaid, DILQRC first
  const auto resp = readDat(d / "figures" / "response_paper_step.dat");
  const Block* dl = findBlock(resp, 1, "dilqrc_tuned: α_h");
  const Block* cc = findBlock(resp, 1, "ccpidc_tuned: α_h");
  ASSERT_TRUE(dl && cc);
  EXPECT_NEAR(dl->y[200], alphaH(2.0, 1.0), 1e-9);
  EXPECT_NEAR(cc->y[200], alphaH(2.0, 2.0), 1e-9);
  EXPECT_LT(&*dl, &*cc);
  // Fig. 3: fast then slow, measured and output
  const auto obs = readDat(d / "figures" / "observer.dat");
  const Block* fast = findBlock(obs, 1, "output α_v");
  const Block* slow = findBlock(obs, 2, "output α_v");
  ASSERT_TRUE(fast && slow);
  EXPECT_NEAR(fast->y[100], alphaV(1.0, 0.8), 1e-9);
  EXPECT_NEAR(slow->y[100], alphaV(1.0, 1.2), 1e-9);
  // Fig. 5 with the marks from analysis.json
  const std::string gpfile = slurp(d / "figures" / "bode_horizontal.gp");
  EXPECT_NE(gpfile.find("bandwidth ω_b = 1.23 rad/s"), std::string::npos);
  EXPECT_NE(gpfile.find("GM = 9.5 dB at 1.41 rad/s"), std::string::npos);
  const FigureFile* bode = figure(r, "bode_horizontal");
  ASSERT_TRUE(bode);
  expectValidImages(*bode, 1000, 780);
  for (const char* fig :
       {"convergence", "response_paper_step", "control_paper_step", "observer", "bode_vertical"})
    EXPECT_TRUE(figure(r, fig)) << fig;
}

// A user's campaign without `assess:`: the tuned controller's responses, controls and margins
// on its own scenarios (best/, analysis/), no paper columns; the control axis is set by the
// saturated signal (the unsaturated 1.5 is clipped and marked); the Bode phase is unwrapped.
TEST(Report, CampaignWithoutAssessmentShowsTheTunedRunsAndMargins) {
  const bool gp = haveGnuplot();
  const fs::path d = freshDir("campaign-own");
  writeFile(d / "own.yaml", "format: tras-campaign/1\nname: own\n");
  writeClosedRun(d / "best" / "my_step", "my-step", "dilqrc_own", "dilqrc", 1.0, false);
  fs::create_directories(d / "analysis");
  writeFreqResp(d / "analysis" / "horizontal_freqresp.csv", 2.0);
  // the loop phase wrapped into (-180, 180] as a solver may return it
  std::vector<double> unwrapped;
  {
    const auto t = readTable((d / "analysis" / "horizontal_freqresp.csv").string());
    ASSERT_TRUE(t);
    unwrapped = t->numbers("loop_phase_deg");
    std::ofstream f(d / "analysis" / "horizontal_freqresp.csv");
    f << "w_rad_s,loop_mag_db,loop_phase_deg,closed_loop_mag_db,closed_loop_phase_deg\n";
    f.precision(12);
    const auto w = t->numbers("w_rad_s"), lm = t->numbers("loop_mag_db"),
               cm = t->numbers("closed_loop_mag_db"), cp = t->numbers("closed_loop_phase_deg");
    for (std::size_t i = 0; i < w.size(); ++i)
      f << w[i] << "," << lm[i] << "," << (unwrapped[i] <= -180 ? unwrapped[i] + 360 : unwrapped[i])
        << "," << cm[i] << "," << cp[i] << "\n";
  }
  writeFile(d / "analysis" / "analysis.json",
            "{\"design_file\":\"x.yaml\",\"name\":\"best_design\",\"planes\":{\"horizontal\":{"
            "\"bandwidth\":1.234,\"plant\":\"model inteco.yaml at (0, 0)\",\"margins\":{"
            "\"gain_margin_db\":9.5424,\"gm_frequency\":1.41421,\"phase_margin_deg\":32.6,"
            "\"pm_frequency\":0.7494},\"sampled\":{\"margins\":{\"gain_margin_db\":8.25,"
            "\"gm_frequency\":1.3,\"phase_margin_deg\":30.5,\"pm_frequency\":0.75}},"
            "\"paper\":{\"bandwidth\":1.43,\"gain_margin_db\":14,\"phase_margin_deg\":175}}}}\n");
  // Requirements and the robust spread (issue 14): which bind, the spread over the models.
  results::RequirementsRecord req;
  req.evaluations = 40, req.feasible_evaluations = 12;
  req.rows = {{"phase_margin", "horizontal", 31.2, 30, true, true, true, 28},
              {"settling_time", "my_step: vertical", 2.5, 4, false, true, false, 5}};
  results::writeRequirementsRecord(d, req);
  const std::string m = "{\"median\":1.5,\"worst\":2.25,\"min\":1,\"mean\":1.6}";
  const std::string plane =
      "{\"st\":" + m + ",\"ov\":" + m + ",\"iae\":" + m + ",\"tv\":" + m + ",\"failed_runs\":1}";
  writeFile(d / "robust.json",
            "{\"models\":16,\"controllers\":[{\"label\":\"robust\",\"cost_both_planes\":{"
            "\"aggregated\":3,\"per_model\":{\"median\":3.5,\"worst\":4.75,\"min\":2,\"mean\":3}},"
            "\"scenarios\":[{\"scenario\":\"my_step.yaml\",\"planes\":{\"horizontal\":" +
                plane + ",\"vertical\":" + plane + "}}]}]}\n");
  writeManifest(d, results::RunKind::Tune, "own");

  const ReportResult r = writeReport(d.string());
  const std::string md = slurp(d / "report.md");
  EXPECT_NE(md.find("The tuned controller on the campaign's scenarios"), std::string::npos) << md;
  EXPECT_NE(md.find("| tuned | horizontal | 2.20 |"), std::string::npos) << md;
  // margins continuous and sampled; a design on a model file: no paper columns
  EXPECT_NE(md.find("| horizontal | 1.234 | 9.54 at 1.41 rad/s | 32.60 at 0.749 rad/s | 8.25 at "
                    "1.3 rad/s | 30.50 at 0.75 rad/s |\n"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("paper GM"), std::string::npos) << md;
  EXPECT_NE(md.find("12 of 40 evaluations of the campaign were feasible"), std::string::npos);
  EXPECT_NE(md.find("| phase_margin | horizontal | 31.2 | ≥ 30 | met, binds | 28 of 40 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| settling_time | my_step: vertical | 2.5 | ≤ 4 | met | 5 of 40 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Robustness over 16 sampled models"), std::string::npos);
  EXPECT_NE(md.find("| robust | 3.5 | 4.75 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| robust | my_step.yaml | vertical | 1.5 / 2.25 | 1.5 / 2.25 | 1.5 / 2.25 | "
                    "1.5 / 2.25 | 1 |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("Tables 4 and 5"), std::string::npos);
  // the control axis: the saturated range [~0, 1] + 10 %, the spike to 1.5 clipped
  const std::string cgp = slurp(d / "figures" / "control_my_step.gp");
  EXPECT_NE(cgp.find("set yrange [-0.0999"), std::string::npos) << cgp;
  EXPECT_NE(cgp.find(":1.09999"), std::string::npos) << cgp;
  const auto cb = readDat(d / "figures" / "control_my_step.dat");
  const Block* clip = findBlock(cb, 1, "tuned: u_h beyond the axis (clipped)");
  ASSERT_TRUE(clip);
  EXPECT_NEAR(clip->y.front(), 1.09999, 1e-4);  // u_h(0) = 1.5 drawn at the edge
  EXPECT_NE(md.find("clipped and marked at the edge (red triangles): (a) up to |u| = 1.5"),
            std::string::npos)
      << md;
  // the Bode phase as MATLAB draws it: unwrapped, no jump to +180
  const auto bb = readDat(d / "figures" / "bode_horizontal.dat");
  const Block* lp = findBlock(bb, 2, "loop L");
  ASSERT_TRUE(lp);
  ASSERT_EQ(lp->y.size(), unwrapped.size());
  for (std::size_t i = 0; i < unwrapped.size(); i += 50) EXPECT_NEAR(lp->y[i], unwrapped[i], 1e-6);
  EXPECT_LT(lp->y.back(), -180);
  if (gp) EXPECT_TRUE(figure(r, "control_my_step"));
}

TEST(Report, IdentificationRunRendersItsRecordAndShowsFitsAndResiduals) {
  const fs::path d = freshDir("identify");
  {
    std::ofstream f(d / "fit_estimation.csv");
    f << "t,alpha_h_meas,alpha_h_sim,alpha_h_res,w_v_rpm_meas,w_v_rpm_sim,w_v_rpm_res\n";
    for (int k = 0; k < 200; ++k) {
      const double t = 0.05 * k, m = std::sin(t), s = std::sin(t) + 0.01 * ((k % 2) ? 1 : -1);
      f << t << "," << m << "," << s << "," << m - s << "," << 1000 + 100 * t << ","
        << 1000 + 100 * t + 5 << ",-5\n";
    }
  }
  writeFile(d / "static_fit.csv",
            "characteristic,x,measured,fitted,paper\nmain_thrust,0,0,0.01,\n"
            "main_thrust,1000,1,0.99,\nmain_thrust,2000,4,4.02,\ntail_thrust,0,0,0,\n"
            "tail_thrust,1000,2,2.1,\n");
  results::IdentificationRecord rec;
  rec.config = "synthetic.yaml", rec.name = "synthetic", rec.description = "result: **good**";
  rec.base_model = "inteco.yaml", rec.model_file = "model.yaml";
  rec.has_static = true, rec.static_degree = 2, rec.static_loss = "cauchy";
  rec.static_fits.push_back(
      {"main speed_to_thrust", 2, {1e-6, 0, 0}, 0.25, 0.5, true, "Eq. 9", {2e-6, 0, 0}, 0.75, 1.5});
  results::DynamicRecord dyn;
  dyn.estimates.push_back({"J_v", "kg m^2", 0.03, 0.0275, 1e-4, 0.01, 0.1});
  dyn.cost_initial = 12.5, dyn.cost_final = 0.25, dyn.delay_h = 1, dyn.delay_v = 2;
  dyn.horizons_s = {0.5};
  dyn.fit.push_back({"alpha_h", 97.5, 96.25, std::nan(""), std::nan(""), 88.5, {93.25}});
  rec.dynamic = dyn;
  results::writeIdentification(d, rec);
  writeManifest(d, results::RunKind::Identify, "synthetic");
  ReportOptions o;
  o.svg = false;
  const ReportResult r = writeReport(d.string(), o);
  EXPECT_EQ(r.kinds, std::vector<std::string>{"identification"});
  EXPECT_TRUE(isGeneratedReport((d / "report.md").string()));
  const std::string md = slurp(d / "report.md");
  EXPECT_NE(md.find("result: **good**"), std::string::npos);
  EXPECT_NE(md.find("cost 12.5 → 0.25"), std::string::npos) << md;
  EXPECT_NE(md.find("| J_v | kg m^2 | 0.03 | 0.0275 | 0.0001 | 0.364 % |"), std::string::npos)
      << md;
  // Fit table: shooting, free run on estimation, free run on validation, k-step per horizon.
  EXPECT_NE(md.find("| alpha_h | 97.5 | 88.5 | — | 93.25 |"), std::string::npos) << md;
  EXPECT_NE(md.find("u_h 1, u_v 2 samples"), std::string::npos) << md;
  EXPECT_NE(md.find("| main speed_to_thrust | 0.25 | 0.5 | yes | Eq. 9 | 0.75 | 1.5 |"),
            std::string::npos)
      << md;
  // RMS residual of alpha_h: 0.01 exactly; of w_v: 5
  EXPECT_NE(md.find("| α_h | rad | 0.01 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| ω_v | rpm | 5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("`fit_validation.csv` is missing"), std::string::npos);
  EXPECT_NE(md.find("| main_thrust | 3 | 0.01414 |"), std::string::npos) << md;  // sqrt(6e-4/3)
  const std::string html = slurp(d / "report.html");
  EXPECT_NE(html.find("result: <strong>good</strong>"), std::string::npos);
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed: figures not checked";
  const auto fit = readDat(d / "figures" / "fit_estimation.dat");
  const Block* res = findBlock(fit, 4, "residual");  // panel 4: w_v residual
  ASSERT_TRUE(res);
  EXPECT_DOUBLE_EQ(res->y[17], -5);
  const FigureFile* sf = figure(r, "static_fit");
  ASSERT_TRUE(sf);
  ASSERT_EQ(sf->images.size(), 1u);
  EXPECT_TRUE(decodePng(sf->images[0]).error.empty());
}

TEST(Report, IdentificationKStepPredictionsAreTabledAndPlotted) {
  const fs::path d = freshDir("identify_kstep");
  {
    // Two horizons; the 0.1 s prediction is off by 0.01, the 0.5 s one by 0.02 (alternating).
    std::ofstream f(d / "kstep_validation.csv");
    f << "horizon_s,t,alpha_h_meas,alpha_h_pred,w_v_rpm_meas,w_v_rpm_pred\n";
    for (double h : {0.1, 0.5})
      for (int k = 0; k < 100; ++k) {
        const double t = 10 + 0.05 * k, m = std::sin(t), e = (k % 2 ? 1 : -1) * (h < 0.2 ? 0.01 : 0.02);
        f << h << "," << t << "," << m << "," << m + e << "," << 1000 + 10 * t << ","
          << 1000 + 10 * t << "\n";
      }
  }
  results::IdentificationRecord rec;
  rec.config = "c.yaml", rec.name = "kstep", rec.base_model = "inteco.yaml";
  rec.model_file = "model.yaml";
  results::writeIdentification(d, rec);
  writeManifest(d, results::RunKind::Identify, "kstep");
  ReportOptions o;
  o.svg = false;
  const ReportResult r = writeReport(d.string(), o);
  const std::string md = slurp(d / "report.md");
  EXPECT_NE(md.find("k-step-ahead predictions, validation data"), std::string::npos) << md;
  EXPECT_NE(md.find("| output | unit | 0.1 s ahead [%] | 0.5 s ahead [%] |"), std::string::npos)
      << md;
  // fit = 100 (1 - rms(e) / std(y)): the w_v prediction is exact.
  EXPECT_NE(md.find("| ω_v | rpm | 100.0 | 100.0 |"), std::string::npos) << md;
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed: figures not checked";
  const auto dat = readDat(d / "figures" / "kstep_validation.dat");
  const Block* b = findBlock(dat, 1, "0.5 s ahead");  // panel 1: alpha_h
  ASSERT_TRUE(b);
  ASSERT_EQ(b->y.size(), 100u);
  EXPECT_NEAR(b->y[1] - std::sin(10.05), 0.02, 1e-5);
  const FigureFile* kf = figure(r, "kstep_validation");
  ASSERT_TRUE(kf);
  ASSERT_EQ(kf->images.size(), 1u);
}

TEST(Report, OpenLoopRun) {
  const fs::path d = freshDir("openloop");
  {
    std::ofstream f(d / "traces.csv");
    f << "t,u_h,u_v,alpha_h,alpha_v,w_h_rpm,w_v_rpm,x1,x2,x3,x4,x5,x6,limits\n";
    for (int k = 0; k <= 100; ++k)
      f << 0.1 * k << ",0.1,0.3," << 0.01 * k << ",0.2,-500," << 10 * k << ",0,0,0,0,0,0,0\n";
  }
  writeFile(d / "summary.json",
            "{\"scenario\":\"openloop-default\",\"model\":\"inteco\",\"model_file\":\"m.yaml\","
            "\"integrator\":\"rk4\",\"substeps\":1,\"Ts\":0.1,\"duration\":10,\"samples\":101,"
            "\"failed\":false,\"alpha_h_rad\":{\"min\":0,\"max\":1,\"final\":1},"
            "\"alpha_v_rad\":{\"min\":0.2,\"max\":0.2,\"final\":0.2},\"w_h_rpm\":{\"min\":-500,"
            "\"max\":-500,\"final\":-500},\"w_v_rpm\":{\"min\":0,\"max\":1000,\"final\":1000},"
            "\"samples_at_limit\":{\"azimuth end stop\":0,\"pitch end stop\":3,"
            "\"tail rotor speed bound\":0,\"main rotor speed bound\":0}}");
  writeManifest(d, results::RunKind::SimulateOpenLoop, "openloop-default");
  ReportOptions o;
  o.svg = false;
  const ReportResult r = writeReport(d.string(), o);
  EXPECT_EQ(r.kinds, std::vector<std::string>{"open-loop"});
  const std::string md = slurp(d / "report.md");
  EXPECT_NE(md.find("| pitch end stop | 3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| ω_v [rpm] | 0 | 1000 | 1000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("no `inputs/` folder"), std::string::npos);
  if (!haveGnuplot()) return;
  const auto b = readDat(d / "figures" / "openloop.dat");
  const Block* w = findBlock(b, 3, "ω_v (main rotor)");
  ASSERT_TRUE(w);
  EXPECT_DOUBLE_EQ(w->y[42], 420);
}

TEST(Report, NotARunDirectoryIsAnInputError) {
  EXPECT_THROW(writeReport("/nonexistent/run/dir"), InputError);
  const fs::path d = freshDir("empty");
  writeFile(d / "notes.txt", "nothing");
  try {
    writeReport(d.string());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("traces.csv"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("manifest.json"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(d / "report.md"));
}

TEST(Report, InlineTextAndTablesToHtml) {
  EXPECT_EQ(inlineHtml("Some `a|b` and **bold** <x>.", ""),
            "Some <code>a|b</code> and <strong>bold</strong> &lt;x&gt;.");
  EXPECT_EQ(inlineHtml("[link](to) *it*", ""), "<a href=\"to\">link</a> <em>it</em>");
  Document doc;
  doc.table({"col", "n"}, {{"a", "1.5"}, {"`p|q`", "2"}}, "caption");
  const std::string h = doc.toHtml("t", "");
  EXPECT_NE(h.find("<caption>caption</caption>"), std::string::npos) << h;
  EXPECT_NE(h.find("<td class=\"num\">1.5</td>"), std::string::npos) << h;
  EXPECT_NE(h.find("<td><code>p|q</code></td>"), std::string::npos) << h;
  const std::string md = doc.toMarkdown("<!-- m -->");
  EXPECT_NE(md.find("| col | n |\n|---|---:|\n| a | 1.5 |\n| `p\\|q` | 2 |\n"), std::string::npos)
      << md;
  EXPECT_EQ(base64("Man"), "TWFu");
  EXPECT_EQ(base64("Ma"), "TWE=");
  EXPECT_EQ(base64("M"), "TQ==");
}

TEST(Report, PaperTables) {
  EXPECT_EQ(paperExperiment("paper-step"), "step");
  EXPECT_EQ(paperExperiment("paper_disturbance"), "disturbance");
  EXPECT_EQ(paperExperiment("paper-noisy-sine"), "");
  const auto t = paperTable("disturbance", "dilqrc");
  ASSERT_TRUE(t);
  ASSERT_EQ(t->rows.size(), 3u);
  EXPECT_DOUBLE_EQ(t->rows[2].horizontal, 199.71);                          // Table 7 DILQRC TV
  EXPECT_DOUBLE_EQ(paperTable("step", "ccpidc")->rows[2].vertical, 62.09);  // Table 4 OV
  EXPECT_FALSE(paperTable("step", "lqg"));
}

}  // namespace
}  // namespace tras::report

namespace tras::report {
namespace {
using namespace tras::report::test;

TEST(Report, LongSeriesAreThinnedInTheDataFile) {
  const fs::path d = freshDir("thin");
  FigureSpec f;
  f.name = "long";
  f.title = "long";
  Panel p;
  p.title = "p";
  Series s;
  s.title = "s";
  for (int i = 0; i <= 50000; ++i) s.x.push_back(i), s.y.push_back(0.5 * i);
  p.series.push_back(s);
  f.panels.push_back(p);
  const FigureFile ff = drawFigure(Gnuplot{}, d.string(), f, true, true, nullptr);
  EXPECT_TRUE(ff.images.empty());  // no gnuplot given: script and data only
  EXPECT_TRUE(fs::exists(ff.script));
  const auto b = readDat(ff.data);
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(b[0].x.size(), 16667u);  // every 3rd of 50001
  EXPECT_DOUBLE_EQ(b[0].x[1000], 3000);
  EXPECT_DOUBLE_EQ(b[0].y[16666], 0.5 * 49998);
}

}  // namespace
}  // namespace tras::report
