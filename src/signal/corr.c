/* Sums over channels of correlations and autocorrelations by real FFTs (sw_signal.h):
 * the kernel's and the signal's transforms multiplied and summed over the channels in
 * frequency, then one inverse transform each for the correlations and the
 * autocorrelations. */
#include <fftw3.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "sw_signal.h"

#define CORR_MIN_LOG2 6 /* the shortest transform, 64 */
#define CORR_MAX_PLANS 32

struct sw_corr {
  size_t n_max;                  /* the longest transform */
  size_t n_plans;                /* plans of 2^(CORR_MIN_LOG2 + k), k < n_plans */
  fftw_plan fwd[CORR_MAX_PLANS]; /* r2c, in -> out */
  fftw_plan inv[CORR_MAX_PLANS]; /* c2r, acc -> in */
  double *in;                    /* n_max reals */
  fftw_complex *out, *cf, *acc;  /* n_max / 2 + 1: a transform, the kernel's, a sum */
  double *pr;                    /* n_max / 2 + 1: the autocorrelations' sum (real) */
  size_t n, k, nc, nb, nr;       /* the sums begun: length, its plan, the sizes */
};

void sw_corr_destroy(sw_corr_t *w) {
  if (!w) return;
  for (size_t k = 0; k < w->n_plans; k++) {
    if (w->fwd[k]) fftw_destroy_plan(w->fwd[k]);
    if (w->inv[k]) fftw_destroy_plan(w->inv[k]);
  }
  fftw_free(w->in);
  fftw_free(w->out);
  fftw_free(w->cf);
  fftw_free(w->acc);
  free(w->pr);
  free(w);
}

sw_status_t sw_corr_create(sw_ctx_t *ctx, size_t n_max, sw_corr_t **out) {
  *out = NULL;
  if (n_max < 2 || n_max > INT_MAX)
    return sw_fail(ctx, SW_EDATA, "correlation length %zu: expected 2 to %d", n_max, INT_MAX);
  sw_corr_t *w = sw_calloc(ctx, 1, sizeof *w);
  if (!w) return SW_ENOMEM;
  size_t n = (size_t)1 << CORR_MIN_LOG2;
  while (n < n_max)
    n *= 2;
  if (n > INT_MAX) {
    free(w);
    return sw_fail(ctx, SW_EDATA, "correlation length %zu: expected 2 to %d", n_max, INT_MAX / 2 + 1);
  }
  w->n_max = n;
  size_t nb = n / 2 + 1;
  w->in = fftw_malloc(n * sizeof *w->in);
  w->out = fftw_malloc(nb * sizeof *w->out);
  w->cf = fftw_malloc(nb * sizeof *w->cf);
  w->acc = fftw_malloc(nb * sizeof *w->acc);
  w->pr = calloc(nb, sizeof *w->pr);
  if (!w->in || !w->out || !w->cf || !w->acc || !w->pr) {
    sw_corr_destroy(w);
    return sw_fail(ctx, SW_ENOMEM, "out of memory allocating correlation buffers of length %zu", n);
  }
  memset(w->in, 0, n * sizeof *w->in);
  /* every plan on the same arrays, so each is executed on them with their alignment;
   * FFTW_ESTIMATE leaves the arrays untouched while planning */
  for (size_t m = (size_t)1 << CORR_MIN_LOG2; m <= n; m *= 2, w->n_plans++) {
    w->fwd[w->n_plans] = fftw_plan_dft_r2c_1d((int)m, w->in, w->out, FFTW_ESTIMATE);
    w->inv[w->n_plans] = fftw_plan_dft_c2r_1d((int)m, w->acc, w->in, FFTW_ESTIMATE);
    if (!w->fwd[w->n_plans] || !w->inv[w->n_plans]) {
      w->n_plans++;
      sw_corr_destroy(w);
      return sw_fail(ctx, SW_ESOFTWARE, "FFTW could not plan a real FFT of length %zu", m);
    }
  }
  *out = w;
  return SW_OK;
}

sw_status_t sw_corr_begin(sw_ctx_t *ctx, sw_corr_t *w, size_t nc, size_t nb, size_t nr) {
  size_t need = nb + nc - 1 > nc + nr - 1 ? nb + nc - 1 : nc + nr - 1;
  if (nc == 0 || nr > nc || need > w->n_max)
    return sw_fail(
        ctx, SW_EDATA,
        "correlations of %zu lags and autocorrelations of %zu of a kernel of %zu: expected a "
        "kernel of 1 or more, no more autocorrelations than its length, and a transform within %zu",
        nb, nr, nc, w->n_max);
  w->n = (size_t)1 << CORR_MIN_LOG2;
  w->k = 0;
  while (w->n < need) {
    w->n *= 2;
    w->k++;
  }
  w->nc = nc, w->nb = nb, w->nr = nr;
  size_t nf = w->n / 2 + 1;
  memset(w->acc, 0, nf * sizeof *w->acc);
  memset(w->pr, 0, nf * sizeof *w->pr);
  return SW_OK;
}

/* The transform of x[0..m) zero-padded to w->n, into w->out. */
static void corr_forward(sw_corr_t *w, const double *x, size_t m) {
  memcpy(w->in, x, m * sizeof *w->in);
  memset(w->in + m, 0, (w->n - m) * sizeof *w->in);
  fftw_execute_dft_r2c(w->fwd[w->k], w->in, w->out);
}

void sw_corr_add(sw_corr_t *w, const double *c, const double *y) {
  size_t nf = w->n / 2 + 1;
  corr_forward(w, c, w->nc);
  memcpy(w->cf, w->out, nf * sizeof *w->cf);
  for (size_t f = 0; f < nf; f++)
    w->pr[f] += w->cf[f][0] * w->cf[f][0] + w->cf[f][1] * w->cf[f][1];
  if (!w->nb) return;
  corr_forward(w, y, w->nb + w->nc - 1);
  /* Σ_d c[d] y[j + d] is the inverse of conj(C) Y */
  for (size_t f = 0; f < nf; f++) {
    double cr = w->cf[f][0], ci = w->cf[f][1], yr = w->out[f][0], yi = w->out[f][1];
    w->acc[f][0] += cr * yr + ci * yi;
    w->acc[f][1] += cr * yi - ci * yr;
  }
}

void sw_corr_end(sw_corr_t *w, double *b, double *r) {
  size_t nf = w->n / 2 + 1;
  double scale = 1.0 / (double)w->n;
  if (w->nb) {
    fftw_execute_dft_c2r(w->inv[w->k], w->acc, w->in); /* c2r overwrites its input: acc last used */
    for (size_t j = 0; j < w->nb; j++)
      b[j] = w->in[j] * scale;
  }
  for (size_t f = 0; f < nf; f++) {
    w->acc[f][0] = w->pr[f];
    w->acc[f][1] = 0;
  }
  fftw_execute_dft_c2r(w->inv[w->k], w->acc, w->in);
  for (size_t l = 0; l < w->nr; l++)
    r[l] = w->in[l] * scale;
}
