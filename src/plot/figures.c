/* The report's figures (paper Figs. 13-20 and the trends), each a chart built from a
 * plain data struct with the chart API; no drawing of its own. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot-private.h"

/* Okabe–Ito indices (sw_palette_okabe_ito) by role */
enum { C_BLACK = 0, C_ORANGE = 1, C_SKY = 2, C_GREEN = 3, C_BLUE = 5, C_VERMILLION = 6, C_PURPLE = 7 };

#define FIG_FONT_PT 9.0 /* tick labels; a figure at 160 mm wide keeps them at print size */

static const char *const X_SPAN = SW_N_("Position along the span <i>x</i> (m)");

/* Plain text made safe for markup; caller g_free()s. */
static char *esc(const char *s) { return g_markup_escape_text(s ? s : "", -1); }

static bool any_finite(const double *v, size_t n) {
  if (!v) return false;
  for (size_t i = 0; i < n; i++)
    if (isfinite(v[i])) return true;
  return false;
}

/* Checks a required array: present, n > 0 and at least one finite value. */
static sw_status_t need(sw_ctx_t *ctx, const char *fig, const char *field, const double *v, size_t n) {
  if (!v || n == 0) return sw_fail(ctx, SW_EDATA, "%s figure: %s is empty (no values given)", fig, field);
  if (!any_finite(v, n))
    return sw_fail(ctx, SW_EDATA, "%s figure: %s has no finite values (all NaN)", fig, field);
  return SW_OK;
}

/* A required array of a figure: its field name, values and count. */
typedef struct fig_field {
  const char *name;
  const double *v;
  size_t n;
} fig_field_t;

/* What every figure does first: *out cleared, then each required array of req (ended by
 * an entry with no name) checked in order (need), then, when span_m is not NULL, the
 * span checked to be > 0. The first failure is returned; nothing is allocated. */
static sw_status_t figure_begin(sw_ctx_t *ctx, sw_chart_t **out, const char *fig, const fig_field_t *req,
                                const double *span_m) {
  *out = NULL;
  for (; req && req->name; req++) {
    sw_status_t st = need(ctx, fig, req->name, req->v, req->n);
    if (st != SW_OK) return st;
  }
  if (span_m && !(*span_m > 0))
    return sw_fail(ctx, SW_EDATA, "%s figure: span_m = %g must be > 0", fig, *span_m);
  return SW_OK;
}

static void finite_range(const double *v, size_t n, double *lo, double *hi) {
  *lo = INFINITY, *hi = -INFINITY;
  for (size_t i = 0; i < n; i++)
    if (isfinite(v[i])) *lo = fmin(*lo, v[i]), *hi = fmax(*hi, v[i]);
}

static sw_status_t chart_new(sw_ctx_t *ctx, size_t panels, const char *title, sw_chart_t **out) {
  sw_status_t st = sw_chart_create(ctx, panels, NULL, FIG_FONT_PT, out);
  if (st == SW_OK && title) st = sw_chart_title_set(ctx, *out, title);
  return st;
}

static sw_style_t style_of(size_t colour, double lw, sw_dash_t dash, sw_marker_t m, double ms) {
  sw_style_t s = sw_style_line(colour);
  s.line_width_pt = lw, s.dash = dash, s.marker = m, s.marker_size_pt = ms;
  return s;
}

/* "28 ± 4 %" from a degree and its half-width */
static void alpha_text(char *buf, size_t n, double a, double ci) {
  if (isfinite(ci))
    snprintf(buf, n, "<i>α</i> = %.0f ± %.0f %%", a, ci);
  else
    snprintf(buf, n, "<i>α</i> = %.0f %%", a);
}

static double min_spacing(const double *x, size_t n, double fallback) {
  double m = INFINITY;
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++)
      if (isfinite(x[i]) && isfinite(x[j]) && fabs(x[i] - x[j]) > 0) m = fmin(m, fabs(x[i] - x[j]));
  return isfinite(m) ? m : fallback;
}

#define TRY(expr)                                                                                            \
  do {                                                                                                       \
    if ((st = (expr)) != SW_OK) goto fail;                                                                   \
  } while (0)

/* ------------------------------------------------------ 1) time history ---- */

sw_status_t sw_plot_history_create(sw_ctx_t *ctx, const sw_plot_history_t *d, sw_chart_t **out) {
  sw_status_t st = figure_begin(
      ctx, out, "strain history",
      (const fig_field_t[]){{"t_s", d->t_s, d->n}, {"strain_ue", d->strain_ue, d->n}, {0}}, NULL);
  if (st != SW_OK) return st;
  sw_chart_t *c = NULL;
  char *sensor = esc(d->sensor), buf[256];
  TRY(chart_new(ctx, 1, d->title, &c));
  sw_axes_t *ax = sw_chart_axes(c, 0);
  double pale_sky[3], pale_green[3];
  sw_palette_okabe_ito(C_SKY, pale_sky);
  sw_palette_okabe_ito(C_GREEN, pale_green);
  if (isfinite(d->forced_t0_s) && isfinite(d->forced_t1_s) && d->forced_t1_s > d->forced_t0_s)
    TRY(sw_axes_xspan_add(ctx, ax, d->forced_t0_s, d->forced_t1_s, pale_sky, 0.18,
                          sw_tr(d->tr, "forced vibration")));
  if (isfinite(d->free_t0_s) && isfinite(d->free_t1_s) && d->free_t1_s > d->free_t0_s)
    TRY(sw_axes_xspan_add(ctx, ax, d->free_t0_s, d->free_t1_s, pale_green, 0.16,
                          sw_tr(d->tr, "free vibration")));
  sw_style_t s = style_of(C_BLUE, 0.8, SW_DASH_SOLID, SW_MARKER_NONE, 0);
  snprintf(buf, sizeof buf, sw_tr(d->tr, "strain at %s"), sensor);
  TRY(sw_axes_series_add(ctx, ax, d->t_s, d->strain_ue, d->n, &s, d->sensor ? buf : NULL));
  if (d->axle_t_s && d->n_axles) {
    sw_style_t r = style_of(C_VERMILLION, 0.9, SW_DASH_SOLID, SW_MARKER_NONE, 0);
    TRY(sw_axes_rug_add(ctx, ax, d->axle_t_s, d->n_axles, true, &r, sw_tr(d->tr, "axle passages")));
  }
  double lo, hi;
  finite_range(d->t_s, d->n, &lo, &hi);
  if (hi > lo) TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_X, lo, hi));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, "Time <i>t</i> (s)")));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Strain <i>ε</i> (µε)")));
  g_free(sensor);
  *out = c;
  return SW_OK;
fail:
  g_free(sensor);
  sw_chart_destroy(c);
  return st;
}

/* ----------------------------------------------------------- 2) spectrum ---- */

/* Amplitude at f by linear interpolation in the (sorted) spectrum; NaN outside. */
static double interp(const double *x, const double *y, size_t n, double f) {
  for (size_t i = 0; i + 1 < n; i++)
    if (x[i] <= f && f <= x[i + 1] && isfinite(y[i]) && isfinite(y[i + 1]))
      return x[i + 1] > x[i] ? y[i] + (y[i + 1] - y[i]) * (f - x[i]) / (x[i + 1] - x[i]) : y[i];
  return NAN;
}

