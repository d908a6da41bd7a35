/* The chart object: panels, their axes settings and what they show (copied in). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot-private.h"

sw_status_t plot_markup_check(sw_ctx_t *ctx, const char *markup) {
  if (!markup) return SW_OK;
  GError *err = NULL;
  if (!pango_parse_markup(markup, -1, 0, NULL, NULL, NULL, &err)) {
    sw_status_t st = sw_fail(ctx, SW_EDATA, "text \"%s\": bad Pango markup: %s", markup,
                             err ? err->message : sw_msg("parse error"));
    if (err) g_error_free(err);
    return st;
  }
  return SW_OK;
}

/* Copies markup after checking it; *dst keeps its old value on failure. */
static sw_status_t text_set(sw_ctx_t *ctx, char **dst, const char *markup) {
  sw_status_t st = plot_markup_check(ctx, markup);
  if (st != SW_OK) return st;
  char *d = NULL;
  if (markup && !(d = sw_strdup(ctx, markup))) return SW_ENOMEM;
  free(*dst);
  *dst = d;
  return SW_OK;
}

sw_style_t sw_style_line(size_t i) {
  sw_style_t s = {
      .alpha = 1, .line_width_pt = 1.5, .dash = SW_DASH_SOLID, .marker = SW_MARKER_NONE, .marker_size_pt = 5};
  sw_palette_okabe_ito(i, s.rgb);
  return s;
}

sw_style_t sw_style_scatter(size_t i, sw_marker_t m) {
  sw_style_t s = sw_style_line(i);
  s.line_width_pt = 0;
  s.marker = m;
  return s;
}

static void axes_destroy(sw_axes_t *ax) {
  if (!ax) return;
  for (size_t i = 0; i < ax->n_items; i++) {
    plot_item_t *it = &ax->items[i];
    free(it->x), free(it->y), free(it->xlo), free(it->xhi), free(it->ylo), free(it->yhi);
    free(it->values), free(it->outline), free(it->text);
  }
  free(ax->items);
  for (int a = 0; a < 3; a++) {
    free(ax->axis[a].label);
    for (size_t k = 0; k < ax->axis[a].n_cats; k++)
      free(ax->axis[a].cats[k]);
    free(ax->axis[a].cats);
  }
  free(ax);
}

void sw_chart_destroy(sw_chart_t *c) {
  if (!c) return;
  for (size_t i = 0; i < c->n_panels; i++)
    axes_destroy(c->panels[i]);
  if (c->pctx) g_object_unref(c->pctx);
  if (c->fm && c->own_fm) g_object_unref(c->fm);
  free(c->family);
  free(c->title);
  free(c);
}

/* A Pango context on the font map with output that does not depend on the device:
 * no hinting, no metric hinting, grey antialiasing, unrounded glyph positions, 72 units
 * per inch (so font sizes in points are user units). */
static sw_status_t context_make(sw_ctx_t *ctx, sw_chart_t *c) {
  if (c->pctx) g_object_unref(c->pctx);
  c->pctx = sw_plot_text_context(c->fm, 72, CAIRO_ANTIALIAS_GRAY, false);
  if (!c->pctx) return sw_fail(ctx, SW_ESOFTWARE, "chart: cannot create a Pango context");
  return SW_OK;
}

sw_status_t sw_chart_create(sw_ctx_t *ctx, size_t n_panels, const char *font_family, double base_pt,
                            sw_chart_t **out) {
  *out = NULL;
  if (n_panels < 1 || n_panels > SW_PLOT_MAX_PANELS)
    return sw_fail(ctx, SW_EDATA, "chart: %zu panels asked, 1 to %d possible", n_panels, SW_PLOT_MAX_PANELS);
  sw_chart_t *c = sw_calloc(ctx, 1, sizeof *c);
  if (!c) return SW_ENOMEM;
  c->base_pt = base_pt > 0 ? base_pt : 9;
  c->family = sw_strdup(ctx, font_family ? font_family : "DejaVu Sans");
  if (!c->family) goto fail;
  for (size_t i = 0; i < n_panels; i++) {
    sw_axes_t *ax = sw_calloc(ctx, 1, sizeof *ax);
    if (!ax) goto fail;
    c->panels[c->n_panels++] = ax;
    ax->chart = c;
    ax->grid = true;
    ax->legend = SW_LEGEND_BEST;
    ax->weight = 1;
    for (int a = 0; a < 3; a++)
      ax->axis[a].show_labels = true;
  }
  c->fm = pango_cairo_font_map_new();
  c->own_fm = true;
  if (!c->fm) {
    sw_fail(ctx, SW_ESOFTWARE, "chart: cannot create a Pango font map");
    goto fail;
  }
  if (context_make(ctx, c) != SW_OK) goto fail;
  *out = c;
  return SW_OK;
fail:
  sw_chart_destroy(c);
  return ctx ? ctx->status : SW_ENOMEM;
}

