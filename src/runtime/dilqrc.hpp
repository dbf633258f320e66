// Discrete DILQRC step: LQR + integral action + observer + exact back-calculation anti-windup.
//
// The same code runs in the engine's closed-loop simulation and on the rig. Dependency-free
// (standard library only), fixed sizes, no heap, no exceptions, no I/O. All per-pattern tables are
// computed once in the constructor; step() is a handful of fixed-size multiply-adds.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace tras::runtime {

/// Fixed-size row-major matrix (R rows of C columns) and vector.
template <int R, int C>
using Mat =
    std::array<std::array<double, static_cast<std::size_t>(C)>, static_cast<std::size_t>(R)>;
template <int N>
using Vec = std::array<double, static_cast<std::size_t>(N)>;

namespace detail {

template <int N>
constexpr Mat<N, N> identity() {
  Mat<N, N> m{};
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) m[i][i] = 1.0;
  return m;
}

template <int N>
constexpr Mat<N, N> matmul(const Mat<N, N>& a, const Mat<N, N>& b) {
  constexpr auto n = static_cast<std::size_t>(N);
  Mat<N, N> c{};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t j = 0; j < n; ++j) c[i][j] += a[i][k] * b[k][j];
  return c;
}

/// Induced 1-norm (maximum absolute column sum); NaN propagates as NaN.
template <int N>
double norm1(const Mat<N, N>& a) {
  constexpr auto n = static_cast<std::size_t>(N);
  double best = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) s += std::abs(a[i][j]);
    if (!(s <= best)) best = s;  // also picks up NaN
  }
  return best;
}

template <std::size_t N>
bool all_finite(const std::array<double, N>& a) {
  for (double v : a)
    if (!std::isfinite(v)) return false;
  return true;
}

template <std::size_t R, std::size_t C>
bool all_finite(const std::array<std::array<double, C>, R>& a) {
  for (const auto& row : a)
    if (!all_finite(row)) return false;
  return true;
}

template <int N>
constexpr std::array<int, static_cast<std::size_t>(N)> first_indices() {
  std::array<int, static_cast<std::size_t>(N)> idx{};
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  return idx;
}

template <int N>
constexpr Vec<N> filled(double v) {
  Vec<N> a{};
  for (double& x : a) x = v;
  return a;
}

}  // namespace detail

/// Matrix exponential exp(A) of a small fixed-size matrix: scaling and squaring (scale until
/// ‖A/2^s‖₁ ≤ 1/2) with a degree-18 Taylor polynomial (truncation error < 1e-22 relative at that
/// norm), then s squarings. Meant for init-time use on small, well-scaled matrices (N ≤ 4); a
/// non-finite argument yields a non-finite result. No allocation.
template <int N>
Mat<N, N> expm(const Mat<N, N>& a) {
  constexpr auto n = static_cast<std::size_t>(N);
  const double nrm = detail::norm1<N>(a);
  if (!std::isfinite(nrm)) {
    Mat<N, N> bad{};
    for (auto& row : bad)
      for (double& v : row) v = std::numeric_limits<double>::quiet_NaN();
    return bad;
  }
  int s = 0;
  if (nrm > 0.5) s = static_cast<int>(std::ceil(std::log2(nrm / 0.5)));
  const double scale = std::ldexp(1.0, -s);
  Mat<N, N> x{};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) x[i][j] = a[i][j] * scale;
  Mat<N, N> result = detail::identity<N>();
  Mat<N, N> term = detail::identity<N>();
  for (int k = 1; k <= 18; ++k) {
    term = detail::matmul<N>(term, x);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        term[i][j] /= static_cast<double>(k);
        result[i][j] += term[i][j];
      }
  }
  for (int i = 0; i < s; ++i) result = detail::matmul<N>(result, result);
  return result;
}

/// exp(A T) and its integral ∫₀ᵀ exp(A s) ds, both from one exponential of the block matrix
/// [[A, I], [0, 0]]·T = [[exp(AT), ∫₀ᵀ exp(As) ds], [0, I]] (Van Loan), so a singular A is fine.
template <int N>
void expm_integral(const Mat<N, N>& a, double T, Mat<N, N>& phi, Mat<N, N>& gamma) {
  constexpr auto n = static_cast<std::size_t>(N);
  Mat<2 * N, 2 * N> big{};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) big[i][j] = a[i][j] * T;
    big[i][n + i] = T;
  }
  const Mat<2 * N, 2 * N> e = expm<2 * N>(big);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      phi[i][j] = e[i][j];
      gamma[i][j] = e[i][n + j];
    }
}