sw_status_t sw_plot_spectrum_create(sw_ctx_t *ctx, const sw_plot_spectrum_t *d, sw_chart_t **out) {
  sw_status_t st = figure_begin(
      ctx, out, "spectrum",
      (const fig_field_t[]){{"f_hz", d->f_hz, d->n_f}, {"amplitude_ue", d->amplitude_ue, d->n_f}, {0}}, NULL);
  if (st != SW_OK) return st;
  if (d->n_t && (st = figure_begin(
                     ctx, out, "spectrum",
                     (const fig_field_t[]){{"t_s", d->t_s, d->n_t}, {"strain_ue", d->strain_ue, d->n_t}, {0}},
                     NULL)) != SW_OK)
    return st;
  sw_chart_t *c = NULL;
  char buf[256];
  size_t np = d->n_t ? 2 : 1;
  TRY(chart_new(ctx, np, d->title, &c));
  if (d->n_t) {
    sw_axes_t *tx = sw_chart_axes(c, 0);
    sw_style_t s = style_of(C_BLUE, 0.8, SW_DASH_SOLID, SW_MARKER_NONE, 0);
    TRY(sw_axes_series_add(ctx, tx, d->t_s, d->strain_ue, d->n_t, &s, NULL));
    double lo, hi;
    finite_range(d->t_s, d->n_t, &lo, &hi);
    if (hi > lo) TRY(sw_axes_limits_set(ctx, tx, SW_AXIS_X, lo, hi));
    TRY(sw_axes_label_set(ctx, tx, SW_AXIS_X, sw_tr(d->tr, "Time <i>t</i> (s), free vibration")));
    TRY(sw_axes_label_set(ctx, tx, SW_AXIS_Y, "<i>ε</i> (µε)"));
    sw_chart_panel_weight_set(c, 1, 1.4);
  }
  sw_axes_t *ax = sw_chart_axes(c, np - 1);
  if (d->log_amplitude) sw_axes_scale_set(ax, SW_AXIS_Y, SW_SCALE_LOG);
  double band[3];
  sw_palette_okabe_ito(C_ORANGE, band);
  bool has_band = isfinite(d->band_lo_hz) && isfinite(d->band_hi_hz) && d->band_hi_hz > d->band_lo_hz;
  if (has_band) TRY(sw_axes_xspan_add(ctx, ax, d->band_lo_hz, d->band_hi_hz, band, 0.25, NULL));
  sw_style_t s = style_of(C_BLUE, 1.2, SW_DASH_SOLID, SW_MARKER_NONE, 0);
  TRY(sw_axes_series_add(ctx, ax, d->f_hz, d->amplitude_ue, d->n_f, &s, sw_tr(d->tr, "amplitude spectrum")));
  if (isfinite(d->f1_hz)) {
    double peak = interp(d->f_hz, d->amplitude_ue, d->n_f, d->f1_hz);
    if (has_band && isfinite(peak)) {
      double hx[2] = {d->band_lo_hz, d->band_hi_hz}, hy[2] = {peak / sqrt(2), peak / sqrt(2)};
      sw_style_t h = style_of(C_ORANGE, 1.6, SW_DASH_SOLID, SW_MARKER_NONE, 0);
      TRY(sw_axes_series_add(ctx, ax, hx, hy, 2, &h,
                             sw_tr(d->tr, "half-power band (<i>A</i><sub>max</sub>/√2)")));
    }
    sw_style_t r = style_of(C_VERMILLION, 1.0, SW_DASH_DASHED, SW_MARKER_NONE, 0);
    if (isfinite(d->damping_ratio))
      snprintf(buf, sizeof buf, "<i>f</i><sub>1</sub> = %.3f Hz, <i>ζ</i> = %.1f %%", d->f1_hz,
               100 * d->damping_ratio);
    else
      snprintf(buf, sizeof buf, "<i>f</i><sub>1</sub> = %.3f Hz", d->f1_hz);
    TRY(sw_axes_refline_add(ctx, ax, SW_AXIS_X, d->f1_hz, &r, buf));
  }
  double lo, hi;
  finite_range(d->f_hz, d->n_f, &lo, &hi);
  if (hi > lo) TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_X, lo, hi));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, "Frequency <i>f</i> (Hz)")));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Amplitude (µε)")));
  *out = c;
  return SW_OK;
fail:
  sw_chart_destroy(c);
  return st;
}

/* --------------------------------------------------------- 3) deflection ---- */

sw_status_t sw_plot_deflection_create(sw_ctx_t *ctx, const sw_plot_deflection_t *d, sw_chart_t **out) {
  sw_status_t st = figure_begin(
      ctx, out, "deflection",
      (const fig_field_t[]){{"x_m", d->x_m, d->n}, {"derived_mm", d->derived_mm, d->n}, {0}}, &d->span_m);
  if (st != SW_OK) return st;
  sw_chart_t *c = NULL;
  char buf[256];
  TRY(chart_new(ctx, 1, d->title, &c));
  sw_axes_t *ax = sw_chart_axes(c, 0);
  if (d->true_x_m && d->true_mm && d->n_true) {
    sw_style_t t = style_of(C_BLACK, 1.2, SW_DASH_DASHED, SW_MARKER_NONE, 0);
    TRY(sw_axes_series_add(ctx, ax, d->true_x_m, d->true_mm, d->n_true, &t,
                           sw_tr(d->tr, "true (simulation)")));
  }
  sw_style_t s = style_of(C_BLUE, 2.0, SW_DASH_SOLID, SW_MARKER_NONE, 0);
  TRY(sw_axes_series_add(ctx, ax, d->x_m, d->derived_mm, d->n, &s, sw_tr(d->tr, "derived from strain")));
  if (d->sensor_x_m && d->n_sensors) {
    sw_style_t r = style_of(C_GREEN, 1.2, SW_DASH_SOLID, SW_MARKER_NONE, 0);
    TRY(sw_axes_rug_add(ctx, ax, d->sensor_x_m, d->n_sensors, false, &r, sw_tr(d->tr, "strain sensors")));
  }
  if (isfinite(d->limit_mm)) {
    char *lab = esc(d->limit_label);
    snprintf(buf, sizeof buf, sw_tr(d->tr, "limit %.2f mm%s%s"), d->limit_mm, d->limit_label ? " — " : "",
             lab);
    g_free(lab);
    sw_style_t r = style_of(C_VERMILLION, 1.2, SW_DASH_DASHED, SW_MARKER_NONE, 0);
    TRY(sw_axes_refline_add(ctx, ax, SW_AXIS_Y, d->limit_mm, &r, buf));
  }
  TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_X, 0, d->span_m));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, X_SPAN)));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Deflection <i>w</i>, downward (mm)")));
  *out = c;
  return SW_OK;
fail:
  sw_chart_destroy(c);
  return st;
}

/* ----------------------------------------------------------- 4) envelope ---- */

sw_status_t sw_plot_envelope_create(sw_ctx_t *ctx, const sw_plot_envelope_t *d, sw_chart_t **out) {
  sw_status_t st = figure_begin(ctx, out, "envelope",
                                (const fig_field_t[]){{"x_m", d->x_m, d->n},
                                                      {"baseline_ue", d->baseline_ue, d->n},
                                                      {"current_ue", d->current_ue, d->n},
                                                      {0}},
                                &d->span_m);
  if (st != SW_OK) return st;
  sw_chart_t *c = NULL;
  char *bl = esc(d->baseline_label ? d->baseline_label : sw_tr(d->tr, "baseline")),
       *cl = esc(d->current_label ? d->current_label : sw_tr(d->tr, "current"));
  TRY(chart_new(ctx, 1, d->title, &c));
  sw_axes_t *ax = sw_chart_axes(c, 0);
  sw_style_t b = style_of(C_BLACK, 1.4, SW_DASH_SOLID, SW_MARKER_CIRCLE, 5);
  sw_style_t k = style_of(C_VERMILLION, 1.4, SW_DASH_SOLID, SW_MARKER_SQUARE, 5);
  TRY(sw_axes_series_add(ctx, ax, d->x_m, d->baseline_ue, d->n, &b, bl));
  TRY(sw_axes_series_add(ctx, ax, d->x_m, d->current_ue, d->n, &k, cl));
  TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_X, 0, d->span_m));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, X_SPAN)));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Peak strain <i>ε</i><sub>max</sub> (µε)")));
  g_free(bl), g_free(cl);
  *out = c;
  return SW_OK;
fail:
  g_free(bl), g_free(cl);
  sw_chart_destroy(c);
  return st;
}

/* -------------------------------------------------------- 5) degradation ---- */

