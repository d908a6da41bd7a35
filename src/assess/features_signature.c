/* The train signature fit of sw_extract_features (features.c): every known train's
 * quasi-static strain signature at the span's sensors (its templates, built with the
 * extractor) fitted to the passage's low-passed strain, a coarse scan and then NLopt
 * on the best two (template_search). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "features-private.h"
#include <nlopt.h>

/* The coarse signature search samples the low-passed strain at this rate (Hz),
 * and judges the direction from the first ONSET_S of the passage. */
#define COARSE_RATE_HZ 25.0
/* The refinement samples it at FINE_RATE_HZ, stopping at FIT_XTOL (relative) or
 * FIT_MAXEVAL evaluations. */
#define FINE_RATE_HZ 50.0
#define FIT_XTOL 1e-6
#define FIT_MAXEVAL 120
/* A train whose quick look reaches less than this share of the second-best fit so
 * far is not searched in full. */
#define QUICK_REJECT 0.5
/* Share of the sensors left out of the recognition residual (at least one). */
#define TRIM_SHARE 0.1
#define ONSET_S 0.15
/* Grid of the train signatures (m): the strain is low-passed at 20 Hz, a few
 * metres at line speed. */
#define TMPL_STEP_M 0.1

/* The signature H (t->n_grid values) of the pattern pt at sensor j of span s (its
 * influence lines in) for the direction d (0 up, 1 down), in microstrain: axle by
 * axle, over the grid points where it is on the girder. The grid's step is two of
 * the lines' (TMPL_STEP_M = 2 INFL_STEP_M), so along an axle's run the position in
 * the line moves by two steps a point (back for d 1) and no division is needed: the
 * templates of every known train at every sensor, both directions, free and frozen
 * girder, were half the CPU of ingesting one record. */
static void signature_row(const sw_span_model_t *s, const span_infl_t *in, const pattern_t *pt,
                          const tmpl_t *t, size_t j, int d, double *H) {
  const double *G = in->G + j * in->n_grid, top = (double)(in->n_grid - 1);
  const double stride = (d == 0 ? 1.0 : -1.0) * (TMPL_STEP_M / INFL_STEP_M);
  for (size_t a = 0; a < pt->n; a++) { /* H zeroed by the caller (calloc) */
    /* the first grid point with the axle on the girder, ua >= u0 */
    double first = floor(pt->axle_m[a] / TMPL_STEP_M);
    size_t g = first > 1 ? (size_t)first - 1 : 0;
    while (g < t->n_grid && t->u0 + (double)g * TMPL_STEP_M - pt->axle_m[a] < t->u0)
      g++;
    if (g >= t->n_grid) continue;
    double ua = t->u0 + (double)g * TMPL_STEP_M - pt->axle_m[a];
    double p0 = ((d == 0 ? ua : s->span_m - ua) - in->x0) / INFL_STEP_M;
    for (size_t k = 0; g + k < t->n_grid; k++) {
      if (t->u0 + (double)(g + k) * TMPL_STEP_M - pt->axle_m[a] > s->span_m - t->u0) break;
      double q = p0 + stride * (double)k;
      if (q < 0 || q > top) continue; /* off the girder: no strain */
      size_t i = (size_t)q;
      double v = i >= in->n_grid - 1 ? G[in->n_grid - 1] : G[i] + (q - (double)i) * (G[i + 1] - G[i]);
      H[g + k] += pt->load_N[a] * v;
    }
  }
  for (size_t g = 0; g < t->n_grid; g++)
    H[g] *= 1e6; /* microstrain */
}

