// Multiple-shooting cost and solves (Ceres): the only Ceres-templated code of the dynamic fit,
// kept in this translation unit. A segment's cost is one hand-assembled CostFunction: the
// simulation runs once on ceres::Jet over the free parameters and the segment's initial state;
// the continuity residual's derivative with respect to the next segment's state (-scale I) is
// filled in directly, so the Jets carry nfree + 6 lanes instead of nfree + 12.
#include "identify/dynamic_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "util/error.hpp"
#include "util/format.hpp"

namespace tras::identify {
namespace {

using Clock = std::chrono::steady_clock;

struct Setup {
  const model::IntecoParams<double>* base;
  const Series* data;
  std::vector<int> free;                // theta indices of the free parameters
  std::array<double, kTheta> theta0{};  // every parameter's base value (maps 1 / 0)
  std::vector<double> scale;            // per free parameter: theta = scale * block value
  std::array<double, 4> w{};            // weight / output std (0 = output not fitted)
  std::array<double, 6> cscale{};       // continuity weight / state scale
  Delays delay;
  int substeps = 1;
  std::vector<double> seg_weight;  // sqrt of each segment's bootstrap count (1 = the data)
};

/// The model on scalar T for block values th (free parameters, scaled) and the speed maps.
/// Rotor states are on the base characteristic's axis: with w' = s w + o the mapped model's
/// dw'/dt = (u - H^-1((w' - o)/s)) inv_I becomes dw/dt = (u - H^-1(w)) inv_I / s and the
/// thrust F(w) is unchanged, so only inv_I and the measured speed w' = s w + o change.
template <class T>
model::IntecoParams<T> paramsOn(const Setup& s, const T* th, std::array<T, 4>& map) {
  model::IntecoParams<T> p = s.base->template cast<T>();
  std::array<T, kTheta> v;
  for (int i = 0; i < kTheta; ++i) v[i] = T(s.theta0[i]);
  for (std::size_t j = 0; j < s.free.size(); ++j) v[s.free[j]] = th[j] * s.scale[j];
  for (int i = 0; i < kParams; ++i) param(p, i) = v[i];
  map = {v[kTailScale], v[kTailOffset], v[kMainScale], v[kMainOffset]};
  p.inv_I_h = p.inv_I_h / map[0];
  p.inv_I_v = p.inv_I_v / map[2];
  return p;
}

template <int NF>
class SegmentFunction final : public ceres::CostFunction {
 public:
  SegmentFunction(const Setup* s, std::size_t g, std::size_t start, std::size_t n, bool has_next,
                  int nout)
      : s_(s), g_(g), start_(start), n_(n), has_next_(has_next) {
    set_num_residuals(static_cast<int>(n) * nout + (has_next ? 6 : 0));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(s->free.size()));
    mutable_parameter_block_sizes()->push_back(6);
    if (has_next) mutable_parameter_block_sizes()->push_back(6);
  }

  bool Evaluate(double const* const* x, double* r, double** jac) const override {
    const double* xnext = has_next_ ? x[2] : nullptr;
    if (!jac) return residuals<double>(x[0], x[1], xnext, r);
    using J = ceres::Jet<double, NF + 6>;
    const int nf = static_cast<int>(s_->free.size());
    std::array<J, NF> th;
    for (int j = 0; j < nf; ++j) th[j] = J(x[0][j], j);
    std::array<J, 6> x0;
    for (int i = 0; i < 6; ++i) x0[i] = J(x[1][i], NF + i);
    const int nr = num_residuals();
    std::vector<J> rj(static_cast<std::size_t>(nr));
    if (!residuals<J>(th.data(), x0.data(), xnext, rj.data())) return false;
    for (int k = 0; k < nr; ++k) {
      r[k] = rj[k].a;
      if (jac[0])
        for (int j = 0; j < nf; ++j) jac[0][k * nf + j] = rj[k].v[j];
      if (jac[1])
        for (int i = 0; i < 6; ++i) jac[1][k * 6 + i] = rj[k].v[NF + i];
    }
    if (has_next_ && jac[2]) {
      std::fill(jac[2], jac[2] + nr * 6, 0.0);
      for (int i = 0; i < 6; ++i) jac[2][(nr - 6 + i) * 6 + i] = -s_->cscale[i];
    }
    return true;
  }