sw_status_t sw_plot_degradation_create(sw_ctx_t *ctx, const sw_plot_degradation_t *d, sw_chart_t **out) {
  sw_status_t st =
      figure_begin(ctx, out, "degradation",
                   (const fig_field_t[]){{"x_m", d->x_m, d->n}, {"score", d->score, d->n}, {0}}, &d->span_m);
  if (st != SW_OK) return st;
  sw_chart_t *c = NULL;
  char buf[256];
  TRY(chart_new(ctx, 1, d->title, &c));
  sw_axes_t *ax = sw_chart_axes(c, 0);
  double lo, hi;
  finite_range(d->score, d->n, &lo, &hi);
  if (!(hi > lo)) lo -= 0.5, hi += 0.5; /* one value: a unit-wide bar of colour */
  const char *label = d->score_label ? d->score_label : sw_tr(d->tr, "Score");
  TRY(sw_axes_colorbar_set(ctx, ax, SW_COLORMAP_CIVIDIS, lo, hi, label));
  double w = 0.6 * min_spacing(d->x_m, d->n, d->span_m / 10);
  if (w > d->span_m / 15) w = d->span_m / 15;
  sw_style_t bs = style_of(C_VERMILLION, 0, SW_DASH_SOLID, SW_MARKER_NONE, 0);
  TRY(sw_axes_bars_add(ctx, ax, d->x_m, d->score, d->n, w, d->score, d->flagged, &bs, NULL));
  if (isfinite(d->threshold)) {
    snprintf(buf, sizeof buf, sw_tr(d->tr, "threshold %.3g"), d->threshold);
    sw_style_t r = style_of(C_VERMILLION, 1.2, SW_DASH_DASHED, SW_MARKER_NONE, 0);
    TRY(sw_axes_refline_add(ctx, ax, SW_AXIS_Y, d->threshold, &r, buf));
  }
  /* room above the bars for the labels of flagged sensors */
  double top = fmax(hi, isfinite(d->threshold) ? d->threshold : hi);
  double bottom = fmin(0, lo);
  TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_Y, bottom, top + 0.45 * (top - bottom)));
  double ink[3] = {0, 0, 0};
  for (size_t i = 0; d->flagged && i < d->n; i++) {
    if (!d->flagged[i] || !isfinite(d->x_m[i]) || !isfinite(d->score[i])) continue;
    char *id = esc(d->sensor_ids ? d->sensor_ids[i] : NULL), deg[96];
    if (d->alpha_pct && isfinite(d->alpha_pct[i])) {
      alpha_text(deg, sizeof deg, d->alpha_pct[i], d->alpha_ci_pct ? d->alpha_ci_pct[i] : NAN);
      snprintf(buf, sizeof buf, "%s%s%s", id, *id ? "\n" : "", deg);
    } else {
      snprintf(buf, sizeof buf, "%s%s%s", id, *id ? "\n" : "", sw_tr(d->tr, "flagged"));
    }
    g_free(id);
    /* to the side with more room along the span */
    double dx = d->x_m[i] < d->span_m / 2 ? 40 : -40;
    TRY(sw_axes_annotate(ctx, ax, d->x_m[i], d->score[i], dx, 22, buf, ink));
  }
  sw_axes_legend_set(ax, SW_LEGEND_NONE);
  TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_X, 0, d->span_m));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, X_SPAN)));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, label));
  *out = c;
  return SW_OK;
fail:
  sw_chart_destroy(c);
  return st;
}

/* -------------------------------------------------------------- 6) modes ---- */

sw_status_t sw_plot_modes_create(sw_ctx_t *ctx, const sw_plot_modes_t *d, sw_chart_t **out) {
  sw_status_t st = figure_begin(
      ctx, out, "mode shape",
      (const fig_field_t[]){
          {"x_m", d->x_m, d->n}, {"baseline", d->baseline, d->n}, {"current", d->current, d->n}, {0}},
      &d->span_m);
  if (st != SW_OK) return st;
  bool beta = d->beta_pct && any_finite(d->beta_pct, d->n);
  sw_chart_t *c = NULL;
  char *bl = esc(d->baseline_label ? d->baseline_label : sw_tr(d->tr, "baseline")),
       *cl = esc(d->current_label ? d->current_label : sw_tr(d->tr, "current"));
  TRY(chart_new(ctx, beta ? 2 : 1, d->title, &c));
  sw_chart_share_x(c, true);
  sw_axes_t *ax = sw_chart_axes(c, 0);
  sw_style_t b = style_of(C_BLACK, 1.4, SW_DASH_SOLID, SW_MARKER_CIRCLE, 5);
  sw_style_t k = style_of(C_VERMILLION, 1.4, SW_DASH_DASHED, SW_MARKER_SQUARE, 5);
  TRY(sw_axes_series_add(ctx, ax, d->x_m, d->baseline, d->n, &b, bl));
  TRY(sw_axes_series_add(ctx, ax, d->x_m, d->current, d->n, &k, cl));
  if (d->baseline_lo && d->baseline_hi)
    TRY(sw_axes_errorbars_add(ctx, ax, d->x_m, d->baseline, NULL, NULL, d->baseline_lo, d->baseline_hi, d->n,
                              &b, NULL));
  if (d->current_lo && d->current_hi)
    TRY(sw_axes_errorbars_add(ctx, ax, d->x_m, d->current, NULL, NULL, d->current_lo, d->current_hi, d->n, &k,
                              NULL));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Strain mode shape")));
  sw_axes_t *bx = ax;
  if (beta) {
    sw_chart_panel_weight_set(c, 0, 1.6);
    bx = sw_chart_axes(c, 1);
    double w = 0.5 * min_spacing(d->x_m, d->n, d->span_m / 10);
    sw_style_t bs = style_of(C_SKY, 0, SW_DASH_SOLID, SW_MARKER_NONE, 0);
    TRY(sw_axes_bars_add(ctx, bx, d->x_m, d->beta_pct, d->n, w, NULL, NULL, &bs,
                         sw_tr(d->tr, "<i>β</i> per sensor")));
    if (d->beta_sigma_pct) { /* β ± z σ: a bar whose interval misses zero lies beyond the healthy band */
      double z = isfinite(d->beta_z) ? d->beta_z : 1;
      double *lo = sw_calloc(ctx, 2 * d->n, sizeof *lo), *hi = lo ? lo + d->n : NULL;
      if (!lo) {
        st = SW_ENOMEM;
        goto fail;
      }
      for (size_t i = 0; i < d->n; i++)
        lo[i] = d->beta_pct[i] - z * d->beta_sigma_pct[i], hi[i] = d->beta_pct[i] + z * d->beta_sigma_pct[i];
      sw_style_t e = sw_style_scatter(C_BLUE, SW_MARKER_NONE);
      st = sw_axes_errorbars_add(ctx, bx, d->x_m, d->beta_pct, NULL, NULL, lo, hi, d->n, &e, NULL);
      free(lo);
      if (st != SW_OK) goto fail;
      sw_style_t zero = style_of(C_BLACK, 0.8, SW_DASH_SOLID, SW_MARKER_NONE, 0);
      TRY(sw_axes_refline_add(ctx, bx, SW_AXIS_Y, 0, &zero, NULL));
    }
    TRY(sw_axes_label_set(ctx, bx, SW_AXIS_Y,
                          d->beta_sigma_pct ? "<i>β</i> ± <i>z</i>σ (%)" : "<i>β</i> (%)"));
    sw_axes_legend_set(bx, SW_LEGEND_NONE);
  }
  TRY(sw_axes_limits_set(ctx, bx, SW_AXIS_X, 0, d->span_m));
  TRY(sw_axes_label_set(ctx, bx, SW_AXIS_X, sw_tr(d->tr, X_SPAN)));
  g_free(bl), g_free(cl);
  *out = c;
  return SW_OK;
fail:
  g_free(bl), g_free(cl);
  sw_chart_destroy(c);
  return st;
}

/* -------------------------------------------------------- 7) calibration ---- */

/* " + 0.98α" / " − 0.004α²": coefficient to 3 significant digits with its sign */
static void term(char *buf, size_t n, double c, const char *var, bool first) {
  char num[32];
  snprintf(num, sizeof num, "%.3g", fabs(c));
  if (first)
    snprintf(buf, n, "%s%s%s", c < 0 ? "−" : "", num, var);
  else
    snprintf(buf, n, " %s %s%s", c < 0 ? "−" : "+", num, var);
}