sw_status_t feat_build_templates(sw_ctx_t *ctx, sw_extractor_t *x) {
  const sw_bridge_model_t *m = x->model;
  x->tm = sw_calloc(ctx, m->n_spans * (x->n_pat ? x->n_pat : 1), sizeof *x->tm);
  if (!x->tm) return SW_ENOMEM;
  for (size_t i = 0; i < m->n_spans; i++) {
    const sw_span_model_t *s = &m->spans[i];
    if (!s->n_sensors) continue;
    const span_infl_t *in = &x->infl[i];
    for (size_t p = 0; p < x->n_pat; p++) {
      const pattern_t *pt = &x->pat[p];
      tmpl_t *t = &x->tm[i * x->n_pat + p];
      t->u0 = -s->overhang_start_m - s->overhang_end_m;
      double u1 = s->span_m + s->overhang_start_m + s->overhang_end_m + pt->axle_m[pt->n - 1];
      t->n_grid = (size_t)ceil((u1 - t->u0) / TMPL_STEP_M) + 1;
      for (int d = 0; d < 2; d++) {
        t->H[d] = sw_calloc(ctx, s->n_sensors * t->n_grid, sizeof(double));
        if (!t->H[d]) return SW_ENOMEM;
        for (size_t j = 0; j < s->n_sensors; j++)
          signature_row(s, in, pt, t, j, d, t->H[d] + j * t->n_grid);
      }
    }
  }
  return SW_OK;
}

/* The template of pattern p on span sp in direction d (0 up, 1 down) on the frozen
 * girder (infl_f), built on first use: only the trains a passage's coarse search
 * picks are refined with it. NULL without a restraint (or memory: the fit is then the
 * free girder's alone). */
static const double *frozen_template(sw_extractor_t *x, const sw_span_model_t *sp, size_t p, int d) {
  const span_infl_t *inf = &x->infl_f[sp->number - 1];
  if (!inf->G || !x->tmf) return NULL;
  double **slot = &x->tmf[((sp->number - 1) * x->n_pat + p) * 2 + (size_t)d];
  if (*slot) return *slot;
  const tmpl_t *t = &x->tm[(sp->number - 1) * x->n_pat + p];
  double *F = calloc(sp->n_sensors * t->n_grid, sizeof *F);
  if (!F) return NULL;
  for (size_t j = 0; j < sp->n_sensors; j++)
    signature_row(sp, inf, &x->pat[p], t, j, d, F + j * t->n_grid);
  return *slot = F;
}

typedef struct tfit {
  const tmpl_t *t;
  int d;             /* 0 up, 1 down */
  const size_t *chs; /* channels used */
  size_t nch;
  const int *sensor;  /* channel -> span sensor */
  const double *yl;   /* low-passed strain, channel-major */
  const double *unit; /* per used channel: the first strain mode shape, unit length */
  size_t n, k0, k1, step;
  double Ts;
  unsigned evals;
  const double *F; /* the frozen girder's signature (frozen_template), NULL: the free girder's alone */
} tfit_t;

/* The signature's loads a (of the free girder's p) and b (of the frozen girder's q)
 * that best explain the projected strain from the normal equations G = [<Pp,Pp>
 * <Pp,Pq>; · <Pq,Pq>], r = [<Py,Pp>, <Py,Pq>], with a and b of one sign (the restraint
 * is a share within [0, 1] of the frozen one's): the unconstrained solution when it
 * has, else the better of the two alone. Returns what they explain, a r₀ + b r₁. */
static double tfit_solve(const double G[3], const double r[2], double coef[2]) {
  double det = G[0] * G[2] - G[1] * G[1];
  if (det > 1e-9 * G[0] * G[2]) {
    double a = (G[2] * r[0] - G[1] * r[1]) / det, b = (G[0] * r[1] - G[1] * r[0]) / det;
    if (a * b >= 0) {
      coef[0] = a, coef[1] = b;
      return a * r[0] + b * r[1];
    }
  }
  double c0 = G[0] > 0 ? r[0] * r[0] / G[0] : 0, c1 = G[2] > 0 ? r[1] * r[1] / G[2] : 0;
  if (c1 > c0) {
    coef[0] = 0, coef[1] = r[1] / G[2];
    return c1;
  }
  coef[0] = G[0] > 0 ? r[0] / G[0] : 0, coef[1] = 0;
  return c0;
}

/* What the signature explains of the strain, <Py, Pp>² / <Pp, Pp>, and its loads'
 * factor λ = <Py, Pp>/<Pp, Pp> in coef[0] (coef[1] 0), for the signature p at speed v
 * entering at t0, where P removes the first mode's shape from the sensor vector at
 * each instant: the bridge's vibration in its first mode (strong near resonance) is
 * not in a quasi-static signature and would pull the fit. With f->frozen the
 * signature is a mix a p + b q of the free girder's and the frozen girder's
 * (tfit_solve): frozen bearings and track restrain the ends and change the strain's
 * shape (less at mid-span and near the bearings), and a known train must still be
 * recognised in winter. *yy gets <Py, Py>; coef may be NULL. */
