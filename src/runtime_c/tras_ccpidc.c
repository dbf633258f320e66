/* CCPIDC step in C99: src/runtime/ccpidc.hpp operation for operation (see tras_runtime.h). */
#include <math.h>
#include <string.h>

#include "runtime_c/tras_runtime.h"

int tras_ccpidc_gains_valid(const tras_ccpidc_gains* g) {
  int p, j;
  for (p = 0; p < 4; ++p) {
    const tras_pid_term* t = &g->term[p];
    if (!isfinite(t->kp) || !isfinite(t->ki) || !isfinite(t->kd)) return TRAS_E_NONFINITE;
    if (!isfinite(t->tf) || t->tf < 0.0) return TRAS_E_INVALID;
  }
  if (g->derivative_on != TRAS_DERIVATIVE_ON_ERROR &&
      g->derivative_on != TRAS_DERIVATIVE_ON_MEASUREMENT)
    return TRAS_E_INVALID;
  if (g->anti_windup != TRAS_ANTI_WINDUP_BACK_CALCULATION &&
      g->anti_windup != TRAS_ANTI_WINDUP_CLAMPING && g->anti_windup != TRAS_ANTI_WINDUP_NONE)
    return TRAS_E_INVALID;
  if (!isfinite(g->Ts) || g->Ts <= 0.0) return TRAS_E_INVALID;
  for (j = 0; j < 2; ++j) {
    if (!isfinite(g->u0[j])) return TRAS_E_NONFINITE;
    if (!(g->u_min[j] < g->u_max[j])) return TRAS_E_LIMITS;
    if (g->anti_windup == TRAS_ANTI_WINDUP_BACK_CALCULATION &&
        (!isfinite(g->kb[j]) || g->kb[j] < 0.0 || !(g->Ts * g->kb[j] < 2.0)))
      return TRAS_E_INVALID;
  }
  return TRAS_OK;
}

int tras_ccpidc_init(tras_ccpidc* c, const tras_ccpidc_gains* g) {
  const int status = tras_ccpidc_gains_valid(g);
  memset(c, 0, sizeof *c);
  c->g = *g;
  c->valid = status == TRAS_OK;
  return status;
}

void tras_ccpidc_reset(tras_ccpidc* c, const double* i0) {
  c->integ[0] = i0 ? i0[0] : 0.0;
  c->integ[1] = i0 ? i0[1] : 0.0;
  memset(c->d, 0, sizeof c->d);
  memset(c->xprev, 0, sizeof c->xprev);
}

static void derivative_input(const tras_ccpidc* c, const double* y, const double* r, double* x) {
  if (c->g.derivative_on == TRAS_DERIVATIVE_ON_MEASUREMENT) {
    x[0] = -y[0];
    x[1] = -y[1];
  } else {
    x[0] = r[0] - y[0];
    x[1] = r[1] - y[1];
  }
}

void tras_ccpidc_prime(tras_ccpidc* c, const double* y, const double* r) {
  derivative_input(c, y, r, c->xprev);
}

int tras_ccpidc_step(tras_ccpidc* c, const double* y, const double* r, tras_ccpidc_output* out) {
  static const int in[4] = {0, 1, 0, 1};
  static const int to[4] = {0, 1, 1, 0};
  const tras_ccpidc_gains* g = &c->g;
  double e[2], x[2], sum[2], integrand[2];
  int p, j;
  memset(out, 0, sizeof *out);
  if (!c->valid || !isfinite(y[0]) || !isfinite(y[1]) || !isfinite(r[0]) || !isfinite(r[1])) {
    out->u[0] = out->u[1] = NAN;
    out->u_sat[0] = out->u_sat[1] = 0.0;
    out->saturated[0] = out->saturated[1] = 1;
    return c->valid ? TRAS_E_INPUT : TRAS_E_INVALID;
  }
  e[0] = r[0] - y[0];
  e[1] = r[1] - y[1];
  derivative_input(c, y, r, x);
  sum[0] = g->u0[0] + c->integ[0];
  sum[1] = g->u0[1] + c->integ[1];
  integrand[0] = integrand[1] = 0.0;
  for (p = 0; p < 4; ++p) {
    const tras_pid_term* t = &g->term[p];
    const int ch = in[p];
    c->d[p] = (t->tf * c->d[p] + t->kd * (x[ch] - c->xprev[ch])) / (t->tf + g->Ts);
    sum[to[p]] += t->kp * e[ch] + c->d[p];
    integrand[to[p]] += t->ki * e[ch];
  }
  for (j = 0; j < 2; ++j) {
    const double v = sum[j];
    double vs = v;
    if (v > g->u_max[j]) vs = g->u_max[j];
    if (v < g->u_min[j]) vs = g->u_min[j];
    out->u[j] = v;
    out->u_sat[j] = vs;
    out->saturated[j] = (vs != v);
    switch (g->anti_windup) {
      case TRAS_ANTI_WINDUP_BACK_CALCULATION:
        integrand[j] += g->kb[j] * (vs - v);
        break;
      case TRAS_ANTI_WINDUP_CLAMPING:
        if ((v > g->u_max[j] && integrand[j] > 0.0) || (v < g->u_min[j] && integrand[j] < 0.0))
          integrand[j] = 0.0;
        break;
      default:
        break;
    }
    c->integ[j] += g->Ts * integrand[j];
  }
  c->xprev[0] = x[0];
  c->xprev[1] = x[1];
  return TRAS_OK;
}
