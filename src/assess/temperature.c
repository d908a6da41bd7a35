/* The healthy span's features against the girder's temperature (issue 17): the
 * first frequency, the damping and each sensor's share of the strain, each as a
 * line above the freezing knee with a ramp below it (sw_assess.h), fitted to the
 * baseline's passages by iteratively reweighted least squares (Huber weights: a
 * weak free vibration's odd frequency does not pull the line). What the baseline
 * cannot show (a slope over too narrow a range, freezing it never saw) comes from
 * the configuration and the updated model instead, and says so. */
#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "assess-private.h"
#include "sw_assess.h"
#include "sw_signal.h"

/* Huber's constant (in scatters) and the reweighting passes */
#define HUBER_K 1.5
#define IRLS_PASSES 6
/* the knee is searched this far either side of the configured one, every KNEE_STEP_C */
#define KNEE_SEARCH_C 5.0
#define KNEE_STEP_C 0.25
/* a fitted knee must lower the squared residual by this F-like ratio */
#define KNEE_MIN_F 10.0
/* the weak free vibrations are used when fewer than this many are trusted (frequency.c) */
#define MIN_TRUSTED 3

void sw_temperature_options_default(sw_temperature_options_t *o) {
  memset(o, 0, sizeof *o);
  o->reference_c = 15.0;
  o->E_per_c = -0.002;
  o->knee_c = 0.0;
  o->ramp_c = 3.0;
  o->min_range_c = 8.0;
  o->min_side = 8;
  o->margin_c = 2.0;
  o->load_norm = SW_LOAD_NORM_MEDIAN_RATIO;
  o->trusted_u = SW_TRUSTED_U;
}

static double hinge(double knee, double ramp, double T) { return fmin(fmax(knee - T, 0.0), ramp); }

/* assess-private.h */
double assess_modulus_at(double E_per_c, double reference_c, double T) {
  return isfinite(T) ? 1.0 + E_per_c * (T - reference_c) : 1.0;
}

/* assess-private.h */
double assess_modulus_factor(const sw_config_t *cfg, double T) {
  return cfg ? assess_modulus_at(cfg->environment.E_per_c, cfg->environment.reference_c, T) : 1.0;
}

double sw_temp_correction(const sw_temperature_model_t *tm, const sw_temp_line_t *l, double T) {
  if (!tm || !tm->n || !l || !isfinite(T)) return 0;
  return l->c1 * (T - tm->reference_c) + l->c2 * hinge(tm->knee_c, tm->ramp_c, T);
}

double sw_temp_correction_var(const sw_temperature_model_t *tm, const sw_temp_line_t *l, double T) {
  if (!tm || !tm->n || !l || !isfinite(T)) return 0;
  double g1 = T - tm->reference_c - l->x1_mean, g2 = hinge(tm->knee_c, tm->ramp_c, T) - l->x2_mean;
  return fmax(0.0, g1 * g1 * l->cov11 + 2 * g1 * g2 * l->cov12 + g2 * g2 * l->cov22);
}

/* The fit's data: n values y at temperatures T, a workspace w of 3 n. */
typedef struct tfit {
  const double *T, *y;
  size_t n;
  double ref, knee, ramp;
  double *w;
} tfit_t;

/* Solves the 3 × 3 (or smaller) normal equations A c = b over the free
 * coefficients (fit[k]); false when singular. */
static bool solve3(double A[3][3], double b[3], const bool fit[3], double c[3]) {
  int idx[3], m = 0;
  for (int k = 0; k < 3; k++)
    if (fit[k]) idx[m++] = k;
  double M[3][4];
  for (int i = 0; i < m; i++) {
    for (int j = 0; j < m; j++)
      M[i][j] = A[idx[i]][idx[j]];
    M[i][3] = b[idx[i]];
  }
  for (int i = 0; i < m; i++) { /* Gauss–Jordan with partial pivoting */
    int p = i;
    for (int r = i + 1; r < m; r++)
      if (fabs(M[r][i]) > fabs(M[p][i])) p = r;
    if (!(fabs(M[p][i]) > 1e-12 * (fabs(M[0][0]) + 1e-300))) return false;
    for (int j = 0; j < 4; j++) {
      double t = M[i][j];
      M[i][j] = M[p][j];
      M[p][j] = t;
    }
    for (int r = 0; r < m; r++) {
      if (r == i) continue;
      double f = M[r][i] / M[i][i];
      for (int j = i; j < 4; j++)
        M[r][j] -= f * M[i][j];
    }
  }
  for (int i = 0; i < m; i++)
    c[idx[i]] = M[i][3] / M[i][i];
  return true;
}

