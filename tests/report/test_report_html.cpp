// The HTML report in headless Chromium (Debian `chromium`; skipped where it is absent):
// - an instrumented copy of the report (a probe script put first in <head>) records error
//   events in the capture phase (failed resource loads included), window errors and
//   console.error calls, and after `load` writes their count and the count of broken images
//   into the DOM, which --dump-dom prints;
// - the report has no scripts and the probe logs nothing, so any CONSOLE entry in Chromium's log
//   (--enable-logging=stderr) of that run is an error too;
// - a screenshot is decoded and must not be blank (luminance variance, dark pixels).
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include "report/report.hpp"
#include "tests/report/chromium.hpp"
#include "tests/report/fixtures.hpp"
#include "tests/report/images.hpp"

namespace tras::report {
namespace {
using namespace tras::report::test;

const char* kProbe = R"(<script>
window.__trasErrors = [];
window.addEventListener('error', function (e) {
  var t = e.target && e.target !== window ? (e.target.tagName + ' ' + (e.target.src || '').slice(0, 40)) : e.message;
  window.__trasErrors.push(String(t));
}, true);
window.addEventListener('unhandledrejection', function (e) { window.__trasErrors.push('rejection'); });
var __ce = console.error; console.error = function () { window.__trasErrors.push('console.error'); __ce.apply(console, arguments); };
window.addEventListener('load', function () {
  var broken = 0, imgs = document.images;
  for (var i = 0; i < imgs.length; ++i) if (!imgs[i].complete || imgs[i].naturalWidth === 0) ++broken;
  var p = document.createElement('pre');
  p.id = 'tras-probe';
  p.textContent = 'TRAS-PROBE errors=' + window.__trasErrors.length + ' images=' + imgs.length +
                  ' broken=' + broken + ' [' + window.__trasErrors.join('; ') + ']';
  document.body.appendChild(p);
});
</script>)";

TEST(ReportHtml, OpensInHeadlessChromiumWithoutErrorsAndIsNotBlank) {
  const std::string exe = chromium();
  if (exe.empty())
    GTEST_SKIP() << "chromium is not installed (Debian: apt-get install chromium; .ci/run "
                    "installs it): the HTML report was not opened";
  const fs::path d = freshDir("html");
  writeClosedRun(d / "run", "paper-step", "dilqrc_paper", "dilqrc", 1.0, true, 0.003);
  const ReportResult r = writeReport((d / "run").string());
  const std::string html = slurp(r.html);
  ASSERT_FALSE(html.empty());
  const bool figures = r.gnuplot_found;

  // 1. An instrumented copy (the probe logs nothing itself): no console message at all, no
  //    error event (resource loads included), no broken image.
  std::string probed = html;
  const auto head = probed.find("<head>");
  ASSERT_NE(head, std::string::npos);
  probed.insert(head + 6, kProbe);
  writeFile(d / "run" / "probe.html", probed);
  const int rc =
      runChromium(exe, d, "--enable-logging=stderr --v=0 --virtual-time-budget=3000 --dump-dom",
                  "file://" + (d / "run" / "probe.html").string(), d / "dom.html", d / "log.txt");
  ASSERT_EQ(rc, 0) << slurp(d / "log.txt");
  const std::string log = slurp(d / "log.txt");
  EXPECT_EQ(log.find(":CONSOLE"), std::string::npos) << log;  // INFO:CONSOLE:line] "message"
  const std::string dom = slurp(d / "dom.html");
  EXPECT_NE(dom.find("Metrics per plane"), std::string::npos);
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(dom, m, std::regex("TRAS-PROBE errors=(\\d+) images=(\\d+) broken=(\\d+)")))
      << dom.substr(0, 2000);
  EXPECT_EQ(m[1], "0") << m.suffix().str().substr(0, 300);
  EXPECT_EQ(m[3], "0");
  if (figures) {
    EXPECT_EQ(m[2], "2");  // response and control, embedded
  }

  // 3. A screenshot that is not blank.
  const fs::path shot = d / "shot.png";
  const int rc3 = runChromium(exe, d, "--window-size=1200,1800 --screenshot=" + shot.string(),
                              "file://" + r.html, d / "shot-out.txt", d / "shot-log.txt");
  ASSERT_EQ(rc3, 0) << slurp(d / "shot-log.txt");
  const Image im = decodePng(shot.string());
  ASSERT_TRUE(im.error.empty()) << im.error;
  EXPECT_EQ(im.width, 1200);
  EXPECT_EQ(im.height, 1800);
  const Stats st = luminance(im);
  EXPECT_GT(st.variance, 200.0) << "the screenshot looks blank";
  EXPECT_GT(st.dark_fraction, 0.01);
  EXPECT_LT(st.dark_fraction, 0.9);
}

}  // namespace
}  // namespace tras::report