void sw_chart_font_map_set(sw_chart_t *c, PangoFontMap *fm) {
  if (!fm || fm == c->fm) return;
  if (c->own_fm) g_object_unref(c->fm);
  c->fm = fm;
  c->own_fm = false;
  context_make(NULL, c);
}

sw_status_t sw_chart_title_set(sw_ctx_t *ctx, sw_chart_t *c, const char *markup) {
  return text_set(ctx, &c->title, markup);
}

void sw_chart_share_x(sw_chart_t *c, bool share) { c->share_x = share; }

void sw_chart_panel_weight_set(sw_chart_t *c, size_t i, double weight) {
  if (i < c->n_panels && weight > 0 && isfinite(weight)) c->panels[i]->weight = weight;
}

size_t sw_chart_panels(const sw_chart_t *c) { return c->n_panels; }

sw_axes_t *sw_chart_axes(sw_chart_t *c, size_t i) { return i < c->n_panels ? c->panels[i] : NULL; }

/* ---- axes settings ---- */

static bool axis_ok(sw_axis_id_t a) { return a == SW_AXIS_X || a == SW_AXIS_Y || a == SW_AXIS_COLORBAR; }

sw_status_t sw_axes_label_set(sw_ctx_t *ctx, sw_axes_t *ax, sw_axis_id_t axis, const char *markup) {
  if (!axis_ok(axis)) return sw_fail(ctx, SW_EDATA, "axis label: unknown axis %d", (int)axis);
  return text_set(ctx, &ax->axis[axis].label, markup);
}

void sw_axes_scale_set(sw_axes_t *ax, sw_axis_id_t axis, sw_scale_t scale) {
  if (axis == SW_AXIS_X || axis == SW_AXIS_Y) ax->axis[axis].scale = scale;
}

sw_status_t sw_axes_limits_set(sw_ctx_t *ctx, sw_axes_t *ax, sw_axis_id_t axis, double lo, double hi) {
  if (axis != SW_AXIS_X && axis != SW_AXIS_Y)
    return sw_fail(ctx, SW_EDATA, "axis limits: only the x and y axes have limits");
  if (!isfinite(lo) || !isfinite(hi) || !(lo < hi))
    return sw_fail(ctx, SW_EDATA, "axis limits [%g, %g]: need finite lo < hi", lo, hi);
  if (ax->axis[axis].scale == SW_SCALE_LOG && !(lo > 0))
    return sw_fail(ctx, SW_EDATA, "axis limits [%g, %g]: a log axis needs lo > 0", lo, hi);
  ax->axis[axis].fixed = true;
  ax->axis[axis].fix_lo = lo;
  ax->axis[axis].fix_hi = hi;
  return SW_OK;
}

sw_status_t sw_axes_categories_set(sw_ctx_t *ctx, sw_axes_t *ax, const char *const *labels, size_t n) {
  plot_axis_t *a = &ax->axis[SW_AXIS_X];
  if (n == 0 || n > SW_PLOT_MAX_TICKS)
    return sw_fail(ctx, SW_EDATA, "categories: %zu given, 1 to %d possible", n, SW_PLOT_MAX_TICKS);
  for (size_t k = 0; k < n; k++) {
    if (!labels[k]) return sw_fail(ctx, SW_EDATA, "categories: label %zu is NULL", k);
    sw_status_t st = plot_markup_check(ctx, labels[k]);
    if (st != SW_OK) return st;
  }
  char **c = sw_calloc(ctx, n, sizeof *c);
  if (!c) return SW_ENOMEM;
  for (size_t k = 0; k < n; k++)
    if (!(c[k] = sw_strdup(ctx, labels[k]))) {
      for (size_t j = 0; j < k; j++)
        free(c[j]);
      free(c);
      return SW_ENOMEM;
    }
  for (size_t k = 0; k < a->n_cats; k++)
    free(a->cats[k]);
  free(a->cats);
  a->cats = c;
  a->n_cats = n;
  a->scale = SW_SCALE_LINEAR;
  a->fixed = true;
  a->fix_lo = -0.5;
  a->fix_hi = (double)n - 0.5;
  return SW_OK;
}