 private:
  template <class T>
  bool residuals(const T* th, const T* x0, const double* xnext, T* r) const {
    std::array<T, 4> map;
    const model::IntecoModel<T> m(paramsOn<T>(*s_, th, map));
    model::State<T> x;
    for (int i = 0; i < 6; ++i) x[i] = x0[i];
    const Series& d = *s_->data;
    const double sw = s_->seg_weight.empty() ? 1.0 : s_->seg_weight[g_];
    int ri = 0;
    const std::size_t steps = has_next_ ? n_ : n_ - 1;
    simulateRecord(
        m, x, d, start_, steps, s_->delay, s_->substeps,
        [&](std::size_t k, const model::State<T>& xk) {
          if (k < n_) {
            const T y[4] = {xk[0], xk[3], map[0] * xk[2] + map[1], map[2] * xk[5] + map[3]};
            for (int j = 0; j < 4; ++j)
              if (s_->w[j] > 0)
                r[ri++] = (sw * s_->w[j]) * (y[j] - d.s[kOutputSignals[j]][start_ + k]);
          } else {
            for (int i = 0; i < 6; ++i) r[ri++] = s_->cscale[i] * (xk[i] - xnext[i]);
          }
        });
    using std::isfinite;
    for (int k = 0; k < ri; ++k)
      if (!isfinite(r[k])) return false;
    return true;
  }

  const Setup* s_;
  std::size_t g_, start_, n_;
  bool has_next_;
};

ceres::CostFunction* segmentFunction(const Setup* s, std::size_t g, std::size_t start,
                                     std::size_t n, bool has_next, int nout) {
  const std::size_t nf = s->free.size();
  if (nf <= 6) return new SegmentFunction<6>(s, g, start, n, has_next, nout);
  if (nf <= 12) return new SegmentFunction<12>(s, g, start, n, has_next, nout);
  return new SegmentFunction<kTheta>(s, g, start, n, has_next, nout);
}

double stdev(const std::vector<double>& v) {
  double m = 0, q = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) q += (x - m) * (x - m);
  return std::sqrt(q / static_cast<double>(v.size()));
}

struct Solved {
  std::vector<double> theta;              // free parameters, scaled
  std::vector<std::array<double, 6>> x0;  // segment initial states (base speed axis)
  double initial_cost = 0, cost = 0;
  int iterations = 0;
  std::string termination;
};

