#pragma once
// Static identification: polynomial fits of the rotor characteristics (control -> speed,
// speed -> thrust, speed -> control) with Ceres, optionally monotone and with a robust loss.
#include <string>
#include <vector>

namespace tras::identify {

struct StaticFitOptions {
  int degree = 5;
  bool monotone = false;      ///< penalise a decreasing polynomial over the data range
  std::string loss = "none";  ///< none | huber | cauchy | soft_l1
  double loss_scale = 0;      ///< residual scale of the robust loss (0: 1 % of the data range)
};

struct PolyFit {
  std::string name;             ///< e.g. "tail speed_to_control"
  std::vector<double> coeffs;   ///< highest power first (polyval order), argument in its unit
  double rms = 0, max_err = 0;  ///< of the residual y - p(x)
  bool monotone = false;        ///< p increases strictly over the data range
  std::vector<double> x, y, yfit;
};

/// Fits y ~ p(x) of the given degree.
PolyFit fitPolynomial(const std::vector<double>& x, const std::vector<double>& y,
                      const StaticFitOptions& o, const std::string& name = "");
/// Evaluates a polynomial (highest power first).
double polyval(const std::vector<double>& c, double x);
/// Whether p increases strictly on [lo, hi] (checked on a fine grid).
bool increasing(const std::vector<double>& c, double lo, double hi);

}  // namespace tras::identify