void sw_axes_grid_set(sw_axes_t *ax, bool on) { ax->grid = on; }
void sw_axes_legend_set(sw_axes_t *ax, sw_legend_pos_t pos) { ax->legend = pos; }

void sw_axes_limits_get(const sw_axes_t *ax, sw_axis_id_t axis, double *lo, double *hi) {
  if (!axis_ok(axis)) {
    *lo = *hi = NAN;
    return;
  }
  *lo = ax->axis[axis].lo;
  *hi = ax->axis[axis].hi;
}

size_t sw_axes_tick_labels(const sw_axes_t *ax, sw_axis_id_t axis, double *values, sw_plot_box_t *boxes,
                           size_t cap) {
  if (!axis_ok(axis)) return 0;
  const plot_axis_t *a = &ax->axis[axis];
  if (!a->show_labels) return 0;
  size_t m = 0;
  for (size_t k = 0; k < a->n_ticks; k++) {
    if (!a->labelled[k]) continue;
    if (m < cap) {
      if (values) values[m] = a->ticks[k];
      if (boxes) boxes[m] = a->box[k];
    }
    m++;
  }
  return m;
}

void sw_axes_plot_area(const sw_axes_t *ax, sw_plot_box_t *box) {
  *box = (sw_plot_box_t){ax->px, ax->py, ax->pw, ax->ph};
}

/* ---- items ---- */

static plot_item_t *item_new(sw_ctx_t *ctx, sw_axes_t *ax, plot_item_kind_t kind, const char *text) {
  if (plot_markup_check(ctx, text) != SW_OK) return NULL;
  if (ax->n_items == ax->cap_items) {
    size_t cap = ax->cap_items ? 2 * ax->cap_items : 8;
    plot_item_t *p = sw_realloc(ctx, ax->items, cap, sizeof *p);
    if (!p) return NULL;
    ax->items = p;
    ax->cap_items = cap;
  }
  plot_item_t *it = &ax->items[ax->n_items];
  memset(it, 0, sizeof *it);
  it->kind = kind;
  it->style = sw_style_line(0);
  if (text && !(it->text = sw_strdup(ctx, text))) return NULL;
  ax->n_items++;
  return it;
}

/* Drops the last item after a failed copy. */
static sw_status_t item_drop(sw_axes_t *ax, sw_status_t st) {
  plot_item_t *it = &ax->items[--ax->n_items];
  free(it->x), free(it->y), free(it->xlo), free(it->xhi), free(it->ylo), free(it->yhi);
  free(it->values), free(it->outline), free(it->text);
  return st;
}

static sw_status_t copy_arr(sw_ctx_t *ctx, double **dst, const double *src, size_t n) {
  if (!src) return SW_OK;
  *dst = sw_calloc(ctx, n, sizeof **dst);
  if (!*dst) return SW_ENOMEM;
  memcpy(*dst, src, n * sizeof **dst);
  return SW_OK;
}

static sw_status_t style_check(sw_ctx_t *ctx, const sw_style_t *s) {
  if (!s) return SW_OK;
  if (!(s->line_width_pt >= 0) || !(s->marker_size_pt >= 0) || !(s->alpha >= 0 && s->alpha <= 1))
    return sw_fail(ctx, SW_EDATA, "style: line width %g, marker size %g, alpha %g out of range",
                   s->line_width_pt, s->marker_size_pt, s->alpha);
  return SW_OK;
}

sw_status_t sw_axes_series_add(sw_ctx_t *ctx, sw_axes_t *ax, const double *x, const double *y, size_t n,
                               const sw_style_t *style, const char *legend) {
  return sw_axes_errorbars_add(ctx, ax, x, y, NULL, NULL, NULL, NULL, n, style, legend);
}

sw_status_t sw_axes_errorbars_add(sw_ctx_t *ctx, sw_axes_t *ax, const double *x, const double *y,
                                  const double *xlo, const double *xhi, const double *ylo, const double *yhi,
                                  size_t n, const sw_style_t *style, const char *legend) {
  if (n == 0 || !x || !y) return sw_fail(ctx, SW_EDATA, "series \"%s\": no points", legend ? legend : "");
  if (style_check(ctx, style) != SW_OK) return SW_EDATA;
  bool bars = xlo || xhi || ylo || yhi;
  plot_item_t *it = item_new(ctx, ax, bars ? PLOT_ERRORBARS : PLOT_SERIES, legend);
  if (!it) return ctx ? ctx->status : SW_ENOMEM;
  if (style) it->style = *style;
  it->n = n;
  sw_status_t st;
  if ((st = copy_arr(ctx, &it->x, x, n)) || (st = copy_arr(ctx, &it->y, y, n)) ||
      (st = copy_arr(ctx, &it->xlo, xlo, n)) || (st = copy_arr(ctx, &it->xhi, xhi, n)) ||
      (st = copy_arr(ctx, &it->ylo, ylo, n)) || (st = copy_arr(ctx, &it->yhi, yhi, n)))
    return item_drop(ax, st);
  return SW_OK;
}

