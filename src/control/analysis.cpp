#include "control/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <utility>

#include "control/c2d.hpp"
#include "control/eig.hpp"

namespace tras::control {
namespace {

using cd = std::complex<double>;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;
constexpr int kPointsPerDecade = 300;
constexpr double kDecadesBeyond = 4.0;  // grid extends this far beyond the pole/zero frequencies
constexpr int kMaxExtraDecades = 12;    // further widening while a crossing may lie outside

[[noreturn]] void fail(const std::string& who, const std::string& why) {
  throw DesignError(who + ": " + why);
}

std::string dims(const MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

/// Validated model with D filled in (empty D means zero).
struct Model {
  MatrixXd A, B, C, D;
};

Model checkModel(const std::string& who, const MatrixXd& A, const MatrixXd& B, const MatrixXd& C,
                 const MatrixXd& D, double Ts) {
  if (A.rows() != A.cols()) fail(who, "A must be square (got " + dims(A) + ")");
  const Eigen::Index n = A.rows();
  if (B.rows() != n) fail(who, "B (" + dims(B) + ") does not conform with A (" + dims(A) + ")");
  if (C.cols() != n) fail(who, "C (" + dims(C) + ") does not conform with A (" + dims(A) + ")");
  Model m{A, B, C, D.size() == 0 ? MatrixXd::Zero(C.rows(), B.cols()) : D};
  if (m.D.rows() != C.rows() || m.D.cols() != B.cols()) {
    fail(who, "D (" + dims(D) + ") does not conform with B and C");
  }
  if (!A.allFinite() || !B.allFinite() || !C.allFinite() || !m.D.allFinite()) {
    fail(who, "matrices have non-finite entries");
  }
  if (!(Ts >= 0.0) || !std::isfinite(Ts)) fail(who, "sample time must be >= 0 and finite");
  return m;
}

void requireSiso(const std::string& who, const Model& m) {
  if (m.B.cols() != 1 || m.C.rows() != 1) {
    fail(who, "needs a SISO model (got " + std::to_string(m.C.rows()) + " outputs, " +
                  std::to_string(m.B.cols()) + " inputs)");
  }
}

/// Evaluates C (sI − A)⁻¹ B + D on the Hessenberg form of A (O(n²) per point).
class Evaluator {
 public:
  Evaluator(const Model& m, double Ts) : Ts_(Ts), D_(m.D) {
    const Eigen::Index n = m.A.rows();
    if (n == 0) {
      H_ = m.A;
      Bt_ = m.B;
      Ct_ = m.C;
      return;
    }
    Eigen::HessenbergDecomposition<MatrixXd> hd(m.A);
    H_ = hd.matrixH();
    const MatrixXd Q = hd.matrixQ();
    Bt_ = Q.transpose() * m.B;
    Ct_ = m.C * Q;
    tol_ =
        static_cast<double>(n) * kEps * std::max(H_.cwiseAbs().colwise().sum().maxCoeff(), 1e-300);
  }

  /// Response at frequency w [rad/s] (s = jw, or z = e^{jwTs}).
  MatrixXcd at(double w) const { return atPoint(point(w)); }
  cd siso(double w) const { return at(w)(0, 0); }
  cd point(double w) const { return Ts_ > 0.0 ? std::polar(1.0, w * Ts_) : cd(0.0, w); }

  /// Response at a complex point s (or z).
  MatrixXcd atPoint(cd s) const {
    const Eigen::Index n = H_.rows();
    if (n == 0) return D_.cast<cd>();
    MatrixXcd T = -H_.cast<cd>();
    T.diagonal().array() += s;
    MatrixXcd X = Bt_.cast<cd>();
    for (Eigen::Index k = 0; k + 1 < n; ++k) {
      if (std::abs(T(k + 1, k)) > std::abs(T(k, k))) {
        T.row(k).segment(k, n - k).swap(T.row(k + 1).segment(k, n - k));
        X.row(k).swap(X.row(k + 1));
      }
      if (T(k + 1, k) != cd(0.0)) {
        const cd f = T(k + 1, k) / T(k, k);
        T.row(k + 1).segment(k + 1, n - k - 1) -= f * T.row(k).segment(k + 1, n - k - 1);
        X.row(k + 1) -= f * X.row(k);
        T(k + 1, k) = 0.0;
      }
    }
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!(std::abs(T(k, k)) > tol_)) {
        return MatrixXcd::Constant(D_.rows(), D_.cols(), cd(kInf, 0.0));
      }
    }
    T.triangularView<Eigen::Upper>().solveInPlace(X);
    return Ct_.cast<cd>() * X + D_.cast<cd>();
  }

