#pragma once
// Axis choices of the report's figures: the control axis set by the saturation limits (not by an
// unsaturated spike) with the clipped samples marked, and the Bode phase unwrapped as MATLAB
// draws it (from the low-frequency end).
#include <vector>

namespace tras::report {

/// A control panel's y range: the saturated signals' range ± a margin; `clipped` when an
/// unsaturated sample lies outside it (max_unsaturated: the largest |u| before saturation).
struct ControlAxis {
  double lo = -1, hi = 1;
  bool clipped = false;
  double max_unsaturated = 0;
};
ControlAxis controlAxis(const std::vector<std::vector<double>>& saturated,
                        const std::vector<std::vector<double>>& unsaturated);
/// The samples of `u` outside [a.lo, a.hi] drawn at the axis edge they cross, NaN elsewhere.
std::vector<double> clippedMarks(const std::vector<double>& u, const ControlAxis& a);

/// Phase in degrees unwrapped along increasing frequency (no jump above 180°), the whole curve
/// shifted by a multiple of 360° so that its low-frequency end lies in (−270°, 90°] (a phase
/// near ±180° there is drawn at −180°, as MATLAB's bode). NaN samples stay NaN.
std::vector<double> unwrapPhase(const std::vector<double>& deg);

}  // namespace tras::report
