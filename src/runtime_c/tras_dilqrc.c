/* DILQRC step in C99: src/runtime/dilqrc.hpp operation for operation (see tras_runtime.h). */
#include <math.h>
#include <string.h>

#include "runtime_c/tras_runtime.h"

#define EXPM_MAX (2 * TRAS_MAX_NU)

static int finite_all(const double* a, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (!isfinite(a[i])) return 0;
  return 1;
}

/* c = a b, n x n, stride EXPM_MAX; c starts at zero and sums over k in order (as detail::matmul).
 */
static void matmul(int n, double a[EXPM_MAX][EXPM_MAX], double b[EXPM_MAX][EXPM_MAX],
                   double c[EXPM_MAX][EXPM_MAX]) {
  int i, j, k;
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j) c[i][j] = 0.0;
  for (i = 0; i < n; ++i)
    for (k = 0; k < n; ++k)
      for (j = 0; j < n; ++j) c[i][j] += a[i][k] * b[k][j];
}

void tras_expm(int n, const double* a, double* out) {
  double x[EXPM_MAX][EXPM_MAX], result[EXPM_MAX][EXPM_MAX], term[EXPM_MAX][EXPM_MAX];
  double tmp[EXPM_MAX][EXPM_MAX];
  double nrm = 0.0, scale;
  int i, j, k, s = 0;
  for (j = 0; j < n; ++j) { /* induced 1-norm; NaN propagates */
    double sum = 0.0;
    for (i = 0; i < n; ++i) sum += fabs(a[i * n + j]);
    if (!(sum <= nrm)) nrm = sum;
  }
  if (!isfinite(nrm)) {
    for (i = 0; i < n * n; ++i) out[i] = NAN;
    return;
  }
  if (nrm > 0.5) s = (int)ceil(log2(nrm / 0.5));
  scale = ldexp(1.0, -s);
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j) {
      x[i][j] = a[i * n + j] * scale;
      result[i][j] = term[i][j] = (i == j) ? 1.0 : 0.0;
    }
  for (k = 1; k <= 18; ++k) {
    matmul(n, term, x, tmp);
    for (i = 0; i < n; ++i)
      for (j = 0; j < n; ++j) {
        term[i][j] = tmp[i][j] / (double)k;
        result[i][j] += term[i][j];
      }
  }
  for (k = 0; k < s; ++k) {
    matmul(n, result, result, tmp);
    memcpy(result, tmp, sizeof result);
  }
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j) out[i * n + j] = result[i][j];
}

/* exp(A T) and its integral from one exponential of [[A, I], [0, 0]] T (expm_integral). */
static void expm_integral(int n, double a[TRAS_MAX_NU][TRAS_MAX_NU], double T,
                          double phi[TRAS_MAX_NU][TRAS_MAX_NU],
                          double gamma[TRAS_MAX_NU][TRAS_MAX_NU]) {
  double big[EXPM_MAX * EXPM_MAX], e[EXPM_MAX * EXPM_MAX];
  const int m = 2 * n;
  int i, j;
  for (i = 0; i < m * m; ++i) big[i] = 0.0;
  for (i = 0; i < n; ++i) {
    for (j = 0; j < n; ++j) big[i * m + j] = a[i][j] * T;
    big[i * m + n + i] = T;
  }
  tras_expm(m, big, e);
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j) {
      phi[i][j] = e[i * m + j];
      gamma[i][j] = e[i * m + n + j];
    }
}

int tras_dilqrc_gains_valid(const tras_dilqrc_gains* g) {
  int i, j;
  if (g->nx < 1 || g->nx > TRAS_MAX_NX || g->nu < 1 || g->nu > TRAS_MAX_NU || g->ny < g->nu ||
      g->ny > TRAS_MAX_NY)
    return TRAS_E_SIZE;
  for (i = 0; i < g->nu; ++i)
    if (!finite_all(g->K[i], g->nx) || !finite_all(g->Ke[i], g->nu)) return TRAS_E_NONFINITE;
  for (i = 0; i < g->nx; ++i)
    if (!finite_all(g->F[i], g->nx) || !finite_all(g->Gu[i], g->nu) || !finite_all(g->Gy[i], g->ny))
      return TRAS_E_NONFINITE;
  if (!finite_all(g->u0, g->nu) || !finite_all(g->y0, g->ny) || !finite_all(g->x0, g->nx))
    return TRAS_E_NONFINITE;
  if (!isfinite(g->Kb) || g->Kb < 0.0 || !isfinite(g->Ts) || g->Ts <= 0.0) return TRAS_E_INVALID;
  for (i = 0; i < g->nu; ++i)
    if (!(g->u_min[i] < g->u_max[i])) return TRAS_E_LIMITS;
  for (j = 0; j < g->nu; ++j)
    if (g->tracked[j] < 0 || g->tracked[j] >= g->ny) return TRAS_E_INVALID;
  return TRAS_OK;
}