class ProgressCallback final : public ceres::IterationCallback {
 public:
  ProgressCallback(const DynamicFitOptions& o, std::string stage, Clock::time_point t0,
                   std::function<double(int)> eta)
      : o_(o), stage_(std::move(stage)), t0_(t0), eta_(std::move(eta)) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    const auto now = Clock::now();
    if (o_.progress && (s.iteration == 0 || now - last_ > std::chrono::milliseconds(500))) {
      last_ = now;
      o_.progress({stage_, s.iteration, s.cost, std::chrono::duration<double>(now - t0_).count(),
                   eta_ ? eta_(s.iteration) : -1});
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const DynamicFitOptions& o_;
  std::string stage_;
  Clock::time_point t0_, last_{};
  std::function<double(int)> eta_;
};

struct Problem {
  ceres::Problem problem;
  std::vector<double*> blocks;  // theta, then the x0 blocks
};

void build(const Setup& su, const DynamicFitOptions& o, const std::vector<std::size_t>& starts,
           Solved& st, Problem& pb) {
  const Series& d = *su.data;
  int nout = 0;
  for (double w : su.w) nout += w > 0;
  pb.blocks = {st.theta.data()};
  for (std::size_t g = 0; g < starts.size(); ++g) {
    const bool has_next = g + 1 < starts.size();
    const std::size_t end = has_next ? starts[g + 1] : d.size();
    ceres::CostFunction* cf = segmentFunction(&su, g, starts[g], end - starts[g], has_next, nout);
    if (has_next)
      pb.problem.AddResidualBlock(cf, nullptr, st.theta.data(), st.x0[g].data(),
                                  st.x0[g + 1].data());
    else
      pb.problem.AddResidualBlock(cf, nullptr, st.theta.data(), st.x0[g].data());
    pb.blocks.push_back(st.x0[g].data());
  }
  for (std::size_t j = 0; j < o.free.size(); ++j) {
    if (std::isfinite(o.free[j].lower))
      pb.problem.SetParameterLowerBound(st.theta.data(), static_cast<int>(j),
                                        o.free[j].lower / su.scale[j]);
    if (std::isfinite(o.free[j].upper))
      pb.problem.SetParameterUpperBound(st.theta.data(), static_cast<int>(j),
                                        o.free[j].upper / su.scale[j]);
  }
}

/// Solves from `init`; `tol` is the relative function tolerance.
Solved solve(const Setup& su, const DynamicFitOptions& o, const std::vector<std::size_t>& starts,
             Solved st, int max_iterations, double tol, ceres::IterationCallback* cb) {
  Problem pb;
  build(su, o, starts, st, pb);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.max_num_iterations = max_iterations;
  so.num_threads = o.threads;
  so.function_tolerance = tol;
  so.parameter_tolerance = tol;
  so.gradient_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  if (cb) so.callbacks.push_back(cb);
  std::string invalid;
  if (!so.IsValid(&invalid))
    throw InputError("", "dynamic", "solver options refused by Ceres: " + invalid);
  ceres::Solver::Summary sum;
  ceres::Solve(so, &pb.problem, &sum);
  // No model may be written from a solve that never started.
  if (sum.iterations.empty())
    throw std::runtime_error("dynamic fit: the solver did not run: " + sum.message);
  st.initial_cost = sum.initial_cost;
  st.cost = sum.final_cost;
  st.iterations = static_cast<int>(sum.iterations.size()) - 1;
  st.termination =
      ceres::TerminationTypeToString(sum.termination_type) + std::string(": ") + sum.message;
  return st;
}

/// At `st`: the information matrix of the free parameters (scaled), the segment states
/// eliminated, M = Htt - Htx Hxx^-1 Hxt with H = J^T J (identifiability), and their
/// covariance by the sandwich H^-1 (J^T V J) H^-1 with V the mean squared residual of each
/// output (and of the continuity rows): each output's own noise level, not one pooled sigma^2
/// (the outputs' noise differs by orders of magnitude after the weighting).
struct Information {
  Eigen::MatrixXd M, C;  // scaled free parameters
  int nres = 0;
};
Information information(const Setup& su, const DynamicFitOptions& o,
                        const std::vector<std::size_t>& starts, Solved st) {
  Problem pb;
  build(su, o, starts, st, pb);
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = pb.blocks;
  eo.apply_loss_function = false;
  eo.num_threads = o.threads;
  ceres::CRSMatrix J;
  double cost = 0;
  std::vector<double> res;
  pb.problem.Evaluate(eo, &cost, &res, nullptr, &J);
  Information out;
  out.nres = J.num_rows;
  // Row classes in the order the residual blocks were added: per segment n x nout outputs
  // (interleaved), then 6 continuity rows (class nout).
  int nout = 0;
  for (double w : su.w) nout += w > 0;
  std::vector<int> cls;
  cls.reserve(res.size());
  const Series& d = *su.data;
  for (std::size_t g = 0; g < starts.size(); ++g) {
    const bool has_next = g + 1 < starts.size();
    const std::size_t n = (has_next ? starts[g + 1] : d.size()) - starts[g];
    for (std::size_t k = 0; k < n; ++k)
      for (int j = 0; j < nout; ++j) cls.push_back(j);
    if (has_next)
      for (int i = 0; i < 6; ++i) cls.push_back(nout);
  }
  std::vector<double> v(static_cast<std::size_t>(nout + 1), 0.0), cnt(v.size(), 0.0);
  const bool rows_match = cls.size() == res.size();
  for (std::size_t r = 0; rows_match && r < res.size(); ++r)
    v[cls[r]] += res[r] * res[r], cnt[cls[r]] += 1;
  double pooled = 0;
  for (double x : res) pooled += x * x;
  pooled /= std::max<double>(1.0, static_cast<double>(res.size()));
  for (std::size_t c = 0; c < v.size(); ++c) v[c] = cnt[c] > 0 ? v[c] / cnt[c] : pooled;
  const int n = J.num_cols, nf = static_cast<int>(su.free.size());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n), G = Eigen::MatrixXd::Zero(n, n);
  for (int r = 0; r < J.num_rows; ++r) {
    const double vr = rows_match ? v[cls[static_cast<std::size_t>(r)]] : pooled;
    for (int a = J.rows[r]; a < J.rows[r + 1]; ++a)
      for (int b = J.rows[r]; b < J.rows[r + 1]; ++b) {
        const double x = J.values[a] * J.values[b];
        H(J.cols[a], J.cols[b]) += x;
        G(J.cols[a], J.cols[b]) += vr * x;
      }
  }
  const int nx = n - nf;
  const Eigen::MatrixXd Htt = H.topLeftCorner(nf, nf), Htx = H.topRightCorner(nf, nx);
  Eigen::MatrixXd Hxx = H.bottomRightCorner(nx, nx);
  Hxx.diagonal().array() += 1e-12 * (Hxx.diagonal().maxCoeff() + 1e-300);
  out.M = Htt - Htx * Hxx.ldlt().solve(Htx.transpose());
  // Sandwich on the diagonal-normalised H; directions below the identifiability threshold are
  // dropped (their parameters are reported as not identifiable by the caller).
  Eigen::VectorXd dn(n);
  for (int a = 0; a < n; ++a) dn[a] = H(a, a) > 0 ? 1.0 / std::sqrt(H(a, a)) : 0.0;
  const Eigen::MatrixXd Hn = dn.asDiagonal() * H * dn.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Hn);
  const double lmax = std::max(es.eigenvalues().maxCoeff(), 1e-300);
  Eigen::MatrixXd Hinv = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k)
    if (es.eigenvalues()[k] > 1e-14 * lmax)
      Hinv += es.eigenvectors().col(k) * es.eigenvectors().col(k).transpose() / es.eigenvalues()[k];
  Hinv = dn.asDiagonal() * Hinv * dn.asDiagonal();
  out.C = (Hinv * G * Hinv).topLeftCorner(nf, nf);
  return out;
}

