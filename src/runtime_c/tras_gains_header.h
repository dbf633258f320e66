/* Loader of an exported C gain header (`tras export ... --formats h`) for the C runtime: the
 * documented generated-C path to the rig (no JSON parsing on the target).
 *
 *   #include "my_gains.h"                    (the exported header: tras_<variable> constants)
 *   #include "runtime_c/tras_gains_header.h"
 *   tras_header_gains g;
 *   if (tras_gains_from_header(&g, 0.01) != TRAS_OK) { ... refuse to start ... }
 *   tras_dilqrc c; tras_dilqrc_init(&c, &g.block[0]); ...
 *
 * The header's values are exact (shortest round-trip decimals) and its variables_sha256 is
 * checked by `tras verify FILE.h` on the host, not here (no SHA-256 of decimal text on the
 * target). Here every value is checked as the C++ loader checks a JSON file's content: sizes,
 * finiteness, the loader's bounds, limits, the step's valid(), a stable observer and a stable
 * closed loop recomputed from the header's own design model (Ad, Bd, Cd) — never a stored
 * verdict. tracked is not exported: the integrators track the first nu outputs (the only layout
 * the exporter writes). C99; C++11 and later. */
#ifndef TRAS_GAINS_HEADER_H
#define TRAS_GAINS_HEADER_H

#include <string.h>

#include "runtime_c/tras_runtime.h"

#ifndef TRAS_GAINS_H
#error "include the exported gain header before runtime_c/tras_gains_header.h"
#endif
#if !defined(TRAS_GAINS_SCHEMA_VERSION) || TRAS_GAINS_SCHEMA_VERSION != 1
#error "this loader reads gain headers of schema version 1 (tras-gains/1)"
#endif

enum { TRAS_KIND_DECOUPLED = 1, TRAS_KIND_COUPLED = 2, TRAS_KIND_CCPIDC = 3 };

/* What a gain header holds, checked. DILQRC: block[0] horizontal and block[1] vertical
 * (decoupled) or block[0] coupled; CCPIDC: ccpidc. */
typedef struct {
  int kind, nblocks;
  tras_dilqrc_gains block[2];
  double rho_loop[2]; /* recomputed closed-loop spectral radius per block */
  tras_ccpidc_gains ccpidc;
  double Ts;
  int forced; /* exported with --force past the margin checks */
} tras_header_gains;

/* Number of doubles in a header constant, and its first one: the header writes 1 x 1 values as
 * scalars and everything else as [rows][cols] arrays; both are row-major runs of doubles. */
#define TRAS_HDR_COUNT_(v) ((int)(sizeof(v) / sizeof(double)))
#define TRAS_HDR_DATA_(v) ((const double*)(const void*)&(v))

/* src (count doubles, row-major rows x cols) into dst (row stride dst_cols) if count = rows cols.
 */
static inline int tras_hdr_copy_(double* dst, int dst_cols, const double* src, int count, int rows,
                                 int cols) {
  int i, j;
  if (count != rows * cols || cols > dst_cols) return TRAS_E_SIZE;
  for (i = 0; i < rows; ++i)
    for (j = 0; j < cols; ++j) dst[i * dst_cols + j] = src[i * cols + j];
  return TRAS_OK;
}
#define TRAS_HDR_MAT_(dst, src, r, c)                                                         \
  tras_hdr_copy_(&(dst)[0][0], (int)(sizeof((dst)[0]) / sizeof(double)), TRAS_HDR_DATA_(src), \
                 TRAS_HDR_COUNT_(src), (r), (c))
#define TRAS_HDR_VEC_(dst, src, n) \
  tras_hdr_copy_((dst), 1, TRAS_HDR_DATA_(src), TRAS_HDR_COUNT_(src), (n), 1)
#define TRAS_HDR_TRY_(st, expr) \
  if ((st) == TRAS_OK) (st) = (expr)

/* One DILQRC block from the variables with suffix SX (_h, _v or empty); sizes from the vectors
 * x0 (nx), u0 (nu), y0 (ny), every matrix checked to hold rows x cols values. */
