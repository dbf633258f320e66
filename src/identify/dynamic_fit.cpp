// Multiple-shooting cost (Ceres AutoDiff on ceres::Jet): the only Ceres-templated code of the
// dynamic fit; kept in this translation unit.
#include "identify/dynamic_fit.hpp"

#include <ceres/ceres.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "identify/simulate.hpp"
#include "util/error.hpp"

namespace tras::identify {
namespace {

using Clock = std::chrono::steady_clock;

struct Setup {
  const model::IntecoParams<double>* base;
  const Series* data;
  std::array<double, kParams> scale;
  std::array<double, 4> w;       // weight / output std (0 = output not fitted)
  std::array<double, 6> cscale;  // continuity weight / state scale
  int delay, substeps;
};

// Residuals of one segment: weighted output errors over its samples and, unless it is the
// last segment, the continuity error between its end state and the next segment's start.
struct SegmentCost {
  const Setup* s;
  std::size_t start, n;  // samples start .. start + n - 1 carry output residuals
  bool has_next;

  template <class T>
  bool operator()(const T* theta, const T* x0, const T* xnext, T* r) const {
    model::IntecoParams<T> p = s->base->template cast<T>();
    for (int i = 0; i < kParams; ++i) param(p, i) = theta[i] * s->scale[i];
    const model::IntecoModel<T> m(std::move(p));
    model::State<T> x;
    for (int i = 0; i < 6; ++i) x[i] = x0[i];
    int ri = 0;
    const std::size_t steps = has_next ? n : n - 1;
    simulateRecord(m, x, *s->data, start, steps, s->delay, s->substeps,
                   [&](std::size_t k, const model::State<T>& xk) {
                     if (k < n) {
                       const model::Output<T> y = m.output(xk);
                       for (int j = 0; j < 4; ++j)
                         if (s->w[j] > 0)
                           r[ri++] = s->w[j] * (y[j] - s->data->s[kOutputSignals[j]][start + k]);
                     } else {
                       for (int i = 0; i < 6; ++i) r[ri++] = s->cscale[i] * (xk[i] - xnext[i]);
                     }
                   });
    return true;
  }
};

double stdev(const std::vector<double>& v) {
  double m = 0, q = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) q += (x - m) * (x - m);
  return std::sqrt(q / static_cast<double>(v.size()));
}

struct Solved {
  std::array<double, kParams> theta;
  std::vector<std::array<double, 6>> x0;
  double initial_cost = 0, cost = 0;
  int iterations = 0;
  std::string termination;
};

// Builds and solves the problem for one delay; optionally computes the covariance.
Solved solveOnce(Setup& su, const DynamicFitOptions& o, const std::vector<std::size_t>& starts,
                 Solved init, DynamicFitResult* cov_out) {
  const Series& d = *su.data;
  ceres::Problem problem;
  Solved st = std::move(init);
  std::array<double, 6> dummy{};
  int nout = 0;
  for (double w : su.w) nout += w > 0;
  std::vector<int> constant;
  std::vector<bool> is_free(kParams, false);
  for (const auto& f : o.free) is_free[f.index] = true;
  for (int i = 0; i < kParams; ++i)
    if (!is_free[i]) constant.push_back(i);
  for (std::size_t g = 0; g < starts.size(); ++g) {
    const bool has_next = g + 1 < starts.size();
    const std::size_t end = has_next ? starts[g + 1] : d.size();
    auto* cost = new SegmentCost{&su, starts[g], end - starts[g], has_next};
    const int nres = static_cast<int>(cost->n) * nout + (has_next ? 6 : 0);
    auto* cf =
        new ceres::AutoDiffCostFunction<SegmentCost, ceres::DYNAMIC, kParams, 6, 6>(cost, nres);
    problem.AddResidualBlock(cf, nullptr, st.theta.data(), st.x0[g].data(),
                             has_next ? st.x0[g + 1].data() : dummy.data());
  }
  problem.SetParameterBlockConstant(dummy.data());
  if (!constant.empty())
    problem.SetManifold(st.theta.data(), new ceres::SubsetManifold(kParams, constant));
  for (const auto& f : o.free) {
    if (std::isfinite(f.lower))
      problem.SetParameterLowerBound(st.theta.data(), f.index, f.lower / su.scale[f.index]);
    if (std::isfinite(f.upper))
      problem.SetParameterUpperBound(st.theta.data(), f.index, f.upper / su.scale[f.index]);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.max_num_iterations = o.max_iterations;
  so.num_threads = o.threads;
  so.function_tolerance = 1e-10;
  so.parameter_tolerance = 1e-10;
  so.gradient_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  std::string invalid;
  if (!so.IsValid(&invalid))
    throw InputError("", "dynamic", "solver options refused by Ceres: " + invalid);
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  // No model may be written from a solve that never started.
  if (sum.iterations.empty())
    throw std::runtime_error("dynamic fit: the solver did not run: " + sum.message);
  st.initial_cost = sum.initial_cost;
  st.cost = sum.final_cost;
  st.iterations = static_cast<int>(sum.iterations.size()) - 1;
  st.termination =
      ceres::TerminationTypeToString(sum.termination_type) + std::string(": ") + sum.message;
  if (cov_out) {
    const auto t0 = Clock::now();
    cov_out->residuals = sum.num_residuals;
    const int dof = sum.num_residuals - (sum.num_effective_parameters_reduced > 0
                                             ? sum.num_effective_parameters_reduced
                                             : sum.num_effective_parameters);
    cov_out->sigma2 = dof > 0 ? 2.0 * sum.final_cost / dof : std::nan("");
    const int nf = static_cast<int>(o.free.size());
    cov_out->correlation = Eigen::MatrixXd::Constant(nf, nf, std::nan(""));
    for (int a = 0; a < nf; ++a) cov_out->estimates[a].std_error = std::nan("");
    if (o.covariance && nf > 0) {
      ceres::Covariance::Options co;
      co.algorithm_type = ceres::SPARSE_QR;
      co.num_threads = o.threads;
      ceres::Covariance cov(co);
      std::vector<std::pair<const double*, const double*>> blocks = {
          {st.theta.data(), st.theta.data()}};
      Eigen::Matrix<double, kParams, kParams, Eigen::RowMajor> C;
      if (cov.Compute(blocks, &problem) &&
          cov.GetCovarianceBlock(st.theta.data(), st.theta.data(), C.data())) {
        for (int a = 0; a < nf; ++a) {
          const int ia = o.free[a].index;
          cov_out->estimates[a].std_error = std::sqrt(C(ia, ia) * cov_out->sigma2) * su.scale[ia];
          for (int b = 0; b < nf; ++b) {
            const int ib = o.free[b].index;
            cov_out->correlation(a, b) = C(ia, ib) / std::sqrt(C(ia, ia) * C(ib, ib));
          }
        }
      } else {
        cov_out->warnings.push_back(
            "covariance unavailable (the Jacobian is rank deficient: some free parameters are not "
            "identifiable from this data, e.g. a common scale of the thrust arm, friction and "
            "inertia)");
      }
    }
    cov_out->covariance_s = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return st;
}

}  // namespace

DynamicFitResult fitDynamic(const model::IntecoParams<double>& base, const Series& data,
                            const DynamicFitOptions& o) {
  const auto t0 = Clock::now();
  if (!data.has(kUh) && !data.has(kUv))
    throw InputError(data.file, "signals",
                     "dynamic identification needs the recorded inputs u_h and/or u_v");
  DynamicFitResult res;
  Setup su{&base, &data, {}, {}, {}, o.delay, std::max(1, o.substeps)};
  for (int i = 0; i < kParams; ++i) {
    const double v = std::abs(param(base, i));
    su.scale[i] = v > 0 ? v : 1e-5;
  }
  int nout = 0;
  for (int j = 0; j < 4; ++j) {
    const int sig = kOutputSignals[j];
    res.output_scale[j] = data.has(sig) ? std::max(stdev(data.s[sig]), 1e-9) : 0;
    su.w[j] = data.has(sig) && o.weights[j] > 0 ? o.weights[j] / res.output_scale[j] : 0;
    nout += su.w[j] > 0;
  }
  if (nout == 0)
    throw InputError(data.file, "outputs",
                     "no measured output to fit (alpha_h, alpha_v, w_h, w_v)");
  // Continuity scales: measured spread of each state (momenta from the inertia x rate spread).
  {
    std::vector<double> col[6];
    for (std::size_t k = 0; k < data.size(); k += 5) {
      const auto x = stateFromData(base, data, k);
      for (int i = 0; i < 6; ++i) col[i].push_back(x[i]);
    }
    for (int i = 0; i < 6; ++i) su.cscale[i] = o.continuity_weight / std::max(stdev(col[i]), 1e-6);
  }
  if (!(o.segment_s >= 2 * data.Ts))
    throw InputError("", "dynamic.segment_s",
                     "expected a segment of at least two samples (2 x Ts = " +
                         std::to_string(2 * data.Ts) + " s), got " + std::to_string(o.segment_s) +
                         " s");
  // Segments of about segment_s, the last one absorbing the remainder.
  const std::size_t seg =
      std::max<std::size_t>(10, static_cast<std::size_t>(std::lround(o.segment_s / data.Ts)));
  for (std::size_t s = 0; s + seg / 2 < data.size() || s == 0; s += seg)
    res.segment_start.push_back(s);
  Solved st;
  for (int i = 0; i < kParams; ++i) st.theta[i] = param(base, i) / su.scale[i];
  for (std::size_t s : res.segment_start) {
    const auto x = stateFromData(base, data, s);
    st.x0.push_back({x[0], x[1], x[2], x[3], x[4], x[5]});
  }
  for (const auto& f : o.free) {
    res.estimates.push_back({kParamKeys[f.index], param(base, f.index), 0, 0});
    const double v = param(base, f.index);
    if (v < f.lower || v > f.upper)
      throw InputError("", std::string("free.") + kParamKeys[f.index],
                       "initial value outside its bounds");
  }
  // Continuous fit at the start delay, then an integer search in the direction that improves.
  auto tryDelay = [&](int dly, const Solved& from) {
    su.delay = dly;
    Solved s = solveOnce(su, o, res.segment_start, from, nullptr);
    res.delay_costs.emplace_back(dly, s.cost);
    res.iterations += s.iterations;
    if (std::getenv("TRAS_IDENTIFY_DEBUG"))
      std::fprintf(stderr, "delay %d: %d iterations, cost %g -> %g, %s\n", dly, s.iterations,
                   s.initial_cost, s.cost, s.termination.c_str());
    return s;
  };
  const int d0 = std::clamp(o.delay, o.delay_min, std::max(o.delay_min, o.delay_max));
  Solved best = tryDelay(d0, st);
  const double initial_cost = best.initial_cost;
  int best_d = d0;
  for (int dir : {+1, -1}) {
    for (int dly = best_d + dir; dly >= o.delay_min && dly <= o.delay_max; dly += dir) {
      Solved s = tryDelay(dly, best);
      if (s.cost < best.cost) {
        best = std::move(s), best_d = dly;
      } else {
        break;
      }
    }
  }
  su.delay = best_d;
  Solved fin = solveOnce(su, o, res.segment_start, best, &res);
  res.initial_cost = initial_cost;
  res.cost = fin.cost;
  res.iterations += fin.iterations;
  res.termination = fin.termination;
  res.delay = best_d;
  res.params = base;
  for (int i = 0; i < kParams; ++i) param(res.params, i) = fin.theta[i] * su.scale[i];
  for (auto& e : res.estimates) e.value = param(res.params, paramIndex(e.key));
  for (const auto& x : fin.x0) {
    model::State<double> s;
    for (int i = 0; i < 6; ++i) s[i] = x[i];
    res.segment_x0.push_back(s);
  }
  // Multiple-shooting outputs: each segment simulated from its estimated initial state.
  res.y_sim.assign(data.size(), {0, 0, 0, 0});
  const model::IntecoModel<double> m(res.params);
  for (std::size_t g = 0; g < res.segment_start.size(); ++g) {
    const std::size_t a = res.segment_start[g];
    const std::size_t b = g + 1 < res.segment_start.size() ? res.segment_start[g + 1] : data.size();
    simulateRecord(m, res.segment_x0[g], data, a, b - a - 1, res.delay, su.substeps,
                   [&](std::size_t k, const model::State<double>& x) {
                     const auto y = m.output(x);
                     res.y_sim[a + k] = {y[0], y[1], y[2], y[3]};
                   });
  }
  const int nf = static_cast<int>(o.free.size());
  for (int a = 0; a < nf; ++a)
    for (int b = a + 1; b < nf; ++b)
      if (std::abs(res.correlation(a, b)) > o.correlation_warn) {
        std::ostringstream w;
        w.precision(3);
        w << "strong correlation " << res.correlation(a, b) << " between " << res.estimates[a].key
          << " and " << res.estimates[b].key;
        res.warnings.push_back(w.str());
      }
  res.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

}  // namespace tras::identify
