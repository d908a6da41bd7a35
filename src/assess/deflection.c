/* Deflection of a span derived from its measured strain (Li et al. 2015, §3.1,
 * Eqs. 8-9): y(x) = C + Σ a_r sin(b_r x + c_r) is fitted so that its curvature,
 * averaged over each sensor's gauge, equals ε/z at the sensors, with zero
 * deflection at both bearings. The linear least-squares sine series (b_r = rπ/L,
 * c_r = 0, C = 0: the bearings hold by construction) is the start; NLopt (SLSQP,
 * analytic gradients, the bearing conditions as equality constraints) refines all
 * 3r + 1 parameters as the paper does. */
#include <lapacke.h>
#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>

#include "sw_assess.h"

/* Mean over the gauge [x - g/2, x + g/2] of y'' for one term a sin(b x + c):
 * (y'(x + g/2) − y'(x − g/2)) / g with y' = a b cos(b x + c). */
static double term_curv(double a, double b, double c, double x, double g) {
  return a * b * (cos(b * (x + g / 2) + c) - cos(b * (x - g / 2) + c)) / g;
}

sw_status_t sw_deflection_fit(sw_ctx_t *ctx, const double *x_m, const double *z_m, const double *gauge_m,
                              const double *strain, size_t n, double span_m, unsigned n_terms, bool refine,
                              sw_deflection_t *out) {
  memset(out, 0, sizeof *out);
  if (n_terms < 1 || n_terms > SW_DEFLECTION_MAX_TERMS)
    return sw_fail(ctx, SW_EUSAGE, "deflection fit: %u terms, expected 1 to %d", n_terms,
                   SW_DEFLECTION_MAX_TERMS);
  if (n < n_terms)
    return sw_fail(ctx, SW_EDATA,
                   "deflection fit: %zu sensors for %u terms, expected at least as many sensors", n, n_terms);
  if (!(span_m > 0)) return sw_fail(ctx, SW_EUSAGE, "deflection fit: span %g m", span_m);
  out->n_terms = n_terms;
  out->span_m = span_m;
  /* the curvature the strain says, y'' = −ε / z (y downward, tension positive) */
  double *A = sw_calloc(ctx, n * n_terms, sizeof(double)), *rhs = sw_calloc(ctx, n, sizeof(double));
  if (!A || !rhs) {
    free(A);
    free(rhs);
    return SW_ENOMEM;
  }
  for (size_t j = 0; j < n; j++) {
    rhs[j] = -strain[j] / z_m[j];
    for (unsigned r = 0; r < n_terms; r++)
      A[r * n + j] = term_curv(1.0, (r + 1) * SW_PI / span_m, 0.0, x_m[j], gauge_m[j]);
  }
  lapack_int info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (lapack_int)n, (lapack_int)n_terms, 1, A,
                                  (lapack_int)n, rhs, (lapack_int)n);
  free(A);
  if (info != 0) {
    free(rhs);
    return sw_fail(ctx, SW_ENUMERIC, "deflection fit: sine-series least squares failed (dgels %d)",
                   (int)info);
  }
  for (unsigned r = 0; r < n_terms; r++) {
    out->a[r] = rhs[r];
    out->b[r] = (r + 1) * SW_PI / span_m;
    out->c[r] = 0;
  }
  free(rhs);
  out->C = 0;
  out->stop = SW_DEFLECTION_LINEAR;
  out->rms_curvature = sw_deflection_residual(out, x_m, z_m, gauge_m, strain, n);
  if (!refine) return SW_OK;
  return sw_deflection_refine(ctx, out, x_m, z_m, gauge_m, strain, n);
}

double sw_deflection_eval(const sw_deflection_t *d, double x) {
  double y = d->C;
  for (unsigned r = 0; r < d->n_terms; r++)
    y += d->a[r] * sin(d->b[r] * x + d->c[r]);
  return y;
}

double sw_deflection_residual(const sw_deflection_t *d, const double *x_m, const double *z_m,
                              const double *gauge_m, const double *strain, size_t n) {
  double ss = 0;
  for (size_t j = 0; j < n; j++) {
    double k = 0;
    for (unsigned r = 0; r < d->n_terms; r++)
      k += term_curv(d->a[r], d->b[r], d->c[r], x_m[j], gauge_m[j]);
    double res = k + strain[j] / z_m[j];
    ss += res * res;
  }
  return sqrt(ss / (double)n);
}

/* ---- NLopt refinement ---- */

typedef struct fitdata {
  const double *x, *z, *g, *e;
  size_t n;
  unsigned nt;
  double span;
  double scale; /* objective scale: the curvature's mean square */
} fitdata_t;

/* Parameters: [C, a_1, b_1, c_1, ..., a_r, b_r, c_r]. The gauge mean of
 * y'' = −Σ a b² sin(b x + c) is Σ a b (cos(b x⁺ + c) − cos(b x⁻ + c)) / g. */
static double objective(unsigned np, const double *p, double *grad, void *data) {
  const fitdata_t *fd = data;
  if (grad) memset(grad, 0, np * sizeof *grad);
  double ss = 0;
  for (size_t j = 0; j < fd->n; j++) {
    double x = fd->x[j], g = fd->g[j], xp = x + g / 2, xm = x - g / 2;
    double k = 0;
    for (unsigned r = 0; r < fd->nt; r++) {
      double a = p[1 + 3 * r], b = p[2 + 3 * r], c = p[3 + 3 * r];
      k += a * b * (cos(b * xp + c) - cos(b * xm + c)) / g;
    }
    double res = k + fd->e[j] / fd->z[j];
    ss += res * res;
    if (grad) {
      for (unsigned r = 0; r < fd->nt; r++) {
        double a = p[1 + 3 * r], b = p[2 + 3 * r], c = p[3 + 3 * r];
        double cp = cos(b * xp + c), cm = cos(b * xm + c), sp = sin(b * xp + c), sm = sin(b * xm + c);
        double da = b * (cp - cm) / g;
        double db = a * (cp - cm) / g + a * b * (-sp * xp + sm * xm) / g;
        double dc = a * b * (-sp + sm) / g;
        grad[1 + 3 * r] += 2 * res * da / fd->scale;
        grad[2 + 3 * r] += 2 * res * db / fd->scale;
        grad[3 + 3 * r] += 2 * res * dc / fd->scale;
      }
    }
  }
  return ss / fd->scale;
}