sw_status_t sw_plot_calibration_create(sw_ctx_t *ctx, const sw_plot_calibration_t *d, sw_chart_t **out) {
  sw_status_t st = figure_begin(
      ctx, out, "calibration",
      (const fig_field_t[]){{"alpha_pct", d->alpha_pct, d->n}, {"beta_pct", d->beta_pct, d->n}, {0}}, NULL);
  if (st != SW_OK) return st;
  for (int k = 0; k < 3; k++)
    if (!isfinite(d->coef[k]))
      return sw_fail(ctx, SW_EDATA, "calibration figure: coefficient c%d = %g is not finite", k, d->coef[k]);
  sw_chart_t *c = NULL;
  char buf[512];
  TRY(chart_new(ctx, 1, d->title, &c));
  sw_axes_t *ax = sw_chart_axes(c, 0);
  double lo, hi;
  finite_range(d->alpha_pct, d->n, &lo, &hi);
  if (isfinite(d->alpha_hi_pct)) hi = fmax(hi, d->alpha_hi_pct);
  lo = fmin(lo, 0);
  enum { NFIT = 101 };
  double fx[NFIT], fy[NFIT];
  for (int i = 0; i < NFIT; i++) {
    double a = lo + (hi - lo) * i / (NFIT - 1);
    fx[i] = a, fy[i] = d->coef[0] + d->coef[1] * a + d->coef[2] * a * a;
  }
  if (d->beta_band_hi_pct > d->beta_band_lo_pct) {
    double sky[3];
    sw_palette_okabe_ito(C_SKY, sky);
    TRY(sw_axes_yband_add(ctx, ax, d->beta_band_lo_pct, d->beta_band_hi_pct, sky, 0.35,
                          d->beta_band_label ? d->beta_band_label : sw_tr(d->tr, "measured <i>β</i>")));
  }
  sw_style_t f = style_of(C_BLACK, 1.4, SW_DASH_SOLID, SW_MARKER_NONE, 0);
  TRY(sw_axes_series_add(ctx, ax, fx, fy, NFIT, &f, sw_tr(d->tr, "fitted quadratic")));
  sw_style_t p = sw_style_scatter(C_BLUE, SW_MARKER_CIRCLE);
  p.marker_size_pt = 6;
  p.marker_open = true;
  TRY(sw_axes_series_add(ctx, ax, d->alpha_pct, d->beta_pct, d->n, &p,
                         sw_tr(d->tr, "simulated degradation")));
  char t0[64], t1[64], t2[64];
  term(t0, sizeof t0, d->coef[0], "", true);
  term(t1, sizeof t1, d->coef[1], "<i>α</i>", false);
  term(t2, sizeof t2, d->coef[2], "<i>α</i>²", false);
  int m = snprintf(buf, sizeof buf, "<i>β</i> = %s%s%s", t0, t1, t2);
  if (isfinite(d->correlation) && m > 0 && (size_t)m < sizeof buf)
    snprintf(buf + m, sizeof buf - (size_t)m, "\n<i>r</i> = %.4f", d->correlation);
  double ylo, yhi;
  finite_range(d->beta_pct, d->n, &ylo, &yhi);
  TRY(sw_axes_text_add(ctx, ax, lo, yhi, 0, 0, buf));
  if (isfinite(d->beta_est_pct) && isfinite(d->alpha_est_pct)) {
    double x = d->alpha_est_pct, y = d->beta_est_pct;
    double xl = d->alpha_lo_pct, xh = d->alpha_hi_pct, yl = d->beta_lo_pct, yh = d->beta_hi_pct;
    sw_style_t e = sw_style_scatter(C_VERMILLION, SW_MARKER_DIAMOND);
    e.marker_size_pt = 8;
    TRY(sw_axes_errorbars_add(ctx, ax, &x, &y, isfinite(xl) ? &xl : NULL, isfinite(xh) ? &xh : NULL,
                              isfinite(yl) ? &yl : NULL, isfinite(yh) ? &yh : NULL, 1, &e,
                              sw_tr(d->tr, "estimate with interval")));
    if (isfinite(xl) && isfinite(xh) && fabs((xh - x) - (x - xl)) < 0.5)
      alpha_text(buf, sizeof buf, x, (xh - xl) / 2);
    else if (isfinite(xl) && isfinite(xh))
      snprintf(buf, sizeof buf, "<i>α</i> = %.0f %% (%.0f–%.0f %%)", x, xl, xh);
    else
      alpha_text(buf, sizeof buf, x, NAN);
    double ink[3];
    sw_palette_okabe_ito(C_VERMILLION, ink);
    TRY(sw_axes_annotate(ctx, ax, x, y, 45, -30, buf, ink));
  }
  sw_axes_legend_set(ax, SW_LEGEND_LOWER_RIGHT);
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, "Degradation degree <i>α</i> (%)")));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Degradation index <i>β</i> (%)")));
  *out = c;
  return SW_OK;
fail:
  sw_chart_destroy(c);
  return st;
}

/* ------------------------------------------------------------- 8) trends ---- */

