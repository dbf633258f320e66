#include "tuners/pso.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tras::tuners {

PsoTuner::PsoTuner(const Box& box, const Settings& settings)
    : Tuner(box, settings.budget), rng_(settings.seed) {
  detail::OptionReader opt("pso", settings.options);
  swarm_ = opt.count("swarm", 50, 1, 1000000);
  iterations_ = opt.count("iterations", 100, 1, 100000000);
  const bool constriction = opt.flag("constriction", false);
  const double big = 1e6;
  w_ = opt.get("w", 1.0, -big, big);
  w_damp_ = opt.get("w_damp", constriction ? 1.0 : 0.99, 0.0, big);
  c1_ = opt.get("c1", constriction ? 2.05 : 2.0, 0.0, big);
  c2_ = opt.get("c2", constriction ? 2.05 : 2.0, 0.0, big);
  const double vclamp = opt.get("vclamp", 0.1, 0.0, big);
  opt.finish();
  if (constriction) {
    const double phi = c1_ + c2_;
    if (!(phi > 4.0))
      opt.fail("c1", "+ c2 must exceed 4 with constriction = 1, got " + detail::fmt(phi));
    chi_ = 2.0 / std::abs(2.0 - phi - std::sqrt(phi * phi - 4.0 * phi));
  }

  const std::size_t n = box.dim();
  vmax_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    vmax_[i] = vclamp > 0.0 ? vclamp * box.range(i) : std::numeric_limits<double>::infinity();
  x_.assign(swarm_, Point(n));
  v_.assign(swarm_, Point(n));
  for (std::size_t k = 0; k < swarm_; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      x_[k][i] = rng_.uniform(box.lower()[i], box.upper()[i]);
      const double vm = std::isfinite(vmax_[i]) ? vmax_[i] : box.range(i);
      v_[k][i] = rng_.uniform(-vm, vm);
    }
  p_ = x_;
  pf_.assign(swarm_, std::numeric_limits<double>::infinity());
  pv_.assign(swarm_, 0.0);
}

std::vector<Point> PsoTuner::propose(std::size_t limit) {
  const std::size_t m = std::min(limit, swarm_);
  return {x_.begin(), x_.begin() + static_cast<std::ptrdiff_t>(m)};
}

void PsoTuner::observe(const std::vector<Point>& /*batch*/, const std::vector<double>& costs,
                       const std::vector<double>& violations) {
  // Personal bests (costs are +inf for failures: never better than anything finite; the first
  // evaluation of a particle sets its personal best whatever the cost).
  for (std::size_t k = 0; k < costs.size(); ++k)
    if (better(costs[k], violations[k], pf_[k], pv_[k]) || moves_ == 0) {
      pf_[k] = costs[k];
      pv_[k] = violations[k];
      p_[k] = x_[k];
    }
  for (std::size_t k = 0; k < swarm_; ++k)
    if (better(pf_[k], pv_[k], pf_[g_], pv_[g_])) g_ = k;
  ++moves_;
  if (costs.size() == swarm_ && moves_ < iterations_) move();
}

void PsoTuner::move() {
  const Box& b = box();
  const std::size_t n = b.dim();
  const bool social = std::isfinite(pf_[g_]);  // no finite best yet: no social pull
  for (std::size_t k = 0; k < swarm_; ++k) {
    auto& x = x_[k];
    auto& v = v_[k];
    for (std::size_t i = 0; i < n; ++i) {
      const double r1 = rng_.uniform();
      const double r2 = rng_.uniform();
      const double g = social ? p_[g_][i] : p_[k][i];
      double vi = chi_ * (w_ * v[i] + c1_ * r1 * (p_[k][i] - x[i]) + c2_ * r2 * (g - x[i]));
      if (!std::isfinite(vi)) vi = 0.0;  // only with an unclamped, diverging swarm
      vi = std::clamp(vi, -vmax_[i], vmax_[i]);
      double xi = x[i] + vi;
      const double lo = b.lower()[i], hi = b.upper()[i];
      for (int bounce = 0; bounce < 4 && (xi < lo || xi > hi); ++bounce) {
        xi = xi < lo ? 2.0 * lo - xi : 2.0 * hi - xi;
        vi = -vi;
      }
      x[i] = std::clamp(xi, lo, hi);
      v[i] = vi;
    }
  }
  w_ *= w_damp_;
}

}  // namespace tras::tuners
