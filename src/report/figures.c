/* The report's figures from the program's data: each function gathers what its
 * chart shows from records, features, the assessment and the calibration, and hands
 * it to the plot or render module. */
#include <jansson.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sw_report.h"
#include "sw_signal.h"

/* points of the deflection curve along the span */
#define DEFL_POINTS 121
/* sine-series terms of the deflection fit (paper: r = 8) */
#define DEFL_TERMS 8
/* a code limit more than this many times the largest value is named, not drawn: a
 * line that far up flattens the data to the axis */
#define LIMIT_OFF_SCALE 5.0

static int channel_of(const sw_record_t *r, const char *id) {
  for (size_t c = 0; c < r->n_channels; c++)
    if (strcmp(r->channel[c], id) == 0) return (int)c;
  return -1;
}

/* Channel c of r with the median of its first second removed, into y (n_samples). */
static void channel_zeroed(const sw_record_t *r, size_t c, double *y, double *work) {
  size_t n = r->n_samples, m = (size_t)fmin((double)n, r->rate_hz);
  for (size_t k = 0; k < m; k++)
    work[k] = r->ue[k * r->n_channels + c];
  double off = m ? sw_median_sort(work, m) : 0;
  for (size_t k = 0; k < n; k++)
    y[k] = r->ue[k * r->n_channels + c] - off;
}

sw_status_t sw_fig_history(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp, const sw_record_t *r,
                           const sw_passage_features_t *f, const char *sensor, sw_chart_t **out) {
  *out = NULL;
  int c = channel_of(r, sensor), j = sw_span_sensor_index(sp, sensor);
  if (c < 0 || j < 0)
    return sw_fail(ctx, SW_EDATA, "figure: record %s has no sensor %s on span %u", r->passage, sensor,
                   sp->number);
  size_t n = r->n_samples;
  double *t = sw_calloc(ctx, 3 * n + SW_MAX_AXLES, sizeof *t);
  if (!t) return SW_ENOMEM;
  double *y = t + n, *work = t + 2 * n, *axle_t = t + 3 * n;
  for (size_t k = 0; k < n; k++)
    t[k] = (double)k / r->rate_hz;
  channel_zeroed(r, (size_t)c, y, work);
  /* an axle passes the sensor when it has travelled the sensor's distance from the
   * entry bearing */
  double x = sp->sensors[j]->x_m, u = f->direction >= 0 ? x : sp->span_m - x;
  size_t na = 0;
  if (isfinite(f->speed_mps) && f->speed_mps > 0)
    for (unsigned a = 0; a < f->n_axles && na < SW_MAX_AXLES; a++)
      axle_t[na++] = f->t_enter_s + (u + f->axle_m[a]) / f->speed_mps;
  char title[384];
  snprintf(title, sizeof title, sw_tr(tr, "Strain at %s, span %u — %s at %.1f m/s"), sensor, sp->number,
           f->train[0] ? f->train : sw_tr(tr, "unidentified train"), f->speed_mps);
  char label[128];
  snprintf(label, sizeof label, "%s (x = %.2f m)", sensor, x);
  double free0 = f->t_leave_s, free1 = fmin((double)(n - 1) / r->rate_hz, f->t_leave_s + 4.0);
  sw_plot_history_t d = {title, label, t, y, n, f->t_enter_s, f->t_leave_s, free0, free1, axle_t, na, tr};
  sw_status_t st = sw_plot_history_create(ctx, &d, out);
  free(t);
  return st;
}

sw_status_t sw_fig_spectrum(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_record_t *r,
                            const sw_passage_features_t *f, const sw_feature_options_t *o, const char *sensor,
                            sw_chart_t **out) {
  *out = NULL;
  int c = channel_of(r, sensor);
  if (c < 0) return sw_fail(ctx, SW_EDATA, "figure: record %s has no sensor %s", r->passage, sensor);
  size_t n = r->n_samples;
  size_t k0 = (size_t)ceil((f->t_leave_s + o->free_skip_s) * r->rate_hz),
         m = (size_t)(o->free_s * r->rate_hz);
  if (!isfinite(f->t_leave_s) || k0 >= n || m < 16)
    return sw_fail(ctx, SW_EDATA, "figure: passage %s has no free vibration in its record", f->passage);
  if (k0 + m > n) m = n - k0;
  double *y = sw_calloc(ctx, 2 * n, sizeof *y);
  sw_fft_t *fft = NULL;
  sw_status_t st = y ? sw_fft_create(ctx, sw_fft_good_size(8 * m), &fft) : SW_ENOMEM;
  double *amp = NULL, *fr = NULL, *ts = NULL;
  if (st == SW_OK) {
    channel_zeroed(r, (size_t)c, y, y + n);
    double *seg = y + k0, mean = 0;
    for (size_t k = 0; k < m; k++)
      mean += seg[k] / (double)m;
    for (size_t k = 0; k < m; k++)
      seg[k] -= mean;
    size_t nb = sw_fft_bins(fft);
    amp = sw_calloc(ctx, nb, sizeof *amp);
    fr = sw_calloc(ctx, nb, sizeof *fr);
    ts = sw_calloc(ctx, m, sizeof *ts);
    st = amp && fr && ts ? sw_fft_amplitude(ctx, fft, seg, m, SW_WINDOW_HANN, amp) : SW_ENOMEM;
    double df = sw_fft_resolution_hz(fft, r->rate_hz);
    /* the bins up to 4 f1 (or 40 Hz): the band where the first modes are */
    size_t shown = nb;
    double f_top = isfinite(f->f1_hz) ? fmax(4 * f->f1_hz, 20) : 40;
    while (shown > 2 && (double)(shown - 1) * df > f_top)
      shown--;
    for (size_t b = 0; b < shown; b++)
      fr[b] = (double)b * df;
    for (size_t k = 0; k < m; k++)
      ts[k] = (double)(k0 + k) / r->rate_hz;
    char title[384];
    snprintf(title, sizeof title, sw_tr(tr, "Free vibration at %s — f<sub>1</sub> = %.3f Hz%s"), sensor,
             f->f1_hz, f->free_weak ? sw_tr(tr, " (weak)") : "");
    double z = f->damping_ratio;
    sw_plot_spectrum_t d = {title,
                            ts,
                            seg,
                            m,
                            fr,
                            amp,
                            shown,
                            f->f1_hz,
                            isfinite(z) ? f->f1_hz * (1 - z) : NAN,
                            isfinite(z) ? f->f1_hz * (1 + z) : NAN,
                            z,
                            false,
                            tr};
    if (st == SW_OK) st = sw_plot_spectrum_create(ctx, &d, out);
  }
  sw_fft_destroy(fft);
  free(y);
  free(amp);
  free(fr);
  free(ts);
  return st;
}

