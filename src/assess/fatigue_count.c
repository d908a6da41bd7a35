/* Fatigue counting at ingest (issue 20): each configured detail of a passage's span
 * gets its stress history from the strain of the passage, and the rainflow cycles of
 * that history go into the detail's log-binned range histogram (sw_fatigue_counts_t,
 * sw_io.h), which the archive stores and sums. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assess-private.h"
#include "sw_assess.h"

/* The strain-to-stress paths in words, stored in the archive in English; the report
 * reads them back in its language by sw_fatigue_path_translate. */
#define PATH_GAUGE SW_N_("gauge %s, E %.4g GPa")
#define PATH_BEARING SW_N_("plane sections: x %.2f m is at or beyond a bearing, no bending moment")
#define PATH_NO_GAUGE SW_N_("not counted: no usable gauge of the span away from the neutral axis")
#define PATH_PLANE SW_N_("plane sections: %.96s; neutral axis %.4g m, detail %.4g m, E %.4g GPa")
#define PATH_PLANE_HEAD "plane sections: "
#define PATH_PLANE_TAIL "; neutral axis %lf m, detail %lf m, E %lf GPa%n"

/* Gauges whose height is within this share of the section's height from the neutral
 * axis carry too little bending to give the curvature. */
#define LEVER_MIN_SHARE 0.1
/* Gauges within this distance along the span are one section (their curvatures
 * averaged). */
#define SECTION_TOL_M 0.25

sw_status_t fatigue_ws_init(sw_ctx_t *ctx, fatigue_ws_t *ws, size_t max_samples, size_t max_ch) {
  memset(ws, 0, sizeof *ws);
  ws->coef = sw_calloc(ctx, max_ch, sizeof *ws->coef);
  ws->sig = sw_calloc(ctx, max_samples, sizeof *ws->sig);
  ws->tp = sw_calloc(ctx, max_samples, sizeof *ws->tp);
  ws->work = sw_calloc(ctx, max_samples, sizeof *ws->work);
  ws->cyc = sw_calloc(ctx, max_samples, sizeof *ws->cyc);
  if (!ws->coef || !ws->sig || !ws->tp || !ws->work || !ws->cyc) {
    fatigue_ws_free(ws);
    return SW_ENOMEM;
  }
  ws->cap = max_samples;
  return SW_OK;
}

void fatigue_ws_free(fatigue_ws_t *ws) {
  free(ws->coef);
  free(ws->sig);
  free(ws->tp);
  free(ws->work);
  free(ws->cyc);
  memset(ws, 0, sizeof *ws);
}

/* The usable channel (of in->chs) of the span sensor named id, or SIZE_MAX. */
static size_t channel_of(const sw_span_model_t *sp, const fatigue_input_t *in, const char *id) {
  for (size_t q = 0; q < in->nh; q++)
    if (strcmp(sp->sensors[in->ch_sensor[in->chs[q]]]->id, id) == 0) return in->chs[q];
  return SIZE_MAX;
}

/* A gauge on the detail: its stress is E times its strain. */
static void gauge_path(const sw_span_model_t *sp, const fatigue_input_t *in, const sw_cfg_fatigue_detail_t *d,
                       const sw_passage_features_t *f, double *sig, sw_fatigue_counts_t *c) {
  size_t ch = channel_of(sp, in, d->gauge);
  if (ch == SIZE_MAX) {
    const char *why = "not in the record";
    for (size_t s = 0; s < f->n_sensors; s++)
      if (strcmp(f->sensor[s].id, d->gauge) == 0 && f->sensor[s].faulty) why = f->sensor[s].fault;
    snprintf(c->path, sizeof c->path, "not counted: gauge %s %s", d->gauge, why);
    return;
  }
  double k = d->E_Pa * 1e-12; /* µε to MPa */
  const double *y = in->y + ch * in->n;
  for (size_t i = 0; i < in->n; i++)
    sig[i] = k * y[i];
  snprintf(c->path, sizeof c->path, PATH_GAUGE, d->gauge, d->E_Pa * 1e-9);
  c->counted = true;
}