sw_status_t sw_plot_trends_create(sw_ctx_t *ctx, const sw_plot_trends_t *d, sw_chart_t **out) {
  *out = NULL;
  if (!d->periods || d->n_periods == 0) return sw_fail(ctx, SW_EDATA, "trends figure: periods is empty");
  sw_status_t st = figure_begin(
      ctx, out, "trends",
      (const fig_field_t[]){{"f1_hz", d->f1_hz, d->n_periods}, {"d_max_mm", d->d_max_mm, d->n_periods}, {0}},
      NULL);
  if (st != SW_OK) return st;
  if (d->n_locations && (!d->alpha_pct || !d->location_labels))
    return sw_fail(ctx, SW_EDATA, "trends figure: %zu locations but no alpha_pct or location_labels",
                   d->n_locations);
  bool alpha = d->n_locations && any_finite(d->alpha_pct, d->n_locations * d->n_periods);
  size_t np = alpha ? 3 : 2, n = d->n_periods;
  sw_chart_t *c = NULL;
  char buf[256], **cats = NULL;
  double *x = NULL, *xs = NULL, *lo = NULL, *hi = NULL;
  if (!(cats = sw_calloc(ctx, n, sizeof *cats)) || !(x = sw_calloc(ctx, n, sizeof *x)) ||
      !(xs = sw_calloc(ctx, n, sizeof *xs)) || !(lo = sw_calloc(ctx, n, sizeof *lo)) ||
      !(hi = sw_calloc(ctx, n, sizeof *hi))) {
    st = SW_ENOMEM;
    goto fail;
  }
  for (size_t i = 0; i < n; i++)
    cats[i] = esc(d->periods[i]), x[i] = (double)i;
  TRY(chart_new(ctx, np, d->title, &c));
  sw_chart_share_x(c, true);
  sw_axes_t *a0 = sw_chart_axes(c, 0), *a1 = sw_chart_axes(c, 1), *last = sw_chart_axes(c, np - 1);
  sw_style_t s0 = style_of(C_BLUE, 1.4, SW_DASH_SOLID, SW_MARKER_CIRCLE, 5);
  bool normalised = any_finite(d->f1_normalised_hz, n);
  TRY(sw_axes_series_add(ctx, a0, x, d->f1_hz, n, &s0,
                         normalised ? sw_tr(d->tr, "<i>f</i><sub>1</sub> measured") : NULL));
  if (normalised) {
    char t[96];
    snprintf(t, sizeof t, "%s", sw_tr(d->tr, "the reference temperature"));
    if (isfinite(d->reference_c)) {
      double r = round(10 * d->reference_c) / 10;
      snprintf(t, sizeof t, "%s%g °C", r < 0 ? "−" : "", fabs(r));
    }
    snprintf(buf, sizeof buf, sw_tr(d->tr, "<i>f</i><sub>1</sub> at %s"), t);
    sw_style_t sn = style_of(C_GREEN, 1.4, SW_DASH_DASHED, SW_MARKER_TRIANGLE, 5.5);
    TRY(sw_axes_series_add(ctx, a0, x, d->f1_normalised_hz, n, &sn, buf));
  }
  sw_style_t r = style_of(C_VERMILLION, 1.2, SW_DASH_DASHED, SW_MARKER_NONE, 0);
  if (isfinite(d->f1_limit_hz)) {
    char *lab = esc(d->f1_limit_label);
    snprintf(buf, sizeof buf, sw_tr(d->tr, "limit %.2f Hz%s%s"), d->f1_limit_hz,
             d->f1_limit_label ? " — " : "", lab);
    g_free(lab);
    TRY(sw_axes_refline_add(ctx, a0, SW_AXIS_Y, d->f1_limit_hz, &r, buf));
  }
  TRY(sw_axes_label_set(ctx, a0, SW_AXIS_Y, "<i>f</i><sub>1</sub> (Hz)"));
  sw_style_t s1 = style_of(C_ORANGE, 1.4, SW_DASH_SOLID, SW_MARKER_SQUARE, 5);
  TRY(sw_axes_series_add(ctx, a1, x, d->d_max_mm, n, &s1, NULL));
  if (isfinite(d->d_limit_mm)) {
    char *lab = esc(d->d_limit_label);
    snprintf(buf, sizeof buf, sw_tr(d->tr, "limit %.2f mm%s%s"), d->d_limit_mm, d->d_limit_label ? " — " : "",
             lab);
    g_free(lab);
    TRY(sw_axes_refline_add(ctx, a1, SW_AXIS_Y, d->d_limit_mm, &r, buf));
  }
  TRY(sw_axes_label_set(ctx, a1, SW_AXIS_Y, sw_tr(d->tr, "<i>d</i><sub>max</sub> (mm)")));
  if (alpha) {
    static const size_t colours[] = {C_VERMILLION, C_BLUE, C_GREEN, C_PURPLE, C_ORANGE, C_SKY};
    static const sw_marker_t marks[] = {SW_MARKER_DIAMOND, SW_MARKER_CIRCLE, SW_MARKER_SQUARE,
                                        SW_MARKER_TRIANGLE};
    sw_axes_t *a2 = sw_chart_axes(c, 2);
    for (size_t l = 0; l < d->n_locations; l++) {
      const double *a = d->alpha_pct + l * n;
      const double *ci = d->alpha_ci_pct ? d->alpha_ci_pct + l * n : NULL;
      /* locations side by side around each period so their intervals do not hide each other */
      double shift = d->n_locations > 1 ? 0.16 * ((double)l / (double)(d->n_locations - 1) - 0.5) : 0;
      for (size_t i = 0; i < n; i++) {
        double h = ci && isfinite(ci[i]) ? ci[i] : 0;
        lo[i] = a[i] - h, hi[i] = a[i] + h;
        xs[i] = (double)i + shift;
      }
      sw_style_t s = style_of(colours[l % 6], 1.2, SW_DASH_SOLID, marks[l % 4], 5.5);
      char *lab = esc(d->location_labels[l]);
      st = sw_axes_errorbars_add(ctx, a2, xs, a, NULL, NULL, ci ? lo : NULL, ci ? hi : NULL, n, &s, lab);
      g_free(lab);
      if (st != SW_OK) goto fail;
    }
    TRY(sw_axes_label_set(ctx, a2, SW_AXIS_Y, "<i>α</i> (%)"));
  }
  TRY(sw_axes_categories_set(ctx, last, (const char *const *)cats, n));
  TRY(sw_axes_label_set(ctx, last, SW_AXIS_X, sw_tr(d->tr, "Monitoring period")));
  for (size_t i = 0; i < n; i++)
    g_free(cats[i]);
  free(cats), free(x), free(xs), free(lo), free(hi);
  *out = c;
  return SW_OK;
fail:
  for (size_t i = 0; cats && i < n; i++)
    g_free(cats[i]);
  free(cats), free(x), free(xs), free(lo), free(hi);
  sw_chart_destroy(c);
  return st;
}

/* ------------------------------------------------------- 10) temperature ---- */

/* "−3.5": a temperature with one decimal and U+2212 for the minus */
static void celsius(char *buf, size_t n, double t) {
  double r = round(10 * t) / 10;
  snprintf(buf, n, "%s%.1f", r < 0 ? "−" : "", fabs(r));
}

sw_status_t sw_plot_temperature_create(sw_ctx_t *ctx, const sw_plot_temperature_t *d, sw_chart_t **out) {
  sw_status_t st = figure_begin(ctx, out, "temperature",
                                (const fig_field_t[]){{"cur_t_c", d->cur_t_c, d->n_cur},
                                                      {"cur_f1_hz", d->cur_f1_hz, d->n_cur},
                                                      {"model_t_c", d->model_t_c, d->n_model},
                                                      {"model_f1_hz", d->model_f1_hz, d->n_model},
                                                      {0}},
                                NULL);
  if (st != SW_OK) return st;
  if (d->n_model < 2) return sw_fail(ctx, SW_EDATA, "temperature figure: the model curve needs 2 points");
  size_t n = d->n_model;
  sw_chart_t *c = NULL;
  char buf[512], *bl = esc(d->base_label ? d->base_label : sw_tr(d->tr, "baseline")),
                 *cl = esc(d->cur_label ? d->cur_label : sw_tr(d->tr, "period"));
  double *in = NULL, *outside = NULL, *lo = NULL, *hi = NULL;
  if (!(in = sw_calloc(ctx, 4 * n, sizeof *in))) {
    st = SW_ENOMEM;
    goto fail;
  }
  outside = in + n, lo = outside + n, hi = lo + n;
  /* the curve over the baseline's temperatures, and beyond them (each side joined to it) */
  bool has_range = isfinite(d->base_t_min_c) && isfinite(d->base_t_max_c);
  bool any_out = false;
  for (size_t k = 0; k < n; k++) {
    double t = d->model_t_c[k];
    bool inside = !has_range || (t >= d->base_t_min_c && t <= d->base_t_max_c);
    in[k] = inside ? d->model_f1_hz[k] : NAN;
    outside[k] = inside ? NAN : d->model_f1_hz[k];
    any_out = any_out || !inside;
  }
  for (size_t k = 0; k + 1 < n; k++) /* the dashed part reaches the solid one */
    if (isnan(outside[k]) != isnan(outside[k + 1]))
      outside[isnan(outside[k]) ? k : k + 1] = d->model_f1_hz[isnan(outside[k]) ? k : k + 1];
  bool band = isfinite(d->sigma_hz) && d->sigma_hz > 0;
  for (size_t k = 0; k < n; k++)
    lo[k] = d->model_f1_hz[k] - 2 * d->sigma_hz, hi[k] = d->model_f1_hz[k] + 2 * d->sigma_hz;
  int m = snprintf(buf, sizeof buf, "%s", d->title ? d->title : "");
  if (d->extrapolated && m >= 0 && (size_t)m < sizeof buf)
    m += snprintf(buf + m, sizeof buf - (size_t)m,
                  "%s<span size=\"smaller\" weight=\"normal\"><i>%s</i></span>", m > 0 ? "\n" : "",
                  sw_tr(d->tr, "the period lies beyond the baseline's temperatures: the model there is "
                               "extrapolated (dashed)"));
  bool fixed = isfinite(d->f1_lo_hz) && isfinite(d->f1_hi_hz) && d->f1_hi_hz > d->f1_lo_hz;
  if (fixed && d->n_off_scale && m >= 0 && (size_t)m < sizeof buf) {
    char off[256];
    snprintf(off, sizeof off,
             sw_trn(d->tr, "%zu passage off the scale (f<sub>1</sub> outside %.2f–%.2f Hz)",
                    "%zu passages off the scale (f<sub>1</sub> outside %.2f–%.2f Hz)", d->n_off_scale),
             d->n_off_scale, d->f1_lo_hz, d->f1_hi_hz);
    snprintf(buf + m, sizeof buf - (size_t)m, "%s<span size=\"smaller\" weight=\"normal\">%s</span>",
             m > 0 ? "\n" : "", off);
  }
  TRY(chart_new(ctx, 1, buf[0] ? buf : NULL, &c));
  sw_axes_t *ax = sw_chart_axes(c, 0);
  double sky[3];
  sw_palette_okabe_ito(C_SKY, sky);
  if (band)
    TRY(sw_axes_fill_add(ctx, ax, d->model_t_c, lo, hi, n, sky, 0.3, sw_tr(d->tr, "model ± 2<i>σ</i>")));
  if (d->base_t_c && d->base_f1_hz && d->n_base) {
    sw_style_t b = sw_style_scatter(C_BLACK, SW_MARKER_CIRCLE);
    b.rgb[0] = b.rgb[1] = b.rgb[2] = 0.55;
    b.alpha = 0.8;
    b.marker_size_pt = 3.2;
    TRY(sw_axes_series_add(ctx, ax, d->base_t_c, d->base_f1_hz, d->n_base, &b, bl));
  }
  sw_style_t f = style_of(C_BLUE, 1.6, SW_DASH_SOLID, SW_MARKER_NONE, 0);
  TRY(sw_axes_series_add(ctx, ax, d->model_t_c, in, n, &f, sw_tr(d->tr, "temperature model")));
  if (any_out) {
    sw_style_t e = style_of(C_BLUE, 1.4, SW_DASH_DASHED, SW_MARKER_NONE, 0);
    TRY(sw_axes_series_add(ctx, ax, d->model_t_c, outside, n, &e, sw_tr(d->tr, "model, extrapolated")));
  }
  sw_style_t p = sw_style_scatter(C_VERMILLION, SW_MARKER_DIAMOND);
  p.marker_size_pt = 5.5;
  TRY(sw_axes_series_add(ctx, ax, d->cur_t_c, d->cur_f1_hz, d->n_cur, &p, cl));
  if (isfinite(d->knee_c)) {
    char t[32];
    celsius(t, sizeof t, d->knee_c);
    snprintf(buf, sizeof buf, sw_tr(d->tr, "freezing knee %s °C (%s)"), t,
             d->knee_fitted ? sw_tr(d->tr, "fitted") : sw_tr(d->tr, "configured"));
    sw_style_t k = style_of(C_BLACK, 1.0, SW_DASH_DOTTED, SW_MARKER_NONE, 0);
    TRY(sw_axes_refline_add(ctx, ax, SW_AXIS_X, d->knee_c, &k, buf));
  }
  if (isfinite(d->reference_c)) {
    char t[32];
    celsius(t, sizeof t, d->reference_c);
    snprintf(buf, sizeof buf, sw_tr(d->tr, "reference %s °C"), t);
    sw_style_t r = style_of(C_GREEN, 1.0, SW_DASH_DASHDOT, SW_MARKER_NONE, 0);
    TRY(sw_axes_refline_add(ctx, ax, SW_AXIS_X, d->reference_c, &r, buf));
  }
  if (fixed) TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_Y, d->f1_lo_hz, d->f1_hi_hz));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, "Girder temperature <i>T</i> (°C)")));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, "<i>f</i><sub>1</sub> (Hz)"));
  g_free(bl), g_free(cl);
  free(in);
  *out = c;
  return SW_OK;