/// Parameters of one discrete DILQRC (plain aggregate; what a gain file holds).
/// Coordinates: the observer state x̂ is a deviation from the design operating point x0; inputs and
/// outputs are absolute, with trim offsets u0 and y0. Paper sign convention u = u0 − K x̂ + Ke x_a.
template <int NX, int NU, int NY>
struct DilqrcGains {
  Mat<NU, NX> K{};   ///< State-feedback gain.
  Mat<NU, NU> Ke{};  ///< Integral gain.
  Mat<NX, NX> F{};   ///< Observer: x̂[k+1] = F x̂[k] + Gu (ū[k] − u0) + Gy (y[k] − y0).
  Mat<NX, NU> Gu{};  ///< Observer input matrix (fed with the saturated input ū).
  Mat<NX, NY> Gy{};  ///< Observer output-injection matrix.
  Vec<NU> u0{};      ///< Input trim (absolute).
  Vec<NY> y0{};      ///< Output trim (absolute).
  Vec<NX> x0{};      ///< Design operating point of the observer state (absolute).
  /// Rows of y that are tracked: e_i = r_i − y[tracked[i]]. Default: the first NU outputs.
  std::array<int, static_cast<std::size_t>(NU)> tracked = detail::first_indices<NU>();
  Vec<NU> u_min = detail::filled<NU>(-1.0);  ///< Absolute lower limits (may be −∞).
  Vec<NU> u_max = detail::filled<NU>(1.0);   ///< Absolute upper limits (may be +∞).
  double Kb = 1.0;   ///< Back-calculation gain (≥ 0; 0 disables anti-windup).
  double Ts = 0.01;  ///< Sample time [s].

  /// Finite matrices, offsets, Kb ≥ 0 and Ts > 0; u_min < u_max; tracked indices in [0, NY).
  bool valid() const {
    using detail::all_finite;
    if (!all_finite(K) || !all_finite(Ke) || !all_finite(F) || !all_finite(Gu) || !all_finite(Gy))
      return false;
    if (!all_finite(u0) || !all_finite(y0) || !all_finite(x0)) return false;
    if (!std::isfinite(Kb) || Kb < 0.0 || !std::isfinite(Ts) || Ts <= 0.0) return false;
    for (std::size_t i = 0; i < u_min.size(); ++i)
      if (!(u_min[i] < u_max[i])) return false;
    for (int t : tracked)
      if (t < 0 || t >= NY) return false;
    return true;
  }
};

/// One discrete DILQRC with NX observer states, NU inputs and NY measured outputs
/// (decoupled plane: <3,1,1> or <3,1,2>; coupled: <6,2,2> or <6,2,4>).
///
/// Step k, given y[k] and r[k]:
///   u      = u0 − K x̂ + Ke x_a,   ū = sat(u),   S = diag(saturated flags)
///   x_a   ← exact solution over Ts of x_a' = e + Kb (ū − u(x_a)), holding e = r − y_tracked, ū, x̂:
///            x_a[k+1] = Φ_S x_a[k] + Γ_S c,  c = e + Kb S (ū − u0 + K x̂),  M_S = Kb S Ke,
///            Φ_S = exp(−M_S Ts),  Γ_S = ∫₀^Ts exp(−M_S s) ds;
///            executed as x_a[k+1] = x_a[k] + Γ_S (e + Kb (ū − u)), which is the same because
///            Φ_S + Γ_S M_S = I. Unsaturated: Γ = Ts I, the forward-Euler integrator (MATLAB lqi).
///            Exact for a fixed pattern S, so the update is stable for any Ts·Kb·Ke (forward Euler
///            on the saturated branch iterates with I − Ts Kb Ke and diverges for Ts·Kb·Ke > 2).
///   x̂     ← F x̂ + Gu (ū − u0) + Gy (y − y0)
/// Precondition: valid(). An invalid controller's step() leaves the state alone and returns
/// ū = 0 (motors off), u = NaN and every input flagged saturated.
template <int NX, int NU, int NY>
class Dilqrc {
  static_assert(NX >= 1 && NU >= 1 && NY >= 1, "sizes must be positive");
  static_assert(NU <= 4, "2^NU saturation patterns are tabulated");
  static_assert(NU <= NY, "every input tracks one measured output");

 public:
  using Gains = DilqrcGains<NX, NU, NY>;
  static constexpr std::size_t kPatterns = std::size_t{1} << NU;

  /// Result of one step.
  struct Output {
    Vec<NU> u{};      ///< Unsaturated, absolute.
    Vec<NU> u_sat{};  ///< Saturated (what the motors get).
    std::array<bool, static_cast<std::size_t>(NU)> saturated{};  ///< u_i outside [u_min, u_max].
    std::uint32_t pattern = 0;                                   ///< Bit i = saturated[i].
  };

  /// Tabulates Φ_S, Γ_S for every saturation pattern; state reset to (x̂ = x0, x_a = 0).
  explicit Dilqrc(const Gains& g = Gains{}) : g_(g) {
    valid_ = g_.valid();
    for (std::size_t p = 0; p < kPatterns; ++p) {
      Mat<NU, NU> minus_m{};
      for (std::size_t i = 0; i < nu; ++i)
        if ((p >> i) & 1U)
          for (std::size_t j = 0; j < nu; ++j) minus_m[i][j] = -g_.Kb * g_.Ke[i][j];
      if (p == 0) {
        phi_[p] = detail::identity<NU>();
        gamma_[p] = Mat<NU, NU>{};
        for (std::size_t i = 0; i < nu; ++i) gamma_[p][i][i] = g_.Ts;
      } else {
        expm_integral<NU>(minus_m, g_.Ts, phi_[p], gamma_[p]);
      }
      if (!detail::all_finite(phi_[p]) || !detail::all_finite(gamma_[p])) valid_ = false;
    }
  }