static double tfit_eval(tfit_t *f, double v, double t0, double coef[2], double *yy) {
  double G[3] = {0}, r[2] = {0}, y2 = 0;
  const tmpl_t *t = f->t;
  double inv = 1.0 / TMPL_STEP_M;
  const double *H0 = t->H[f->d], *F0 = f->F;
  for (size_t k = f->k0; k < f->k1; k += f->step) {
    double g = (v * ((double)k * f->Ts - t0) - t->u0) * inv;
    int inside = g >= 0 && g < (double)(t->n_grid - 1);
    size_t i = inside ? (size_t)g : 0;
    double fr = inside ? g - (double)i : 0;
    double syp = 0, sy = 0, sp = 0, spp = 0, syy = 0, syq = 0, sq = 0, spq = 0, sqq = 0;
    for (size_t q = 0; q < f->nch; q++) {
      size_t c = f->chs[q];
      double pv = 0, qv = 0;
      if (inside) {
        const double *H = H0 + (size_t)f->sensor[c] * t->n_grid;
        pv = H[i] + fr * (H[i + 1] - H[i]);
        if (F0) {
          const double *F = F0 + (size_t)f->sensor[c] * t->n_grid;
          qv = F[i] + fr * (F[i + 1] - F[i]);
        }
      }
      double y = f->yl[c * f->n + k], u = f->unit[q];
      syp += y * pv;
      spp += pv * pv;
      syy += y * y;
      sy += u * y;
      sp += u * pv;
      if (F0) {
        syq += y * qv;
        spq += pv * qv;
        sqq += qv * qv;
        sq += u * qv;
      }
    }
    r[0] += syp - sy * sp;
    G[0] += spp - sp * sp;
    y2 += syy - sy * sy;
    if (F0) {
      r[1] += syq - sy * sq;
      G[1] += spq - sp * sq;
      G[2] += sqq - sq * sq;
    }
  }
  f->evals++;
  if (yy) *yy = y2;
  double c[2] = {G[0] > 0 ? r[0] / G[0] : 0, 0};
  double C = F0 ? tfit_solve(G, r, c) : G[0] > 0 ? r[0] * r[0] / G[0] : 0;
  if (coef) coef[0] = c[0], coef[1] = c[1];
  return C;
}

/* The first strain mode shape over the given channels, scaled to unit length. */
static void mode_unit(const sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nch,
                      double *u) {
  double n2 = 0;
  for (size_t q = 0; q < nch; q++) {
    u[q] = sp->mode_strain[(size_t)x->ch_sensor[chs[q]] * sp->n_modes];
    n2 += u[q] * u[q];
  }
  double nn = n2 > 0 ? sqrt(n2) : 1;
  for (size_t q = 0; q < nch; q++)
    u[q] /= nn;
}

static double tfit_nlopt(unsigned nx, const double *xx, double *grad, void *data) {
  (void)nx;
  (void)grad;
  return tfit_eval(data, xx[0], xx[1], NULL, NULL);
}

/* The share of the projected strain the fitted signature leaves unexplained, with
 * the sensors of the largest residual (TRIM_SHARE of them) left out: a local
 * degradation changes the strain at a sensor or two, and must not make a train
 * unrecognisable. */