sw_status_t sw_fig_deflection(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp,
                              const sw_passage_features_t *f, double limit_m, const char *limit_label,
                              sw_chart_t **out) {
  *out = NULL;
  size_t ns = f->n_sensors;
  double *buf = sw_calloc(ctx, 5 * (ns + 1) + 2 * DEFL_POINTS, sizeof *buf);
  if (!buf) return SW_ENOMEM;
  double *x = buf, *z = x + ns + 1, *g = z + ns + 1, *e = g + ns + 1, *sx = e + ns + 1;
  double *px = sx + ns + 1, *py = px + DEFL_POINTS;
  sw_deflection_t best;
  double best_mid = -INFINITY;
  size_t best_k = 0, n_used = 0;
  for (size_t k = 0; k < f->n_ref; k++) {
    size_t n = sw_profile_gauges(sp, f, k, x, z, g, e);
    unsigned terms = n / 2 < DEFL_TERMS ? (unsigned)(n / 2) : DEFL_TERMS;
    sw_deflection_t d;
    sw_ctx_t dctx;
    sw_ctx_init(&dctx);
    if (terms < 1 || sw_deflection_fit(&dctx, x, z, g, e, n, sp->span_m, terms, true, &d) != SW_OK) continue;
    double w = sw_deflection_eval(&d, 0.5 * sp->span_m);
    if (w > best_mid) best_mid = w, best = d, best_k = k, n_used = n;
  }
  sw_status_t st = SW_OK;
  if (!isfinite(best_mid))
    st = sw_fail(ctx, SW_EDATA, "figure: passage %s has too few sensors with strain for a deflection",
                 f->passage);
  if (st == SW_OK) {
    for (size_t i = 0; i < DEFL_POINTS; i++) {
      px[i] = sp->span_m * (double)i / (DEFL_POINTS - 1);
      py[i] = 1e3 * sw_deflection_eval(&best, px[i]);
    }
    for (size_t j = 0; j < sp->n_sensors; j++)
      sx[j] = sp->sensors[j]->x_m;
    char title[480];
    int len =
        snprintf(title, sizeof title,
                 sw_tr(tr, "Deflection from strain, span %u — first axle %.1f spans past the entry (%zu "
                           "sensors)"),
                 sp->number, f->ref_pos[best_k], n_used);
    /* a limit far above the curve would flatten it: named in the title instead */
    double lim_mm = isfinite(limit_m) ? 1e3 * limit_m : NAN;
    if (isfinite(lim_mm) && lim_mm > LIMIT_OFF_SCALE * 1e3 * best_mid && len > 0 &&
        (size_t)len < sizeof title) {
      snprintf(title + len, sizeof title - (size_t)len, sw_tr(tr, "\nlimit %.1f mm (%s): %.1f %% of it used"),
               lim_mm, limit_label ? limit_label : "", 100 * 1e3 * best_mid / lim_mm);
      lim_mm = NAN;
    }
    sw_plot_deflection_t d = {title, sp->span_m,    px,     py,          DEFL_POINTS, NULL, NULL, 0,
                              sx,    sp->n_sensors, lim_mm, limit_label, tr};
    st = sw_plot_deflection_create(ctx, &d, out);
  }
  free(buf);
  return st;
}

/* The median over passages of sensor id's peak strain (faulty and non-finite values
 * left out). */
static double median_peak(const sw_passage_features_t *const *p, size_t n, const char *id, double *work) {
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    for (size_t j = 0; j < p[i]->n_sensors; j++)
      if (strcmp(p[i]->sensor[j].id, id) == 0) {
        double v = p[i]->sensor[j].peak_ue;
        if (!p[i]->sensor[j].faulty && isfinite(v)) work[k++] = v;
        break;
      }
  }
  return k ? sw_median_sort(work, k) : NAN;
}

sw_status_t sw_fig_envelope(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp,
                            const sw_passage_features_t *const *base, size_t nb,
                            const sw_passage_features_t *const *cur, size_t nc, const char *base_label,
                            const char *cur_label, sw_chart_t **out) {
  *out = NULL;
  size_t ns = sp->n_sensors;
  double *buf = sw_calloc(ctx, 3 * ns + nb + nc + 1, sizeof *buf);
  if (!buf) return SW_ENOMEM;
  double *x = buf, *b = x + ns, *c = b + ns, *work = c + ns;
  for (size_t j = 0; j < ns; j++) {
    x[j] = sp->sensors[j]->x_m;
    b[j] = median_peak(base, nb, sp->sensors[j]->id, work);
    c[j] = median_peak(cur, nc, sp->sensors[j]->id, work);
  }
  char title[256];
  snprintf(title, sizeof title, sw_tr(tr, "Peak strain along span %u (median over the passages)"),
           sp->number);
  sw_plot_envelope_t d = {title, sp->span_m, x, b, c, ns, base_label, cur_label, tr};
  sw_status_t st = sw_plot_envelope_create(ctx, &d, out);
  free(buf);
  return st;
}