/* The basis at sample i: 1, T − ref, h(T). */
static void basis(const tfit_t *f, size_t i, double x[3]) {
  x[0] = 1;
  x[1] = f->T[i] - f->ref;
  x[2] = hinge(f->knee, f->ramp, f->T[i]);
}

/* The covariance of the fitted coefficients, σ² (Xᵀ W X)⁻¹ over the free ones (the
 * last pass's weights), zero for the others: cov (3 × 3). */
static void covariance(const tfit_t *f, const bool fit[3], const double *wt, double sigma, double cov[3][3]) {
  double A[3][3] = {{0}};
  for (size_t i = 0; i < f->n; i++) {
    double x[3];
    basis(f, i, x);
    for (int a = 0; a < 3; a++)
      for (int d = 0; d < 3; d++)
        A[a][d] += wt[i] * x[a] * x[d];
  }
  memset(cov, 0, 9 * sizeof(double));
  for (int k = 0; k < 3; k++) {
    if (!fit[k]) continue;
    double e[3] = {0, 0, 0}, col[3] = {0, 0, 0};
    e[k] = 1;
    if (!solve3(A, e, fit, col)) return;
    for (int r = 0; r < 3; r++)
      cov[r][k] = fit[r] ? sigma * sigma * col[r] : 0;
  }
}

/* Fits c (the coefficients not free keep their values) by Huber IRLS; the squared
 * residual weighted as the last pass weighs it into *ssr, the scatter of the residuals into
 * *sigma and, when cov is given, the coefficients' covariance. False when the
 * equations are singular. */
static bool irls_cov(const tfit_t *f, const bool fit[3], double c[3], double *ssr, double *sigma,
                     double cov[3][3]);
static bool irls(const tfit_t *f, const bool fit[3], double c[3], double *ssr, double *sigma) {
  return irls_cov(f, fit, c, ssr, sigma, NULL);
}
static bool irls_cov(const tfit_t *f, const bool fit[3], double c[3], double *ssr, double *sigma,
                     double cov[3][3]) {
  double *r = f->w, *wt = f->w + f->n, *tmp = f->w + 2 * f->n;
  for (size_t i = 0; i < f->n; i++)
    wt[i] = 1;
  double s = NAN;
  for (int pass = 0; pass < IRLS_PASSES; pass++) {
    double A[3][3] = {{0}}, b[3] = {0};
    for (size_t i = 0; i < f->n; i++) {
      double x[3];
      basis(f, i, x);
      double y = f->y[i];
      for (int k = 0; k < 3; k++)
        if (!fit[k]) y -= c[k] * x[k];
      for (int a = 0; a < 3; a++) {
        b[a] += wt[i] * x[a] * y;
        for (int d = 0; d < 3; d++)
          A[a][d] += wt[i] * x[a] * x[d];
      }
    }
    if (!solve3(A, b, fit, c)) return false;
    for (size_t i = 0; i < f->n; i++) {
      double x[3];
      basis(f, i, x);
      r[i] = f->y[i] - (c[0] * x[0] + c[1] * x[1] + c[2] * x[2]);
      tmp[i] = r[i];
    }
    s = sw_mad_sigma(tmp, f->n, 0.0);
    for (size_t i = 0; i < f->n; i++) {
      double u = s > 0 ? fabs(r[i]) / (HUBER_K * s) : 0;
      wt[i] = u > 1 ? 1 / u : 1;
    }
  }
  /* the Huber-weighted squared residual: an odd frequency (another mode taken for
   * f1) must not decide between two fits */
  double q = 0;
  for (size_t i = 0; i < f->n; i++)
    q += wt[i] * r[i] * r[i];
  *ssr = q;
  *sigma = s;
  if (cov) covariance(f, fit, wt, s, cov);
  return true;
}

/* How many of the n temperatures lie below t (strictly). */
static size_t count_below(const double *T, size_t n, double t) {
  size_t k = 0;
  for (size_t i = 0; i < n; i++)
    k += T[i] < t;
  return k;
}

