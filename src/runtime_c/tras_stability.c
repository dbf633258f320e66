/* Stability of a DILQRC block on its stored design model, and the eigenvalue routine behind it
 * (balancing, Householder Hessenberg reduction, Francis double-shift QR; eigenvalues only).
 * C99, no heap: every matrix lives on the stack (n <= TRAS_EIG_MAX). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "runtime_c/tras_runtime.h"

#define N_MAX TRAS_EIG_MAX

const char* tras_status_text(int status) {
  switch (status) {
    case TRAS_OK:
      return "ok";
    case TRAS_E_SIZE:
      return "sizes outside what the structure allows";
    case TRAS_E_NONFINITE:
      return "a non-finite value";
    case TRAS_E_RANGE:
      return "a value outside the loader's bounds";
    case TRAS_E_LIMITS:
      return "u_min >= u_max or the trim input outside the limits";
    case TRAS_E_INVALID:
      return "refused by the runtime step's validity check";
    case TRAS_E_OBSERVER:
      return "the observer F is unstable (spectral radius >= 1)";
    case TRAS_E_UNSTABLE:
      return "the closed loop on the design model is unstable";
    case TRAS_E_EIG:
      return "the eigenvalue iteration did not converge";
    case TRAS_E_INPUT:
      return "non-finite measurement or reference";
    default:
      return "unknown status";
  }
}

/* Similarity scaling by powers of two (exact) so that row and column norms are comparable. */
static void balance(int n, double h[N_MAX][N_MAX]) {
  int sweep, i, j, done = 0;
  for (sweep = 0; sweep < 64 && !done; ++sweep) {
    done = 1;
    for (i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0, f = 1.0, s;
      for (j = 0; j < n; ++j)
        if (j != i) {
          c += fabs(h[j][i]);
          r += fabs(h[i][j]);
        }
      if (c == 0.0 || r == 0.0) continue;
      s = c + r;
      /* Column i scaled by f, row i by 1/f: the new sum is c f + r / f. */
      while (c * f * f < r / 2.0) f *= 2.0;
      while (c * f * f > r * 2.0) f /= 2.0;
      if (c * f + r / f < 0.95 * s) {
        done = 0;
        for (j = 0; j < n; ++j) h[i][j] /= f;
        for (j = 0; j < n; ++j) h[j][i] *= f;
      }
    }
  }
}

/* Householder vector u for x[0..m) (m = 2 or 3): (I - beta u u') x = (alpha, 0, ...).
 * Returns 0 when x is zero (nothing to do). */
static int householder(int m, const double* x, double* u, double* beta, double* alpha) {
  double scale = 0.0, norm2 = 0.0, nrm;
  int i;
  for (i = 0; i < m; ++i) scale = fmax(scale, fabs(x[i]));
  if (scale == 0.0) return 0;
  for (i = 0; i < m; ++i) {
    u[i] = x[i] / scale;
    norm2 += u[i] * u[i];
  }
  nrm = sqrt(norm2);
  if (u[0] < 0) nrm = -nrm;
  u[0] += nrm; /* u = x/scale + sign(x0) |x| e0, alpha = -sign(x0) |x| */
  *alpha = -nrm * scale;
  *beta = 1.0 / (nrm * u[0]); /* 2 / (u'u) = 1 / (|x| (|x| + |x0|)) */
  return 1;
}

static void hessenberg(int n, double h[N_MAX][N_MAX]) {
  int k, i, j, m;
  for (k = 0; k + 2 < n; ++k) {
    double x[N_MAX], u[N_MAX], scale = 0.0, norm2 = 0.0, nrm, beta;
    m = n - k - 1;
    for (i = 0; i < m; ++i) {
      x[i] = h[k + 1 + i][k];
      scale = fmax(scale, fabs(x[i]));
    }
    if (scale == 0.0) continue;
    for (i = 0; i < m; ++i) {
      u[i] = x[i] / scale;
      norm2 += u[i] * u[i];
    }
    nrm = sqrt(norm2);
    if (u[0] < 0) nrm = -nrm;
    u[0] += nrm;
    beta = 1.0 / (nrm * u[0]);
    /* Left: rows k+1.., columns k.. */
    for (j = k; j < n; ++j) {
      double s = 0.0;
      for (i = 0; i < m; ++i) s += u[i] * h[k + 1 + i][j];
      s *= beta;
      for (i = 0; i < m; ++i) h[k + 1 + i][j] -= s * u[i];
    }
    /* Right: all rows, columns k+1.. */
    for (i = 0; i < n; ++i) {
      double s = 0.0;
      for (j = 0; j < m; ++j) s += h[i][k + 1 + j] * u[j];
      s *= beta;
      for (j = 0; j < m; ++j) h[i][k + 1 + j] -= s * u[j];
    }
    h[k + 1][k] = -nrm * scale;
    for (i = k + 2; i < n; ++i) h[i][k] = 0.0;
  }
}