sw_status_t sw_fig_degradation(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp,
                               const sw_span_assessment_t *a, double threshold, sw_chart_t **out) {
  *out = NULL;
  const sw_location_t *loc = &a->location;
  size_t n = loc->n_sensors;
  if (!a->located || n == 0)
    return sw_fail(ctx, SW_EDATA, "figure: span %u: degradation was not located (too few matched passages)",
                   sp->number);
  double *buf = sw_calloc(ctx, 4 * n, sizeof *buf);
  unsigned char *flag = sw_calloc(ctx, n, 1);
  const char **ids = sw_calloc(ctx, n, sizeof *ids);
  sw_status_t st = buf && flag && ids ? SW_OK : SW_ENOMEM;
  if (st == SW_OK) {
    double *x = buf, *score = x + n, *al = score + n, *ci = al + n;
    for (size_t j = 0; j < n; j++) {
      int m = sw_span_sensor_index(sp, loc->sensor[j].id);
      x[j] = m >= 0 ? sp->sensors[m]->x_m : NAN;
      score[j] = loc->sensor[j].z;
      flag[j] = loc->sensor[j].flagged;
      ids[j] = loc->sensor[j].id;
      al[j] = ci[j] = NAN;
    }
    for (size_t i = 0; i < a->n_findings; i++) {
      const sw_damage_finding_t *d = &a->finding[i];
      al[d->sensor] = d->alpha_pct;
      ci[d->sensor] = 0.5 * (d->alpha_hi_pct - d->alpha_lo_pct);
    }
    char title[256];
    snprintf(title, sizeof title, sw_tr(tr, "Degradation location, span %u%s"), sp->number,
             loc->by_area ? sw_tr(tr, " (strain areas)") : "");
    sw_plot_degradation_t d = {title,     sp->span_m, x,  score, n, ids, sw_tr(tr, "z-score of Δε"),
                               threshold, flag,       al, ci,    tr};
    st = sw_plot_degradation_create(ctx, &d, out);
  }
  free(buf);
  free(flag);
  free(ids);
  return st;
}

/* fig-6 shows β where its standard uncertainty is below this (percentage points) */
#define FIG_BETA_MAX_SIGMA 50.0

sw_status_t sw_fig_modes(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp,
                         const sw_span_assessment_t *a, const char *base_label, const char *cur_label,
                         sw_chart_t **out) {
  *out = NULL;
  const sw_strain_mode_t *m = &a->mode;
  if (!m->fitted)
    return sw_fail(ctx, SW_EDATA, "figure: span %u: no strain mode shape (%s)", sp->number, m->why);
  size_t ns = m->n_sensors;
  double *buf = sw_calloc(ctx, 9 * ns + 1, sizeof *buf);
  if (!buf) return SW_ENOMEM;
  double *x = buf, *b = x + ns, *c = b + ns, *bl = c + ns, *bh = bl + ns, *cl = bh + ns, *ch = cl + ns;
  double *beta = ch + ns, *bs = beta + ns;
  /* the shapes with their 95 % intervals; β with its σ at every sensor */
  for (size_t j = 0; j < ns; j++) {
    const sw_strain_mode_sensor_t *e = &m->sensor[j];
    x[j] = e->x_m;
    b[j] = e->phi_base, c[j] = e->phi_period;
    bl[j] = b[j] - 1.96 * e->phi_base_sigma, bh[j] = b[j] + 1.96 * e->phi_base_sigma;
    cl[j] = c[j] - 1.96 * e->phi_period_sigma, ch[j] = c[j] + 1.96 * e->phi_period_sigma;
    /* near the bearings the shape is near zero and β says nothing: left out */
    bool shown = e->beta_sigma_pct < FIG_BETA_MAX_SIGMA;
    beta[j] = shown ? e->beta_pct : NAN, bs[j] = shown ? e->beta_sigma_pct : NAN;
  }
  char title[400];
  snprintf(title, sizeof title,
           sw_tr(tr, "First strain mode, span %u: joint fits of %zu baseline and %zu period passages "
                     "(normalised at %s)"),
           sp->number, m->n_base, m->n_period, m->reference);
  sw_plot_modes_t d = {title,     sp->span_m, x,  b,  c,  ns, beta,        base_label,
                       cur_label, bl,         bh, cl, ch, bs, m->z_family, tr};
  sw_status_t st = sw_plot_modes_create(ctx, &d, out);
  free(buf);
  return st;
}

sw_status_t sw_fig_calibration(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_calibration_t *cal,
                               const sw_span_assessment_t *a, size_t i, sw_chart_t **out) {
  *out = NULL;
  if (!cal || i >= a->n_findings)
    return sw_fail(ctx, SW_EDATA, "figure: no calibration or no finding %zu", i);
  const sw_damage_finding_t *d = &a->finding[i];
  const char *id = a->location.sensor[d->sensor].id;
  const sw_degree_curve_t *c = sw_span_calibration_curve(cal, id);
  if (!c || c->beta_fit.n == 0) return sw_fail(ctx, SW_EDATA, "figure: no calibration curve at %s", id);
  const sw_beta_fit_t *f = &c->beta_fit;
  /* the reported α on the curve with its interval; the measured β as a band */
  bool from_beta = isfinite(d->alpha_pct) && d->alpha_basis && strcmp(d->alpha_basis, "strain mode") == 0;
  double be = NAN, blo = NAN, bhi = NAN;
  if (isfinite(d->alpha_pct)) {
    be = sw_beta_eval(f, d->alpha_pct);
    blo = sw_beta_eval(f, d->alpha_lo_pct);
    bhi = sw_beta_eval(f, d->alpha_hi_pct);
  }
  double mb = d->beta_pct, ms = isfinite(d->beta_sigma_pct) ? d->beta_sigma_pct : NAN;
  double sm = cal->model_sigma_pct, hw = 1.96 * sqrt(ms * ms + sm * sm + f->rms * f->rms);
  char title[400], band[256] = "";
  const char *how = from_beta          ? ""
                    : d->beta_reported ? sw_tr(tr, " — α from the strain change (the narrower), on β(α)")
                    : isfinite(d->alpha_pct) ? sw_tr(tr, " — α from the strain change, shown on β(α)")
                                             : "";
  snprintf(title, sizeof title, sw_tr(tr, "Calibration of β(α) at %s (%.1f m)%s"), id, c->x_m, how);
  if (isfinite(mb) && isfinite(hw))
    snprintf(band, sizeof band, sw_tr(tr, "measured <i>β</i> = %.1f ± %.1f %% (95 %%)%s"), mb, hw,
             d->beta_reported ? "" : sw_tr(tr, ", too uncertain for α"));
  sw_plot_calibration_t p = {title,
                             c->alpha_pct,
                             c->beta_pct,
                             c->n,
                             {f->c[0], f->c[1], f->c[2]},
                             f->correlation,
                             be,
                             blo,
                             bhi,
                             d->alpha_pct,
                             d->alpha_lo_pct,
                             d->alpha_hi_pct,
                             isfinite(mb) && isfinite(hw) ? mb - hw : NAN,
                             isfinite(mb) && isfinite(hw) ? mb + hw : NAN,
                             band,
                             tr};
  return sw_plot_calibration_create(ctx, &p, out);
}

/* ---- trends ---- */

#define TREND_MAX_LOC 16