fail:
  g_free(bl), g_free(cl);
  free(in);
  sw_chart_destroy(c);
  return st;
}

/* ----------------------------------------------------------- 11) fatigue ---- */

/* "2·10<sup>6</sup>": a power of ten's multiple in markup (a plain number below 10^4) */
static void cycles_text(char *buf, size_t n, double N) {
  if (!(N >= 1e4)) {
    snprintf(buf, n, "%.0f", N);
    return;
  }
  int e = (int)floor(log10(N) + 1e-9);
  double m = N / pow(10, e);
  if (fabs(m - 1) < 1e-6)
    snprintf(buf, n, "10<sup>%d</sup>", e);
  else
    snprintf(buf, n, "%.3g·10<sup>%d</sup>", m, e);
}

/* The S-N diagram: the curve with its knee and cut-off, the exceedance spectrum, the
 * equivalent range. */
static sw_status_t fatigue_sn_panel(sw_ctx_t *ctx, sw_axes_t *ax, const sw_plot_fatigue_t *d) {
  sw_status_t st = SW_OK;
  char buf[320], nb[64];
  bool cut = isfinite(d->cutoff_N) && isfinite(d->cutoff_range_MPa) && d->cutoff_range_MPa > 0;
  char *cl = esc(d->curve_label ? d->curve_label : sw_tr(d->tr, "S-N curve"));
  snprintf(buf, sizeof buf, sw_tr(d->tr, "S-N curve %s%s"), cl, cut ? "" : sw_tr(d->tr, " (no cut-off)"));
  g_free(cl);
  sw_style_t sc = style_of(C_BLACK, 1.6, SW_DASH_SOLID, SW_MARKER_NONE, 0);
  TRY(sw_axes_series_add(ctx, ax, d->sn_N, d->sn_range_MPa, d->n_sn, &sc, buf));
  /* the cut-off's range, below which cycles do no damage, to the right edge */
  double x_end = d->sn_N[d->n_sn - 1];
  for (size_t i = 0; i < d->n_spec; i++)
    if (isfinite(d->spec_cycles[i])) x_end = fmax(x_end, d->spec_cycles[i]);
  if (cut) {
    x_end = fmax(x_end, 100 * d->cutoff_N);
    const double cx[2] = {d->cutoff_N, x_end}, cy[2] = {d->cutoff_range_MPa, d->cutoff_range_MPa};
    sw_style_t sd = style_of(C_BLACK, 1.2, SW_DASH_DASHED, SW_MARKER_NONE, 0);
    TRY(sw_axes_series_add(ctx, ax, cx, cy, 2, &sd, NULL));
    sw_style_t m = style_of(C_BLACK, 0, SW_DASH_SOLID, SW_MARKER_SQUARE, 5.5);
    cycles_text(nb, sizeof nb, d->cutoff_N);
    snprintf(buf, sizeof buf, sw_tr(d->tr, "cut-off %.3g MPa at %s"), d->cutoff_range_MPa, nb);
    TRY(sw_axes_series_add(ctx, ax, &d->cutoff_N, &d->cutoff_range_MPa, 1, &m, buf));
  }
  if (isfinite(d->knee_N) && isfinite(d->knee_range_MPa) && d->knee_range_MPa > 0) {
    sw_style_t m = style_of(C_BLACK, 0, SW_DASH_SOLID, SW_MARKER_CIRCLE, 5.5);
    m.marker_open = true;
    cycles_text(nb, sizeof nb, d->knee_N);
    snprintf(buf, sizeof buf, sw_tr(d->tr, "knee %.3g MPa at %s"), d->knee_range_MPa, nb);
    TRY(sw_axes_series_add(ctx, ax, &d->knee_N, &d->knee_range_MPa, 1, &m, buf));
  }
  if (d->n_spec) {
    sw_style_t ss = style_of(C_BLUE, 1.2, SW_DASH_SOLID, SW_MARKER_CIRCLE, 3.5);
    char *dn = esc(d->detail ? d->detail : sw_tr(d->tr, "detail"));
    snprintf(buf, sizeof buf, sw_tr(d->tr, "%s, period: cycles ≥ Δ<i>σ</i>"), dn);
    g_free(dn);
    TRY(sw_axes_series_add(ctx, ax, d->spec_cycles, d->spec_range_MPa, d->n_spec, &ss, buf));
  }
  if (isfinite(d->eq_N) && isfinite(d->eq_range_MPa) && d->eq_range_MPa > 0) {
    sw_style_t se = style_of(C_VERMILLION, 0, SW_DASH_SOLID, SW_MARKER_DIAMOND, 7);
    cycles_text(nb, sizeof nb, d->eq_N);
    snprintf(buf, sizeof buf, sw_tr(d->tr, "equivalent range Δ<i>σ</i><sub>E</sub> %.3g MPa at %s"),
             d->eq_range_MPa, nb);
    TRY(sw_axes_series_add(ctx, ax, &d->eq_N, &d->eq_range_MPa, 1, &se, buf));
  }
  sw_axes_scale_set(ax, SW_AXIS_X, SW_SCALE_LOG);
  sw_axes_scale_set(ax, SW_AXIS_Y, SW_SCALE_LOG);
  /* two decades above the data for the legend in the upper left, above the curve's
   * start (10^4 cycles in the report, which a wide legend reaches) and the spectrum */
  double lo = INFINITY, hi = -INFINITY, l2, h2;
  finite_range(d->sn_range_MPa, d->n_sn, &lo, &hi);
  if (d->n_spec) {
    finite_range(d->spec_range_MPa, d->n_spec, &l2, &h2);
    lo = fmin(lo, l2), hi = fmax(hi, h2);
  }
  if (isfinite(d->eq_range_MPa) && d->eq_range_MPa > 0) lo = fmin(lo, d->eq_range_MPa);
  if (lo > 0 && isfinite(hi))
    TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_Y, pow(10, floor(log10(lo) + 1e-9)),
                           pow(10, ceil(log10(hi) - 1e-9) + 2)));
  sw_axes_legend_set(ax, SW_LEGEND_UPPER_LEFT);
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, "Cycles <i>N</i>")));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Range Δ<i>σ</i> (MPa)")));
fail:
  return st;
}