/* y(x_b) = 0 at a bearing x_b (0 or L), scaled by the first term's amplitude. */
typedef struct bcdata {
  const fitdata_t *fd;
  double xb;
  double scale;
} bcdata_t;

static double bearing(unsigned np, const double *p, double *grad, void *data) {
  const bcdata_t *bd = data;
  double y = p[0];
  if (grad) {
    memset(grad, 0, np * sizeof *grad);
    grad[0] = 1 / bd->scale;
  }
  for (unsigned r = 0; r < bd->fd->nt; r++) {
    double a = p[1 + 3 * r], b = p[2 + 3 * r], c = p[3 + 3 * r];
    double s = sin(b * bd->xb + c), co = cos(b * bd->xb + c);
    y += a * s;
    if (grad) {
      grad[1 + 3 * r] = s / bd->scale;
      grad[2 + 3 * r] = a * co * bd->xb / bd->scale;
      grad[3 + 3 * r] = a * co / bd->scale;
    }
  }
  return y / bd->scale;
}

sw_status_t sw_deflection_refine(sw_ctx_t *ctx, sw_deflection_t *d, const double *x_m, const double *z_m,
                                 const double *gauge_m, const double *strain, size_t n) {
  unsigned nt = d->n_terms, np = 1 + 3 * nt;
  double p[1 + 3 * SW_DEFLECTION_MAX_TERMS], lb[1 + 3 * SW_DEFLECTION_MAX_TERMS],
      ub[1 + 3 * SW_DEFLECTION_MAX_TERMS];
  double amp = 0, k2 = 0;
  for (size_t j = 0; j < n; j++)
    k2 += (strain[j] / z_m[j]) * (strain[j] / z_m[j]);
  for (unsigned r = 0; r < nt; r++)
    amp = fmax(amp, fabs(d->a[r]));
  if (!(k2 > 0) || !(amp > 0)) return SW_OK; /* nothing to refine: a zero record */
  p[0] = d->C;
  lb[0] = -10 * amp;
  ub[0] = 10 * amp;
  for (unsigned r = 0; r < nt; r++) {
    double b0 = (r + 1) * SW_PI / d->span_m;
    p[1 + 3 * r] = d->a[r];
    p[2 + 3 * r] = d->b[r];
    p[3 + 3 * r] = d->c[r];
    lb[1 + 3 * r] = -100 * amp;
    ub[1 + 3 * r] = 100 * amp;
    /* each term keeps near its half-wave count: the shape stays a beam's */
    lb[2 + 3 * r] = b0 * (1 - SW_DEFLECTION_B_SPREAD);
    ub[2 + 3 * r] = b0 * (1 + SW_DEFLECTION_B_SPREAD);
    lb[3 + 3 * r] = -SW_PI;
    ub[3 + 3 * r] = SW_PI;
  }
  fitdata_t fd = {x_m, z_m, gauge_m, strain, n, nt, d->span_m, k2 / (double)n * (double)n};
  bcdata_t b0 = {&fd, 0.0, amp}, b1 = {&fd, d->span_m, amp};
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, np);
  if (!opt) return sw_fail(ctx, SW_ENOMEM, "deflection fit: cannot create the optimiser");
  nlopt_set_min_objective(opt, objective, &fd);
  nlopt_set_lower_bounds(opt, lb);
  nlopt_set_upper_bounds(opt, ub);
  nlopt_add_equality_constraint(opt, bearing, &b0, 1e-10);
  nlopt_add_equality_constraint(opt, bearing, &b1, 1e-10);
  nlopt_set_ftol_rel(opt, SW_DEFLECTION_FTOL);
  nlopt_set_maxeval(opt, SW_DEFLECTION_MAXEVAL);
  double before = objective(np, p, NULL, &fd), val = before;
  double keep[1 + 3 * SW_DEFLECTION_MAX_TERMS];
  memcpy(keep, p, np * sizeof *p);
  nlopt_result res = nlopt_optimize(opt, p, &val);
  nlopt_destroy(opt);
  /* keep the start when the optimiser did not improve it or broke a bearing */
  double y0 = bearing(np, p, NULL, &b0), y1 = bearing(np, p, NULL, &b1);
  if (res < 0 || !(val <= before) || fabs(y0) > 1e-6 || fabs(y1) > 1e-6) {
    memcpy(p, keep, np * sizeof *p);
    d->stop = SW_DEFLECTION_KEPT_LINEAR;
  } else {
    d->stop = res == NLOPT_FTOL_REACHED      ? SW_DEFLECTION_FTOL_REACHED
              : res == NLOPT_MAXEVAL_REACHED ? SW_DEFLECTION_MAXEVAL_REACHED
                                             : SW_DEFLECTION_CONVERGED;
  }
  d->C = p[0];
  for (unsigned r = 0; r < nt; r++) {
    d->a[r] = p[1 + 3 * r];
    d->b[r] = p[2 + 3 * r];
    d->c[r] = p[3 + 3 * r];
  }
  d->rms_curvature = sw_deflection_residual(d, x_m, z_m, gauge_m, strain, n);
  return SW_OK;
}