/* The spread of the temperatures above the knee: their 90th less their 10th
 * percentile (scratch tmp, n). */
static double range_above(const double *T, size_t n, double knee, double *tmp) {
  size_t m = 0;
  for (size_t i = 0; i < n; i++)
    if (T[i] >= knee) tmp[m++] = T[i];
  if (m < 3) return 0;
  for (size_t i = 1; i < m; i++) /* insertion sort: a few hundred values */
    for (size_t j = i; j > 0 && tmp[j - 1] > tmp[j]; j--) {
      double t = tmp[j];
      tmp[j] = tmp[j - 1];
      tmp[j - 1] = t;
    }
  return tmp[(size_t)(0.9 * (double)(m - 1))] - tmp[(size_t)(0.1 * (double)(m - 1))];
}

/* One feature's line over data f (the knee already chosen): the slope fitted when
 * the range allows it (else slope0), the freezing term when enough passages lie
 * below the knee (else freeze0). */
static void fit_line(tfit_t *f, const sw_temperature_options_t *o, double slope0, double freeze0,
                     sw_temp_line_t *l) {
  memset(l, 0, sizeof *l);
  l->c0 = l->sigma = NAN;
  if (f->n < 3) return;
  bool fit[3] = {true, range_above(f->T, f->n, f->knee, f->w) >= o->min_range_c,
                 count_below(f->T, f->n, f->knee) >= o->min_side};
  double c[3] = {0, slope0, freeze0}, ssr, sigma, cov[3][3];
  if (!irls_cov(f, fit, c, &ssr, &sigma, cov)) {
    fit[1] = fit[2] = false;
    c[1] = slope0;
    c[2] = freeze0;
    if (!irls_cov(f, fit, c, &ssr, &sigma, cov)) return;
  }
  l->cov11 = cov[1][1];
  l->cov12 = cov[1][2];
  l->cov22 = cov[2][2];
  for (size_t i = 0; i < f->n; i++) {
    double x[3];
    basis(f, i, x);
    l->x1_mean += x[1] / (double)f->n;
    l->x2_mean += x[2] / (double)f->n;
  }
  l->c0 = c[0];
  l->c1 = c[1];
  l->c2 = c[2];
  l->sigma = sigma;
  l->n = f->n;
  l->slope_fitted = fit[1];
  l->freeze_fitted = fit[2];
}

/* The knee that best explains f's data with a freezing term, searched about the
 * configured one where at least min_side passages lie below it and above it; the
 * configured one when none lowers the squared residual enough. *fitted says which. */
static double find_knee(tfit_t *f, const sw_temperature_options_t *o, bool *fitted) {
  *fitted = false;
  f->knee = o->knee_c;
  bool lin[3] = {true, true, false};
  double c0[3] = {0, 0, 0}, ssr0, s0;
  if (f->n < 2 * o->min_side || !irls(f, lin, c0, &ssr0, &s0)) return o->knee_c;
  double best = o->knee_c, best_ssr = INFINITY;
  for (double k = o->knee_c - KNEE_SEARCH_C; k <= o->knee_c + KNEE_SEARCH_C + 1e-9; k += KNEE_STEP_C) {
    size_t below = count_below(f->T, f->n, k);
    if (below < o->min_side || f->n - below < o->min_side) continue;
    f->knee = k;
    bool all[3] = {true, true, true};
    double c[3] = {0, 0, 0}, ssr, s;
    if (!irls(f, all, c, &ssr, &s) || !(c[2] > 0)) continue;
    if (ssr < best_ssr) best_ssr = ssr, best = k;
  }
  f->knee = o->knee_c;
  if (!isfinite(best_ssr) || !(best_ssr > 0)) return o->knee_c;
  /* the freezing term must earn its place */
  double F = (ssr0 - best_ssr) / best_ssr * (double)(f->n - 3);
  if (F < KNEE_MIN_F) return o->knee_c;
  *fitted = true;
  return best;
}

/* The passages' f1 (weak_too: the weak ones as well), damping (what 1), or sensor
 * j's deviation D (what 2, D row-major nb × ns) with their temperatures into T, y;
 * how many. */