/* Channel c's lever (z_na − z of its gauge), 0 when the gauge is too near the neutral
 * axis to give the curvature. */
static double lever_of(const sw_span_model_t *sp, const fatigue_input_t *in, size_t c) {
  double lever = sp->healthy.z_na_m - sp->sensors[in->ch_sensor[c]]->fibre_z_m;
  return fabs(lever) < LEVER_MIN_SHARE * sp->healthy.height_m ? 0 : lever;
}

/* The sections of usable gauges nearest x on either side (each the gauges within
 * SECTION_TOL_M of the nearest one; x within the tolerance of a gauge: that section
 * alone), their curvature coefficients in coef (per channel, so that Σ coef_c ε_c is
 * the curvature at x: the two sections' mean curvatures interpolated linearly, a
 * bearing's zero where one side has none). Returns how many channels have a
 * coefficient and names them in names. */
static size_t plane_coefs(const sw_span_model_t *sp, const fatigue_input_t *in, double x, double *coef,
                          char *names, size_t names_len) {
  double xl = -INFINITY, xr = INFINITY;
  for (size_t q = 0; q < in->nh; q++) {
    double xs = sp->sensors[in->ch_sensor[in->chs[q]]]->x_m;
    if (lever_of(sp, in, in->chs[q]) == 0) continue;
    if (xs <= x && xs > xl) xl = xs;
    if (xs >= x && xs < xr) xr = xs;
  }
  if (!isfinite(xl) && !isfinite(xr)) return 0;
  if (x - xl <= SECTION_TOL_M || xr - x <= SECTION_TOL_M) xl = xr = x - xl <= xr - x ? xl : xr;
  /* a missing side: the bearing, where a simply supported span has no moment */
  double bl = isfinite(xl) ? xl : 0, br = isfinite(xr) ? xr : sp->span_m;
  double wr = xl == xr ? 0 : (x - bl) / (br - bl), wl = 1 - wr;
  /* side of each channel: 1 left, 2 right, 0 neither */
  size_t nl = 0, nr = 0, used = 0, len = 0;
  for (int pass = 0; pass < 2; pass++)
    for (size_t q = 0; q < in->nh; q++) {
      size_t c = in->chs[q];
      double lever = lever_of(sp, in, c), xs = sp->sensors[in->ch_sensor[c]]->x_m;
      bool left = lever != 0 && isfinite(xl) && fabs(xs - xl) <= SECTION_TOL_M;
      bool right = lever != 0 && isfinite(xr) && xl != xr && fabs(xs - xr) <= SECTION_TOL_M;
      if (pass == 0) {
        nl += left;
        nr += right;
        continue;
      }
      /* ε = κ (z_na − z): a gauge's curvature is its strain over its lever */
      coef[c] = ((left ? wl / (double)nl : 0) + (right ? wr / (double)nr : 0)) / (lever != 0 ? lever : 1);
      if (!left && !right) continue;
      used++;
      if (len + 40 < names_len)
        len += (size_t)snprintf(names + len, names_len - len, "%s%s (x %.2f m)", len ? ", " : "",
                                sp->sensors[in->ch_sensor[c]]->id, sw_span_local_x(sp, xs));
    }
  if (!used) names[0] = '\0';
  return used;
}

/* A detail without a gauge: plane sections through the span's strain distribution
 * at (x_m, z_m). */
static void plane_path(const sw_span_model_t *sp, const fatigue_input_t *in, const sw_cfg_fatigue_detail_t *d,
                       double *coef, double *sig, sw_fatigue_counts_t *c) {
  double x = sw_span_local_x(sp, d->x_m), na = sp->healthy.z_na_m;
  memset(sig, 0, in->n * sizeof *sig);
  if (x <= 0 || x >= sp->span_m) {
    snprintf(c->path, sizeof c->path, PATH_BEARING, d->x_m);
    c->counted = true;
    return;
  }
  char names[128] = "";
  if (!plane_coefs(sp, in, x, coef, names, sizeof names)) {
    snprintf(c->path, sizeof c->path, "%s", PATH_NO_GAUGE);
    return;
  }
  double k = d->E_Pa * 1e-12 * (na - d->z_m); /* curvature (µε/m) to MPa at z_m */
  for (size_t q = 0; q < in->nh; q++) {
    size_t ch = in->chs[q];
    if (coef[ch] == 0) continue;
    const double *y = in->y + ch * in->n;
    double a = k * coef[ch];
    for (size_t i = 0; i < in->n; i++)
      sig[i] += a * y[i];
  }
  snprintf(c->path, sizeof c->path, PATH_PLANE, names, na, d->z_m, d->E_Pa * 1e-9);
  c->counted = true;
}