/* Eigenvalues of the 2 x 2 block [[a, b], [c, d]]. */
static void eig2(double a, double b, double c, double d, double* re, double* im) {
  const double p = 0.5 * (a - d), bc = b * c;
  const double q = p * p + bc;
  if (q >= 0.0) {
    const double z = p + copysign(sqrt(q), p);
    re[0] = d + z;
    re[1] = z != 0.0 ? d - bc / z : d;
    im[0] = im[1] = 0.0;
  } else {
    re[0] = re[1] = d + p;
    im[0] = sqrt(-q);
    im[1] = -im[0];
  }
}

/* Francis double-shift QR on the Hessenberg h (eigenvalues only). 0 ok, -1 no convergence. */
static int hqr(int n, double h[N_MAX][N_MAX], double* wr, double* wi) {
  double norm = 0.0;
  int hi = n - 1, iter = 0, total = 0, i, j;
  for (i = 0; i < n; ++i)
    for (j = (i > 0 ? i - 1 : 0); j < n; ++j) norm += fabs(h[i][j]);
  while (hi >= 0) {
    int l, k;
    double tr, det;
    for (l = hi; l > 0; --l) { /* a negligible subdiagonal splits the problem */
      double s = fabs(h[l - 1][l - 1]) + fabs(h[l][l]);
      if (s == 0.0) s = norm;
      if (fabs(h[l][l - 1]) <= DBL_EPSILON * s) {
        h[l][l - 1] = 0.0;
        break;
      }
    }
    if (l == hi) { /* one real eigenvalue */
      wr[hi] = h[hi][hi];
      wi[hi] = 0.0;
      --hi;
      iter = 0;
      continue;
    }
    if (l == hi - 1) { /* a 2 x 2 block */
      double re[2], im[2];
      eig2(h[hi - 1][hi - 1], h[hi - 1][hi], h[hi][hi - 1], h[hi][hi], re, im);
      wr[hi - 1] = re[0], wi[hi - 1] = im[0];
      wr[hi] = re[1], wi[hi] = im[1];
      hi -= 2;
      iter = 0;
      continue;
    }
    if (++total > 40 * n) return -1;
    ++iter;
    /* Shifts: the eigenvalues of the trailing 2 x 2 (trace, determinant); exceptional ones
     * after 10 and 20 iterations without deflation. */
    if (iter % 10 == 0) {
      const double s = fabs(h[hi][hi - 1]) + fabs(h[hi - 1][hi - 2]);
      tr = 1.5 * s;
      det = 0.5625 * s * s + 0.4375 * s * s;
    } else {
      tr = h[hi - 1][hi - 1] + h[hi][hi];
      det = h[hi - 1][hi - 1] * h[hi][hi] - h[hi - 1][hi] * h[hi][hi - 1];
    }
    for (k = l - 1; k <= hi - 2; ++k) {
      double x[3], u[3], beta, alpha;
      const int m = (k + 3 <= hi) ? 3 : 2;
      int r0, c0, c1;
      if (k == l - 1) { /* first column of (H - s1 I)(H - s2 I) */
        const double a = h[l][l], b = h[l][l + 1], c = h[l + 1][l], d = h[l + 1][l + 1];
        x[0] = a * a + b * c - tr * a + det;
        x[1] = c * (a + d - tr);
        x[2] = c * h[l + 2][l + 1];
      } else {
        x[0] = h[k + 1][k];
        x[1] = h[k + 2][k];
        x[2] = m == 3 ? h[k + 3][k] : 0.0;
      }
      if (!householder(m, x, u, &beta, &alpha)) continue;
      r0 = k + 1;
      c0 = k > l ? k : l;
      for (j = c0; j <= hi; ++j) { /* left */
        double s = 0.0;
        for (i = 0; i < m; ++i) s += u[i] * h[r0 + i][j];
        s *= beta;
        for (i = 0; i < m; ++i) h[r0 + i][j] -= s * u[i];
      }
      c1 = k + 4 < hi ? k + 4 : hi;
      for (i = l; i <= c1; ++i) { /* right */
        double s = 0.0;
        for (j = 0; j < m; ++j) s += h[i][r0 + j] * u[j];
        s *= beta;
        for (j = 0; j < m; ++j) h[i][r0 + j] -= s * u[j];
      }
      if (k >= l) {
        h[k + 1][k] = alpha;
        h[k + 2][k] = 0.0;
        if (m == 3) h[k + 3][k] = 0.0;
      }
    }
  }
  return 0;
}