static size_t gather(const sw_passage_features_t *const *p, size_t n, int what, bool weak_too,
                     const double *D, size_t ns, size_t j, double *T, double *y) {
  size_t m = 0;
  for (size_t i = 0; i < n; i++) {
    double t = p[i]->temperature_c, v;
    if (!isfinite(t)) continue;
    if (what == 2) {
      v = D[i * ns + j];
    } else {
      if ((!weak_too && p[i]->free_weak) || !(p[i]->f1_hz > 0)) continue;
      v = what ? p[i]->damping_ratio : p[i]->f1_hz;
    }
    if (!isfinite(v)) continue;
    T[m] = t;
    y[m++] = v;
  }
  return m;
}

/* The first frequencies kept: within F1_BAND of f_ref (the seasons and a frozen span
 * move f1 by several per cent, never by a tenth), n of them in T, y compacted; how
 * many are kept. */
#define F1_BAND 0.10
static size_t f1_within(size_t n, double f_ref, double *T, double *y) {
  size_t m = 0;
  for (size_t i = 0; i < n; i++)
    if (fabs(y[i] - f_ref) <= F1_BAND * f_ref) T[m] = T[i], y[m++] = y[i];
  return m;
}

void sw_temperature_model_free(sw_temperature_model_t *tm) {
  if (!tm) return;
  free(tm->sensor);
  free(tm->share);
  tm->sensor = NULL;
  tm->share = NULL;
  tm->n_sensors = 0;
}

int sw_temperature_sensor(const sw_temperature_model_t *tm, const char *id) {
  for (size_t j = 0; tm && j < tm->n_sensors; j++)
    if (strcmp(tm->sensor[j], id) == 0) return (int)j;
  return -1;
}

/* The shares' lines: each sensor's deviation against its temperature, the knee of f1,
 * no slope unless the data show one (a uniform change of the modulus scales every
 * sensor alike), the freezing term from the model when the baseline never froze. */
static sw_status_t fit_shares(sw_ctx_t *ctx, const sw_passage_features_t *const *base, size_t nb,
                              const sw_temperature_options_t *o, tfit_t *f, double *T, double *y,
                              sw_temperature_model_t *tm) {
  size_t ns = base[0]->n_sensors;
  double *D = sw_calloc(ctx, nb * (ns ? ns : 1), sizeof *D);
  tm->sensor = sw_calloc(ctx, ns ? ns : 1, sizeof *tm->sensor);
  tm->share = sw_calloc(ctx, ns ? ns : 1, sizeof *tm->share);
  if (!D || !tm->sensor || !tm->share) {
    free(D);
    return SW_ENOMEM;
  }
  tm->n_sensors = ns;
  sw_locate_options_t lo;
  sw_locate_options_default(&lo);
  lo.load_norm = o->load_norm;
  lo.trusted_u = o->trusted_u;
  lo.E_per_c = o->E_per_c;
  lo.reference_c = o->reference_c;
  sw_ctx_t lctx;
  sw_ctx_init(&lctx);
  bool have = sw_locate_deviations(&lctx, base, nb, &lo, D) == SW_OK;
  for (size_t j = 0; j < ns; j++) {
    snprintf(tm->sensor[j], sizeof tm->sensor[j], "%s", base[0]->sensor[j].id);
    double freeze0 = o->share_freeze && o->ramp_c > 0 ? o->share_freeze[j] / o->ramp_c : 0;
    f->n = have ? gather(base, nb, 2, false, D, ns, j, T, y) : 0;
    fit_line(f, o, 0.0, freeze0, &tm->share[j]);
  }
  free(D);
  return SW_OK;
}

