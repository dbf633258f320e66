// Polynomial fits with Ceres (the only Ceres-templated code of the static fit).
#include "identify/static_fit.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "util/error.hpp"

namespace tras::identify {
namespace {

// y - sum_k c_k s^k at one point, s = x / x_scale (coefficients lowest power first).
struct PointCost {
  double s, y;
  int n;
  template <class T>
  bool operator()(T const* const* c, T* r) const {
    T acc = c[0][n - 1];
    for (int k = n - 2; k >= 0; --k) acc = acc * s + c[0][k];
    r[0] = T(y) - acc;
    return true;
  }
};

// Monotonicity penalty at one grid point: weight * max(0, margin - p'(s)).
struct SlopeCost {
  double s, weight, margin;
  int n;
  template <class T>
  bool operator()(T const* const* c, T* r) const {
    T d = T(0);
    for (int k = n - 1; k >= 1; --k) d = d * s + double(k) * c[0][k];
    const T v = T(margin) - d;
    r[0] = v > T(0) ? weight * v : T(0);
    return true;
  }
};

}  // namespace

double polyval(const std::vector<double>& c, double x) {
  double a = 0;
  for (double k : c) a = a * x + k;
  return a;
}

bool increasing(const std::vector<double>& c, double lo, double hi) {
  const int n = 4000;
  double prev = polyval(c, lo);
  for (int i = 1; i <= n; ++i) {
    const double v = polyval(c, lo + (hi - lo) * i / n);
    if (!(v > prev)) return false;
    prev = v;
  }
  return true;
}

PolyFit fitPolynomial(const std::vector<double>& x, const std::vector<double>& y,
                      const StaticFitOptions& o, const std::string& name) {
  if (x.size() != y.size() || static_cast<int>(x.size()) <= o.degree)
    throw InputError(name, "static",
                     "expected more points than the degree (" + std::to_string(x.size()) +
                         " points, degree " + std::to_string(o.degree) + ")");
  const int n = o.degree + 1;
  double xs = 0, ylo = y[0], yhi = y[0];
  for (double v : x) xs = std::max(xs, std::abs(v));
  for (double v : y) ylo = std::min(ylo, v), yhi = std::max(yhi, v);
  if (xs == 0) xs = 1;
  std::vector<double> c(n, 0.0);
  ceres::Problem problem;
  const double ls = o.loss_scale > 0 ? o.loss_scale : 0.01 * (yhi - ylo);
  for (std::size_t i = 0; i < x.size(); ++i) {
    auto* cf =
        new ceres::DynamicAutoDiffCostFunction<PointCost, 8>(new PointCost{x[i] / xs, y[i], n});
    cf->AddParameterBlock(n);
    cf->SetNumResiduals(1);
    ceres::LossFunction* loss = nullptr;
    if (o.loss == "huber")
      loss = new ceres::HuberLoss(ls);
    else if (o.loss == "cauchy")
      loss = new ceres::CauchyLoss(ls);
    else if (o.loss == "soft_l1")
      loss = new ceres::SoftLOneLoss(ls);
    else if (o.loss != "none")
      throw InputError(name, "loss",
                       "expected none, huber, cauchy or soft_l1, got '" + o.loss + "'");
    problem.AddResidualBlock(cf, loss, c.data());
  }
  if (o.monotone) {
    const double lo = *std::min_element(x.begin(), x.end()) / xs,
                 hi = *std::max_element(x.begin(), x.end()) / xs;
    const double margin = 1e-3 * (yhi - ylo) / (hi - lo);
    for (int g = 0; g <= 200; ++g) {
      auto* cf = new ceres::DynamicAutoDiffCostFunction<SlopeCost, 8>(
          new SlopeCost{lo + (hi - lo) * g / 200.0, 100.0, margin, n});
      cf->AddParameterBlock(n);
      cf->SetNumResiduals(1);
      problem.AddResidualBlock(cf, nullptr, c.data());
    }
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 200;
  so.function_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.gradient_tolerance = 1e-16;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  if (sum.iterations.empty())  // never started (invalid options or problem): no fit to report
    throw std::runtime_error("static fit '" + name + "': the solver did not run: " + sum.message);
  PolyFit f;
  f.name = name;
  f.coeffs.resize(n);
  for (int k = 0; k < n; ++k) f.coeffs[n - 1 - k] = c[k] / std::pow(xs, k);
  f.x = x, f.y = y;
  double s2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    f.yfit.push_back(polyval(f.coeffs, x[i]));
    const double e = y[i] - f.yfit.back();
    s2 += e * e;
    f.max_err = std::max(f.max_err, std::abs(e));
  }
  f.rms = std::sqrt(s2 / static_cast<double>(x.size()));
  f.monotone = increasing(f.coeffs, *std::min_element(x.begin(), x.end()),
                          *std::max_element(x.begin(), x.end()));
  return f;
}

}  // namespace tras::identify
