/* Degradation degree from the strain mode shape (paper §3.2): the index β at a
 * flagged sensor, the fit of β against the degree α that the calibration computes
 * on the updated model (the paper's Eq. 10 for its own bridge), and its inverse. */
#include <lapacke.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sw_assess.h"

size_t sw_beta_reference(const double *phi_h, const double *x_m, const bool *flagged, const bool *faulty,
                         size_t n, double min_gap_m) {
  size_t best = SIZE_MAX;
  for (size_t i = 0; i < n; i++) {
    if (flagged[i] || (faulty && faulty[i]) || !isfinite(phi_h[i]) || phi_h[i] == 0) continue;
    bool near = false;
    for (size_t k = 0; k < n && !near; k++)
      near = flagged[k] && fabs(x_m[k] - x_m[i]) < min_gap_m;
    if (near) continue;
    if (best == SIZE_MAX || fabs(phi_h[i]) > fabs(phi_h[best])) best = i;
  }
  return best;
}

double sw_beta_index(const double *phi_h, const double *phi_d, size_t b, size_t j) {
  if (phi_h[b] == 0 || phi_d[b] == 0 || phi_h[j] == 0) return NAN;
  double h = phi_h[j] / phi_h[b], d = phi_d[j] / phi_d[b];
  return (d - h) / h * 100.0;
}

double sw_beta_eval(const sw_beta_fit_t *f, double a) { return f->c[0] + a * (f->c[1] + a * f->c[2]); }

sw_status_t sw_beta_fit(sw_ctx_t *ctx, const double *alpha, const double *beta, size_t n, unsigned degree,
                        sw_beta_fit_t *out) {
  memset(out, 0, sizeof *out);
  if (degree < 1 || degree > 2)
    return sw_fail(ctx, SW_EDATA,
                   "degradation calibration: fit degree %u, expected 1 (linear) or 2 (quadratic)", degree);
  size_t p = degree + 1;
  if (n < p + 1)
    return sw_fail(ctx, SW_EDATA,
                   "degradation calibration: %zu degrees simulated, a degree-%u fit needs at least %zu", n,
                   degree, p + 1);
  double *A = sw_calloc(ctx, n * p, sizeof *A), *y = sw_calloc(ctx, n, sizeof *y);
  if (!A || !y) {
    free(A);
    free(y);
    return SW_ENOMEM;
  }
  /* columns 1, α, α² scaled by the largest |α| so the system stays well conditioned */
  double s = 0;
  for (size_t i = 0; i < n; i++)
    s = fmax(s, fabs(alpha[i]));
  if (s == 0) s = 1;
  for (size_t i = 0; i < n; i++) {
    double a = alpha[i] / s;
    A[i] = 1;
    A[n + i] = a;
    if (p == 3) A[2 * n + i] = a * a;
    y[i] = beta[i];
  }
  lapack_int info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (lapack_int)n, (lapack_int)p, 1, A, (lapack_int)n, y,
                                  (lapack_int)n);
  sw_status_t st = SW_OK;
  if (info != 0) {
    st = sw_fail(
        ctx, SW_ENUMERIC,
        "degradation calibration: the degrees do not determine a degree-%u fit (LAPACK dgels info %d)",
        degree, (int)info);
  } else {
    out->degree = degree;
    out->n = n;
    for (size_t k = 0; k < p; k++)
      out->c[k] = y[k] / pow(s, (double)k);
    /* residual and correlation between fitted and given β */
    double mb = 0, mf = 0;
    for (size_t i = 0; i < n; i++)
      mb += beta[i], mf += sw_beta_eval(out, alpha[i]);
    mb /= (double)n;
    mf /= (double)n;
    double sbb = 0, sff = 0, sbf = 0, rr = 0;
    for (size_t i = 0; i < n; i++) {
      double fi = sw_beta_eval(out, alpha[i]), db = beta[i] - mb, df = fi - mf;
      sbb += db * db;
      sff += df * df;
      sbf += db * df;
      rr += (beta[i] - fi) * (beta[i] - fi);
    }
    out->rms = sqrt(rr / (double)n);
    out->correlation = sbb > 0 && sff > 0 ? sbf / sqrt(sbb * sff) : NAN;
  }
  free(A);
  free(y);
  return st;
}

double sw_beta_invert(const sw_beta_fit_t *f, double beta, double lo, double hi) {
  double blo = sw_beta_eval(f, lo), bhi = sw_beta_eval(f, hi);
  /* the fit must rise over the range: its slope at both ends positive */
  double d_lo = f->c[1] + 2 * f->c[2] * lo, d_hi = f->c[1] + 2 * f->c[2] * hi;
  if (!(d_lo > 0 && d_hi > 0) || !isfinite(beta)) return NAN;
  if (beta <= blo) return lo;
  if (beta >= bhi) return hi;
  if (f->c[2] == 0) return (beta - f->c[0]) / f->c[1];
  /* c2 α² + c1 α + (c0 − β) = 0, the root in [lo, hi]: the numerically stable form */
  double a = f->c[2], b = f->c[1], c = f->c[0] - beta;
  double disc = sqrt(fmax(0.0, b * b - 4 * a * c));
  double q = -0.5 * (b + copysign(disc, b));
  double r1 = q / a, r2 = q != 0 ? c / q : r1;
  return (r1 >= lo && r1 <= hi) ? r1 : r2;
}