static double tfit_trimmed_resid(const tfit_t *f, double v, double t0, const double coef[2], double *rs,
                                 double *ys) {
  const tmpl_t *t = f->t;
  double inv = 1.0 / TMPL_STEP_M;
  const double *H0 = t->H[f->d], *F0 = f->F;
  memset(rs, 0, f->nch * sizeof *rs);
  memset(ys, 0, f->nch * sizeof *ys);
  double pv[SW_LOCATE_MAX_SENSORS];
  for (size_t k = f->k0; k < f->k1; k += f->step) {
    double g = (v * ((double)k * f->Ts - t0) - t->u0) * inv;
    int inside = g >= 0 && g < (double)(t->n_grid - 1);
    size_t i = inside ? (size_t)g : 0;
    double fr = inside ? g - (double)i : 0, sy = 0, sp = 0;
    for (size_t q = 0; q < f->nch; q++) {
      size_t j = (size_t)f->sensor[f->chs[q]];
      const double *H = H0 + j * t->n_grid, *F = F0 ? F0 + j * t->n_grid : NULL;
      /* the fitted signature: λ p, or a p + b q */
      pv[q] = !inside ? 0
                      : coef[0] * (H[i] + fr * (H[i + 1] - H[i])) +
                            (F ? coef[1] * (F[i] + fr * (F[i + 1] - F[i])) : 0);
      sy += f->unit[q] * f->yl[f->chs[q] * f->n + k];
      sp += f->unit[q] * pv[q];
    }
    for (size_t q = 0; q < f->nch; q++) {
      double py = f->yl[f->chs[q] * f->n + k] - f->unit[q] * sy, pp = pv[q] - f->unit[q] * sp;
      double r = py - pp;
      rs[q] += r * r;
      ys[q] += py * py;
    }
  }
  /* leave out the worst sensors by their residual */
  size_t drop = (size_t)ceil(TRIM_SHARE * (double)f->nch);
  if (drop >= f->nch) drop = 0;
  for (size_t d = 0; d < drop; d++) {
    size_t w = 0;
    for (size_t q = 1; q < f->nch; q++)
      if (rs[q] > rs[w]) w = q;
    rs[w] = -1; /* marked */
  }
  double R = 0, Y = 0;
  for (size_t q = 0; q < f->nch; q++)
    if (rs[q] >= 0) R += rs[q], Y += ys[q];
  return Y > 0 ? R / Y : INFINITY;
}

/* The direction from the onset of the passage at sample ka: while the first axle is
 * near its entry bearing the strain at a section grows with its distance from the
 * far bearing, so the sensors on the entry side rise first. 0 up, 1 down; -1 when it
 * cannot be told (sensors only mid-span: both directions are tried). */
static int onset_direction(const sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh,
                           size_t n, size_t ka) {
  const double Ts = 1.0 / x->rate_hz, L = sp->span_m;
  int dir_only = -1;
  size_t kend = ka + (size_t)(ONSET_S / Ts) < n ? ka + (size_t)(ONSET_S / Ts) : n;
  double e1 = 0, e3 = 0;
  size_t n1 = 0, n3 = 0;
  for (size_t q = 0; q < nh; q++) {
    double xs = sp->sensors[x->ch_sensor[chs[q]]]->x_m, acc = 0;
    for (size_t k = ka; k < kend; k++)
      acc += x->yl[chs[q] * n + k];
    if (xs < L / 3) e1 += acc, n1++;
    if (xs > 2 * L / 3) e3 += acc, n3++;
  }
  if (n1 >= 2 && n3 >= 2) {
    e1 /= (double)n1;
    e3 /= (double)n3;
    if (e1 > 1.5 * e3 && e1 > 0) dir_only = 0;
    if (e3 > 1.5 * e1 && e3 > 0) dir_only = 1;
  }
  return dir_only;
}

/* A candidate of the coarse signature search: pattern, direction (0 up, 1 down),
 * speed, entry time and the fit's objective. */
typedef struct tcand {
  size_t p;
  int d;
  double v, t0, C;
} tcand_t;

/* The coarse grid of one pattern p and direction d (the fit fd) around the speed v0
 * from the passage's duration and the onset time ta, kept in best[0] (the best) and
 * best[1] (the best of another pattern or direction). A quick look first (the speed
 * from the duration, five entry times): a pattern far below the second best so far
 * is not searched further. */
static void coarse_pattern_scan(tfit_t *fd, size_t p, int d, double v0, double ta, tcand_t best[2]) {
  double quick = 0;
  for (int it = -4; it <= 8; it += 3)
    quick = fmax(quick, tfit_eval(fd, v0, ta + 0.02 * it, NULL, NULL));
  if (best[1].C > 0 && quick < QUICK_REJECT * best[1].C) return;
  for (int iv = -5; iv <= 5; iv++) { /* v0 from the duration is within a few % */
    double v = v0 * (1 + 0.02 * iv);
    for (int it = -5; it <= 10; it++) {
      double t0 = ta + 0.02 * it;
      double C = tfit_eval(fd, v, t0, NULL, NULL);
      tcand_t c = {p, d, v, t0, C};
      if (C > best[0].C) {
        if (best[0].p != p || best[0].d != d) best[1] = best[0];
        best[0] = c;
      } else if (C > best[1].C && (best[0].p != p || best[0].d != d)) {
        best[1] = c;
      }
    }
  }
}