sw_status_t fatigue_count(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_span_model_t *sp,
                          const fatigue_input_t *in, fatigue_ws_t *ws, sw_passage_features_t *f) {
  const sw_cfg_fatigue_t *fc = &cfg->fatigue;
  size_t nd = 0;
  for (unsigned k = 0; k < fc->details_count; k++)
    nd += fc->details[k].span == sp->number;
  sw_status_t st = sw_features_alloc_fatigue(ctx, f, nd);
  if (st != SW_OK || !nd) return st;
  if (in->n > ws->cap)
    return sw_fail(ctx, SW_ESOFTWARE, "fatigue counting: %zu samples, room for %zu", in->n, ws->cap);
  size_t j = 0;
  for (unsigned k = 0; k < fc->details_count; k++) {
    const sw_cfg_fatigue_detail_t *d = &fc->details[k];
    if (d->span != sp->number) continue;
    sw_fatigue_counts_t *c = &f->fatigue[j++];
    snprintf(c->detail, sizeof c->detail, "%s", d->name);
    if (d->gauge)
      gauge_path(sp, in, d, f, ws->sig, c);
    else
      plane_path(sp, in, d, ws->coef, ws->sig, c);
    if (!c->counted) continue;
    /* the hysteresis gate: reversals within the history's own noise are not cycles */
    double gate = fc->gate_noise * assess_noise_sigma(ws->sig, in->n, ws->work);
    size_t m = sw_turning_points(ws->sig, in->n, gate, ws->tp);
    size_t ncyc = sw_rainflow(ws->tp, m, ws->work, ws->cyc);
    for (size_t i = 0; i < ncyc; i++)
      sw_fatigue_counts_add_cycle(c, ws->cyc[i].range, ws->cyc[i].count);
  }
  return SW_OK;
}

void sw_fatigue_path_translate(const char *path, const sw_tr_t *tr, char *buf, size_t n) {
  double a, b, c;
  int end = 0;
  char id[SW_ID_MAX];
  size_t nh = strlen(PATH_PLANE_HEAD);
  const char *semi = strstr(path, "; neutral axis ");
  if (!tr) {
    snprintf(buf, n, "%s", path);
  } else if (strcmp(path, PATH_NO_GAUGE) == 0) {
    snprintf(buf, n, "%s", sw_tr(tr, PATH_NO_GAUGE));
  } else if (sscanf(path, "plane sections: x %lf m is at or beyond a bearing, no bending moment%n", &a,
                    &end) == 1 &&
             path[end] == '\0') {
    snprintf(buf, n, sw_tr(tr, PATH_BEARING), a);
  } else if (strncmp(path, PATH_PLANE_HEAD, nh) == 0 && semi &&
             sscanf(semi, PATH_PLANE_TAIL, &a, &b, &c, &end) == 3 && semi[end] == '\0') {
    char names[128];
    snprintf(names, sizeof names, "%.*s", (int)(semi - path - (ptrdiff_t)nh), path + nh);
    snprintf(buf, n, sw_tr(tr, PATH_PLANE), names, a, b, c);
  } else if (sscanf(path, "gauge %63[^,], E %lf GPa%n", id, &a, &end) == 2 && path[end] == '\0') {
    snprintf(buf, n, sw_tr(tr, PATH_GAUGE), id, a);
  } else {
    snprintf(buf, n, "%s", path); /* a path of an older version, or not counted: as stored */
  }
}