#define TRAS_HDR_BLOCK_(st, g, SX)                                               \
  do {                                                                           \
    int i_;                                                                      \
    memset((g), 0, sizeof *(g));                                                 \
    (g)->nx = TRAS_HDR_COUNT_(tras_x0##SX);                                      \
    (g)->nu = TRAS_HDR_COUNT_(tras_u0##SX);                                      \
    (g)->ny = TRAS_HDR_COUNT_(tras_y0##SX);                                      \
    if ((g)->nx > TRAS_MAX_NX || (g)->nu > TRAS_MAX_NU || (g)->ny > TRAS_MAX_NY) \
      (st) = TRAS_E_SIZE;                                                        \
    TRAS_HDR_TRY_(st, TRAS_HDR_MAT_((g)->K, tras_K##SX, (g)->nu, (g)->nx));      \
    TRAS_HDR_TRY_(st, TRAS_HDR_MAT_((g)->Ke, tras_Ke##SX, (g)->nu, (g)->nu));    \
    TRAS_HDR_TRY_(st, TRAS_HDR_MAT_((g)->F, tras_F##SX, (g)->nx, (g)->nx));      \
    TRAS_HDR_TRY_(st, TRAS_HDR_MAT_((g)->Gu, tras_Gu##SX, (g)->nx, (g)->nu));    \
    TRAS_HDR_TRY_(st, TRAS_HDR_MAT_((g)->Gy, tras_Gy##SX, (g)->nx, (g)->ny));    \
    TRAS_HDR_TRY_(st, TRAS_HDR_MAT_((g)->Ad, tras_Ad##SX, (g)->nx, (g)->nx));    \
    TRAS_HDR_TRY_(st, TRAS_HDR_MAT_((g)->Bd, tras_Bd##SX, (g)->nx, (g)->nu));    \
    TRAS_HDR_TRY_(st, TRAS_HDR_MAT_((g)->Cd, tras_Cd##SX, (g)->ny, (g)->nx));    \
    TRAS_HDR_TRY_(st, TRAS_HDR_VEC_((g)->u0, tras_u0##SX, (g)->nu));             \
    TRAS_HDR_TRY_(st, TRAS_HDR_VEC_((g)->y0, tras_y0##SX, (g)->ny));             \
    TRAS_HDR_TRY_(st, TRAS_HDR_VEC_((g)->x0, tras_x0##SX, (g)->nx));             \
    TRAS_HDR_TRY_(st, TRAS_HDR_VEC_((g)->u_min, tras_u_min##SX, (g)->nu));       \
    TRAS_HDR_TRY_(st, TRAS_HDR_VEC_((g)->u_max, tras_u_max##SX, (g)->nu));       \
    for (i_ = 0; i_ < TRAS_MAX_NU; ++i_) (g)->tracked[i_] = i_;                  \
    (g)->Kb = tras_Kb##SX;                                                       \
    (g)->Ts = tras_Ts;                                                           \
  } while (0)

static inline int tras_hdr_option_(const char* text, const char* a, const char* b, const char* c) {
  if (strcmp(text, a) == 0) return 0;
  if (strcmp(text, b) == 0) return 1;
  if (c && strcmp(text, c) == 0) return 2;
  return -1;
}

/* Fills *out from the included header's constants and checks them (see the file comment).
 * expected_Ts > 0: the header's Ts must equal it (relative 1e-12). *out is written only on
 * success; otherwise the status says why (tras_status_text). */
static inline int tras_gains_from_header(tras_header_gains* out, double expected_Ts) {
  tras_header_gains h;
  int st = TRAS_OK, b;
  memset(&h, 0, sizeof h);
  h.Ts = tras_Ts;
  h.forced = tras_gain_forced != 0.0;
  if (!(h.Ts >= 1e-4 && h.Ts <= 1.0)) return TRAS_E_RANGE;
  if (expected_Ts > 0 &&
      !(h.Ts - expected_Ts <= 1e-12 * expected_Ts && expected_Ts - h.Ts <= 1e-12 * expected_Ts))
    return TRAS_E_RANGE;
#if defined(TRAS_GAINS_DECOUPLED)
  h.kind = TRAS_KIND_DECOUPLED;
  h.nblocks = 2;
  TRAS_HDR_BLOCK_(st, &h.block[0], _h);
  if (st == TRAS_OK) TRAS_HDR_BLOCK_(st, &h.block[1], _v);
#elif defined(TRAS_GAINS_COUPLED)
  h.kind = TRAS_KIND_COUPLED;
  h.nblocks = 1;
  TRAS_HDR_BLOCK_(st, &h.block[0], );
#elif defined(TRAS_GAINS_CCPIDC)
  h.kind = TRAS_KIND_CCPIDC;
  {
    tras_ccpidc_gains* g = &h.ccpidc;
    const tras_pid_term t[4] = {{tras_P_hh, tras_I_hh, tras_D_hh, tras_Tf_hh},
                                {tras_P_vv, tras_I_vv, tras_D_vv, tras_Tf_vv},
                                {tras_P_hv, tras_I_hv, tras_D_hv, tras_Tf_hv},
                                {tras_P_vh, tras_I_vh, tras_D_vh, tras_Tf_vh}};
    memcpy(g->term, t, sizeof t);
    g->derivative_on = tras_hdr_option_(tras_derivative_on, "error", "measurement", NULL);
    g->anti_windup = tras_hdr_option_(tras_anti_windup, "back_calculation", "clamping", "none");
    g->kb[0] = tras_Kb_h, g->kb[1] = tras_Kb_v;
    g->u0[0] = tras_u0_h, g->u0[1] = tras_u0_v;
    g->u_min[0] = tras_u_min_h, g->u_min[1] = tras_u_min_v;
    g->u_max[0] = tras_u_max_h, g->u_max[1] = tras_u_max_v;
    g->Ts = tras_Ts;
    st = tras_ccpidc_check(g);
  }
#else
#error "the gain header names no controller (TRAS_GAINS_DECOUPLED, _COUPLED or _CCPIDC)"
#endif
  for (b = 0; b < h.nblocks && st == TRAS_OK; ++b)
    st = tras_dilqrc_check(&h.block[b], 1.0, NULL, &h.rho_loop[b]);
  if (st == TRAS_OK) *out = h;
  return st;
}

#endif /* TRAS_GAINS_HEADER_H */