sw_status_t sw_fig_trends_tr(sw_ctx_t *ctx, const sw_tr_t *tr, const char *const *periods,
                             const char *const *span_json, size_t n, const char *title, double reference_c,
                             sw_chart_t **out) {
  *out = NULL;
  if (n == 0) return sw_fail(ctx, SW_EDATA, "figure: no assessments for the trends");
  sw_stored_assessment_t *js = sw_calloc(ctx, n, sizeof *js);
  double *buf = sw_calloc(ctx, 3 * n + 2 * TREND_MAX_LOC * n, sizeof *buf);
  sw_status_t st = js && buf ? SW_OK : SW_ENOMEM;
  double *f1 = buf, *dm = f1 + n, *fn = dm + n, *al = fn + n, *ci = al + TREND_MAX_LOC * n;
  char loc[TREND_MAX_LOC][SW_ID_MAX + 32];
  const char *loc_p[TREND_MAX_LOC];
  char sid[TREND_MAX_LOC][SW_ID_MAX];
  size_t nl = 0;
  double f_lim = NAN, d_lim = NAN;
  char f_lab[96] = "", d_lab[96] = "";
  for (size_t i = 0; st == SW_OK && i < n; i++) {
    sw_ctx_t e;
    sw_ctx_init(&e);
    if (sw_assessment_from_json(&e, span_json[i], periods[i], &js[i]) != SW_OK) {
      st = sw_fail(ctx, SW_EDATA, "figure: the assessment of %s is not readable", periods[i]);
      break;
    }
    f1[i] = js[i].f1_hz;
    dm[i] = js[i].d_max_mm;
    fn[i] = js[i].f1_normalised_hz; /* NAN before schema 4 or without a temperature model */
    /* the strictest normative limits: the highest frequency bound, the lowest deflection bound */
    for (size_t k = 0; k < js[i].n_checks; k++) {
      const sw_stored_check_t *c = &js[i].check[k];
      if (c->informative || !c->has_quantity || !isfinite(c->limit)) continue;
      if (c->quantity == SW_CHECK_FREQUENCY && !(c->limit <= f_lim)) {
        f_lim = c->limit;
        snprintf(f_lab, sizeof f_lab, "%s", c->code);
      } else if (c->quantity == SW_CHECK_DEFLECTION && !(1e3 * c->limit >= d_lim)) {
        d_lim = 1e3 * c->limit;
        snprintf(d_lab, sizeof d_lab, "%s", c->code);
      }
    }
    for (size_t k = 0; k < js[i].n_findings; k++) {
      const sw_stored_finding_t *d = &js[i].finding[k];
      if (!d->has_sensor) continue;
      size_t l = 0;
      while (l < nl && strcmp(sid[l], d->sensor) != 0)
        l++;
      if (l == nl && nl < TREND_MAX_LOC) {
        snprintf(sid[nl], SW_ID_MAX, "%s", d->sensor);
        snprintf(loc[nl], sizeof loc[nl], "%s (%.1f m)", d->sensor, d->x_m);
        loc_p[nl] = loc[nl];
        nl++;
      }
    }
  }
  if (st == SW_OK) {
    for (size_t l = 0; l < nl; l++)
      for (size_t i = 0; i < n; i++) {
        al[l * n + i] = ci[l * n + i] = NAN;
        for (size_t k = 0; k < js[i].n_findings; k++) {
          const sw_stored_finding_t *d = &js[i].finding[k];
          if (!d->has_sensor || strcmp(d->sensor, sid[l]) != 0) continue;
          al[l * n + i] = d->alpha_pct;
          if (isfinite(d->alpha_lo_pct) && isfinite(d->alpha_hi_pct))
            ci[l * n + i] = 0.5 * (d->alpha_hi_pct - d->alpha_lo_pct);
        }
      }
    double dmax = 0;
    for (size_t i = 0; i < n; i++)
      if (isfinite(dm[i])) dmax = fmax(dmax, dm[i]);
    char full[320];
    snprintf(full, sizeof full, "%s", title ? title : "");
    if (isfinite(d_lim) && d_lim > LIMIT_OFF_SCALE * dmax) {
      size_t len = strlen(full);
      snprintf(full + len, sizeof full - len,
               sw_tr(tr, "\nd<sub>max</sub> limit %.1f mm (%s), off the scale"), d_lim, d_lab);
      d_lim = NAN;
    }
    sw_plot_trends_t d = {full,  periods, n,     f1, dm, f_lim, d_lim,       f_lab,
                          d_lab, nl,      loc_p, al, ci, fn,    reference_c, tr};
    st = sw_plot_trends_create(ctx, &d, out);
  }
  for (size_t i = 0; js && i < n; i++)
    sw_stored_assessment_free(&js[i]);
  free(js);
  free(buf);
  return st;
}

sw_status_t sw_fig_trends(sw_ctx_t *ctx, const char *const *periods, const char *const *span_json, size_t n,
                          const char *title, double reference_c, sw_chart_t **out) {
  return sw_fig_trends_tr(ctx, NULL, periods, span_json, n, title, reference_c, out);
}

/* ---- fatigue (issue 20) ---- */

/* points of the S-N curve, from FATIGUE_N_FIRST cycles to the cut-off (or FATIGUE_N_LAST) */
#define FATIGUE_SN_POINTS 61
#define FATIGUE_N_FIRST 1e4
#define FATIGUE_N_LAST 1e10

/* The exceedance spectrum of histogram h: from the largest range down, the cycles at or
 * above each bin's mean range. Returns the number of points (at most SW_FATIGUE_BINS). */
static size_t exceedance(const sw_fatigue_counts_t *h, double *cycles, double *range) {
  size_t n = 0;
  double cum = 0;
  for (size_t b = SW_FATIGUE_BINS; b-- > 0;) {
    if (!(h->count[b] > 0)) continue;
    cum += h->count[b];
    cycles[n] = cum;
    range[n] = h->range_sum_MPa[b] / h->count[b];
    n++;
  }
  return n;
}

/* The cumulative damage of every detail named in the stored assessments (oldest
 * first), names[] and dmg[k * n + i] (NAN where period i has no such detail). */
