#include "report/freqresp.hpp"

#include <algorithm>
#include <cmath>

namespace tras::report {

static double interpLog(double w0, double w1, double y0, double y1, double y) {
  const double a = (y - y0) / (y1 - y0);
  return std::pow(10.0, std::log10(w0) + a * (std::log10(w1) - std::log10(w0)));
}
static double interpAt(double w0, double w1, double y0, double y1, double w) {
  const double a = (std::log10(w) - std::log10(w0)) / (std::log10(w1) - std::log10(w0));
  return y0 + a * (y1 - y0);
}

Marks marksFromResponse(const Table& t) {
  Marks m;
  const auto w = t.numbers("w_rad_s"), lm = t.numbers("loop_mag_db"),
             lp = t.numbers("loop_phase_deg"), cm = t.numbers("closed_loop_mag_db");
  const std::size_t n = w.size();
  if (n < 2) return m;
  if (!cm.empty())
    for (std::size_t i = 1; i < n; ++i)
      if (cm[i] < cm[0] - 3 && cm[i - 1] >= cm[0] - 3) {
        m.bw = interpLog(w[i - 1], w[i], cm[i - 1], cm[i], cm[0] - 3);
        break;
      }
  // All crossings; as MATLAB's margin, the smallest |PM| and the smallest |GM in dB| win.
  if (!lm.empty() && !lp.empty()) {
    for (std::size_t i = 1; i < n; ++i) {
      if ((lm[i - 1] >= 0) == (lm[i] >= 0)) continue;
      const double w0 = interpLog(w[i - 1], w[i], lm[i - 1], lm[i], 0);
      const double ph = interpAt(w[i - 1], w[i], lp[i - 1], lp[i], w0);
      double pm = std::fmod(std::fmod(ph + 180.0, 360.0) + 360.0, 360.0);
      if (pm >= 180) pm -= 360;
      if (!std::isfinite(m.pm_deg) || std::abs(pm) < std::abs(m.pm_deg)) m.pm_deg = pm, m.pm_w = w0;
    }
    for (std::size_t i = 1; i < n; ++i) {
      // a crossing of -180 + k 360 between samples i-1 and i
      const double k0 = std::floor((lp[i - 1] + 180.0) / 360.0);
      const double k1 = std::floor((lp[i] + 180.0) / 360.0);
      if (k0 == k1 || std::abs(lp[i] - lp[i - 1]) >= 180) continue;
      const double target = -180.0 + 360.0 * std::max(k0, k1);
      const double w0 = interpLog(w[i - 1], w[i], lp[i - 1], lp[i], target);
      const double gm = -interpAt(w[i - 1], w[i], lm[i - 1], lm[i], w0);
      if (!std::isfinite(m.gm_db) || std::abs(gm) < std::abs(m.gm_db)) m.gm_db = gm, m.gm_w = w0;
    }
  }
  return m;
}

}  // namespace tras::report