/* The cumulative Miner's sum of every detail over the periods. */
static sw_status_t fatigue_damage_panel(sw_ctx_t *ctx, sw_axes_t *ax, const sw_plot_fatigue_t *d) {
  static const size_t colours[] = {C_BLUE, C_ORANGE, C_GREEN, C_PURPLE, C_SKY, C_VERMILLION};
  static const sw_marker_t marks[] = {SW_MARKER_CIRCLE, SW_MARKER_SQUARE, SW_MARKER_TRIANGLE,
                                      SW_MARKER_DIAMOND};
  size_t n = d->n_periods;
  sw_status_t st = SW_OK;
  char **cats = sw_calloc(ctx, n, sizeof *cats);
  double *x = sw_calloc(ctx, n, sizeof *x);
  if (!cats || !x) {
    st = SW_ENOMEM;
    goto fail;
  }
  for (size_t i = 0; i < n; i++)
    cats[i] = esc(d->periods[i]), x[i] = (double)i;
  for (size_t k = 0; k < d->n_details; k++) {
    const double *y = d->damage_total + k * n;
    sw_style_t s = style_of(colours[k % 6], 1.4, SW_DASH_SOLID, marks[k % 4], 5.5);
    char *dn = esc(d->detail_names[k]), lab[512];
    snprintf(lab, sizeof lab, "%s%s", dn, k == d->governing ? sw_tr(d->tr, " (governing)") : "");
    g_free(dn);
    TRY(sw_axes_series_add(ctx, ax, x, y, n, &s, lab));
  }
  sw_axes_scale_set(ax, SW_AXIS_Y, SW_SCALE_LOG);
  TRY(sw_axes_categories_set(ctx, ax, (const char *const *)cats, n));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, "Monitoring period")));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Damage <i>D</i>")));
fail:
  for (size_t i = 0; cats && i < n; i++)
    g_free(cats[i]);
  free(cats), free(x);
  return st;
}

sw_status_t sw_plot_fatigue_create(sw_ctx_t *ctx, const sw_plot_fatigue_t *d, sw_chart_t **out) {
  sw_status_t st = figure_begin(
      ctx, out, "fatigue",
      (const fig_field_t[]){{"sn_N", d->sn_N, d->n_sn}, {"sn_range_MPa", d->sn_range_MPa, d->n_sn}, {0}},
      NULL);
  if (st != SW_OK) return st;
  if (d->n_spec && (!d->spec_cycles || !d->spec_range_MPa))
    return sw_fail(ctx, SW_EDATA, "fatigue figure: %zu spectrum points but no arrays", d->n_spec);
  /* the damage panel when a detail has damage to show on its log axis */
  bool damage = false;
  if (d->n_periods && d->periods && d->detail_names && d->damage_total)
    for (size_t i = 0; i < d->n_details * d->n_periods; i++)
      damage = damage || (isfinite(d->damage_total[i]) && d->damage_total[i] > 0);
  sw_chart_t *c = NULL;
  TRY(chart_new(ctx, damage ? 2 : 1, d->title, &c));
  TRY(fatigue_sn_panel(ctx, sw_chart_axes(c, 0), d));
  if (damage) {
    sw_chart_panel_weight_set(c, 0, 1.5);
    TRY(fatigue_damage_panel(ctx, sw_chart_axes(c, 1), d));
  }
  *out = c;
  return SW_OK;
fail:
  sw_chart_destroy(c);
  return st;
}

/* ------------------------------------------------------------- 12) loads ---- */

/* The train-mass histogram: each bin's passages stacked by type, one colour a type
 * (the stack's top type drawn first, each lower one over it: the bars start at 0). */
sw_status_t sw_plot_loads_create(sw_ctx_t *ctx, const sw_plot_loads_t *d, sw_chart_t **out) {
  *out = NULL;
  size_t nb = d->n_bins, nt = d->n_types;
  if (!nb || !nt || !d->counts || !d->types)
    return sw_fail(ctx, SW_EDATA, "loads figure: no weighed passages (%zu bins, %zu types)", nb, nt);
  if (!(d->bin_width_t > 0) || !isfinite(d->bin_lo_t))
    return sw_fail(ctx, SW_EDATA, "loads figure: bin width %g t from %g t", d->bin_width_t, d->bin_lo_t);
  static const size_t colours[] = {C_BLUE, C_ORANGE, C_GREEN, C_SKY, C_PURPLE, C_VERMILLION};
  sw_status_t st = SW_OK;
  sw_chart_t *c = NULL;
  double *x = sw_calloc(ctx, nb * (nt + 1), sizeof *x), *cum = x + nb, ymax = 0;
  if (!x) return SW_ENOMEM;
  TRY(chart_new(ctx, 1, d->title, &c));
  sw_axes_t *ax = sw_chart_axes(c, 0);
  for (size_t b = 0; b < nb; b++) {
    x[b] = d->bin_lo_t + ((double)b + 0.5) * d->bin_width_t;
    for (size_t k = 0; k < nt; k++) {
      double v = d->counts[k * nb + b];
      cum[k * nb + b] = (k ? cum[(k - 1) * nb + b] : 0) + (isfinite(v) && v > 0 ? v : 0);
    }
    ymax = fmax(ymax, cum[(nt - 1) * nb + b]);
  }
  /* the legend lists the types as the stacks hold them, the top one first */
  for (size_t k = nt; k-- > 0;) {
    sw_style_t s = style_of(colours[k % 6], 0.6, SW_DASH_SOLID, SW_MARKER_NONE, 0);
    char *tn = esc(d->types[k]);
    st = sw_axes_bars_add(ctx, ax, x, cum + k * nb, nb, 0.96 * d->bin_width_t, NULL, NULL, &s, tn);
    g_free(tn);
    if (st != SW_OK) goto fail;
  }
  TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_X, d->bin_lo_t, d->bin_lo_t + (double)nb * d->bin_width_t));
  /* whole passages on the y axis, a fifth above the tallest bar for the legend */
  TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_Y, 0, fmax(4, ceil(1.25 * ymax))));
  sw_axes_legend_set(ax, SW_LEGEND_BEST);
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, "Train mass (t)")));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Passages")));
  free(x);
  *out = c;
  return SW_OK;
fail:
  free(x);
  sw_chart_destroy(c);
  return st;
}

/* ------------------------------------------------- 14) the gauges' health ---- */

/* The four rules' measures of gauge j as shares of their limits (1: at the limit):
 * the missing usable share over the allowed, the noise ratio's excess over the allowed
 * excess, |zero walk| over its limit, the larger |sensitivity change| over its limit. */
static void health_shares(const sw_plot_health_t *d, size_t j, double q[4]) {
  double su = 100 - d->min_usable_pct, sn = d->noise_factor - 1;
  q[0] = isfinite(d->usable_pct[j]) && su > 0 ? (100 - d->usable_pct[j]) / su : NAN;
  q[1] = isfinite(d->noise_ratio[j]) && sn > 0 ? fmax(0.0, d->noise_ratio[j] - 1) / sn : NAN;
  q[2] = d->drift_limit_ue_month > 0 ? fabs(d->drift_ue_month[j]) / d->drift_limit_ue_month : NAN;
  double m = fmax(fabs(d->sens_model_pct[j]), fabs(d->sens_neighbours_pct[j])); /* NaN only when both are */
  q[3] = d->sensitivity_limit_pct > 0 ? m / d->sensitivity_limit_pct : NAN;
}