int tras_spectral_radius(int n, const double* a, double* rho, double* eig_re, double* eig_im) {
  double h[N_MAX][N_MAX], wr[N_MAX], wi[N_MAX], best = 0.0;
  int i, j;
  *rho = NAN;
  if (n < 1 || n > N_MAX) return TRAS_E_SIZE;
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j) {
      h[i][j] = a[i * n + j];
      if (!isfinite(h[i][j])) return TRAS_E_NONFINITE;
    }
  balance(n, h);
  hessenberg(n, h);
  if (hqr(n, h, wr, wi) != 0) return TRAS_E_EIG;
  for (i = 0; i < n; ++i) {
    const double m = hypot(wr[i], wi[i]);
    if (!isfinite(m)) return TRAS_E_EIG;
    if (m > best) best = m;
    if (eig_re) eig_re[i] = wr[i];
    if (eig_im) eig_im[i] = wi[i];
  }
  *rho = best;
  return TRAS_OK;
}

void tras_dilqrc_closed_loop(const tras_dilqrc_gains* g, double* m, int* size) {
  const int nx = g->nx, nu = g->nu, ny = g->ny, n = 2 * nx + nu;
  const int X = 0, XA = nx, XH = nx + nu; /* offsets of x, x_a, xhat */
  int i, j, k;
  *size = n;
  for (i = 0; i < n * n; ++i) m[i] = 0.0;
  for (i = 0; i < nx; ++i) {
    for (j = 0; j < nx; ++j) m[(X + i) * n + X + j] = g->Ad[i][j];
    for (j = 0; j < nu; ++j) { /* Bd Ke, Gu Ke */
      double bk = 0.0, gk = 0.0;
      for (k = 0; k < nu; ++k) {
        bk += g->Bd[i][k] * g->Ke[k][j];
        gk += g->Gu[i][k] * g->Ke[k][j];
      }
      m[(X + i) * n + XA + j] = bk;
      m[(XH + i) * n + XA + j] = gk;
    }
    for (j = 0; j < nx; ++j) { /* -Bd K, F - Gu K, Gy Cd */
      double bk = 0.0, gk = 0.0, gc = 0.0;
      for (k = 0; k < nu; ++k) {
        bk += g->Bd[i][k] * g->K[k][j];
        gk += g->Gu[i][k] * g->K[k][j];
      }
      for (k = 0; k < ny; ++k) gc += g->Gy[i][k] * g->Cd[k][j];
      m[(X + i) * n + XH + j] = -bk;
      m[(XH + i) * n + XH + j] = g->F[i][j] - gk;
      m[(XH + i) * n + X + j] = gc;
    }
  }
  for (i = 0; i < nu; ++i) {
    m[(XA + i) * n + XA + i] = 1.0;
    for (j = 0; j < nx; ++j) m[(XA + i) * n + X + j] = -g->Ts * g->Cd[g->tracked[i]][j];
  }
}

static int in_bounds(const double* a, int n, double lo, double hi) {
  int i;
  for (i = 0; i < n; ++i) {
    if (!isfinite(a[i])) return TRAS_E_NONFINITE;
    if (a[i] < lo || a[i] > hi) return TRAS_E_RANGE;
  }
  return TRAS_OK;
}

#define CHECK(expr)               \
  do {                            \
    const int s_ = (expr);        \
    if (s_ != TRAS_OK) return s_; \
  } while (0)