static sw_status_t damage_history(sw_ctx_t *ctx, const char *const *periods, const char *const *span_json,
                                  size_t n, char (*names)[SW_ID_MAX], size_t *n_names, double *dmg) {
  *n_names = 0;
  for (size_t i = 0; i < n * SW_MAX_FATIGUE_DETAILS; i++)
    dmg[i] = NAN;
  for (size_t i = 0; i < n; i++) {
    sw_ctx_t e;
    sw_ctx_init(&e);
    sw_stored_assessment_t sa;
    if (sw_assessment_from_json(&e, span_json[i], periods[i], &sa) != SW_OK)
      return sw_fail(ctx, SW_EDATA, "figure: the assessment of %s is not readable", periods[i]);
    for (size_t k = 0; k < sa.n_fatigue; k++) {
      size_t l = 0;
      while (l < *n_names && strcmp(names[l], sa.fatigue[k].name) != 0)
        l++;
      if (l == *n_names && *n_names < SW_MAX_FATIGUE_DETAILS)
        snprintf(names[(*n_names)++], SW_ID_MAX, "%s", sa.fatigue[k].name);
      if (l < *n_names) dmg[l * n + i] = sa.fatigue[k].damage_total;
    }
    sw_stored_assessment_free(&sa);
  }
  return SW_OK;
}

sw_status_t sw_fig_fatigue(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_assessment_t *a,
                           const char *const *periods, const char *const *span_json, size_t n,
                           const char *title, sw_chart_t **out) {
  *out = NULL;
  const sw_fatigue_assessment_t *fa = &a->fatigue;
  if (fa->n == 0) return sw_fail(ctx, SW_EDATA, "the span has no fatigue details");
  if (fa->governing >= fa->n) return sw_fail(ctx, SW_EDATA, "no fatigue detail governs");
  const sw_fatigue_detail_result_t *r = &fa->detail[fa->governing];
  const sw_cfg_sn_curve_t *sn = &r->sn;
  double *buf =
      sw_calloc(ctx, 2 * FATIGUE_SN_POINTS + 2 * SW_FATIGUE_BINS + n * SW_MAX_FATIGUE_DETAILS, sizeof *buf);
  char(*names)[SW_ID_MAX] = sw_calloc(ctx, SW_MAX_FATIGUE_DETAILS, sizeof *names);
  sw_status_t st = buf && names ? SW_OK : SW_ENOMEM;
  double *cN = buf, *cR = cN + FATIGUE_SN_POINTS, *sC = cR + FATIGUE_SN_POINTS, *sR = sC + SW_FATIGUE_BINS,
         *dmg = sR + SW_FATIGUE_BINS;
  size_t nn = 0;
  if (st == SW_OK && n) st = damage_history(ctx, periods, span_json, n, names, &nn, dmg);
  if (st == SW_OK) {
    double n_end = sn->N_cutoff > 0 ? sn->N_cutoff : FATIGUE_N_LAST;
    for (size_t i = 0; i < FATIGUE_SN_POINTS; i++) {
      cN[i] = FATIGUE_N_FIRST * pow(n_end / FATIGUE_N_FIRST, (double)i / (FATIGUE_SN_POINTS - 1));
      cR[i] = sw_sn_range(sn, cN[i]);
    }
    size_t ns = exceedance(&r->histogram, sC, sR);
    const char *np[SW_MAX_FATIGUE_DETAILS];
    size_t gov = SIZE_MAX;
    for (size_t k = 0; k < nn; k++) {
      np[k] = names[k];
      if (strcmp(names[k], r->name) == 0) gov = k;
    }
    char lab[160];
    snprintf(lab, sizeof lab, "%s", r->curve);
    sw_plot_fatigue_t d = {.tr = tr,
                           .title = title,
                           .detail = r->name,
                           .curve_label = lab,
                           .sn_N = cN,
                           .sn_range_MPa = cR,
                           .n_sn = FATIGUE_SN_POINTS,
                           .knee_N = sn->N_knee > 0 ? sn->N_knee : NAN,
                           .knee_range_MPa = sn->N_knee > 0 ? sw_sn_range(sn, sn->N_knee) : NAN,
                           .cutoff_N = sn->N_cutoff > 0 ? sn->N_cutoff : NAN,
                           .cutoff_range_MPa = sn->N_cutoff > 0 ? sw_sn_range(sn, sn->N_cutoff) : NAN,
                           .spec_cycles = sC,
                           .spec_range_MPa = sR,
                           .n_spec = ns,
                           .eq_N = SW_FATIGUE_N_EQ,
                           .eq_range_MPa = r->equivalent_range_MPa,
                           .periods = periods,
                           .n_periods = nn ? n : 0,
                           .detail_names = np,
                           .n_details = nn,
                           .damage_total = dmg,
                           .governing = gov};
    st = sw_plot_fatigue_create(ctx, &d, out);
  }
  free(buf);
  free(names);
  return st;
}

/* ---- f1 against the girder's temperature ---- */

/* points of the temperature model's curve */
#define TEMP_POINTS 161
/* a passage further from the model than this many of its σ, and this fraction of f1
 * (far more than a degradation or a season moves f1; another mode taken for the
 * first is 50 % or more off), is off the figure's scale */
#define TEMP_OFF_SIGMA 10.0
#define TEMP_OFF_REL 0.10

/* The passages' (T, f1) where both are finite, the weak free vibrations only when
 * weak; returns how many, their temperature range widened into *lo, *hi. */
static size_t temperature_points(const sw_passage_features_t *const *p, size_t n, bool weak, double *t,
                                 double *f1, double *lo, double *hi) {
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(p[i]->temperature_c) || !isfinite(p[i]->f1_hz) || (p[i]->free_weak && !weak)) continue;
    t[k] = p[i]->temperature_c, f1[k] = p[i]->f1_hz, k++;
    *lo = fmin(*lo, p[i]->temperature_c), *hi = fmax(*hi, p[i]->temperature_c);
  }
  return k;
}