  /// Response at zero frequency (s = 0 or z = 1).
  MatrixXcd dc() const { return atPoint(Ts_ > 0.0 ? cd(1.0) : cd(0.0)); }

 private:
  double Ts_;
  MatrixXd H_, Bt_, Ct_, D_;
  double tol_ = 0.0;
};

/// Brent's root finder on [a, b] with f(a) f(b) < 0.
double brent(const std::function<double(double)>& f, double a, double b, double fa, double fb) {
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < 200; ++it) {
    if ((fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol1 = 4.0 * kEps * std::max(std::abs(b), 1.0);
    const double xm = 0.5 * (c - b);
    if (std::abs(xm) <= tol1 || fb == 0.0) return b;
    if (std::abs(e) >= tol1 && std::abs(fa) > std::abs(fb)) {
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2.0 * xm * s;
        q = 1.0 - s;
      } else {
        const double q0 = fa / fc, r = fb / fc;
        p = s * (2.0 * xm * q0 * (q0 - r) - (b - a) * (r - 1.0));
        q = (q0 - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      p = std::abs(p);
      if (2.0 * p < std::min(3.0 * xm * q - std::abs(tol1 * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = xm;
        e = d;
      }
    } else {
      d = xm;
      e = d;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol1 ? d : (xm > 0.0 ? tol1 : -tol1);
    fb = f(b);
  }
  return b;
}

/// A characteristic frequency and the damping of a pole or zero.
struct Feature {
  double w, zeta;
};

/// Frequencies of the poles and (SISO) transmission zeros.
std::vector<Feature> features(const Model& m, double Ts) {
  std::vector<cd> roots;
  const Eigen::Index n = m.A.rows();
  if (n > 0) {
    const Eigen::VectorXcd ev = eig(m.A);
    for (Eigen::Index i = 0; i < n; ++i) roots.push_back(ev[i]);
    if (m.B.cols() == 1 && m.C.rows() == 1) {
      // Zeros: finite generalised eigenvalues of ([A B; C D], [I 0; 0 0]).
      MatrixXd S(n + 1, n + 1), T = MatrixXd::Zero(n + 1, n + 1);
      S << m.A, m.B, m.C, m.D;
      T.topLeftCorner(n, n).setIdentity();
      Eigen::GeneralizedEigenSolver<MatrixXd> ges(S, T, false);
      if (ges.info() == Eigen::Success) {
        const double big = 1e6 * (m.A.norm() + 1.0) * (1.0 + m.B.norm() * m.C.norm());
        for (Eigen::Index i = 0; i < n + 1; ++i) {
          const cd z = cd(ges.alphas()[i].real(), ges.alphas()[i].imag()) / ges.betas()[i];
          if (std::isfinite(z.real()) && std::isfinite(z.imag()) && std::abs(z) < big) {
            roots.push_back(z);
          }
        }
      }
    }
  }
  std::vector<Feature> out;
  for (const cd r : roots) {
    cd s = r;
    if (Ts > 0.0) {
      if (std::abs(r) < 1e-300) continue;
      s = std::log(r) / Ts;
    }
    const double w = std::abs(s);
    if (!(w > 1e-300) || !std::isfinite(w)) continue;
    out.push_back({w, -std::cos(std::arg(s))});
  }
  return out;
}

/// Log grid over the features ± kDecadesBeyond (discrete: up to the Nyquist frequency), denser
/// around lightly damped poles and zeros. Sorted, unique, positive.
std::vector<double> frequencyGrid(const std::vector<Feature>& feats, double Ts) {
  double lo = 1.0, hi = 1.0;
  if (!feats.empty()) {
    lo = kInf;
    hi = 0.0;
    for (const auto& f : feats) {
      lo = std::min(lo, f.w);
      hi = std::max(hi, f.w);
    }
  }
  const double nyquist = Ts > 0.0 ? kPi / Ts : kInf;
  lo = std::min(lo, nyquist) * std::pow(10.0, -kDecadesBeyond);
  hi = std::min(hi * std::pow(10.0, kDecadesBeyond), nyquist);
  std::vector<double> w;
  const double l0 = std::log10(lo), l1 = std::log10(hi);
  const int count = std::max(2, static_cast<int>(std::ceil((l1 - l0) * kPointsPerDecade)) + 1);
  for (int i = 0; i < count; ++i) w.push_back(std::pow(10.0, l0 + (l1 - l0) * i / (count - 1)));
  w.back() = hi;
  for (const auto& f : feats) {
    const double z = std::abs(f.zeta);
    if (z >= 0.3) continue;
    const double width = std::max(z, 1e-8);
    for (int k = -40; k <= 40; ++k) {
      const double wk = f.w * (1.0 + width * 0.25 * k);
      if (wk > lo && wk < hi) w.push_back(wk);
    }
  }
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

/// True if the transfer has a pole exactly at s = lambda (0 continuous, 1 discrete) that the
/// nonzero pattern of the realization shows, whatever rounding makes of L there: a state that is
/// a 1 x 1 diagonal block of A's block-triangular form (its own strongly connected component in
/// the graph "x_j drives x_i" of A's off-diagonal nonzeros) with A(i, i) == lambda exactly
/// (an integrator x_a' = r - y, or x_a[k+1] = x_a[k] + Ts e[k]), driven by the input and seen by
/// the output through that graph. (Generic: a transmission zero cancelling it exactly is missed.)
bool structuralPoleAt(const Model& m, double lambda) {
  const Eigen::Index n = m.A.rows();
  if (n == 0) return false;
  // reach(i, j): a path j -> ... -> i of length >= 1 (Warshall's transitive closure).
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> reach(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) reach(i, j) = i != j && m.A(i, j) != 0.0;
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index i = 0; i < n; ++i)
      if (reach(i, k))
        for (Eigen::Index j = 0; j < n; ++j) reach(i, j) = reach(i, j) || reach(k, j);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (m.A(i, i) != lambda || reach(i, i)) continue;  // reach(i, i): on a cycle, not 1 x 1
    bool driven = false, seen = false;
    for (Eigen::Index k = 0; k < n && !driven; ++k)
      driven = (k == i || reach(i, k)) && m.B.row(k).cwiseAbs().maxCoeff() > 0.0;
    for (Eigen::Index l = 0; l < n && !seen; ++l)
      seen = (l == i || reach(l, i)) && m.C.col(l).cwiseAbs().maxCoeff() > 0.0;
    if (driven && seen) return true;
  }
  return false;
}

double phaseMarginOf(cd L) {
  double pm = 180.0 + std::arg(L) * 180.0 / kPi;  // (0, 360]
  pm = std::fmod(pm + 180.0, 360.0);
  if (pm < 0.0) pm += 360.0;
  return pm - 180.0;  // [−180, 180)
}

}  // namespace

std::vector<DampInfo> damp(const Eigen::VectorXcd& eigs, double Ts) {
  if (!(Ts >= 0.0) || !std::isfinite(Ts)) fail("damp", "sample time must be >= 0 and finite");
  std::vector<DampInfo> out;
  for (Eigen::Index i = 0; i < eigs.size(); ++i) {
    const cd p = eigs[i];
    if (!std::isfinite(p.real()) || !std::isfinite(p.imag())) {
      fail("damp", "eigenvalue " + std::to_string(i) + " is not finite");
    }
    const cd s = Ts > 0.0 ? std::log(p) / Ts : p;
    DampInfo d;
    d.pole = p;
    d.wn = std::abs(s);
    d.zeta = -std::cos(std::arg(s));
    d.time_constant = 1.0 / (d.wn * d.zeta);
    out.push_back(d);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const DampInfo& a, const DampInfo& b) { return a.wn < b.wn; });
  return out;
}

std::vector<MatrixXcd> freqresp(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C,
                                const MatrixXd& D, const VectorXd& w, double Ts) {
  const Model m = checkModel("freqresp", A, B, C, D, Ts);
  if (!w.allFinite()) fail("freqresp", "frequencies must be finite");
  const Evaluator ev(m, Ts);
  std::vector<MatrixXcd> out;
  out.reserve(static_cast<size_t>(w.size()));
  for (Eigen::Index i = 0; i < w.size(); ++i) out.push_back(ev.at(w[i]));
  return out;
}

BodeData bode(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& D,
              const VectorXd& w, double Ts, int output, int input) {
  const Model m = checkModel("bode", A, B, C, D, Ts);
  if (output < 0 || output >= m.C.rows() || input < 0 || input >= m.B.cols()) {
    fail("bode",
         "channel (" + std::to_string(output) + ", " + std::to_string(input) + ") out of range");
  }
  if (!w.allFinite()) fail("bode", "frequencies must be finite");
  const Evaluator ev(m, Ts);
  BodeData b;
  b.w = w;
  b.mag_db.resize(w.size());
  b.phase_deg.resize(w.size());
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    const cd g = ev.at(w[i])(output, input);
    b.mag_db[i] = 20.0 * std::log10(std::abs(g));
    double ph = std::arg(g) * 180.0 / kPi;
    if (i > 0 && std::isfinite(b.phase_deg[i - 1])) {
      ph -= 360.0 * std::round((ph - b.phase_deg[i - 1]) / 360.0);
    }
    b.phase_deg[i] = ph;
  }
  return b;
}

Margins margin(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& D,
               double Ts) {
  const Model m = checkModel("margin", A, B, C, D, Ts);
  requireSiso("margin", m);
  const Evaluator ev(m, Ts);
  std::vector<double> w = frequencyGrid(features(m, Ts), Ts);
  auto mag = [&](double x) { return std::abs(ev.siso(x)); };

  if (Ts == 0.0) {
    // Widen the grid while a gain crossover may lie beyond it.
    for (int k = 0; k < kMaxExtraDecades && mag(w.back()) > 1.0; ++k) {
      const double top = w.back();
      for (int i = 1; i <= kPointsPerDecade; ++i)
        w.push_back(top * std::pow(10.0, double(i) / kPointsPerDecade));
    }
    for (int k = 0; k < kMaxExtraDecades; ++k) {
      const double m0 = mag(w.front());
      if (!(m0 < 1.0 && m0 > mag(w[1]))) break;
      const double bottom = w.front();
      std::vector<double> ext;
      for (int i = kPointsPerDecade; i >= 1; --i)
        ext.push_back(bottom * std::pow(10.0, -double(i) / kPointsPerDecade));
      w.insert(w.begin(), ext.begin(), ext.end());
    }
  }

  const size_t N = w.size();
  std::vector<cd> L(N);
  for (size_t i = 0; i < N; ++i) L[i] = ev.siso(w[i]);

  std::vector<std::pair<double, double>> gms;  // (gain margin, frequency)
  std::vector<std::pair<double, double>> pms;  // (phase margin, frequency)
  auto addGm = [&](cd l, double x) {
    if (std::isfinite(std::abs(l)) && std::abs(l) > 0.0 && l.real() < 0.0) {
      gms.emplace_back(1.0 / std::abs(l), x);
    }
  };

  // Exactly real points: zero frequency (unless a pole sits there: |L| is infinite, no phase
  // crossover, even when rounding makes L(0) finite) and (discrete) the Nyquist frequency.
  if (!structuralPoleAt(m, Ts > 0.0 ? 1.0 : 0.0)) addGm(ev.dc()(0, 0), 0.0);
  if (Ts > 0.0) addGm(ev.atPoint(cd(-1.0))(0, 0), kPi / Ts);

  auto fGain = [&](double u) { return std::log(mag(std::exp(u))); };
  auto fPhase = [&](double u) {
    const cd l = ev.siso(std::exp(u));
    return l.imag() / std::abs(l);
  };
  for (size_t i = 0; i + 1 < N; ++i) {
    const double a = std::log(w[i]), b = std::log(w[i + 1]);
    // Gain crossover |L| = 1.
    const double ga = std::log(std::abs(L[i])), gb = std::log(std::abs(L[i + 1]));
    if (std::isfinite(ga) && std::isfinite(gb) && (ga == 0.0 || ga * gb < 0.0)) {
      const double u = ga == 0.0 ? a : brent(fGain, a, b, ga, gb);
      const double x = std::exp(u);
      pms.emplace_back(phaseMarginOf(ev.siso(x)), x);
    }
    // Phase crossover: L real negative.
    const double pa = L[i].imag() / std::abs(L[i]), pb = L[i + 1].imag() / std::abs(L[i + 1]);
    if (std::isfinite(pa) && std::isfinite(pb) && (L[i].real() < 0.0 || L[i + 1].real() < 0.0) &&
        (pa == 0.0 || pa * pb < 0.0)) {
      const double u = pa == 0.0 ? a : brent(fPhase, a, b, pa, pb);
      const double x = std::exp(u);
      addGm(ev.siso(x), x);
    }
  }

  Margins r;
  if (!gms.empty()) {
    auto best = std::min_element(gms.begin(), gms.end(), [](const auto& p, const auto& q) {
      return std::abs(std::log(p.first)) < std::abs(std::log(q.first));
    });
    r.gain_margin = best->first;
    r.gain_margin_db = 20.0 * std::log10(best->first);
    r.gm_frequency = best->second;
  }
  if (!pms.empty()) {
    auto best = std::min_element(pms.begin(), pms.end(), [](const auto& p, const auto& q) {
      return std::abs(p.first) < std::abs(q.first);
    });
    r.phase_margin_deg = best->first;
    r.pm_frequency = best->second;
  }
  return r;
}

double bandwidth(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& D,
                 double db_drop, double Ts) {
  const Model m = checkModel("bandwidth", A, B, C, D, Ts);
  requireSiso("bandwidth", m);
  if (!(db_drop < 0.0) || !std::isfinite(db_drop)) {
    fail("bandwidth", "db_drop must be negative and finite");
  }
  const Evaluator ev(m, Ts);
  const double g0 = std::abs(ev.dc()(0, 0));
  if (!std::isfinite(g0) || structuralPoleAt(m, Ts > 0.0 ? 1.0 : 0.0)) return kNaN;
  if (g0 == 0.0) return kInf;
  const double target = g0 * std::pow(10.0, db_drop / 20.0);
  std::vector<double> w = frequencyGrid(features(m, Ts), Ts);
  auto mag = [&](double x) { return std::abs(ev.siso(x)); };
  if (Ts == 0.0) {
    for (int k = 0; k < kMaxExtraDecades && mag(w.back()) >= target; ++k) {
      const double top = w.back();
      for (int i = 1; i <= kPointsPerDecade; ++i)
        w.push_back(top * std::pow(10.0, double(i) / kPointsPerDecade));
    }
  }
  for (int k = 0; k < kMaxExtraDecades && mag(w.front()) < target; ++k) {
    w.insert(w.begin(), w.front() * 1e-3);
  }
  auto f = [&](double u) { return std::log(mag(std::exp(u))) - std::log(target); };
  double prev = f(std::log(w[0]));
  for (size_t i = 1; i < w.size(); ++i) {
    const double cur = f(std::log(w[i]));
    if (cur < 0.0) {
      if (!(prev >= 0.0)) return w[i];
      return std::exp(brent(f, std::log(w[i - 1]), std::log(w[i]), prev, cur));
    }
    prev = cur;
  }
  return kInf;
}

StepResponse stepResponse(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C,
                          const MatrixXd& D, double t_final, double dt, int output, int input) {
  const Model m = checkModel("stepResponse", A, B, C, D, 0.0);
  if (output < 0 || output >= m.C.rows() || input < 0 || input >= m.B.cols()) {
    fail("stepResponse", "channel out of range");
  }
  if (!(dt > 0.0) || !std::isfinite(dt) || !(t_final >= 0.0) || !std::isfinite(t_final)) {
    fail("stepResponse", "need dt > 0 and t_final >= 0, both finite");
  }
  const double steps_d = std::ceil(t_final / dt - 1e-9);
  if (steps_d > 5e7) fail("stepResponse", "too many steps (t_final / dt > 5e7)");
  const Eigen::Index steps = static_cast<Eigen::Index>(steps_d);
  StepResponse r;
  r.t.resize(steps + 1);
  r.y.resize(steps + 1);
  const double d = m.D(output, input);
  const Eigen::Index n = m.A.rows();
  if (n == 0) {
    for (Eigen::Index k = 0; k <= steps; ++k) {
      r.t[k] = k * dt;
      r.y[k] = d;
    }
    return r;
  }
  const DiscreteStateSpace sd =
      c2d(m.A, m.B.col(input), m.C.row(output), MatrixXd::Constant(1, 1, d), dt);
  const VectorXd bd = sd.B.col(0);
  const Eigen::RowVectorXd c = sd.C.row(0);
  VectorXd x = VectorXd::Zero(n), xn(n);
  for (Eigen::Index k = 0; k <= steps; ++k) {
    r.t[k] = k * dt;
    r.y[k] = c.dot(x) + d;
    xn.noalias() = sd.A * x;
    x = xn + bd;
  }
  return r;
}

namespace {

/// Time where the linear interpolant of (t, v) between samples k−1 and k reaches level.
double crossTime(const VectorXd& t, const VectorXd& v, Eigen::Index k, double level) {
  if (k == 0) return t[0];
  const double dv = v[k] - v[k - 1];
  if (dv == 0.0) return t[k];
  return t[k - 1] + (level - v[k - 1]) / dv * (t[k] - t[k - 1]);
}

/// Parabolic refinement of a sampled maximum at index k: (value, time).
std::pair<double, double> refineMax(const VectorXd& t, const VectorXd& v, Eigen::Index k) {
  if (k <= 0 || k + 1 >= v.size()) return {v[k], t[k]};
  const double a = v[k - 1], b = v[k], c = v[k + 1];
  const double den = a - 2.0 * b + c;
  if (!(den < 0.0)) return {b, t[k]};
  const double delta = 0.5 * (a - c) / den;
  return {b - 0.25 * (a - c) * delta, t[k] + delta * (t[k + 1] - t[k])};
}

}  // namespace

StepInfo stepinfo(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& D,
                  const StepOptions& o) {
  const Model m = checkModel("stepinfo", A, B, C, D, 0.0);
  if (o.output < 0 || o.output >= m.C.rows() || o.input < 0 || o.input >= m.B.cols()) {
    fail("stepinfo", "channel out of range");
  }
  if (!(o.settling_threshold > 0.0 && o.settling_threshold < 1.0) ||
      !(o.rise_low >= 0.0 && o.rise_low < o.rise_high && o.rise_high <= 1.0)) {
    fail("stepinfo", "need 0 < settling_threshold < 1 and 0 <= rise_low < rise_high <= 1");
  }
  StepInfo info;
  const Eigen::Index n = m.A.rows();
  double slowest = kInf, fastest = 0.0;
  if (n > 0) {
    const Eigen::VectorXcd ev = eig(m.A);
    for (Eigen::Index i = 0; i < n; ++i) {
      const cd p = ev[i];
      if (!(p.real() < 0.0)) return info;
      slowest = std::min(slowest, -p.real());
      fastest = std::max(fastest, std::abs(p));
    }
  }
  info.stable = true;
  const double d = m.D(o.output, o.input);
  double y_final = d;
  if (n > 0) {
    const VectorXd x = m.A.partialPivLu().solve(m.B.col(o.input));
    y_final = d - m.C.row(o.output).dot(x);
  }
  info.final_value = y_final;

  double t_final = o.t_final;
  if (!(t_final > 0.0)) t_final = n > 0 ? 12.0 / slowest : 1.0;
  double dt = o.dt;
  if (!(dt > 0.0)) {
    dt = t_final / 10000.0;
    if (fastest > 0.0) dt = std::min(dt, 0.25 / fastest);
    dt = std::max(dt, t_final / 1e6);
  }
  const StepResponse s = stepResponse(m.A, m.B, m.C, m.D, t_final, dt, o.output, o.input);
  const Eigen::Index N = s.y.size();

  // Peak of |y|.
  Eigen::Index kp;
  s.y.cwiseAbs().maxCoeff(&kp);
  const auto [peak, peak_time] = refineMax(s.t, s.y.cwiseAbs(), kp);
  info.peak = peak;
  info.peak_time = peak_time;

  const double delta = y_final;  // y_init = 0
  if (delta == 0.0) return info;
  const VectorXd r = s.y / delta;
  Eigen::Index kmax, kmin;
  r.maxCoeff(&kmax);
  r.minCoeff(&kmin);
  info.overshoot = 100.0 * std::max(0.0, refineMax(s.t, r, kmax).first - 1.0);
  const VectorXd neg = -r;
  info.undershoot = 100.0 * std::max(0.0, refineMax(s.t, neg, kmin).first);

  // Rise time: first crossings of rise_low and rise_high.
  Eigen::Index klo = -1, khi = -1;
  for (Eigen::Index k = 0; k < N && khi < 0; ++k) {
    if (klo < 0 && r[k] >= o.rise_low) klo = k;
    if (r[k] >= o.rise_high) khi = k;
  }
  if (klo >= 0 && khi >= 0) {
    info.rise_time = crossTime(s.t, r, khi, o.rise_high) - crossTime(s.t, r, klo, o.rise_low);
  }

  // Settling time: last time the error exceeds the threshold fraction of its peak.
  const VectorXd e = (s.y.array() - y_final).abs();
  const double level = o.settling_threshold * e.maxCoeff();
  Eigen::Index last = -1;
  for (Eigen::Index k = N - 1; k >= 0; --k) {
    if (e[k] > level) {
      last = k;
      break;
    }
  }
  if (last < 0) {
    info.settling_time = 0.0;
  } else if (last + 1 < N) {
    info.settling_time = crossTime(s.t, e, last + 1, level);
  }
  return info;
}

}  // namespace tras::control