int tras_dilqrc_init(tras_dilqrc* c, const tras_dilqrc_gains* g) {
  int status = tras_dilqrc_gains_valid(g);
  unsigned p;
  int i, j;
  memset(c, 0, sizeof *c);
  c->g = *g;
  if (status != TRAS_OK) return status; /* c->valid stays 0: the step commands zero */
  for (p = 0; p < (1u << g->nu); ++p) {
    double minus_m[TRAS_MAX_NU][TRAS_MAX_NU];
    memset(minus_m, 0, sizeof minus_m);
    for (i = 0; i < g->nu; ++i)
      if ((p >> i) & 1u)
        for (j = 0; j < g->nu; ++j) minus_m[i][j] = -g->Kb * g->Ke[i][j];
    if (p == 0) {
      for (i = 0; i < g->nu; ++i)
        for (j = 0; j < g->nu; ++j) {
          c->phi[p][i][j] = (i == j) ? 1.0 : 0.0;
          c->gamma[p][i][j] = (i == j) ? g->Ts : 0.0;
        }
    } else {
      expm_integral(g->nu, minus_m, g->Ts, c->phi[p], c->gamma[p]);
    }
    for (i = 0; i < g->nu; ++i)
      if (!finite_all(c->phi[p][i], g->nu) || !finite_all(c->gamma[p][i], g->nu))
        status = TRAS_E_INVALID;
  }
  c->valid = status == TRAS_OK;
  return status;
}

void tras_dilqrc_reset(tras_dilqrc* c) {
  memset(c->xhat, 0, sizeof c->xhat);
  memset(c->xa, 0, sizeof c->xa);
}

static void safe_output(int nu, tras_dilqrc_output* out) {
  int i;
  memset(out, 0, sizeof *out);
  for (i = 0; i < nu; ++i) {
    out->u[i] = NAN;
    out->u_sat[i] = 0.0;
    out->saturated[i] = 1;
  }
  out->pattern = (1u << nu) - 1u;
}

int tras_dilqrc_step(tras_dilqrc* c, const double* y, const double* r, tras_dilqrc_output* out) {
  const tras_dilqrc_gains* g = &c->g;
  const int nx = g->nx, nu = g->nu, ny = g->ny;
  double d[TRAS_MAX_NU], next[TRAS_MAX_NX];
  int i, j;
  if (!c->valid) {
    safe_output(nu >= 1 && nu <= TRAS_MAX_NU ? nu : TRAS_MAX_NU, out);
    return TRAS_E_INVALID;
  }
  if (!finite_all(y, ny) || !finite_all(r, nu)) {
    safe_output(nu, out);
    return TRAS_E_INPUT;
  }
  memset(out, 0, sizeof *out);
  /* Control law and saturation. */
  for (i = 0; i < nu; ++i) {
    double v = g->u0[i], vs;
    for (j = 0; j < nx; ++j) v -= g->K[i][j] * c->xhat[j];
    for (j = 0; j < nu; ++j) v += g->Ke[i][j] * c->xa[j];
    out->u[i] = v;
    vs = v;
    if (v > g->u_max[i]) vs = g->u_max[i];
    if (v < g->u_min[i]) vs = g->u_min[i];
    out->u_sat[i] = vs;
    out->saturated[i] = (vs != v);
    if (out->saturated[i]) out->pattern |= (1u << i);
  }
  /* Integrator with back-calculation, exact over the sample for the current pattern. */
  for (i = 0; i < nu; ++i) d[i] = (r[i] - y[g->tracked[i]]) + g->Kb * (out->u_sat[i] - out->u[i]);
  for (i = 0; i < nu; ++i)
    for (j = 0; j < nu; ++j) c->xa[i] += c->gamma[out->pattern][i][j] * d[j];
  /* Observer, driven by the saturated input. */
  for (i = 0; i < nx; ++i) {
    double v = 0.0;
    for (j = 0; j < nx; ++j) v += g->F[i][j] * c->xhat[j];
    for (j = 0; j < nu; ++j) v += g->Gu[i][j] * (out->u_sat[j] - g->u0[j]);
    for (j = 0; j < ny; ++j) v += g->Gy[i][j] * (y[j] - g->y0[j]);
    next[i] = v;
  }
  for (i = 0; i < nx; ++i) c->xhat[i] = next[i];
  return TRAS_OK;
}