sw_status_t sw_axes_bars_add(sw_ctx_t *ctx, sw_axes_t *ax, const double *x, const double *y, size_t n,
                             double width, const double *values, const unsigned char *outline,
                             const sw_style_t *style, const char *legend) {
  if (n == 0 || !x || !y) return sw_fail(ctx, SW_EDATA, "bars \"%s\": no bars", legend ? legend : "");
  if (!(width > 0) || !isfinite(width)) return sw_fail(ctx, SW_EDATA, "bars: width %g must be > 0", width);
  if (style_check(ctx, style) != SW_OK) return SW_EDATA;
  plot_item_t *it = item_new(ctx, ax, PLOT_BARS, legend);
  if (!it) return ctx ? ctx->status : SW_ENOMEM;
  if (style) it->style = *style;
  it->n = n;
  it->a = width;
  sw_status_t st;
  if ((st = copy_arr(ctx, &it->x, x, n)) || (st = copy_arr(ctx, &it->y, y, n)) ||
      (st = copy_arr(ctx, &it->values, values, n)))
    return item_drop(ax, st);
  if (outline) {
    if (!(it->outline = sw_calloc(ctx, n, 1))) return item_drop(ax, SW_ENOMEM);
    memcpy(it->outline, outline, n);
  }
  return SW_OK;
}

sw_status_t sw_axes_rug_add(sw_ctx_t *ctx, sw_axes_t *ax, const double *x, size_t n, bool at_top,
                            const sw_style_t *style, const char *legend) {
  if (n == 0 || !x) return sw_fail(ctx, SW_EDATA, "marks \"%s\": none given", legend ? legend : "");
  if (style_check(ctx, style) != SW_OK) return SW_EDATA;
  plot_item_t *it = item_new(ctx, ax, PLOT_RUG, legend);
  if (!it) return ctx ? ctx->status : SW_ENOMEM;
  if (style) it->style = *style;
  it->n = n;
  it->a = at_top ? 1 : 0;
  sw_status_t st = copy_arr(ctx, &it->x, x, n);
  if (st) return item_drop(ax, st);
  return SW_OK;
}

static sw_status_t region_add(sw_ctx_t *ctx, sw_axes_t *ax, plot_item_kind_t kind, double v0, double v1,
                              const double rgb[3], double alpha, const char *label) {
  if (!isfinite(v0) || !isfinite(v1) || !(v0 < v1))
    return sw_fail(ctx, SW_EDATA, "shaded %s [%g, %g]: need finite lo < hi",
                   kind == PLOT_XSPAN ? sw_msg("interval") : sw_msg("band"), v0, v1);
  plot_item_t *it = item_new(ctx, ax, kind, label);
  if (!it) return ctx ? ctx->status : SW_ENOMEM;
  it->a = v0;
  it->b = v1;
  memcpy(it->style.rgb, rgb, sizeof it->style.rgb);
  it->style.alpha = alpha >= 0 && alpha <= 1 ? alpha : 0.2;
  return SW_OK;
}

sw_status_t sw_axes_xspan_add(sw_ctx_t *ctx, sw_axes_t *ax, double x0, double x1, const double rgb[3],
                              double alpha, const char *label) {
  return region_add(ctx, ax, PLOT_XSPAN, x0, x1, rgb, alpha, label);
}

sw_status_t sw_axes_yband_add(sw_ctx_t *ctx, sw_axes_t *ax, double y0, double y1, const double rgb[3],
                              double alpha, const char *legend) {
  return region_add(ctx, ax, PLOT_YBAND, y0, y1, rgb, alpha, legend);
}