sw_status_t sw_fig_temperature(sw_ctx_t *ctx, const sw_tr_t *tr, unsigned span,
                               const sw_span_calibration_t *cal, const sw_span_assessment_t *a,
                               const sw_passage_features_t *const *base, size_t nb,
                               const sw_passage_features_t *const *cur, size_t nc, const char *base_label,
                               const char *cur_label, sw_chart_t **out) {
  *out = NULL;
  const sw_temperature_model_t *tm = cal ? &cal->temperature : NULL;
  if (!tm || tm->n == 0)
    return sw_fail(ctx, SW_EDATA,
                   "span %u: the calibration has no temperature model (fewer than 3 baseline passages with a "
                   "girder temperature)",
                   span);
  bool weak = a->freq.from_weak;
  const sw_temp_line_t *l = weak ? &tm->f1_weak : &tm->f1;
  if (l->n == 0 || !isfinite(l->c0))
    return weak ? sw_fail(ctx, SW_EDATA,
                          "span %u: the temperature model has no line of the weak first frequency", span)
                : sw_fail(ctx, SW_EDATA,
                          "span %u: the temperature model has no line of the trusted first frequency", span);
  double *buf = sw_calloc(ctx, 2 * (nb + nc) + 2 * TEMP_POINTS, sizeof *buf);
  if (!buf) return SW_ENOMEM;
  double *bt = buf, *bf = bt + nb, *ct = bf + nb, *cf = ct + nc, *mt = cf + nc, *mf = mt + TEMP_POINTS;
  double lo = INFINITY, hi = -INFINITY;
  size_t kc = temperature_points(cur, nc, weak, ct, cf, &lo, &hi);
  sw_status_t st = SW_OK;
  if (kc == 0)
    st = sw_fail(ctx, SW_EDATA, "span %u: no passage of the period has a girder temperature and a frequency",
                 span);
  if (st == SW_OK) {
    size_t kb = temperature_points(base, nb, weak, bt, bf, &lo, &hi);
    /* the curve over every passage's temperature, the baseline's range and the reference */
    lo = fmin(lo, fmin(tm->t_min_c, tm->reference_c)), hi = fmax(hi, fmax(tm->t_max_c, tm->reference_c));
    if (!(hi > lo)) lo -= 1, hi += 1;
    /* the knee where freezing begins, when within a ramp of the temperatures: the curve
     * reaches it */
    bool knee = isfinite(tm->knee_c) && tm->knee_c >= lo - tm->ramp_c && tm->knee_c <= hi + tm->ramp_c;
    if (knee) lo = fmin(lo, tm->knee_c), hi = fmax(hi, tm->knee_c);
    for (size_t i = 0; i < TEMP_POINTS; i++) {
      mt[i] = lo + (hi - lo) * (double)i / (TEMP_POINTS - 1);
      mf[i] = l->c0 + sw_temp_correction(tm, l, mt[i]);
    }
    /* a passage whose f1 is far from the model (another mode taken for the first)
     * would flatten the rest: the f1 axis covers the band and the passages within
     * TEMP_OFF_* of the model, the others are counted */
    double s2 = isfinite(l->sigma) ? 2 * l->sigma : 0;
    double off = fmax(TEMP_OFF_SIGMA * s2 / 2, TEMP_OFF_REL * fabs(l->c0));
    double ylo = INFINITY, yhi = -INFINITY;
    size_t n_off = 0;
    for (size_t i = 0; i < TEMP_POINTS; i++)
      ylo = fmin(ylo, mf[i] - s2), yhi = fmax(yhi, mf[i] + s2);
    for (int set = 0; set < 2; set++) {
      const double *t = set ? ct : bt, *y = set ? cf : bf;
      for (size_t i = 0, k = set ? kc : kb; i < k; i++) {
        if (fabs(y[i] - (l->c0 + sw_temp_correction(tm, l, t[i]))) > off) {
          n_off++;
          continue;
        }
        ylo = fmin(ylo, y[i]), yhi = fmax(yhi, y[i]);
      }
    }
    double pad = 0.05 * (yhi - ylo);
    char title[400];
    snprintf(title, sizeof title, sw_tr(tr, "<i>f</i><sub>1</sub> against the girder temperature, span %u%s"),
             span, weak ? sw_tr(tr, " (weak free vibrations too)") : "");
    sw_plot_temperature_t d = {.tr = tr,
                               .title = title,
                               .base_t_c = bt,
                               .base_f1_hz = bf,
                               .n_base = kb,
                               .cur_t_c = ct,
                               .cur_f1_hz = cf,
                               .n_cur = kc,
                               .model_t_c = mt,
                               .model_f1_hz = mf,
                               .n_model = TEMP_POINTS,
                               .sigma_hz = l->sigma,
                               .base_t_min_c = tm->t_min_c,
                               .base_t_max_c = tm->t_max_c,
                               .knee_c = knee ? tm->knee_c : NAN,
                               .knee_fitted = tm->knee_fitted,
                               .reference_c = tm->reference_c,
                               .extrapolated = a->freq.normalised && a->freq.extrapolated,
                               .base_label = base_label,
                               .cur_label = cur_label,
                               .f1_lo_hz = n_off ? ylo - pad : NAN,
                               .f1_hi_hz = n_off ? yhi + pad : NAN,
                               .n_off_scale = n_off};
    char bl[SW_ID_MAX + 64], cl[SW_ID_MAX + 64];
    if (base_label) snprintf(bl, sizeof bl, sw_tr(tr, "baseline %s"), base_label), d.base_label = bl;
    if (cur_label) snprintf(cl, sizeof cl, sw_tr(tr, "period %s"), cur_label), d.cur_label = cl;
    st = sw_plot_temperature_create(ctx, &d, out);
  }
  free(buf);
  return st;
}

/* ---- the 3-D girder ---- */

