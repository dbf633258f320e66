/* TRAS controller runtime in C99: the DILQRC and CCPIDC steps of src/runtime (dilqrc.hpp,
 * ccpidc.hpp) with the same operation order (bitwise equal results when both are compiled
 * without FMA contraction, -ffp-contract=off, and without -ffast-math), a stability check of a
 * DILQRC block on its stored design model, and status codes. No heap, no I/O; only math.h and
 * string.h. Loading the exported C header: tras_gains_header.h. */
#ifndef TRAS_RUNTIME_H
#define TRAS_RUNTIME_H

#ifdef __cplusplus
extern "C" {
#endif

#define TRAS_MAX_NX 6 /* observer states (decoupled plane 3, coupled 6) */
#define TRAS_MAX_NU 2 /* inputs */
#define TRAS_MAX_NY 4 /* measured outputs */
/* Largest matrix tras_spectral_radius() takes (the DILQRC closed loop has 2 nx + nu <= 14). */
#define TRAS_EIG_MAX 16

/* Status codes (0 = ok). */
enum {
  TRAS_OK = 0,
  TRAS_E_SIZE = 1,      /* nx, nu, ny outside what the structure allows */
  TRAS_E_NONFINITE = 2, /* a non-finite gain, offset or model entry */
  TRAS_E_RANGE = 3,     /* a value outside the loader's bounds (as src/runtime/gain_file.cpp) */
  TRAS_E_LIMITS = 4,    /* u_min >= u_max, or the trim input outside them */
  TRAS_E_INVALID = 5,   /* refused by the step's own validity check (valid() in C++) */
  TRAS_E_OBSERVER = 6,  /* the observer F has spectral radius >= 1 */
  TRAS_E_UNSTABLE = 7,  /* the closed loop on the design model has spectral radius >= limit */
  TRAS_E_EIG = 8,       /* the eigenvalue iteration did not converge */
  TRAS_E_INPUT = 9      /* a step got a non-finite measurement or reference */
};
/* A short English text for a status code. */
const char* tras_status_text(int status);

/* ---- DILQRC ------------------------------------------------------------------------------ */

/* One DILQRC block as the gain file stores it (see src/export/SCHEMA.md), row-major, sizes
 * nx, nu, ny (entries beyond them unused). Ad, Bd, Cd: the design model sampled at Ts in the
 * runtime's deviation coordinates, x[k+1] = Ad x + Bd (u_sat - u0), y - y0 = Cd x. */
typedef struct {
  int nx, nu, ny;
  double K[TRAS_MAX_NU][TRAS_MAX_NX];
  double Ke[TRAS_MAX_NU][TRAS_MAX_NU];
  double F[TRAS_MAX_NX][TRAS_MAX_NX];
  double Gu[TRAS_MAX_NX][TRAS_MAX_NU];
  double Gy[TRAS_MAX_NX][TRAS_MAX_NY];
  double u0[TRAS_MAX_NU], y0[TRAS_MAX_NY], x0[TRAS_MAX_NX];
  int tracked[TRAS_MAX_NU]; /* rows of y tracked: e_i = r_i - y[tracked[i]] */
  double u_min[TRAS_MAX_NU], u_max[TRAS_MAX_NU];
  double Kb, Ts;
  double Ad[TRAS_MAX_NX][TRAS_MAX_NX];
  double Bd[TRAS_MAX_NX][TRAS_MAX_NU];
  double Cd[TRAS_MAX_NY][TRAS_MAX_NX];
} tras_dilqrc_gains;

/* A DILQRC controller: gains, the per-pattern tables Phi_S, Gamma_S and the state. */
typedef struct {
  tras_dilqrc_gains g;
  int valid;
  double phi[1 << TRAS_MAX_NU][TRAS_MAX_NU][TRAS_MAX_NU];
  double gamma[1 << TRAS_MAX_NU][TRAS_MAX_NU][TRAS_MAX_NU];
  double xhat[TRAS_MAX_NX]; /* deviation from x0 */
  double xa[TRAS_MAX_NU];
} tras_dilqrc;

typedef struct {
  double u[TRAS_MAX_NU];     /* unsaturated, absolute */
  double u_sat[TRAS_MAX_NU]; /* saturated: what the motors get */
  int saturated[TRAS_MAX_NU];
  unsigned pattern; /* bit i = saturated[i] */
} tras_dilqrc_output;

/* The C++ DilqrcGains::valid(): finite matrices and offsets, Kb >= 0, Ts > 0, u_min < u_max,
 * tracked in [0, ny); sizes 1 <= nx <= 6, 1 <= nu <= 2, nu <= ny <= 4. TRAS_OK or a code. */
int tras_dilqrc_gains_valid(const tras_dilqrc_gains* g);
/* Copies the gains, tabulates Phi_S, Gamma_S per saturation pattern (as the C++ constructor)
 * and resets the state. Returns TRAS_OK, or the reason the controller is invalid: an invalid
 * controller's step() commands u_sat = 0 (motors off). */
int tras_dilqrc_init(tras_dilqrc* c, const tras_dilqrc_gains* g);
/* xhat = x0 (zero deviation), x_a = 0. */
void tras_dilqrc_reset(tras_dilqrc* c);
/* One sample with y[ny], r[nu] (the C++ Dilqrc::step). Fail-safe: an invalid controller, or a
 * non-finite entry of y or r, leaves the state alone and commands u_sat = 0 (motors off) with
 * u = NaN and every input flagged saturated; the return value says why (TRAS_E_INVALID,
 * TRAS_E_INPUT). Otherwise TRAS_OK. */
int tras_dilqrc_step(tras_dilqrc* c, const double* y, const double* r, tras_dilqrc_output* out);

/* exp(A) of an n x n (n <= 2 TRAS_MAX_NU) row-major matrix: dilqrc.hpp's expm, same order. */
void tras_expm(int n, const double* a, double* result);

/* ---- CCPIDC ------------------------------------------------------------------------------ */

typedef struct {
  double kp, ki, kd, tf;
} tras_pid_term;

enum { TRAS_DERIVATIVE_ON_ERROR = 0, TRAS_DERIVATIVE_ON_MEASUREMENT = 1 };
enum {
  TRAS_ANTI_WINDUP_BACK_CALCULATION = 0,
  TRAS_ANTI_WINDUP_CLAMPING = 1,
  TRAS_ANTI_WINDUP_NONE = 2
};

/* CcpidcGains: terms in the order h_to_uh, v_to_uv, h_to_uv, v_to_uh; index 0 horizontal. */
typedef struct {
  tras_pid_term term[4];
  int derivative_on, anti_windup;
  double kb[2], u_min[2], u_max[2], u0[2];
  double Ts;
} tras_ccpidc_gains;

typedef struct {
  tras_ccpidc_gains g;
  int valid;
  double integ[2], d[4], xprev[2];
} tras_ccpidc;

typedef struct {
  double u[2], u_sat[2];
  int saturated[2];
} tras_ccpidc_output;

/* The C++ CcpidcGains::valid(). TRAS_OK or a code. */
int tras_ccpidc_gains_valid(const tras_ccpidc_gains* g);
int tras_ccpidc_init(tras_ccpidc* c, const tras_ccpidc_gains* g);
/* Integrators to i0 (NULL: zero), derivative filters and memories to zero. */
void tras_ccpidc_reset(tras_ccpidc* c, const double* i0);
/* Derivative memory to the current signals (bumpless start). */
void tras_ccpidc_prime(tras_ccpidc* c, const double* y, const double* r);
/* One sample, y = [alpha_h, alpha_v], r = [r_h, r_v]; fail-safe as tras_dilqrc_step. */
int tras_ccpidc_step(tras_ccpidc* c, const double* y, const double* r, tras_ccpidc_output* out);

/* ---- stability ---------------------------------------------------------------------------- */

/* Spectral radius (largest eigenvalue modulus) of the n x n row-major matrix a, n <= 16:
 * balancing, Householder reduction to Hessenberg form, Francis double-shift QR. TRAS_OK, or
 * TRAS_E_NONFINITE / TRAS_E_SIZE / TRAS_E_EIG. If eig_re, eig_im are not NULL they receive the
 * n eigenvalues (in no particular order). */
int tras_spectral_radius(int n, const double* a, double* rho, double* eig_re, double* eig_im);

/* The linear, unsaturated closed loop of the block's design model and its own
 * observer/controller/integrator update (r = 0, deviation coordinates), state [x; x_a; xhat]:
 *   u = -K xhat + Ke x_a;  x+ = Ad x + Bd u;  x_a+ = x_a - Ts Cd[tracked] x;
 *   xhat+ = F xhat + Gu u + Gy Cd x.
 * Writes the (2 nx + nu) square matrix, row-major, to m (room for 14 x 14) and its size to *n. */
void tras_dilqrc_closed_loop(const tras_dilqrc_gains* g, double* m, int* n);

/* Content check of one block, as the C++ gain-file loader: sizes, finite entries, the loader's
 * bounds, limits, valid(), observer spectral radius < 1 and closed-loop spectral radius < limit
 * (limit <= 1 is used as given, larger as 1). *rho_loop receives the closed-loop radius (may
 * be NULL). TRAS_OK or the first failure. */
int tras_dilqrc_check(const tras_dilqrc_gains* g, double limit, double* rho_observer,
                      double* rho_loop);
/* The CCPIDC bounds and valid() (the file holds no design model for it). */
int tras_ccpidc_check(const tras_ccpidc_gains* g);

#ifdef __cplusplus
}
#endif

#endif /* TRAS_RUNTIME_H */