sw_status_t sw_axes_fill_add(sw_ctx_t *ctx, sw_axes_t *ax, const double *x, const double *ylo,
                             const double *yhi, size_t n, const double rgb[3], double alpha,
                             const char *legend) {
  if (n < 2 || !x || !ylo || !yhi)
    return sw_fail(ctx, SW_EDATA, "shaded area \"%s\": needs 2 points or more", legend ? legend : "");
  for (size_t k = 1; k < n; k++)
    if (isfinite(x[k - 1]) && isfinite(x[k]) && !(x[k] > x[k - 1]))
      return sw_fail(ctx, SW_EDATA, "shaded area \"%s\": x must increase (x[%zu] = %g after %g)",
                     legend ? legend : "", k, x[k], x[k - 1]);
  plot_item_t *it = item_new(ctx, ax, PLOT_FILL, legend);
  if (!it) return ctx ? ctx->status : SW_ENOMEM;
  it->n = n;
  memcpy(it->style.rgb, rgb, sizeof it->style.rgb);
  it->style.alpha = alpha >= 0 && alpha <= 1 ? alpha : 0.2;
  sw_status_t st;
  if ((st = copy_arr(ctx, &it->x, x, n)) || (st = copy_arr(ctx, &it->ylo, ylo, n)) ||
      (st = copy_arr(ctx, &it->yhi, yhi, n)))
    return item_drop(ax, st);
  return SW_OK;
}

sw_status_t sw_axes_refline_add(sw_ctx_t *ctx, sw_axes_t *ax, sw_axis_id_t axis, double v,
                                const sw_style_t *style, const char *label) {
  if (axis != SW_AXIS_X && axis != SW_AXIS_Y)
    return sw_fail(ctx, SW_EDATA, "reference line: axis must be x or y");
  if (!isfinite(v))
    return sw_fail(ctx, SW_EDATA, "reference line \"%s\": value %g is not finite", label ? label : "", v);
  if (style_check(ctx, style) != SW_OK) return SW_EDATA;
  plot_item_t *it = item_new(ctx, ax, PLOT_REFLINE, label);
  if (!it) return ctx ? ctx->status : SW_ENOMEM;
  if (style) it->style = *style;
  it->axis = axis;
  it->a = v;
  return SW_OK;
}

sw_status_t sw_axes_text_add(sw_ctx_t *ctx, sw_axes_t *ax, double x, double y, double halign, double valign,
                             const char *markup) {
  if (!markup) return sw_fail(ctx, SW_EDATA, "text: NULL");
  if (!isfinite(x) || !isfinite(y)) return sw_fail(ctx, SW_EDATA, "text \"%s\": position not finite", markup);
  plot_item_t *it = item_new(ctx, ax, PLOT_TEXT, markup);
  if (!it) return ctx ? ctx->status : SW_ENOMEM;
  it->p = x, it->q = y, it->a = halign, it->b = valign;
  return SW_OK;
}

sw_status_t sw_axes_annotate(sw_ctx_t *ctx, sw_axes_t *ax, double x, double y, double dx_pt, double dy_pt,
                             const char *markup, const double rgb[3]) {
  if (!markup) return sw_fail(ctx, SW_EDATA, "annotation: NULL text");
  if (!isfinite(x) || !isfinite(y) || !isfinite(dx_pt) || !isfinite(dy_pt))
    return sw_fail(ctx, SW_EDATA, "annotation \"%s\": position not finite", markup);
  plot_item_t *it = item_new(ctx, ax, PLOT_ANNOT, markup);
  if (!it) return ctx ? ctx->status : SW_ENOMEM;
  it->p = x, it->q = y, it->a = dx_pt, it->b = dy_pt;
  if (rgb) memcpy(it->style.rgb, rgb, sizeof it->style.rgb);
  return SW_OK;
}

sw_status_t sw_axes_colorbar_set(sw_ctx_t *ctx, sw_axes_t *ax, sw_colormap_id_t map, double lo, double hi,
                                 const char *label) {
  if (!isfinite(lo) || !isfinite(hi) || !(lo < hi))
    return sw_fail(ctx, SW_EDATA, "colour bar [%g, %g]: need finite lo < hi", lo, hi);
  sw_status_t st = text_set(ctx, &ax->axis[SW_AXIS_COLORBAR].label, label);
  if (st != SW_OK) return st;
  ax->has_cbar = true;
  ax->cmap = map;
  ax->axis[SW_AXIS_COLORBAR].lo = lo;
  ax->axis[SW_AXIS_COLORBAR].hi = hi;
  ax->axis[SW_AXIS_COLORBAR].fixed = true;
  ax->axis[SW_AXIS_COLORBAR].fix_lo = lo;
  ax->axis[SW_AXIS_COLORBAR].fix_hi = hi;
  return SW_OK;
}