sw_status_t sw_plot_health_create(sw_ctx_t *ctx, const sw_plot_health_t *d, sw_chart_t **out) {
  *out = NULL;
  size_t n = d->n;
  if (!n || !d->x_m || !d->ids || !d->reasons || !d->usable_pct || !d->noise_ratio || !d->drift_ue_month ||
      !d->sens_model_pct || !d->sens_neighbours_pct)
    return sw_fail(ctx, SW_EDATA, "gauge health figure: %zu gauges, or a quantity missing", n);
  static const size_t colours[4] = {C_SKY, C_ORANGE, C_GREEN, C_PURPLE};
  static const char *const names[4] = {SW_N_("unusable passages"), SW_N_("noise"), SW_N_("zero walk"),
                                       SW_N_("sensitivity")};
  sw_status_t st = SW_OK;
  sw_chart_t *c = NULL;
  double *x = sw_calloc(ctx, 9 * n, sizeof *x), *q = x + n, top = 1;
  unsigned char *over = sw_calloc(ctx, 4 * n, sizeof *over);
  if (!x || !over) {
    free(x);
    free(over);
    return SW_ENOMEM;
  }
  /* the bars of a gauge side by side, a fifth of the narrowest spacing each */
  double wbar = 0.2 * min_spacing(d->x_m, n, 1.0);
  for (size_t j = 0; j < n; j++) {
    double v[4];
    health_shares(d, j, v);
    for (size_t k = 0; k < 4; k++) {
      q[k * n + j] = v[k];
      over[k * n + j] = v[k] > 1;
      if (isfinite(v[k])) top = fmax(top, v[k]);
    }
  }
  TRY(chart_new(ctx, 1, d->title, &c));
  sw_axes_t *ax = sw_chart_axes(c, 0);
  for (size_t k = 0; k < 4; k++) {
    for (size_t j = 0; j < n; j++)
      x[j] = d->x_m[j] + ((double)k - 1.5) * wbar;
    sw_style_t s = style_of(colours[k], 0.6, SW_DASH_SOLID, SW_MARKER_NONE, 0);
    TRY(sw_axes_bars_add(ctx, ax, x, q + k * n, n, 0.95 * wbar, NULL, over + k * n, &s,
                         sw_tr(d->tr, names[k])));
  }
  sw_style_t lim = style_of(C_VERMILLION, 0.9, SW_DASH_DASHED, SW_MARKER_NONE, 0);
  TRY(sw_axes_refline_add(ctx, ax, SW_AXIS_Y, 1.0, &lim, sw_tr(d->tr, "limit")));
  /* a gauge needing attention named over its tallest bar */
  for (size_t j = 0; j < n; j++) {
    if (!d->reasons[j]) continue;
    double h = 0;
    for (size_t k = 0; k < 4; k++)
      if (isfinite(q[k * n + j])) h = fmax(h, q[k * n + j]);
    char *id = esc(d->ids[j]);
    char *m = g_strdup_printf("<span foreground=\"#b34700\"><b>%s</b></span>", id);
    st = sw_axes_text_add(ctx, ax, d->x_m[j], h, 0.5, 1.0, m);
    g_free(id);
    g_free(m);
    if (st != SW_OK) goto fail;
  }
  TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_Y, 0, 1.25 * fmax(1.2, top)));
  double x0, x1;
  finite_range(d->x_m, n, &x0, &x1);
  if (isfinite(x0)) TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_X, x0 - 5 * wbar, x1 + 5 * wbar));
  sw_axes_legend_set(ax, SW_LEGEND_BEST);
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, "Gauge position (m)")));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Share of the rule's limit")));
  free(x);
  free(over);
  *out = c;
  return SW_OK;
fail:
  free(x);
  free(over);
  sw_chart_destroy(c);
  return st;
}

/* --------------------------------------------------- 13) influence lines ---- */

/* the lower panel: each sensor's calibrated scale on the model's, filled where chosen */
static sw_status_t infl_scales(sw_ctx_t *ctx, sw_axes_t *ax, const sw_plot_infl_t *d, double *tmp) {
  sw_status_t st = SW_OK;
  size_t n = d->n_lines;
  double *y = tmp + n;
  for (int k = 0; k < 2 && st == SW_OK; k++) {
    for (size_t j = 0; j < n; j++) {
      tmp[j] = d->sensor_x_m[j];
      y[j] = (d->chosen[j] != 0) == (k == 0) ? d->scale_pct[j] : NAN;
    }
    sw_style_t s = sw_style_scatter(C_BLUE, SW_MARKER_CIRCLE);
    s.marker_size_pt = 5;
    s.marker_open = k == 1;
    st = sw_axes_series_add(ctx, ax, tmp, y, n, &s,
                            k == 0 ? sw_tr(d->tr, "calibrated line chosen")
                                   : sw_tr(d->tr, "model's line chosen"));
  }
  if (st == SW_OK) st = sw_axes_refline_add(ctx, ax, SW_AXIS_Y, 0, NULL, NULL);
  if (st == SW_OK) st = sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, "Sensor position (m)"));
  if (st == SW_OK) st = sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Δ scale (%)"));
  sw_axes_legend_set(ax, SW_LEGEND_BEST);
  return st;
}

sw_status_t sw_plot_infl_create(sw_ctx_t *ctx, const sw_plot_infl_t *d, sw_chart_t **out) {
  *out = NULL;
  if (!d->n_lines || d->n_nodes < 2 || !d->node_m || !d->cal || !d->model || !d->sensor || !d->n_shown ||
      d->n_shown > 6)
    return sw_fail(ctx, SW_EDATA, "influence-line figure: %zu lines of %zu nodes, %zu shown", d->n_lines,
                   d->n_nodes, d->n_shown);
  static const size_t colours[] = {C_BLUE, C_VERMILLION, C_GREEN, C_PURPLE, C_ORANGE, C_SKY};
  sw_status_t st = SW_OK;
  sw_chart_t *c = NULL;
  double *tmp = sw_calloc(ctx, 2 * (d->n_lines + d->n_nodes), sizeof *tmp);
  if (!tmp) return SW_ENOMEM;
  TRY(chart_new(ctx, 2, d->title, &c));
  sw_chart_panel_weight_set(c, 0, 1.25);
  sw_axes_t *ax = sw_chart_axes(c, 0);
  for (size_t k = 0; k < d->n_shown; k++) {
    size_t j = d->shown[k];
    if (j >= d->n_lines) continue;
    char *id = esc(d->sensor[j]), leg[160];
    snprintf(leg, sizeof leg, "%s%s", id, d->chosen[j] ? sw_tr(d->tr, " (calibrated chosen)") : "");
    g_free(id);
    sw_style_t s = style_of(colours[k % 6], 1.4, SW_DASH_SOLID, SW_MARKER_NONE, 0);
    TRY(sw_axes_series_add(ctx, ax, d->node_m, d->cal + j * d->n_nodes, d->n_nodes, &s, leg));
    s = style_of(colours[k % 6], 1.0, SW_DASH_DASHED, SW_MARKER_NONE, 0);
    TRY(sw_axes_series_add(ctx, ax, d->node_m, d->model + j * d->n_nodes, d->n_nodes, &s,
                           k == 0 ? sw_tr(d->tr, "dashed: the updated model's") : NULL));
  }
  sw_axes_legend_set(ax, SW_LEGEND_BEST);
  TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_X, d->node_m[0], d->node_m[d->n_nodes - 1]));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_X, sw_tr(d->tr, "Load position (m)")));
  TRY(sw_axes_label_set(ctx, ax, SW_AXIS_Y, sw_tr(d->tr, "Line (µε/kN)")));
  ax = sw_chart_axes(c, 1);
  TRY(infl_scales(ctx, ax, d, tmp));
  TRY(sw_axes_limits_set(ctx, ax, SW_AXIS_X, d->node_m[0], d->node_m[d->n_nodes - 1]));
  free(tmp);
  *out = c;
  return SW_OK;
fail:
  free(tmp);
  sw_chart_destroy(c);
  return st;
}
