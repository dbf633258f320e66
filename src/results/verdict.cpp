#include "results/verdict.hpp"

#include <cmath>

#include "util/format.hpp"

namespace tras::results {

double standingStillIae(const sim::ClosedLoopTrace& tr, int plane) {
  const std::size_t n = std::min(tr.t.size(), std::min(tr.r.size(), tr.y_seen.size()));
  if (n < 2) return 0;
  const auto p = static_cast<std::size_t>(plane);
  const double y0 = tr.y_seen[0][p];
  const double Ts = (tr.t[n - 1] - tr.t[0]) / static_cast<double>(n - 1);
  double s = 0;
  for (std::size_t k = 0; k < n; ++k) s += std::abs(tr.r[k][p] - y0);
  return s * Ts;
}

PlaneVerdict planeVerdict(const metrics::PlaneMetrics& m, double still_iae) {
  PlaneVerdict v;
  v.sat_fraction = m.sat_fraction;
  v.saturated = m.sat_fraction > kMostlySaturated;
  // A reference that barely moves (less than 1e-6 rad s) has nothing to track.
  if (std::isfinite(still_iae) && still_iae > 1e-6) {
    v.tracking_ratio = m.iae / still_iae;
    v.not_tracking = !(v.tracking_ratio < kNoTracking);
  }
  return v;
}

std::string verdictText(const PlaneVerdict& v) {
  std::string s;
  if (v.saturated) s = util::format("saturated %.0f %% of the run", 100 * v.sat_fraction);
  if (v.not_tracking)
    s += (s.empty() ? "" : "; ") +
         util::format(
             "does not track its reference (IAE %.2f x that of an output that never "
             "moved)",
             v.tracking_ratio);
  return s;
}

}  // namespace tras::results