sw_status_t sw_temperature_fit(sw_ctx_t *ctx, const sw_passage_features_t *const *base, size_t nb,
                               const sw_temperature_options_t *o, sw_temperature_model_t *tm) {
  memset(tm, 0, sizeof *tm);
  tm->reference_c = o->reference_c;
  tm->knee_c = o->knee_c;
  tm->ramp_c = o->ramp_c;
  tm->margin_c = o->margin_c;
  tm->t_min_c = tm->t_max_c = NAN;
  size_t nt = 0;
  for (size_t i = 0; i < nb; i++)
    if (isfinite(base[i]->temperature_c)) {
      double t = base[i]->temperature_c;
      tm->t_min_c = nt ? fmin(tm->t_min_c, t) : t;
      tm->t_max_c = nt ? fmax(tm->t_max_c, t) : t;
      nt++;
    }
  if (nt < 3) return SW_OK;
  double *T = sw_calloc(ctx, nb, sizeof *T), *y = sw_calloc(ctx, nb, sizeof *y);
  double *w = sw_calloc(ctx, 3 * nb, sizeof *w);
  if (!T || !y || !w) {
    free(T), free(y), free(w);
    return SW_ENOMEM;
  }
  tfit_t f = {T, y, 0, o->reference_c, o->knee_c, o->ramp_c, w};
  /* the frequencies within F1_BAND of their median: a free vibration whose f1 is
   * another mode (twice or half the first) is no season */
  /* f1: the knee from the frequencies that show it best (the trusted ones, else all) */
  size_t all = gather(base, nb, 0, true, NULL, 0, 0, T, y);
  double f_ref = all ? sw_median_sort(memcpy(w, y, all * sizeof *w), all) : NAN;
  size_t trusted = f1_within(gather(base, nb, 0, false, NULL, 0, 0, T, y), f_ref, T, y);
  bool weak_knee = trusted < MIN_TRUSTED;
  f.n = f1_within(gather(base, nb, 0, weak_knee, NULL, 0, 0, T, y), f_ref, T, y);
  tm->knee_c = f.knee = find_knee(&f, o, &tm->knee_fitted);
  double slope0 = isfinite(f_ref) ? f_ref * o->E_per_c / 2 : 0;
  double freeze0 = isfinite(f_ref) && o->ramp_c > 0 ? f_ref * o->f1_freeze_gain / o->ramp_c : 0;
  f.n = f1_within(gather(base, nb, 0, false, NULL, 0, 0, T, y), f_ref, T, y);
  fit_line(&f, o, slope0, freeze0, &tm->f1);
  f.n = f1_within(gather(base, nb, 0, true, NULL, 0, 0, T, y), f_ref, T, y);
  fit_line(&f, o, slope0, freeze0, &tm->f1_weak);
  f.n = gather(base, nb, 1, false, NULL, 0, 0, T, y);
  fit_line(&f, o, 0.0, 0.0, &tm->damping);
  tm->n = nt;
  sw_status_t st = nb && base[0]->n_sensors ? fit_shares(ctx, base, nb, o, &f, T, y, tm) : SW_OK;
  free(T), free(y), free(w);
  if (st != SW_OK) sw_temperature_model_free(tm);
  return st;
}

/* ---- what the model says of freezing ---- */

/* Travel step of the load for the influence lines' areas (m). */
#define FREEZE_STEP_M 0.1

/* The strain area of each of the n sensors of span sp under a unit load crossing
 * it (FREEZE_STEP_M apart, trapezoidal), into A; work: n_dof × 2. */
static void influence_areas(const sw_span_model_t *sp, double *A, size_t n, double *work) {
  size_t nd = sp->n_dof, steps = (size_t)ceil(sp->span_m / FREEZE_STEP_M);
  double *f = work, *u = work + nd;
  for (size_t j = 0; j < n; j++)
    A[j] = 0;
  for (size_t k = 0; k <= steps; k++) {
    double x = sp->span_m * (double)k / (double)steps, w = (k == 0 || k == steps) ? 0.5 : 1.0;
    memset(f, 0, nd * sizeof *f);
    sw_span_add_point_load(sp, x, 1.0, f);
    sw_span_static(sp, f, u);
    for (size_t j = 0; j < n; j++)
      A[j] += w * sp->span_m / (double)steps * sw_span_sensor_strain(sp, j, u);
  }
}

