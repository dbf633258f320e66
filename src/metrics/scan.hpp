// The passes of metrics::compute over a window, two samples at a time (GCC/Clang vector
// extensions; SSE2 on x86-64). Each result is bit for bit that of the scalar definition in
// metrics.hpp: a sum keeps its sample order, only order-free reductions (max, min, counts, masks)
// are split into lanes. Internal to src/metrics.
#pragma once

#include <array>
#include <cstddef>

namespace tras::metrics::scan {

/// All |t_k − t_{k−1} − ts| ≤ tol for 1 ≤ k < n (false for any NaN: a non-finite t fails).
bool uniform(const double* t, std::size_t n, double ts, double tol);

/// The window's integrals over [a, b), b − a ≥ 2 (sums by the rectangle rule, without the Ts
/// factor). u, us, c are null when there is no control signal; c is u or us.
struct Integrals {
  double iae = 0.0, ise = 0.0, itae = 0.0, iac = 0.0, tv = 0.0, u_max = 0.0, u_sat_max = 0.0;
  std::size_t saturated = 0;
  bool maybe_nonfinite = false;  ///< A sample may be NaN or Inf (false: all are finite).
  double jump_max = 0.0;  ///< max |r_k − r_{k−1}|, a < k < b (meaningful when all finite).
};
Integrals integrals(const double* t, const double* r, const double* y, const double* u,
                    const double* us, const double* c, std::size_t a, std::size_t b,
                    double sat_tol);

/// The integrals of two planes over [0, n), n ≥ 2, every signal interleaved per sample as
/// (plane 0, plane 1): element j is integrals() of plane j, bit for bit.
std::array<Integrals, 2> integralsPair(const double* t, const double* r, const double* y,
                                       const double* u, const double* us, const double* c,
                                       std::size_t n, double sat_tol);

/// min and max of x[a, b), b > a, all finite.
void minMax(const double* x, std::size_t a, std::size_t b, double& lo, double& hi);

/// The first k in [a, b) with x_k − c == v (as rounded), b if none.
std::size_t firstDifference(const double* x, std::size_t a, std::size_t b, double c, double v);

/// The smallest k in [a, b] with |x_j − c| ≤ band for every j in [k, b).
std::size_t bandStart(const double* x, std::size_t a, std::size_t b, double c, double band);

}  // namespace tras::metrics::scan
