/* Least-squares removal of a low-order polynomial trend (offset, linear and thermal
 * drift), fitted on chosen quiet ranges of a record or on all of it. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sw_signal.h"

#define NP (SW_DETREND_MAX_ORDER + 1)
_Static_assert(SW_DETREND_MAX_ORDER == 3, "the power-basis conversion at the end is written for a cubic");

/* Normalised time of sample i of n, in [−1, 1]. */
static double norm_t(size_t i, size_t n) {
  if (n < 2) return 0.0;
  double h = (double)(n - 1);
  return (2.0 * (double)i - h) / h;
}

/* Legendre polynomials P_0..P_order at t. The fit is made in this basis because its
 * Gram matrix over uniform samples on [−1, 1] is nearly diagonal (∫P_j P_k = δ_jk
 * 2/(2k+1)), so the normal equations stay well conditioned where the powers
 * 1, t, t², t³ would not. */
static void legendre(double t, unsigned order, double P[NP]) {
  P[0] = 1.0;
  if (order >= 1) P[1] = t;
  for (unsigned k = 2; k <= order; k++) /* Bonnet: k P_k = (2k−1) t P_{k−1} − (k−1) P_{k−2} */
    P[k] = ((2.0 * k - 1.0) * t * P[k - 1] - (k - 1.0) * P[k - 2]) / (double)k;
}

sw_status_t sw_detrend_poly(sw_ctx_t *ctx, double *x, size_t n, unsigned order,
                            const sw_index_range_t *ranges, size_t n_ranges,
                            double coef[SW_DETREND_MAX_ORDER + 1]) {
  return sw_detrend_poly_channels(ctx, &x, 1, n, order, ranges, n_ranges,
                                  (double(*)[SW_DETREND_MAX_ORDER + 1]) coef);
}

/* rhs[j] += Σ B[i m + j] x[i] over the ranges, in the order of the samples; written
 * out for each m so that the compiler unrolls the basis. */
static inline void accumulate_m(const double *B, unsigned m, const sw_index_range_t *rg, size_t nrg,
                                const double *x, double *rhs) {
  for (size_t r = 0; r < nrg; r++)
    for (size_t i = rg[r].begin; i < rg[r].end; i++)
      for (unsigned j = 0; j < m; j++)
        rhs[j] += B[i * m + j] * x[i];
}

static void accumulate(const double *B, unsigned m, const sw_index_range_t *rg, size_t nrg, const double *x,
                       double *rhs) {
  switch (m) {
  case 1: accumulate_m(B, 1, rg, nrg, x, rhs); break;
  case 2: accumulate_m(B, 2, rg, nrg, x, rhs); break;
  case 3: accumulate_m(B, 3, rg, nrg, x, rhs); break;
  default: accumulate_m(B, 4, rg, nrg, x, rhs); break;
  }
}

/* x[i] −= Σ c[j] B[i m + j] at every sample. */
static inline void subtract_m(const double *B, unsigned m, size_t n, const double *c, double *x) {
  for (size_t i = 0; i < n; i++) {
    double tr = 0;
    for (unsigned j = 0; j < m; j++)
      tr += c[j] * B[i * m + j];
    x[i] -= tr;
  }
}

static void subtract(const double *B, unsigned m, size_t n, const double *c, double *x) {
  switch (m) {
  case 1: subtract_m(B, 1, n, c, x); break;
  case 2: subtract_m(B, 2, n, c, x); break;
  case 3: subtract_m(B, 3, n, c, x); break;
  default: subtract_m(B, 4, n, c, x); break;
  }
}

/* Channels whose right-hand sides fit on the stack; more are allocated. */
#define STACK_CHANNELS 64