int tras_dilqrc_check(const tras_dilqrc_gains* g, double limit, double* rho_observer,
                      double* rho_loop) {
  double f[TRAS_MAX_NX * TRAS_MAX_NX], cl[N_MAX * N_MAX], rho;
  int i, n;
  tras_dilqrc c;
  if (rho_observer) *rho_observer = NAN;
  if (rho_loop) *rho_loop = NAN;
  if (g->nx < 1 || g->nx > TRAS_MAX_NX || g->nu < 1 || g->nu > TRAS_MAX_NU || g->ny < g->nu ||
      g->ny > TRAS_MAX_NY)
    return TRAS_E_SIZE;
  for (i = 0; i < g->nu; ++i) {
    CHECK(in_bounds(g->K[i], g->nx, -1e9, 1e9));
    CHECK(in_bounds(g->Ke[i], g->nu, -1e9, 1e9));
  }
  for (i = 0; i < g->nx; ++i) {
    CHECK(in_bounds(g->F[i], g->nx, -1e9, 1e9));
    CHECK(in_bounds(g->Gu[i], g->nu, -1e9, 1e9));
    CHECK(in_bounds(g->Gy[i], g->ny, -1e9, 1e9));
    CHECK(in_bounds(g->Ad[i], g->nx, -1e9, 1e9));
    CHECK(in_bounds(g->Bd[i], g->nu, -1e9, 1e9));
  }
  for (i = 0; i < g->ny; ++i) CHECK(in_bounds(g->Cd[i], g->nx, -1e9, 1e9));
  CHECK(in_bounds(g->u0, g->nu, -1.0, 1.0));
  CHECK(in_bounds(g->u_min, g->nu, -1.0, 1.0));
  CHECK(in_bounds(g->u_max, g->nu, -1.0, 1.0));
  CHECK(in_bounds(g->y0, g->ny, -1e6, 1e6));
  CHECK(in_bounds(g->x0, g->nx, -1e6, 1e6));
  CHECK(in_bounds(&g->Kb, 1, 0.0, 1e3));
  CHECK(in_bounds(&g->Ts, 1, 1e-4, 1.0));
  for (i = 0; i < g->nu; ++i)
    if (!(g->u_min[i] < g->u_max[i]) || g->u0[i] < g->u_min[i] || g->u0[i] > g->u_max[i])
      return TRAS_E_LIMITS;
  CHECK(tras_dilqrc_init(&c, g));
  for (i = 0; i < g->nx; ++i) memcpy(f + i * g->nx, g->F[i], sizeof(double) * (size_t)g->nx);
  CHECK(tras_spectral_radius(g->nx, f, &rho, NULL, NULL));
  if (rho_observer) *rho_observer = rho;
  if (!(rho < 1.0)) return TRAS_E_OBSERVER;
  tras_dilqrc_closed_loop(g, cl, &n);
  CHECK(tras_spectral_radius(n, cl, &rho, NULL, NULL));
  if (rho_loop) *rho_loop = rho;
  if (!(limit < 1.0)) limit = 1.0; /* also a NaN limit: a file cannot widen the unit circle */
  if (!(rho < limit)) return TRAS_E_UNSTABLE;
  return TRAS_OK;
}

int tras_ccpidc_check(const tras_ccpidc_gains* g) {
  int p;
  for (p = 0; p < 4; ++p) {
    CHECK(in_bounds(&g->term[p].kp, 1, -1e6, 1e6));
    CHECK(in_bounds(&g->term[p].ki, 1, -1e6, 1e6));
    CHECK(in_bounds(&g->term[p].kd, 1, -1e6, 1e6));
    CHECK(in_bounds(&g->term[p].tf, 1, 0.0, 10.0));
  }
  CHECK(in_bounds(&g->Ts, 1, 1e-4, 1.0));
  CHECK(in_bounds(g->kb, 2, 0.0, 1e3));
  CHECK(in_bounds(g->u_min, 2, -1.0, 1.0));
  CHECK(in_bounds(g->u_max, 2, -1.0, 1.0));
  CHECK(in_bounds(g->u0, 2, -1.0, 1.0));
  for (p = 0; p < 2; ++p)
    if (!(g->u_min[p] < g->u_max[p]) || g->u0[p] < g->u_min[p] || g->u0[p] > g->u_max[p])
      return TRAS_E_LIMITS;
  return tras_ccpidc_gains_valid(g);
}
