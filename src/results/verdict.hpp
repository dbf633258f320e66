#pragma once
// Whether a closed-loop run's numbers are a result. A run that failed, a plane whose control is
// saturated most of the run, or a plane that tracks its reference no better than an output that
// never moved is marked in every table and report (a flagged row and a note, never plain numbers).
#include <limits>
#include <string>

#include "metrics/metrics.hpp"
#include "sim/closed_loop.hpp"

namespace tras::results {

inline constexpr double kMostlySaturated = 0.5;  ///< sat_fraction above this: "saturated"
inline constexpr double kNoTracking =
    1.0;  ///< IAE / IAE of standing still at or above: "no tracking"

/// IAE had the output stayed at its first sample: sum_k |r_k - y_0| Ts over the trace (plane 0
/// horizontal, 1 vertical); 0 for a reference that never leaves the start (nothing to track).
double standingStillIae(const sim::ClosedLoopTrace& tr, int plane);

struct PlaneVerdict {
  double sat_fraction = 0;  ///< share of samples with the control saturated
  double tracking_ratio = std::numeric_limits<double>::quiet_NaN();  ///< IAE / standing still
  bool saturated = false, not_tracking = false;
  bool ok() const { return !saturated && !not_tracking; }
};
/// The verdict on one plane; still_iae <= 0 or NaN: tracking not judged.
PlaneVerdict planeVerdict(const metrics::PlaneMetrics& m, double still_iae);
/// "saturated 99 % of the run; IAE 3.85 x that of standing still" (the flagged parts); "" if ok.
std::string verdictText(const PlaneVerdict& v);

}  // namespace tras::results