/* The variance of the quiet record before the passage at sample ka (low-passed, per
 * channel about its mean, averaged over the nh channels); 0 if too short. */
static double quiet_variance(const sw_extractor_t *x, const size_t *chs, size_t nh, size_t n, size_t ka) {
  const double Ts = 1.0 / x->rate_hz;
  size_t qe = ka > (size_t)(1.0 / Ts) ? ka - (size_t)(1.0 / Ts) : 0;
  size_t qb = ka > (size_t)(LP_BEFORE_S / Ts) ? ka - (size_t)(LP_BEFORE_S / Ts) : 0;
  /* the low-passed window starts LP_BEFORE_S before the passage; skip the
   * filter's start-up there */
  qb += (qe - qb) / 4;
  double var = 0;
  if (qe > qb + 10) {
    for (size_t q = 0; q < nh; q++) {
      const double *y = x->yl + chs[q] * n;
      double m1 = 0, m2 = 0;
      for (size_t k = qb; k < qe; k++)
        m1 += y[k];
      m1 /= (double)(qe - qb);
      for (size_t k = qb; k < qe; k++)
        m2 += (y[k] - m1) * (y[k] - m1);
      var += m2 / (double)(qe - qb) / (double)nh;
    }
  }
  return var;
}

/* The candidate b refined by NLopt (BOBYQA, speed within ±4 %, entry time within
 * ±0.05 s) with all sensors (the fit fd), judged over every sample, and kept in res
 * if it leaves less of the strain unexplained than what res holds; ka: the
 * passage's start (for the noise floor). */
static void refine_candidate(const sw_extractor_t *x, tfit_t *fd, const tcand_t *b, size_t ka,
                             tresult_t *res) {
  size_t nh = fd->nch;
  double xx[2] = {b->v, b->t0};
  double lb[2] = {b->v * 0.96, b->t0 - 0.05}, ub[2] = {b->v * 1.04, b->t0 + 0.05};
  nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, 2);
  double val = 0;
  if (opt) {
    nlopt_set_max_objective(opt, tfit_nlopt, fd);
    nlopt_set_lower_bounds(opt, lb);
    nlopt_set_upper_bounds(opt, ub);
    nlopt_set_xtol_rel(opt, FIT_XTOL);
    nlopt_set_maxeval(opt, FIT_MAXEVAL);
    double dx[2] = {b->v * 0.005, 0.005};
    nlopt_set_initial_step(opt, dx);
    if (nlopt_optimize(opt, xx, &val) < 0) xx[0] = b->v, xx[1] = b->t0;
    nlopt_destroy(opt);
  }
  double coef[2], yy;
  fd->step = 1;
  double C = tfit_eval(fd, xx[0], xx[1], coef, &yy);
  /* noise floor: the quiet record's variance (low-passed, first mode removed,
   * nh − 1 degrees of freedom per instant) over the samples fitted */
  double var = quiet_variance(x, fd->chs, nh, fd->n, ka);
  double floor_share = yy > 0 ? var * (double)(nh > 1 ? nh - 1 : 1) * (double)(fd->k1 - fd->k0) / yy : 0;
  double full = yy > 0 ? 1 - C / yy : INFINITY;
  double rs[SW_LOCATE_MAX_SENSORS], ys[SW_LOCATE_MAX_SENSORS];
  double resid = nh <= SW_LOCATE_MAX_SENSORS ? tfit_trimmed_resid(fd, xx[0], xx[1], coef, rs, ys) : full;
  if (full < res->full) {
    res->full = full;
    res->found = 1;
    res->pattern = b->p;
    res->dir = b->d == 0 ? 1 : -1;
    res->v = xx[0];
    res->t0 = xx[1];
    /* the loads' factor: the frozen signature is the same train's, of the same loads */
    res->lambda = coef[0] + coef[1];
    res->frozen_share = coef[0] + coef[1] != 0 ? coef[1] / (coef[0] + coef[1]) : 0;
    res->resid = resid;
    res->floor = floor_share;
  }
}