sw_status_t sw_detrend_poly_channels(sw_ctx_t *ctx, double *const *ch, size_t n_ch, size_t n, unsigned order,
                                     const sw_index_range_t *ranges, size_t n_ranges,
                                     double (*coef)[SW_DETREND_MAX_ORDER + 1]) {
  if (n == 0) return sw_fail(ctx, SW_EDATA, "detrend: empty record");
  if (order > SW_DETREND_MAX_ORDER)
    return sw_fail(ctx, SW_EDATA, "detrend: polynomial order %u, expected 0 to %d", order,
                   SW_DETREND_MAX_ORDER);
  const sw_index_range_t all = {0, n};
  if (!ranges) {
    ranges = &all;
    n_ranges = 1;
  }
  if (n_ranges == 0) return sw_fail(ctx, SW_EDATA, "detrend: no index ranges to fit the trend on");
  size_t count = 0;
  for (size_t r = 0; r < n_ranges; r++) {
    const sw_index_range_t *g = &ranges[r];
    if (g->begin >= g->end || g->end > n)
      return sw_fail(ctx, SW_EDATA, "detrend: range %zu is [%zu, %zu), expected begin < end <= %zu samples",
                     r, g->begin, g->end, n);
    if (r > 0 && g->begin < ranges[r - 1].end)
      return sw_fail(ctx, SW_EDATA,
                     "detrend: range %zu [%zu, %zu) overlaps or precedes range %zu ending at %zu", r,
                     g->begin, g->end, r - 1, ranges[r - 1].end);
    count += g->end - g->begin;
  }
  unsigned m = order + 1;
  if (count < m)
    return sw_fail(ctx, SW_EDATA,
                   "detrend: %zu samples in the ranges cannot determine a polynomial of order %u", count,
                   order);
  if (n_ch == 0) return SW_OK;
  double rhs_stack[STACK_CHANNELS][NP], (*rhs)[NP] = rhs_stack;
  if (n_ch > STACK_CHANNELS) {
    rhs = sw_calloc(ctx, n_ch, sizeof *rhs);
    if (!rhs) return SW_ENOMEM;
  } else {
    memset(rhs_stack, 0, n_ch * sizeof *rhs_stack);
  }

  /* the basis at every sample, once for all channels */
  double *B = sw_calloc(ctx, n, m * sizeof *B);
  if (!B) {
    if (rhs != rhs_stack) free(rhs);
    return SW_ENOMEM;
  }
  for (size_t i = 0; i < n; i++) {
    double P[NP];
    legendre(norm_t(i, n), order, P);
    memcpy(B + i * m, P, m * sizeof *B);
  }
  /* normal equations G c = r in the Legendre basis, one G for every channel */
  double G[NP][NP] = {{0}};
  for (size_t r = 0; r < n_ranges; r++)
    for (size_t i = ranges[r].begin; i < ranges[r].end; i++)
      for (unsigned j = 0; j < m; j++)
        for (unsigned k = 0; k <= j; k++)
          G[j][k] += B[i * m + j] * B[i * m + k];
  for (size_t q = 0; q < n_ch; q++)
    accumulate(B, m, ranges, n_ranges, ch[q], rhs[q]);
  /* Cholesky G = L Lᵀ in the lower triangle */
  for (unsigned j = 0; j < m; j++) {
    double d = G[j][j];
    for (unsigned k = 0; k < j; k++)
      d -= G[j][k] * G[j][k];
    if (!(d > 0)) {
      free(B);
      if (rhs != rhs_stack) free(rhs);
      return sw_fail(ctx, SW_ENUMERIC, "detrend: normal equations of order %u singular (pivot %g)", order, d);
    }
    G[j][j] = sqrt(d);
    for (unsigned i = j + 1; i < m; i++) {
      double s = G[i][j];
      for (unsigned k = 0; k < j; k++)
        s -= G[i][k] * G[j][k];
      G[i][j] = s / G[j][j];
    }
  }
  /* each channel's coefficients, in place of its right-hand side */
  for (size_t q = 0; q < n_ch; q++) {
    double *c = rhs[q];
    for (unsigned j = 0; j < m; j++) { /* L y = rhs */
      double s = c[j];
      for (unsigned k = 0; k < j; k++)
        s -= G[j][k] * c[k];
      c[j] = s / G[j][j];
    }
    for (unsigned j = m; j-- > 0;) { /* Lᵀ c = y */
      double s = c[j];
      for (unsigned k = j + 1; k < m; k++)
        s -= G[k][j] * c[k];
      c[j] = s / G[j][j];
    }
    for (unsigned j = m; j < NP; j++)
      c[j] = 0;
  }

  for (size_t q = 0; q < n_ch; q++)
    subtract(B, m, n, rhs[q], ch[q]);
  free(B);
  for (size_t q = 0; coef && q < n_ch;
       q++) { /* Legendre → powers of t: P_2 = (3t² − 1)/2, P_3 = (5t³ − 3t)/2 */
    const double *c = rhs[q];
    coef[q][0] = c[0] - 0.5 * c[2];
    coef[q][1] = c[1] - 1.5 * c[3];
    coef[q][2] = 1.5 * c[2];
    coef[q][3] = 2.5 * c[3];
  }
  if (rhs != rhs_stack) free(rhs);
  return SW_OK;
}