sw_status_t sw_fig_render(sw_ctx_t *ctx, const sw_tr_t *tr, sw_renderer_t *r, const sw_bridge_model_t *model,
                          const sw_train_library_t *lib, const sw_span_model_t *sp,
                          const sw_passage_features_t *f, const sw_span_assessment_t *a, double zone_m,
                          const char *period) {
  if (!f->train[0])
    return sw_fail(ctx, SW_EDATA, "figure: passage %s has no identified train to load the model with",
                   f->passage);
  /* the axles: the library train's, or a train in no library as measured (its loads
   * where they were measured, else the mean axle load of its load index) */
  sw_train_model_t *t = NULL;
  bool measured = strcmp(f->train, SW_TRAIN_UNKNOWN) == 0;
  size_t n_ax = f->n_axles;
  const double *ax_m = f->axle_m;
  double ax_load[SW_MAX_AXLES];
  sw_status_t st = SW_OK;
  if (measured) {
    if (!n_ax)
      return sw_fail(ctx, SW_EDATA, "figure: passage %s: no axle of its train was measured", f->passage);
    for (size_t ax = 0; ax < n_ax; ax++)
      ax_load[ax] = isfinite(f->axle_load_N[ax]) ? f->axle_load_N[ax] : 1e3 * f->load_index;
  } else {
    st = sw_train_create(ctx, model->cfg, lib, f->train, SW_LOAD_NORMAL, &t);
    if (st) return st;
    n_ax = t->n_axles;
    ax_m = t->axle_m;
    for (size_t ax = 0; ax < n_ax && ax < SW_MAX_AXLES; ax++)
      ax_load[ax] = t->axle_load_N[ax];
    if (n_ax > SW_MAX_AXLES) n_ax = SW_MAX_AXLES;
  }
  size_t nd = sp->n_dof, ns = f->n_sensors;
  double *u = sw_calloc(ctx, 2 * nd, sizeof *u), *strain = sw_calloc(ctx, sp->n_nodes, sizeof *strain);
  sw_render_span_t *spans = sw_calloc(ctx, model->n_spans, sizeof *spans);
  sw_cfg_damage_t *zones = sw_calloc(ctx, a->n_findings + 1, sizeof *zones);
  st = u && strain && spans && zones ? SW_OK : SW_ENOMEM;
  /* the reference position where the mid-span sensor (the one nearest mid-span) strains most */
  size_t kb = 0;
  if (st == SW_OK) {
    size_t mid = sw_span_mid_sensor(sp), jm = 0;
    for (size_t j = 0; mid != SIZE_MAX && j < ns; j++)
      if (strcmp(f->sensor[j].id, sp->sensors[mid]->id) == 0) jm = j;
    for (size_t k = 1; k < f->n_ref; k++)
      if (f->profile_ue[k * ns + jm] > f->profile_ue[kb * ns + jm]) kb = k;
    /* the train there, loads as identified (nominal loads times the load index's ratio
     * is left out: the picture shows the shape, its scale is printed) */
    double *fl = u + nd, L = sp->span_m, lo = sp->x_node[0], hi = sp->x_node[sp->n_nodes - 1];
    for (size_t ax = 0; ax < n_ax; ax++) {
      double s = f->ref_pos[kb] * L - ax_m[ax], x = f->direction >= 0 ? s : L - s;
      if (x >= lo && x <= hi && isfinite(ax_load[ax])) sw_span_add_point_load(sp, x, ax_load[ax], fl);
    }
    sw_span_static(sp, fl, u);
    /* bottom-fibre strain at the nodes from the curvature: ε = −z_na w'' (w downward,
     * as the model's sensor operator) */
    for (size_t i = 0; i < sp->n_nodes; i++) {
      double ddN[4], xn = sp->x_node[i];
      size_t e = sw_span_shape(sp, xn, NULL, NULL, ddN);
      double kappa = 0;
      for (int q = 0; q < 4; q++) {
        int dof = sp->dof[2 * (e + (size_t)(q / 2)) + (size_t)(q % 2)];
        if (dof >= 0) kappa += ddN[q] * u[dof];
      }
      strain[i] = -1e6 * kappa * sp->z_na_elem[e < sp->n_elem ? e : sp->n_elem - 1];
    }
    spans[sp->number - 1] = (sw_render_span_t){u, NULL, strain};
    size_t nz = 0;
    for (size_t i = 0; i < a->n_findings; i++) {
      int m = sw_span_sensor_index(sp, a->location.sensor[a->finding[i].sensor].id);
      if (m >= 0) zones[nz++] = (sw_cfg_damage_t){sp->number, sp->sensors[m]->x_fixed_m, zone_m, 0};
    }
    char span_s[16], note[320];
    snprintf(span_s, sizeof span_s, "%u", sp->number);
    snprintf(note, sizeof note,
             sw_tr(tr, "%s at %.1f m/s, first axle %.1f spans past the entry; outlined: located degradation"),
             measured ? sw_tr(tr, "a train in no library (its axles as measured)") : f->train, f->speed_mps,
             f->ref_pos[kb]);
    sw_render_scene_t sc = {.model = model,
                            .spans = spans,
                            .damage = zones,
                            .n_damage = nz,
                            .focus_span = sp->number,
                            .bridge = model->name,
                            .span = span_s,
                            .period = period,
                            .note = note,
                            .tr = tr};
    st = sw_renderer_draw(ctx, r, &sc);
  }
  sw_train_destroy(t);
  free(u);
  free(strain);
  free(spans);
  free(zones);
  return st;
}

sw_status_t sw_fig_loads(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_assessment_t *a, const char *title,
                         sw_chart_t **out) {
  *out = NULL;
  const sw_load_stats_t *l = &a->loads;
  if (!a->have_loads || !l->n_bins || !l->weighed)
    return sw_fail(ctx, SW_EDATA, "no passage of the period was weighed");
  /* the types with a weighed passage, in the statistics' order */
  const char *types[SW_LOADS_MAX_TYPES];
  double counts[SW_LOADS_MAX_TYPES * SW_LOADS_MAX_BINS];
  size_t nt = 0;
  for (size_t k = 0; k < l->n_types; k++) {
    if (!l->type[k].weighed) continue;
    for (size_t b = 0; b < l->n_bins; b++)
      counts[nt * l->n_bins + b] = (double)l->type[k].hist[b];
    /* the unknown trains' id in words, as the report's tables have it */
    types[nt++] =
        strcmp(l->type[k].train, SW_TRAIN_UNKNOWN) == 0 ? sw_trc(tr, "train", "unknown") : l->type[k].train;
  }
  sw_plot_loads_t d = {.tr = tr,
                       .title = title,
                       .bin_lo_t = l->bin_lo_t,
                       .bin_width_t = l->bin_width_t,
                       .n_bins = l->n_bins,
                       .types = types,
                       .n_types = nt,
                       .counts = counts};
  return sw_plot_loads_create(ctx, &d, out);
}

/* j added to shown (of *n, at most cap) unless there */
static void shown_add(size_t *shown, size_t *n, size_t cap, size_t j) {
  for (size_t k = 0; k < *n; k++)
    if (shown[k] == j) return;
  if (*n < cap) shown[(*n)++] = j;
}