#define TEMPLATE_HOPELESS 0.6
/* Fits every known train's signature to the low-passed strain: a coarse grid in
 * speed (from the passage's duration) and entry time (from its onset) on a few
 * sensors at a low rate, then NLopt (BOBYQA) on the best two with all sensors. */
void feat_template_search(sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh,
                          size_t n, size_t ka, size_t kb, tresult_t *res) {
  const double Ts = 1.0 / x->rate_hz, L = sp->span_m;
  memset(res, 0, sizeof *res);
  res->resid = INFINITY;
  res->full = INFINITY;
  size_t k0 = ka > (size_t)(0.3 / Ts) ? ka - (size_t)(0.3 / Ts) : 0;
  size_t k1 = kb + (size_t)(0.3 / Ts) < n ? kb + (size_t)(0.3 / Ts) : n;
  size_t sub[COARSE_SENSORS], nsub = nh < COARSE_SENSORS ? nh : COARSE_SENSORS;
  for (size_t q = 0; q < nsub; q++)
    sub[q] = chs[nsub > 1 ? q * (nh - 1) / (nsub - 1) : 0];
  double Tf = (double)(kb - ka) * Ts, ta = (double)ka * Ts;
  double usub[COARSE_SENSORS], *uall = x->tmp; /* tmp is free here */
  mode_unit(x, sp, sub, nsub, usub);
  mode_unit(x, sp, chs, nh, uall);
  double a0 = sp->overhang_start_m + sp->overhang_end_m;
  size_t coarse_step = (size_t)(x->rate_hz / COARSE_RATE_HZ) > 0 ? (size_t)(x->rate_hz / COARSE_RATE_HZ) : 1;
  int dir_only = onset_direction(x, sp, chs, nh, n, ka);
  tcand_t best[2] = {{0, 0, 0, 0, -1}, {0, 0, 0, 0, -1}};
  for (size_t p = 0; p < x->n_pat; p++) {
    const tmpl_t *t = &x->tm[(sp->number - 1) * x->n_pat + p];
    if (!t->H[0]) continue;
    double v0 = (L + a0 + x->pat[p].axle_m[x->pat[p].n - 1]) / Tf;
    if (v0 < 0.8 * x->opt.speed_min_mps || v0 > 1.25 * x->opt.speed_max_mps) continue;
    for (int d = 0; d < 2; d++) {
      if (dir_only >= 0 && d != dir_only) continue;
      tfit_t fd = {t, d, sub, nsub, x->ch_sensor, x->yl, usub, n, k0, k1, coarse_step, Ts, 0, NULL};
      coarse_pattern_scan(&fd, p, d, v0, ta, best);
    }
  }
  for (int b = 0; b < 2; b++) {
    if (best[b].C <= 0) continue;
    const tmpl_t *t = &x->tm[(sp->number - 1) * x->n_pat + best[b].p];
    /* a candidate whose coarse fit leaves most of the strain unexplained (a train in
     * no library) is not refined: refining takes a known train from about a third
     * unexplained to a few per cent, never from over TEMPLATE_HOPELESS */
    double yy = 0;
    tfit_t fc = {t, best[b].d, sub, nsub, x->ch_sensor, x->yl, usub, n, k0, k1, coarse_step, Ts, 0, NULL};
    tfit_eval(&fc, best[b].v, best[b].t0, NULL, &yy);
    if (yy > 0 && 1 - best[b].C / yy > TEMPLATE_HOPELESS) continue;
    size_t fine = (size_t)(x->rate_hz / FINE_RATE_HZ) > 0 ? (size_t)(x->rate_hz / FINE_RATE_HZ) : 1;
    /* refined as a mix of the free and the frozen girder's signatures: the coarse
     * search finds a frozen girder's train by its timing */
    tfit_t fd = {t, best[b].d, chs, nh,   x->ch_sensor, x->yl, uall,
                 n, k0,        k1,  fine, Ts,           0,     frozen_template(x, sp, best[b].p, best[b].d)};
    refine_candidate(x, &fd, &best[b], ka, res);
  }
}