  /// Gains valid and every tabulated Φ_S, Γ_S finite.
  bool valid() const { return valid_; }
  const Gains& gains() const { return g_; }

  /// x̂ = x0 (zero deviation), x_a = 0.
  void reset() {
    xhat_ = Vec<NX>{};
    xa_ = Vec<NU>{};
  }
  /// x̂ from an absolute state estimate (x0 is subtracted), x_a as given.
  void reset(const Vec<NX>& xhat0_absolute, const Vec<NU>& xa0) {
    for (std::size_t i = 0; i < nx; ++i) xhat_[i] = xhat0_absolute[i] - g_.x0[i];
    xa_ = xa0;
  }

  /// One sample: control from the current state, then integrator and observer updates.
  Output step(const Vec<NY>& y, const Vec<NU>& r) {
    Output out;
    if (!valid_) {
      for (std::size_t i = 0; i < nu; ++i) {
        out.u[i] = std::numeric_limits<double>::quiet_NaN();
        out.u_sat[i] = 0.0;
        out.saturated[i] = true;
      }
      out.pattern = static_cast<std::uint32_t>(kPatterns - 1);
      return out;
    }
    // Control law and saturation.
    for (std::size_t i = 0; i < nu; ++i) {
      double v = g_.u0[i];
      for (std::size_t j = 0; j < nx; ++j) v -= g_.K[i][j] * xhat_[j];
      for (std::size_t j = 0; j < nu; ++j) v += g_.Ke[i][j] * xa_[j];
      out.u[i] = v;
      double vs = v;
      if (v > g_.u_max[i]) vs = g_.u_max[i];
      if (v < g_.u_min[i]) vs = g_.u_min[i];
      out.u_sat[i] = vs;
      out.saturated[i] = (vs != v);
      if (out.saturated[i]) out.pattern |= (std::uint32_t{1} << i);
    }
    // Integrator with back-calculation, exact over the sample for the current pattern.
    Vec<NU> d{};
    for (std::size_t i = 0; i < nu; ++i) {
      // One output: valid() holds here, so tracked[0] = 0 (a constant index keeps y in a register).
      const auto row = ny == 1 ? std::size_t{0} : static_cast<std::size_t>(g_.tracked[i]);
      d[i] = (r[i] - y[row]) + g_.Kb * (out.u_sat[i] - out.u[i]);
    }
    // One input: the pattern is the saturation flag (a select, not an index computed from it).
    const Mat<NU, NU>& gam =
        nu == 1 ? (out.saturated[0] ? gamma_[1] : gamma_[0]) : gamma_[out.pattern];
    for (std::size_t i = 0; i < nu; ++i)
      for (std::size_t j = 0; j < nu; ++j) xa_[i] += gam[i][j] * d[j];
    // Observer, driven by the saturated input.
    Vec<NX> next{};
    for (std::size_t i = 0; i < nx; ++i) {
      double v = 0.0;
      for (std::size_t j = 0; j < nx; ++j) v += g_.F[i][j] * xhat_[j];
      for (std::size_t j = 0; j < nu; ++j) v += g_.Gu[i][j] * (out.u_sat[j] - g_.u0[j]);
      for (std::size_t j = 0; j < ny; ++j) v += g_.Gy[i][j] * (y[j] - g_.y0[j]);
      next[i] = v;
    }
    xhat_ = next;
    return out;
  }

  /// Observer state as a deviation from x0.
  const Vec<NX>& x_hat() const { return xhat_; }
  /// Observer state in absolute coordinates (x̂ + x0).
  Vec<NX> x_hat_absolute() const {
    Vec<NX> a{};
    for (std::size_t i = 0; i < nx; ++i) a[i] = xhat_[i] + g_.x0[i];
    return a;
  }
  /// Integral state.
  const Vec<NU>& x_a() const { return xa_; }

  /// Tabulated Φ_S = exp(−Kb S Ke Ts) and Γ_S (pattern bit i = input i saturated; < kPatterns).
  const Mat<NU, NU>& phi(std::uint32_t pattern) const { return phi_[pattern]; }
  const Mat<NU, NU>& gamma(std::uint32_t pattern) const { return gamma_[pattern]; }

 private:
  static constexpr auto nx = static_cast<std::size_t>(NX);
  static constexpr auto nu = static_cast<std::size_t>(NU);
  static constexpr auto ny = static_cast<std::size_t>(NY);

  Gains g_;
  bool valid_ = false;
  std::array<Mat<NU, NU>, kPatterns> phi_{};
  std::array<Mat<NU, NU>, kPatterns> gamma_{};
  Vec<NX> xhat_{};
  Vec<NU> xa_{};
};

}  // namespace tras::runtime
