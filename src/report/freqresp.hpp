#pragma once
// Bandwidth and stability margins read off a sampled frequency response (the CSV that
// `tras analyze` writes), for runs without analysis.json.
#include <limits>

#include "report/table.hpp"

namespace tras::report {

/// NaN where not found (no crossing in the sampled range).
struct Marks {
  double bw = std::numeric_limits<double>::quiet_NaN();     ///< closed loop -3 dB below DC [rad/s]
  double gm_db = std::numeric_limits<double>::quiet_NaN();  ///< -|L| dB at a -180 deg crossing
  double gm_w = std::numeric_limits<double>::quiet_NaN();   ///< phase crossover [rad/s]
  double pm_deg =
      std::numeric_limits<double>::quiet_NaN();  ///< 180 + arg L at |L| = 1, in [-180, 180)
  double pm_w = std::numeric_limits<double>::quiet_NaN();  ///< gain crossover [rad/s]
};

/// From columns w_rad_s, loop_mag_db, loop_phase_deg, closed_loop_mag_db, interpolated linearly
/// in log10 w: the first -3 dB crossing; of several margin crossings the smallest |PM| and the
/// smallest |GM| in dB (MATLAB `margin`).
Marks marksFromResponse(const Table& t);

}  // namespace tras::report