sw_status_t sw_fig_infl(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp,
                        const sw_span_calibration_t *cal, const char *title, sw_chart_t **out) {
  *out = NULL;
  const sw_infl_calibration_t *ic = &cal->infl;
  size_t n = ic->n_lines, K = ic->n_nodes;
  if (!n || K < 2 || n != sp->n_sensors)
    return sw_fail(ctx, SW_EDATA, "the calibration has no influence lines of the span's sensors");
  const char **ids = sw_calloc(ctx, n, sizeof *ids);
  double *buf = sw_calloc(ctx, 2 * n * K + 2 * n, sizeof *buf);
  bool *chosen = sw_calloc(ctx, n, sizeof *chosen);
  if (!ids || !buf || !chosen) {
    free(ids), free(buf), free(chosen);
    return SW_ENOMEM;
  }
  double *cl = buf, *ml = cl + n * K, *xs = ml + n * K, *sc = xs + n;
  for (size_t j = 0; j < n; j++) {
    ids[j] = ic->line[j].sensor;
    xs[j] = sp->sensors[j]->x_m;
    chosen[j] = ic->line[j].calibrated;
    sc[j] = 100 * (ic->line[j].scale_ratio - 1);
    memcpy(cl + j * K, ic->line[j].g_ue_kN, K * sizeof *cl);
    memcpy(ml + j * K, ic->line[j].model_ue_kN, K * sizeof *ml);
  }
  /* mid-span, a quarter, then the chosen calibrated lines farthest from the model's in
   * strain (the scale difference times the line's peak: an end gauge's line is small) */
  double *peak = sw_calloc(ctx, n, sizeof *peak);
  if (!peak) {
    free(ids), free(buf), free(chosen);
    return SW_ENOMEM;
  }
  for (size_t j = 0; j < n; j++)
    for (size_t i = 0; i < K; i++)
      peak[j] = fmax(peak[j], fabs(ml[j * K + i]));
  size_t shown[4], ns = 0, jm = 0, jq = 0;
  for (size_t j = 0; j < n; j++) {
    if (fabs(xs[j] - sp->span_m / 2) < fabs(xs[jm] - sp->span_m / 2)) jm = j;
    if (fabs(xs[j] - sp->span_m / 4) < fabs(xs[jq] - sp->span_m / 4)) jq = j;
  }
  shown_add(shown, &ns, 4, jm);
  shown_add(shown, &ns, 4, jq);
  for (int r = 0; r < 2; r++) {
    size_t best = n;
    for (size_t j = 0; j < n; j++) {
      bool taken = false;
      for (size_t k = 0; k < ns; k++)
        taken = taken || shown[k] == j;
      if (!taken && chosen[j] && isfinite(sc[j]) &&
          (best == n || fabs(sc[j]) * peak[j] > fabs(sc[best]) * peak[best]))
        best = j;
    }
    if (best < n) shown_add(shown, &ns, 4, best);
  }
  sw_plot_infl_t d = {.tr = tr,
                      .title = title,
                      .node_m = ic->node_m,
                      .n_nodes = K,
                      .n_lines = n,
                      .sensor = ids,
                      .sensor_x_m = xs,
                      .cal = cl,
                      .model = ml,
                      .chosen = chosen,
                      .scale_pct = sc,
                      .shown = shown,
                      .n_shown = ns};
  sw_status_t st = sw_plot_infl_create(ctx, &d, out);
  free(ids), free(buf), free(chosen), free(peak);
  return st;
}

const sw_passage_features_t *sw_report_median_passage(const sw_passage_features_t *const *p, size_t n) {
  const sw_passage_features_t *best = NULL;
  size_t n_ok = 0;
  for (size_t i = 0; i < n; i++)
    n_ok += isfinite(p[i]->d_max_m) && p[i]->train[0];
  /* the passage ranked at the middle by d_max (ties by order) */
  size_t want = n_ok / 2;
  for (size_t i = 0; i < n && !best; i++) {
    if (!isfinite(p[i]->d_max_m) || !p[i]->train[0]) continue;
    size_t below = 0;
    for (size_t k = 0; k < n; k++)
      if (isfinite(p[k]->d_max_m) && p[k]->train[0] &&
          (p[k]->d_max_m < p[i]->d_max_m || (p[k]->d_max_m == p[i]->d_max_m && k < i)))
        below++;
    if (below == want) best = p[i];
  }
  return best;
}

sw_status_t sw_fig_health(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_assessment_t *a, const char *title,
                          sw_chart_t **out) {
  *out = NULL;
  const sw_span_health_t *h = &a->health;
  if (!h->assessed || !h->n) return sw_fail(ctx, SW_EDATA, "the gauges' health was not assessed");
  size_t n = h->n;
  double *v = sw_calloc(ctx, 6 * n, sizeof *v);
  const char **ids = sw_calloc(ctx, n, sizeof *ids);
  unsigned *reasons = sw_calloc(ctx, n, sizeof *reasons);
  sw_status_t st = v && ids && reasons ? SW_OK : SW_ENOMEM;
  for (size_t j = 0; st == SW_OK && j < n; j++) {
    const sw_gauge_health_t *g = &h->gauge[j];
    v[j] = g->x_m;
    v[n + j] = 100 * g->usable_share;
    v[2 * n + j] = g->noise_ue / g->noise_baseline_ue;
    v[3 * n + j] = g->offset_drift_rel_ue_per_month;
    v[4 * n + j] = 100 * (g->sensitivity_model / g->sensitivity_model_baseline - 1);
    v[5 * n + j] = 100 * (g->sensitivity_neighbours / g->sensitivity_neighbours_baseline - 1);
    ids[j] = g->id;
    reasons[j] = g->reasons;
  }
  const sw_health_rules_t *r = &h->rules;
  sw_plot_health_t d = {.tr = tr,
                        .title = title,
                        .n = n,
                        .x_m = v,
                        .ids = ids,
                        .usable_pct = v + n,
                        .noise_ratio = v + 2 * n,
                        .drift_ue_month = v + 3 * n,
                        .sens_model_pct = v + 4 * n,
                        .sens_neighbours_pct = v + 5 * n,
                        .reasons = reasons,
                        .min_usable_pct = 100 * r->min_usable_share,
                        .noise_factor = r->noise_factor,
                        .drift_limit_ue_month = r->offset_drift_ue_month,
                        .sensitivity_limit_pct = 100 * r->sensitivity_share};
  if (st == SW_OK) st = sw_plot_health_create(ctx, &d, out);
  free(v);
  free(ids);
  free(reasons);
  return st;
}
