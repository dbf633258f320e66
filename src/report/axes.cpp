#include "report/axes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tras::report {

ControlAxis controlAxis(const std::vector<std::vector<double>>& saturated,
                        const std::vector<std::vector<double>>& unsaturated) {
  ControlAxis a;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : saturated)
    for (double v : s)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) {  // no saturated signal: the unsaturated ones set the axis
    for (const auto& s : unsaturated)
      for (double v : s)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!(lo <= hi)) lo = -1, hi = 1;
  // A margin of 10 % of the span (at least 0.05, the span at least 0.1 around a flat signal).
  const double span = std::max(hi - lo, 0.1);
  const double m = std::max(0.1 * span, 0.05);
  const double mid = 0.5 * (lo + hi);
  a.lo = std::min(lo, mid - 0.5 * span) - m;
  a.hi = std::max(hi, mid + 0.5 * span) + m;
  for (const auto& s : unsaturated)
    for (double v : s)
      if (std::isfinite(v)) {
        a.max_unsaturated = std::max(a.max_unsaturated, std::abs(v));
        if (v < a.lo || v > a.hi) a.clipped = true;
      }
  return a;
}

std::vector<double> clippedMarks(const std::vector<double>& u, const ControlAxis& a) {
  std::vector<double> y(u.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < u.size(); ++i)
    if (u[i] > a.hi)
      y[i] = a.hi;
    else if (u[i] < a.lo)
      y[i] = a.lo;
  return y;
}

std::vector<double> unwrapPhase(const std::vector<double>& deg) {
  std::vector<double> out(deg.size(), std::numeric_limits<double>::quiet_NaN());
  bool started = false;
  double prev = 0, shift = 0;
  for (std::size_t i = 0; i < deg.size(); ++i) {
    const double v = deg[i];
    if (!std::isfinite(v)) continue;
    if (!started) {
      // The low-frequency end into (−270, 90].
      shift = -360.0 * std::ceil((v - 90.0) / 360.0);
      started = true;
    } else {
      const double d = v + shift - prev;
      shift -= 360.0 * std::round(d / 360.0);
    }
    out[i] = prev = v + shift;
  }
  return out;
}

}  // namespace tras::report