sw_status_t sw_temperature_freeze_effect(sw_ctx_t *ctx, const sw_config_t *cfg, unsigned span,
                                         double restraint, double *f1_gain, double *share, size_t n) {
  *f1_gain = 0;
  for (size_t j = 0; j < n; j++)
    share[j] = 0;
  if (!(restraint > 0)) return SW_OK;
  sw_model_conditions_t fz = {1.0, restraint};
  sw_bridge_model_t *m0 = NULL, *m1 = NULL;
  sw_status_t st = sw_bridge_model_create_at(ctx, cfg, NULL, 0, span, NULL, &m0);
  if (st == SW_OK) st = sw_bridge_model_create_at(ctx, cfg, NULL, 0, span, &fz, &m1);
  const sw_span_model_t *s0 = st == SW_OK ? sw_bridge_span(m0, span) : NULL,
                        *s1 = s0 ? sw_bridge_span(m1, span) : NULL;
  if (st == SW_OK && (!s0 || !s1 || s0->n_sensors != n || !s0->n_modes || !s1->n_modes))
    st = sw_fail(ctx, SW_ESOFTWARE, "span %u: no model of its %zu sensors to freeze", span, n);
  double *A0 = NULL, *A1 = NULL, *work = NULL, *r = NULL;
  if (st == SW_OK) {
    A0 = sw_calloc(ctx, n ? n : 1, sizeof *A0);
    A1 = sw_calloc(ctx, n ? n : 1, sizeof *A1);
    r = sw_calloc(ctx, n ? n : 1, sizeof *r);
    work = sw_calloc(ctx, 2 * s0->n_dof, sizeof *work);
    if (!A0 || !A1 || !r || !work) st = SW_ENOMEM;
  }
  if (st == SW_OK) {
    *f1_gain = s1->freq_hz[0] / s0->freq_hz[0] - 1;
    influence_areas(s0, A0, n, work);
    influence_areas(s1, A1, n, work);
    double peak = 0;
    for (size_t j = 0; j < n; j++)
      peak = fmax(peak, fabs(A0[j]));
    size_t m = 0;
    for (size_t j = 0; j < n; j++)
      if (fabs(A0[j]) >= 0.2 * peak && A0[j] != 0) r[m++] = A1[j] / A0[j];
    double g = m ? sw_median_sort(r, m) : 1;
    for (size_t j = 0; j < n; j++)
      share[j] = A0[j] != 0 && g != 0 ? A1[j] / A0[j] / g - 1 : 0;
  }
  free(A0), free(A1), free(r), free(work);
  sw_bridge_model_destroy(m0);
  sw_bridge_model_destroy(m1);
  return st;
}

/* ---- JSON ---- */

static json_t *line_json(const sw_temp_line_t *l) {
  json_t *o = json_object();
  json_object_set_new(
      o, "c", json_pack("[ooo]", assess_json_num(l->c0), assess_json_num(l->c1), assess_json_num(l->c2)));
  json_object_set_new(o, "sigma", assess_json_num(l->sigma));
  json_object_set_new(o, "n", json_integer((json_int_t)l->n));
  json_object_set_new(o, "slope_fitted", json_boolean(l->slope_fitted));
  json_object_set_new(o, "freeze_fitted", json_boolean(l->freeze_fitted));
  json_object_set_new(
      o, "cov",
      json_pack("[ooo]", assess_json_num(l->cov11), assess_json_num(l->cov12), assess_json_num(l->cov22)));
  json_object_set_new(o, "x_mean",
                      json_pack("[oo]", assess_json_num(l->x1_mean), assess_json_num(l->x2_mean)));
  return o;
}

static bool line_from_json(const json_t *o, sw_temp_line_t *l) {
  memset(l, 0, sizeof *l);
  const json_t *c = json_object_get(o, "c");
  if (!json_is_object(o) || !json_is_array(c) || json_array_size(c) != 3) return false;
  double *cc[3] = {&l->c0, &l->c1, &l->c2};
  for (size_t k = 0; k < 3; k++) {
    const json_t *v = json_array_get(c, k);
    *cc[k] = json_is_number(v) ? json_number_value(v) : NAN;
  }
  l->sigma = assess_num_of(o, "sigma");
  json_int_t n = json_integer_value(json_object_get(o, "n"));
  l->n = n > 0 ? (size_t)n : 0;
  l->slope_fitted = json_is_true(json_object_get(o, "slope_fitted"));
  l->freeze_fitted = json_is_true(json_object_get(o, "freeze_fitted"));
  const json_t *cv = json_object_get(o, "cov"), *xm = json_object_get(o, "x_mean");
  double *cvs[3] = {&l->cov11, &l->cov12, &l->cov22}, *xms[2] = {&l->x1_mean, &l->x2_mean};
  for (size_t k = 0; k < 3; k++) {
    const json_t *v = json_array_get(cv, k);
    *cvs[k] = json_is_number(v) ? json_number_value(v) : 0;
  }
  for (size_t k = 0; k < 2; k++) {
    const json_t *v = json_array_get(xm, k);
    *xms[k] = json_is_number(v) ? json_number_value(v) : 0;
  }
  return true;
}