std::string pct(double v) {
  return util::format("%.2g %%", 100 * v);
}

}  // namespace

DynamicFitResult fitDynamic(const model::IntecoParams<double>& base, const Series& data,
                            const DynamicFitOptions& o) {
  const auto t0 = Clock::now();
  if (!data.has(kUh) && !data.has(kUv))
    throw InputError(data.file, "signals",
                     "dynamic identification needs the recorded inputs u_h and/or u_v");
  if (o.free.empty()) throw InputError("", "dynamic.free", "expected at least one parameter");
  DynamicFitResult res;
  Setup su;
  su.base = &base;
  su.data = &data;
  su.substeps = std::max(1, o.substeps);
  for (int i = 0; i < kTheta; ++i) su.theta0[i] = thetaBase(base, i);
  for (const auto& f : o.free) {
    su.free.push_back(f.index);
    const double v = std::abs(su.theta0[f.index]);
    const double sc = f.index == kTailOffset || f.index == kMainOffset ? 100.0 : 1e-5;
    su.scale.push_back(v > 0 ? v : sc);
    const double v0 = su.theta0[f.index];
    if (v0 < f.lower || v0 > f.upper)
      throw InputError("", std::string("free.") + kParamKeys[f.index],
                       "initial value outside its bounds");
    res.estimates.push_back({kParamKeys[f.index], v0, 0, 0, std::nan(""), false});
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
    throw InputError(
        "", "dynamic.segment_s",
        "expected a segment of at least two samples (2 x Ts = " + util::messageNumber(2 * data.Ts) +
            " s), got " + util::messageNumber(o.segment_s) + " s");
  // Segments of about segment_s, the last one absorbing the remainder.
  const std::size_t seg =
      std::max<std::size_t>(10, static_cast<std::size_t>(std::lround(o.segment_s / data.Ts)));
  for (std::size_t s = 0; s + seg / 2 < data.size() || s == 0; s += seg)
    res.segment_start.push_back(s);
  const auto& starts = res.segment_start;
  Solved st;
  for (std::size_t j = 0; j < o.free.size(); ++j)
    st.theta.push_back(su.theta0[su.free[j]] / su.scale[j]);
  for (std::size_t s : starts) {
    const auto x = stateFromData(base, data, s);
    st.x0.push_back({x[0], x[1], x[2], x[3], x[4], x[5]});
  }

  // Delay search: a solve at the initial pair, then per input a walk of +-1 sample while the
  // cost improves (each pair solved once, warm-started from the best, relative tolerance 1e-7,
  // at most 15 iterations: enough to rank it), then a tight polish at the best pair.
  const bool search_h = data.has(kUh) && o.delay[0].max > o.delay[0].min;
  const bool search_v = data.has(kUv) && o.delay[1].max > o.delay[1].min;
  const bool searching = search_h || search_v;
  std::map<std::pair<int, int>, double> tried;
  double per_iter_s = -1;
  int first_iters = -1;
  auto eta = [&](int it, int remaining_solves) -> double {
    if (per_iter_s < 0) return -1;
    const int expect = first_iters > 0 ? first_iters : o.max_iterations;
    return per_iter_s * (std::max(0, expect - it) + remaining_solves * expect / 2.0);
  };
  auto run = [&](Delays dl, const Solved& from, double tol, int max_it, const char* stage) {
    su.delay = dl;
    const auto ts = Clock::now();
    ProgressCallback cb(o, util::format("%s, delay u_h %d u_v %d", stage, dl.h, dl.v), t0,
                        [&](int it) { return eta(it, searching ? 2 : 0); });
    Solved s = solve(su, o, starts, from, max_it, tol, &cb);
    const double dt = std::chrono::duration<double>(Clock::now() - ts).count();
    if (s.iterations > 0) per_iter_s = dt / (s.iterations + 1);
    if (first_iters < 0) first_iters = s.iterations;
    res.iterations += s.iterations;
    if (std::getenv("TRAS_IDENTIFY_DEBUG"))
      std::fprintf(stderr, "%s delay %d/%d: %d iterations, cost %g -> %g, %.2f s, %s\n", stage,
                   dl.h, dl.v, s.iterations, s.initial_cost, s.cost, dt, s.termination.c_str());
    return s;
  };
  Delays best_d{std::clamp(o.delay[0].initial, o.delay[0].min, o.delay[0].max),
                std::clamp(o.delay[1].initial, o.delay[1].min, o.delay[1].max)};
  const auto ts0 = Clock::now();
  Solved best = run(best_d, st, searching ? 1e-7 : 1e-10, o.max_iterations,
                    searching ? "delay search" : "fit");
  const double initial_cost = best.initial_cost;
  tried[{best_d.h, best_d.v}] = best.cost;
  res.delay_costs.emplace_back(best_d, best.cost);
  for (int pass = 0; pass < 3 && searching; ++pass) {
    bool moved = false;
    for (int in = 0; in < 2; ++in) {
      if (!(in == 0 ? search_h : search_v)) continue;
      for (int dir : {+1, -1}) {
        for (;;) {
          Delays c = best_d;
          (in == 0 ? c.h : c.v) += dir;
          const int cv = in == 0 ? c.h : c.v;
          if (cv < o.delay[in].min || cv > o.delay[in].max) break;
          if (tried.count({c.h, c.v})) break;
          // A neighbouring pair only has to be ranked: warm-started, 15 iterations at most.
          Solved s = run(c, best, 1e-7, std::min(o.max_iterations, 15), "delay search");
          tried[{c.h, c.v}] = s.cost;
          res.delay_costs.emplace_back(c, s.cost);
          if (!(s.cost < best.cost)) break;
          best = std::move(s), best_d = c, moved = true;
        }
      }
    }
    if (!moved) break;
  }
  res.delay_search_s = std::chrono::duration<double>(Clock::now() - ts0).count();
  const auto tf0 = Clock::now();
  Solved fin = searching ? run(best_d, best, 1e-10, o.max_iterations, "fit") : best;
  res.final_s = std::chrono::duration<double>(Clock::now() - tf0).count();
  su.delay = best_d;
  res.initial_cost = initial_cost;
  res.cost = fin.cost;
  res.termination = fin.termination;
  res.delay = best_d;
  res.theta = su.theta0;
  for (std::size_t j = 0; j < o.free.size(); ++j)
    res.theta[su.free[j]] = fin.theta[j] * su.scale[j];
  res.params = withTheta(base, res.theta);
  for (std::size_t j = 0; j < o.free.size(); ++j) {
    auto& e = res.estimates[j];
    e.value = res.theta[su.free[j]];
    const auto& f = o.free[j];
    const double span = std::isfinite(f.upper - f.lower) ? f.upper - f.lower : 0.0;
    auto near = [&](double b) {
      return std::isfinite(b) &&
             std::abs(e.value - b) <= 1e-6 * std::max({span, std::abs(b), 1e-12});
    };
    e.at_bound = near(f.lower) || near(f.upper);
    if (e.at_bound)
      res.warnings.push_back(e.key + " = " + util::messageNumber(e.value) + " sits at its " +
                             (near(f.lower) ? "lower" : "upper") + " bound " +
                             util::messageNumber(near(f.lower) ? f.lower : f.upper) +
                             ": the data pull it further (widen the bound, or fix the parameter "
                             "if the bound is physical); its standard error does not hold");
  }
  // Segment states back on the measured speed axes.
  for (const auto& x : fin.x0) {
    model::State<double> s;
    for (int i = 0; i < 6; ++i) s[i] = x[i];
    s[2] = res.theta[kTailScale] * s[2] + res.theta[kTailOffset];
    s[5] = res.theta[kMainScale] * s[5] + res.theta[kMainOffset];
    res.segment_x0.push_back(s);
  }
  // Multiple-shooting outputs: each segment simulated from its estimated initial state.
  res.y_sim.assign(data.size(), {0, 0, 0, 0});
  const model::IntecoModel<double> m(res.params);
  for (std::size_t g = 0; g < starts.size(); ++g) {
    const std::size_t a = starts[g];
    const std::size_t b = g + 1 < starts.size() ? starts[g + 1] : data.size();
    simulateRecord(m, res.segment_x0[g], data, a, b - a - 1, res.delay, su.substeps,
                   [&](std::size_t k, const model::State<double>& x) {
                     const auto y = m.output(x);
                     res.y_sim[a + k] = {y[0], y[1], y[2], y[3]};
                   });
  }

  // Linearised covariance from J^T J (segment states eliminated), identifiability from its
  // normalised eigenvalues: a direction with a tiny eigenvalue is a combination the data cannot
  // separate; it is named in relative changes of the parameters.
  const int nf = static_cast<int>(o.free.size());
  res.correlation = Eigen::MatrixXd::Constant(nf, nf, std::nan(""));
  for (auto& e : res.estimates) e.std_error = std::nan("");
  if (o.covariance) {
    const auto tc = Clock::now();
    const Information info = information(su, o, starts, fin);
    const Eigen::MatrixXd& M = info.M;
    res.residuals = info.nres;
    const int nres = info.nres;
    const int dof = nres - nf - 6 * static_cast<int>(starts.size());
    res.sigma2 = dof > 0 ? 2.0 * fin.cost / dof : std::nan("");
    Eigen::VectorXd dn(nf);
    for (int a = 0; a < nf; ++a) dn[a] = M(a, a) > 0 ? 1.0 / std::sqrt(M(a, a)) : 0.0;
    const Eigen::MatrixXd R = dn.asDiagonal() * M * dn.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(R);
    const double lmax = std::max(es.eigenvalues().maxCoeff(), 1e-300);
    std::vector<bool> unident(static_cast<std::size_t>(nf), false);
    for (int k = 0; k < nf; ++k) {
      const double lk = es.eigenvalues()[k];
      const Eigen::VectorXd v = es.eigenvectors().col(k);
      if (lk > o.identifiability_warn * lmax) continue;
      // Relative changes of the parameters along this direction, largest = 1.
      Eigen::VectorXd rel = dn.asDiagonal() * v;
      for (int a = 0; a < nf; ++a)
        if (dn[a] == 0) rel[a] = 1;  // no information at all
      rel /= rel.cwiseAbs().maxCoeff();
      std::string combo;
      for (int a = 0; a < nf; ++a)
        if (std::abs(rel[a]) > 0.05) {
          unident[a] = true;
          combo += util::format("%s%+.2f %s", combo.empty() ? "" : ", ", rel[a],
                                res.estimates[a].key.c_str());
        }
      res.warnings.push_back(
          "not identifiable from this data: the combination (" + combo +
          ") (relative changes) leaves the fit unchanged (normalised information " +
          util::format("%.1e", lk / lmax) +
          " of the best direction); fix one of these parameters or add excitation "
          "(e.g. a common scale of a plane's thrust arm, inertia, friction and torques)");
    }
    const Eigen::MatrixXd& C = info.C;  // sandwich covariance, scaled parameters
    for (int a = 0; a < nf; ++a) {
      if (!unident[a]) res.estimates[a].std_error = std::sqrt(C(a, a)) * su.scale[a];
      for (int b = 0; b < nf; ++b)
        if (!unident[a] && !unident[b])
          res.correlation(a, b) = C(a, b) / std::sqrt(C(a, a) * C(b, b));
    }
    for (int a = 0; a < nf; ++a)
      for (int b = a + 1; b < nf; ++b)
        if (std::abs(res.correlation(a, b)) > o.correlation_warn)
          res.warnings.push_back(util::format(
              "strong correlation %.3f between %s and %s (their separate values are uncertain; "
              "the combination is not)",
              res.correlation(a, b), res.estimates[a].key.c_str(), res.estimates[b].key.c_str()));
    res.covariance_s = std::chrono::duration<double>(Clock::now() - tc).count();
  }

  // Block bootstrap: segments drawn with replacement in blocks, each re-fit warm-started at the
  // optimum with the delays held; the spread of the re-fits is the honest uncertainty.
  if (o.bootstrap.refits > 0) {
    const auto tb = Clock::now();
    const std::size_t ns = starts.size();
    const std::size_t per_block =
        o.bootstrap.block_s > 0
            ? std::max<std::size_t>(
                  1, static_cast<std::size_t>(std::lround(o.bootstrap.block_s / o.segment_s)))
            : 1;
    const std::size_t nb = (ns + per_block - 1) / per_block;
    std::uint64_t rng = o.bootstrap.seed * 0x9E3779B97F4A7C15ULL + 1;
    auto draw = [&]() {
      rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<std::size_t>((rng >> 33) % nb);
    };
    const int B = o.bootstrap.refits;
    for (int b = 0; b < B; ++b) {
      std::vector<double> count(ns, 0.0);
      for (std::size_t k = 0; k < nb; ++k) {
        const std::size_t blk = draw();
        for (std::size_t g = blk * per_block; g < std::min(ns, (blk + 1) * per_block); ++g)
          count[g] += 1;
      }
      su.seg_weight.assign(ns, 0.0);
      for (std::size_t g = 0; g < ns; ++g) su.seg_weight[g] = std::sqrt(count[g]);
      const double done_s = std::chrono::duration<double>(Clock::now() - tb).count();
      ProgressCallback cb(o, util::format("bootstrap %d/%d", b + 1, B), t0,
                          [&](int) { return b > 0 ? done_s / b * (B - b) : -1.0; });
      Solved s = solve(su, o, starts, fin, o.bootstrap.max_iterations, 1e-8, &cb);
      res.bootstrap_iterations += s.iterations;
      std::vector<double> row;
      for (std::size_t j = 0; j < o.free.size(); ++j) row.push_back(s.theta[j] * su.scale[j]);
      res.bootstrap_samples.push_back(std::move(row));
    }
    su.seg_weight.clear();
    Eigen::MatrixXd X(B, nf);
    for (int b = 0; b < B; ++b)
      for (int a = 0; a < nf; ++a) X(b, a) = res.bootstrap_samples[b][a];
    const Eigen::RowVectorXd mean = X.colwise().mean();
    const Eigen::MatrixXd Xc = X.rowwise() - mean;
    res.bootstrap_covariance =
        B > 1 ? Eigen::MatrixXd(Xc.transpose() * Xc / (B - 1)) : Eigen::MatrixXd::Zero(nf, nf);
    for (int a = 0; a < nf; ++a) {
      auto& e = res.estimates[a];
      e.spread = std::sqrt(res.bootstrap_covariance(a, a));
      if (B < 5 || !std::isfinite(e.std_error)) continue;
      const double ratio = e.spread / std::max(e.std_error, 1e-300);
      if (ratio > 2 || ratio < 0.5)
        res.warnings.push_back(
            e.key + ": linearised standard error " + pct(e.std_error / std::abs(e.value)) +
            " but re-fits on resampled "
            "segments spread " +
            pct(e.spread / std::abs(e.value)) + " (ratio " + util::format("%.2g", ratio) +
            "): quote the spread (model error or correlated residuals make the "
            "standard error " +
            (ratio > 1 ? "optimistic" : "pessimistic") + ")");
    }
    res.bootstrap_s = std::chrono::duration<double>(Clock::now() - tb).count();
  }
  res.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

}  // namespace tras::identify