void *sw_temperature_to_json(const sw_temperature_model_t *tm) {
  json_t *o = json_object();
  json_object_set_new(o, "passages", json_integer((json_int_t)tm->n));
  json_object_set_new(o, "reference_c", assess_json_num(tm->reference_c));
  json_object_set_new(o, "knee_c", assess_json_num(tm->knee_c));
  json_object_set_new(o, "knee_fitted", json_boolean(tm->knee_fitted));
  json_object_set_new(o, "ramp_c", assess_json_num(tm->ramp_c));
  json_object_set_new(o, "margin_c", assess_json_num(tm->margin_c));
  json_object_set_new(o, "t_min_c", assess_json_num(tm->t_min_c));
  json_object_set_new(o, "t_max_c", assess_json_num(tm->t_max_c));
  json_object_set_new(o, "f1_hz", line_json(&tm->f1));
  json_object_set_new(o, "f1_weak_hz", line_json(&tm->f1_weak));
  json_object_set_new(o, "damping", line_json(&tm->damping));
  json_t *sh = json_array();
  for (size_t j = 0; j < tm->n_sensors; j++) {
    json_t *l = line_json(&tm->share[j]);
    json_object_set_new(l, "sensor", json_string(tm->sensor[j]));
    json_array_append_new(sh, l);
  }
  json_object_set_new(o, "shares", sh);
  return o;
}

sw_status_t sw_temperature_from_json(sw_ctx_t *ctx, const void *json, sw_temperature_model_t *tm) {
  const json_t *o = json;
  memset(tm, 0, sizeof *tm);
  tm->t_min_c = tm->t_max_c = NAN;
  if (!o || json_is_null(o)) return SW_OK;
  const json_t *sh = json_object_get(o, "shares");
  json_int_t n = json_integer_value(json_object_get(o, "passages"));
  if (!json_is_object(o) || !json_is_array(sh) || n < 0)
    return sw_fail(ctx, SW_EDATA, "the calibration's temperature model is not readable (shares missing)");
  tm->reference_c = assess_num_of(o, "reference_c");
  tm->knee_c = assess_num_of(o, "knee_c");
  tm->knee_fitted = json_is_true(json_object_get(o, "knee_fitted"));
  tm->ramp_c = assess_num_of(o, "ramp_c");
  tm->margin_c = assess_num_of(o, "margin_c");
  tm->t_min_c = assess_num_of(o, "t_min_c");
  tm->t_max_c = assess_num_of(o, "t_max_c");
  if (!line_from_json(json_object_get(o, "f1_hz"), &tm->f1) ||
      !line_from_json(json_object_get(o, "f1_weak_hz"), &tm->f1_weak) ||
      !line_from_json(json_object_get(o, "damping"), &tm->damping))
    return sw_fail(ctx, SW_EDATA,
                   "the calibration's temperature model is not readable (f1_hz, f1_weak_hz "
                   "or damping missing)");
  size_t ns = json_array_size(sh);
  if (ns) {
    tm->sensor = sw_calloc(ctx, ns, sizeof *tm->sensor);
    tm->share = sw_calloc(ctx, ns, sizeof *tm->share);
    if (!tm->sensor || !tm->share) {
      sw_temperature_model_free(tm);
      return SW_ENOMEM;
    }
  }
  tm->n_sensors = ns;
  for (size_t j = 0; j < ns; j++) {
    const json_t *l = json_array_get(sh, j);
    const char *id = json_string_value(json_object_get(l, "sensor"));
    if (!id || !line_from_json(l, &tm->share[j])) {
      sw_temperature_model_free(tm);
      return sw_fail(ctx, SW_EDATA, "the calibration's temperature model: share %zu is not readable", j);
    }
    snprintf(tm->sensor[j], sizeof tm->sensor[j], "%s", id);
  }
  /* only now a model: every part read */
  tm->n = (size_t)n;
  if (!isfinite(tm->reference_c) || !isfinite(tm->knee_c) || !isfinite(tm->ramp_c)) tm->n = 0;
  return SW_OK;
}
