/* Layout and drawing of a chart onto any cairo context: ranges, tick choice by measured
 * label extents, plot areas, then the items, axes, legends and colour bars. Sizes are in
 * points relative to the chart's base font size fs, so a chart looks the same at any DPI. */
#include <math.h>
#include <string.h>

#include "plot-private.h"

/* Proportions of the layout, in units of the tick-label font size fs. */
#define PAD_FS 0.7       /* outer margin */
#define TICK_FS 0.4      /* tick length */
#define GAP_FS 0.3       /* tick to label, label to axis label */
#define XSEP_FS 0.6      /* least free space between neighbouring x tick labels */
#define YSEP_FS 0.2      /* ... between y tick labels */
#define XSPACING_FS 4.0  /* first guess of the x tick spacing; thinned from there */
#define YSPACING_FS 2.6  /* ... of the y tick spacing */
#define MAX_TICKS 20     /* more would be clutter at any size */
#define PANEL_GAP_FS 1.2 /* between stacked panels */
#define CBAR_GAP_FS 0.9  /* plot to colour bar */
#define CBAR_W_FS 1.0    /* colour bar width */
#define RUG_FS 0.9       /* axle marks length */
#define MIN_PANEL_FS 3.5 /* least panel height */

static const double GRID_GREY = 0.86, FRAME_W = 0.8, GRID_W = 0.5;

typedef struct text_box {
  double w, h;
} text_box_t;

/* ------------------------------------------------------------------ text ---- */

/* Pango 1.50 sizes <sub>/<sup> (font_scale attributes) wrongly under a scaled cairo
 * matrix (a PNG at 150 dpi drew subscripts twice too large), so they become spans of a
 * smaller size with an explicit rise, which scale correctly. Caller g_free()s. */
static char *markup_rewrite(const char *in, double size_pt) {
  GString *g = g_string_sized_new(strlen(in) + 64);
  char sub[80], sup[80];
  snprintf(sub, sizeof sub, "<span size='smaller' rise='%ld'>", lround(-0.22 * size_pt * PANGO_SCALE));
  snprintf(sup, sizeof sup, "<span size='smaller' rise='%ld'>", lround(0.40 * size_pt * PANGO_SCALE));
  for (const char *p = in; *p;) {
    if (strncmp(p, "<sub>", 5) == 0)
      g_string_append(g, sub), p += 5;
    else if (strncmp(p, "<sup>", 5) == 0)
      g_string_append(g, sup), p += 5;
    else if (strncmp(p, "</sub>", 6) == 0 || strncmp(p, "</sup>", 6) == 0)
      g_string_append(g, "</span>"), p += 6;
    else
      g_string_append_c(g, *p++);
  }
  return g_string_free(g, FALSE);
}

static PangoLayout *layout_make(const sw_chart_t *c, const char *markup, double size_pt, bool bold,
                                PangoAlignment align) {
  PangoLayout *l = pango_layout_new(c->pctx);
  PangoFontDescription *fd = pango_font_description_new();
  pango_font_description_set_family(fd, c->family);
  pango_font_description_set_size(fd, (gint)lround(size_pt * PANGO_SCALE));
  if (bold) pango_font_description_set_weight(fd, PANGO_WEIGHT_BOLD);
  pango_layout_set_font_description(l, fd);
  pango_font_description_free(fd);
  pango_layout_set_alignment(l, align); /* of multi-line texts */
  char *m = markup_rewrite(markup, size_pt);
  pango_layout_set_markup(l, m, -1);
  g_free(m);
  return l;
}

static text_box_t text_measure(const sw_chart_t *c, const char *markup, double size_pt, bool bold) {
  PangoLayout *l = layout_make(c, markup, size_pt, bold, PANGO_ALIGN_LEFT);
  PangoRectangle r;
  pango_layout_get_extents(l, NULL, &r);
  g_object_unref(l);
  text_box_t b = {(double)r.width / PANGO_SCALE, (double)r.height / PANGO_SCALE};
  return b;
}

/* Draws markup with its box's (halign, valign) point at (x, y), rotated by angle (radians,
 * about that point). Returns the unrotated box. */
static sw_plot_box_t text_draw(cairo_t *cr, const sw_chart_t *c, const char *markup, double size_pt,
                               bool bold, double x, double y, double halign, double valign,
                               const double rgb[3], double angle) {
  PangoLayout *l =
      layout_make(c, markup, size_pt, bold, halign == 0.5 ? PANGO_ALIGN_CENTER : PANGO_ALIGN_LEFT);
  sw_plot_box_t b = sw_plot_text_show(cr, l, x, y, halign, valign, SW_PLOT_TEXT_LOGICAL, rgb, angle);
  g_object_unref(l);
  return b;
}

static const double BLACK[3] = {0, 0, 0}, DARK[3] = {0.2, 0.2, 0.2};

/* ------------------------------------------------------------ mapping ---- */

static double tr(const plot_axis_t *a, double v) {
  if (a->scale == SW_SCALE_LOG) return v > 0 ? log10(v) : NAN;
  return v;
}

static double map_x(const sw_axes_t *ax, double v) {
  const plot_axis_t *a = &ax->axis[SW_AXIS_X];
  return ax->px + (tr(a, v) - tr(a, a->lo)) / (tr(a, a->hi) - tr(a, a->lo)) * ax->pw;
}

static double map_y(const sw_axes_t *ax, double v) {
  const plot_axis_t *a = &ax->axis[SW_AXIS_Y];
  return ax->py + ax->ph - (tr(a, v) - tr(a, a->lo)) / (tr(a, a->hi) - tr(a, a->lo)) * ax->ph;
}

static bool usable(double v, sw_scale_t s) { return isfinite(v) && (s != SW_SCALE_LOG || v > 0); }

/* ------------------------------------------------------------- ranges ---- */

typedef struct range {
  double lo, hi;
  bool any;
} range_t;

static void range_add(range_t *r, double v, sw_scale_t s) {
  if (!usable(v, s)) return;
  if (!r->any || v < r->lo) r->lo = v;
  if (!r->any || v > r->hi) r->hi = v;
  r->any = true;
}

/* Data range of a panel along x (which = 0) or y (1): points count only where both
 * coordinates are usable, so a NaN y does not widen x. */
static void panel_range(const sw_axes_t *ax, int which, sw_scale_t sx, sw_scale_t sy, range_t *r) {
  for (size_t i = 0; i < ax->n_items; i++) {
    const plot_item_t *it = &ax->items[i];
    switch (it->kind) {
    case PLOT_SERIES:
    case PLOT_ERRORBARS:
      for (size_t k = 0; k < it->n; k++) {
        if (!usable(it->x[k], sx) || !usable(it->y[k], sy)) continue;
        if (which == 0) {
          range_add(r, it->x[k], sx);
          if (it->xlo) range_add(r, it->xlo[k], sx);
          if (it->xhi) range_add(r, it->xhi[k], sx);
        } else {
          range_add(r, it->y[k], sy);
          if (it->ylo) range_add(r, it->ylo[k], sy);
          if (it->yhi) range_add(r, it->yhi[k], sy);
        }
      }
      break;
    case PLOT_BARS:
      for (size_t k = 0; k < it->n; k++) {
        if (!usable(it->x[k], sx) || !isfinite(it->y[k])) continue;
        if (which == 0) {
          range_add(r, it->x[k] - it->a / 2, sx);
          range_add(r, it->x[k] + it->a / 2, sx);
        } else {
          range_add(r, it->y[k], sy);
          range_add(r, 0, sy);
        }
      }
      break;
    case PLOT_RUG:
      if (which == 0)
        for (size_t k = 0; k < it->n; k++)
          range_add(r, it->x[k], sx);
      break;
    case PLOT_XSPAN:
      if (which == 0) range_add(r, it->a, sx), range_add(r, it->b, sx);
      break;
    case PLOT_YBAND:
      if (which == 1) range_add(r, it->a, sy), range_add(r, it->b, sy);
      break;
    case PLOT_FILL:
      for (size_t k = 0; k < it->n; k++) {
        if (!usable(it->x[k], sx) || !usable(it->ylo[k], sy) || !usable(it->yhi[k], sy)) continue;
        if (which == 0)
          range_add(r, it->x[k], sx);
        else
          range_add(r, it->ylo[k], sy), range_add(r, it->yhi[k], sy);
      }
      break;
    case PLOT_REFLINE:
      if ((which == 0) == (it->axis == SW_AXIS_X)) range_add(r, it->a, which ? sy : sx);
      break;
    case PLOT_TEXT:
    case PLOT_ANNOT:
      if (usable(it->p, sx) && usable(it->q, sy)) range_add(r, which ? it->q : it->p, which ? sy : sx);
      break;
    }
  }
}

/* Keeps reference lines off the frame: the range reaches 3 % past each line. */
static void refline_margin(const sw_axes_t *ax, int which, sw_scale_t s, range_t *r) {
  if (!r->any) return;
  double t0 = s == SW_SCALE_LOG ? log10(r->lo) : r->lo, t1 = s == SW_SCALE_LOG ? log10(r->hi) : r->hi;
  double m = 0.03 * (t1 - t0);
  for (size_t i = 0; i < ax->n_items; i++) {
    const plot_item_t *it = &ax->items[i];
    if (it->kind != PLOT_REFLINE || (which == 0) != (it->axis == SW_AXIS_X) || !usable(it->a, s)) continue;
    double t = s == SW_SCALE_LOG ? log10(it->a) : it->a;
    double lo = t - m, hi = t + m;
    if (s == SW_SCALE_LOG) lo = pow(10, lo), hi = pow(10, hi);
    if (t + m > t1) range_add(r, hi, s);
    if (t - m < t0) range_add(r, lo, s);
  }
}

/* Whether a panel has any drawable data point. */
static bool panel_has_data(const sw_axes_t *ax, sw_scale_t sx, sw_scale_t sy) {
  for (size_t i = 0; i < ax->n_items; i++) {
    const plot_item_t *it = &ax->items[i];
    if (it->kind != PLOT_SERIES && it->kind != PLOT_ERRORBARS && it->kind != PLOT_BARS) continue;
    for (size_t k = 0; k < it->n; k++)
      if (usable(it->x[k], sx) && usable(it->y[k], sy)) return true;
  }
  return false;
}

/* -------------------------------------------------------------- ticks ---- */

/* Label sizes of the ticks of a, measured. */
static void labels_measure(const sw_chart_t *c, const plot_axis_t *a, double fs, text_box_t *tb) {
  for (size_t k = 0; k < a->n_ticks; k++)
    tb[k] = a->labelled[k] ? text_measure(c, a->text[k], fs, false) : (text_box_t){0, 0};
}

/* Whether the labelled ticks of a fit along an axis of length len (x: widths across,
 * y and colour bar: heights). */
static bool labels_fit(const plot_axis_t *a, const text_box_t *tb, double len, bool horizontal, double fs) {
  double t0 = tr(a, a->lo), t1 = tr(a, a->hi);
  double prev_end = -INFINITY;
  for (size_t k = 0; k < a->n_ticks; k++) {
    if (!a->labelled[k]) continue;
    double pos = (tr(a, a->ticks[k]) - t0) / (t1 - t0) * len;
    double half = (horizontal ? tb[k].w : tb[k].h) / 2;
    double sep = (horizontal ? XSEP_FS : YSEP_FS) * fs;
    if (pos - half < prev_end + sep) return false;
    prev_end = pos + half;
  }
  return true;
}

/* Labels every k-th tick (counting from the one nearest zero when there is one, else the
 * first), k = 1, 2, 3, ... until they fit. */
static void labels_thin(plot_axis_t *a, const text_box_t *tb, double len, bool horizontal, double fs) {
  size_t origin = 0;
  for (size_t k = 0; k < a->n_ticks; k++)
    if (fabs(a->ticks[k]) < fabs(a->ticks[origin])) origin = k;
  if (a->scale == SW_SCALE_LOG || a->n_cats) origin = 0;
  for (size_t every = 1; every <= a->n_ticks; every++) {
    for (size_t k = 0; k < a->n_ticks; k++)
      a->labelled[k] = (k + a->n_ticks * every - origin) % every == 0;
    if (labels_fit(a, tb, len, horizontal, fs)) return;
  }
  /* not even one label per axis fits two apart: keep just one */
  for (size_t k = 0; k < a->n_ticks; k++)
    a->labelled[k] = k == origin;
}

/* Fills ticks and label texts of a linear axis with the given step candidate. */
static sw_status_t linear_try(sw_ctx_t *ctx, plot_axis_t *a, const range_t *data, size_t maxn, double *step) {
  double lo = a->fixed ? a->fix_lo : data->lo, hi = a->fixed ? a->fix_hi : data->hi;
  double t[SW_PLOT_MAX_TICKS];
  size_t n;
  sw_status_t st = sw_plot_ticks_nice(ctx, lo, hi, maxn, t, SW_PLOT_MAX_TICKS, &n, step);
  if (st != SW_OK) return st;
  a->n_ticks = 0;
  if (a->fixed) {
    a->lo = lo, a->hi = hi;
    double eps = (hi - lo) * 1e-9;
    for (size_t k = 0; k < n; k++)
      if (t[k] >= lo - eps && t[k] <= hi + eps) a->ticks[a->n_ticks++] = t[k];
  } else {
    a->lo = t[0], a->hi = t[n - 1];
    memcpy(a->ticks, t, n * sizeof *t);
    a->n_ticks = n;
  }
  for (size_t k = 0; k < a->n_ticks; k++) {
    sw_plot_tick_format(a->ticks[k], *step, a->text[k], sizeof a->text[k]);
    a->labelled[k] = true;
  }
  a->n_minor = 0;
  return SW_OK;
}

static sw_status_t log_try(sw_ctx_t *ctx, plot_axis_t *a, const range_t *data, size_t every) {
  double lo, hi;
  if (a->fixed) {
    lo = a->fix_lo, hi = a->fix_hi;
  } else {
    lo = pow(10, floor(log10(data->lo) + 1e-9));
    hi = pow(10, ceil(log10(data->hi) - 1e-9));
    if (!(hi > lo)) hi = lo * 10;
  }
  double t[SW_PLOT_MAX_TICKS];
  size_t n;
  sw_status_t st = sw_plot_ticks_log(ctx, lo, hi, every, t, SW_PLOT_MAX_TICKS, &n);
  if (st != SW_OK) return st;
  if (!a->fixed) lo = t[0], hi = t[n - 1]; /* the ticks cover the data */
  a->lo = lo, a->hi = hi;
  a->n_ticks = 0;
  for (size_t k = 0; k < n; k++)
    if (t[k] >= lo * (1 - 1e-9) && t[k] <= hi * (1 + 1e-9)) {
      a->ticks[a->n_ticks] = t[k];
      plot_log_format((int)lround(log10(t[k])), a->text[a->n_ticks], sizeof a->text[0]);
      a->labelled[a->n_ticks] = true;
      a->n_ticks++;
    }
  /* minor ticks 2..9 in each decade when every decade is labelled */
  a->n_minor = 0;
  if (every == 1)
    for (double d = floor(log10(lo)); d < ceil(log10(hi)); d++)
      for (int m = 2; m <= 9 && a->n_minor < SW_PLOT_MAX_TICKS; m++) {
        double v = m * pow(10, d);
        if (v > lo && v < hi) a->minor[a->n_minor++] = v;
      }
  return SW_OK;
}

/* Chooses ticks and limits of axis a over data range r for an axis len points long: the
 * densest nice ticks (up to the first-guess spacing) whose labels, measured with Pango,
 * do not overlap; labels are thinned when even the sparsest do. */
static sw_status_t axis_ticks(sw_ctx_t *ctx, const sw_chart_t *c, plot_axis_t *a, const range_t *r,
                              double len, bool horizontal, double fs) {
  text_box_t tb[SW_PLOT_MAX_TICKS];
  if (a->n_cats) {
    a->lo = a->fix_lo, a->hi = a->fix_hi;
    a->n_ticks = a->n_cats;
    a->n_minor = 0;
    for (size_t k = 0; k < a->n_cats; k++) {
      a->ticks[k] = (double)k;
      snprintf(a->text[k], sizeof a->text[k], "%s", a->cats[k]);
      a->labelled[k] = true;
    }
    labels_measure(c, a, fs, tb);
    labels_thin(a, tb, len, horizontal, fs);
    return SW_OK;
  }
  if (a->scale == SW_SCALE_LOG) {
    static const size_t every[] = {1, 2, 3, 5, 10, 20, 50, 100};
    for (size_t i = 0; i < sizeof every / sizeof *every; i++) {
      sw_status_t st = log_try(ctx, a, r, every[i]);
      if (st != SW_OK) return st;
      labels_measure(c, a, fs, tb);
      if (labels_fit(a, tb, len, horizontal, fs)) return SW_OK;
    }
    labels_thin(a, tb, len, horizontal, fs);
    return SW_OK;
  }
  double guess = len / ((horizontal ? XSPACING_FS : YSPACING_FS) * fs);
  size_t maxn = guess > MAX_TICKS - 1 ? MAX_TICKS : guess < 1 ? 2 : (size_t)guess + 1;
  double last_step = NAN;
  for (; maxn >= 2; maxn--) {
    double step;
    sw_status_t st = linear_try(ctx, a, r, maxn, &step);
    if (st != SW_OK) return st;
    if (step == last_step) continue;
    last_step = step;
    labels_measure(c, a, fs, tb);
    if (a->n_ticks >= 2 && labels_fit(a, tb, len, horizontal, fs)) return SW_OK;
    if (a->n_ticks < 2 && a->fixed) break; /* sparser steps leave fewer ticks inside */
  }
  /* densest that still has two ticks inside, then thin its labels */
  for (maxn = 2; maxn <= MAX_TICKS; maxn++) {
    double step;
    sw_status_t st = linear_try(ctx, a, r, maxn, &step);
    if (st != SW_OK) return st;
    if (a->n_ticks >= 2) break;
  }
  labels_measure(c, a, fs, tb);
  labels_thin(a, tb, len, horizontal, fs);
  return SW_OK;
}

static double labels_max(const sw_chart_t *c, const plot_axis_t *a, double fs, bool width) {
  double m = 0;
  for (size_t k = 0; k < a->n_ticks; k++) {
    if (!a->labelled[k]) continue;
    text_box_t b = text_measure(c, a->text[k], fs, false);
    double v = width ? b.w : b.h;
    if (v > m) m = v;
  }
  return m;
}

static void axis_layout_copy(plot_axis_t *dst, const plot_axis_t *src) {
  dst->lo = src->lo, dst->hi = src->hi;
  dst->n_ticks = src->n_ticks;
  memcpy(dst->ticks, src->ticks, sizeof dst->ticks);
  memcpy(dst->labelled, src->labelled, sizeof dst->labelled);
  memcpy(dst->text, src->text, sizeof dst->text);
  dst->n_minor = src->n_minor;
  memcpy(dst->minor, src->minor, sizeof dst->minor);
}

/* ------------------------------------------------------------- layout ---- */

/* Distance from the bottom of the plot area to the top of the x tick labels: past the
 * ticks, and past the lower half of the bottom y tick label, so a wide first x label
 * cannot touch it. */
static double xlabels_offset(const sw_chart_t *c, double fs) {
  double half = text_measure(c, "0", fs, false).h / 2 + YSEP_FS * fs;
  double off = (TICK_FS + GAP_FS) * fs;
  return off > half ? off : half;
}

/* The axis that defines panel i's x axis: its own, or the bottom panel's when shared. */
static plot_axis_t *xdef(sw_chart_t *c, size_t i) {
  return c->share_x ? &c->panels[c->n_panels - 1]->axis[SW_AXIS_X] : &c->panels[i]->axis[SW_AXIS_X];
}

static double colorbar_extent(const sw_chart_t *c, const sw_axes_t *ax, double fs) {
  if (!ax->has_cbar) return 0;
  const plot_axis_t *a = &ax->axis[SW_AXIS_COLORBAR];
  double w = (CBAR_GAP_FS + CBAR_W_FS + TICK_FS + GAP_FS) * fs + labels_max(c, a, fs, true);
  if (a->label) w += GAP_FS * fs + text_measure(c, a->label, 1.1 * fs, false).h;
  return w;
}

/* Title size: 1.3 fs, smaller (down to 0.8 fs) when the title is wider than the chart. */
static double title_size(const sw_chart_t *c, double W) {
  double fs = c->base_pt, size = 1.3 * fs, avail = W - 2 * PAD_FS * fs;
  double tw = text_measure(c, c->title, size, true).w;
  if (tw > avail && tw > 0) size = fmax(0.8 * fs, 0.98 * size * avail / tw); /* 2 % for rounding of sizes */
  return size;
}

/* Each panel's data ranges (reference lines given room) into xr, yr, and the x range
 * over all panels into shared; SW_EDATA naming a panel with nothing to draw. */
static sw_status_t data_ranges(sw_ctx_t *ctx, sw_chart_t *c, range_t *xr, range_t *yr, range_t *shared) {
  for (size_t i = 0; i < c->n_panels; i++) {
    sw_axes_t *ax = c->panels[i];
    sw_scale_t sx = xdef(c, i)->scale, sy = ax->axis[SW_AXIS_Y].scale;
    if (!panel_has_data(ax, sx, sy))
      return sw_fail(ctx, SW_EDATA, "chart panel %zu: no finite data to draw%s", i + 1,
                     sy == SW_SCALE_LOG || sx == SW_SCALE_LOG ? sw_msg(" (a log axis skips values <= 0)")
                                                              : "");
    panel_range(ax, 0, sx, sy, &xr[i]);
    panel_range(ax, 1, sx, sy, &yr[i]);
    refline_margin(ax, 0, sx, &xr[i]);
    refline_margin(ax, 1, sy, &yr[i]);
    if (xr[i].any) range_add(shared, xr[i].lo, sx), range_add(shared, xr[i].hi, sx);
  }
  return SW_OK;
}

static sw_status_t layout(sw_ctx_t *ctx, sw_chart_t *c, double W, double H) {
  double fs = c->base_pt, pad = PAD_FS * fs;
  size_t np = c->n_panels;
  double top = pad + 0.6 * fs;
  if (c->title) top += text_measure(c, c->title, title_size(c, W), true).h + 0.4 * fs;

  range_t xr[SW_PLOT_MAX_PANELS] = {{0}}, yr[SW_PLOT_MAX_PANELS] = {{0}}, shared = {0};
  sw_status_t rs = data_ranges(ctx, c, xr, yr, &shared);
  if (rs != SW_OK) return rs;

  /* heights */
  double tick_h = text_measure(c, "0", fs, false).h;
  double avail = H - top - pad, weights = 0;
  for (size_t i = 0; i < np; i++) {
    sw_axes_t *ax = c->panels[i];
    bool xl = !c->share_x || i == np - 1;
    ax->axis[SW_AXIS_X].show_labels = xl;
    double bottom = TICK_FS * fs;
    if (xl) {
      bottom = xlabels_offset(c, fs) + tick_h;
      const char *lab = xdef(c, i)->label;
      if (lab) bottom += GAP_FS * fs + text_measure(c, lab, 1.1 * fs, false).h;
    }
    if (i + 1 < np) bottom += PANEL_GAP_FS * fs;
    avail -= bottom;
    weights += ax->weight;
    ax->ph = bottom; /* kept for the next loop */
  }
  if (avail < 2 * fs * (double)np)
    return sw_fail(ctx, SW_EDATA, "chart of %.0f x %.0f pt is too small for %zu panels with %.3g pt text", W,
                   H, np, fs);
  double y = top;
  for (size_t i = 0; i < np; i++) {
    sw_axes_t *ax = c->panels[i];
    double bottom = ax->ph;
    ax->py = y;
    ax->ph = avail * ax->weight / weights;
    y += ax->ph + bottom;
    /* under about three lines of text a panel cannot show two y labels */
    if (ax->ph < MIN_PANEL_FS * fs)
      return sw_fail(ctx, SW_EDATA,
                     "chart of %.0f x %.0f pt is too small: panel %zu would be %.0f pt high, under %.0f pt "
                     "for %.3g pt text",
                     W, H, i + 1, ax->ph, MIN_PANEL_FS * fs, fs);
  }

  /* texts that cannot be fitted make the chart too small rather than clipped */
  if (c->title && text_measure(c, c->title, title_size(c, W), true).w > W - 2 * pad)
    return sw_fail(ctx, SW_EDATA, "chart of %.0f x %.0f pt is too small for its title", W, H);
  for (size_t i = 0; i < np; i++) {
    sw_axes_t *ax = c->panels[i];
    const char *lab = ax->axis[SW_AXIS_Y].label;
    if (lab && text_measure(c, lab, 1.1 * fs, false).w > ax->ph + 2 * fs)
      return sw_fail(ctx, SW_EDATA, "chart of %.0f x %.0f pt is too small for the y label of panel %zu", W, H,
                     i + 1);
    lab = xdef(c, i)->label;
    if (lab && text_measure(c, lab, 1.1 * fs, false).w > W - 2 * pad)
      return sw_fail(ctx, SW_EDATA, "chart of %.0f x %.0f pt is too small for the x label of panel %zu", W, H,
                     i + 1);
  }

  /* y and colour-bar ticks, then the left and right margins */
  double ylab_w = 0, ytick_w = 0, right = 0;
  for (size_t i = 0; i < np; i++) {
    sw_axes_t *ax = c->panels[i];
    sw_status_t st = axis_ticks(ctx, c, &ax->axis[SW_AXIS_Y], &yr[i], ax->ph, false, fs);
    if (st != SW_OK) return st;
    double w = labels_max(c, &ax->axis[SW_AXIS_Y], fs, true);
    if (w > ytick_w) ytick_w = w;
    if (ax->axis[SW_AXIS_Y].label) {
      double h = text_measure(c, ax->axis[SW_AXIS_Y].label, 1.1 * fs, false).h;
      if (h > ylab_w) ylab_w = h;
    }
    if (ax->has_cbar) {
      plot_axis_t *cb = &ax->axis[SW_AXIS_COLORBAR];
      range_t cr = {cb->fix_lo, cb->fix_hi, true};
      st = axis_ticks(ctx, c, cb, &cr, ax->ph, false, fs);
      if (st != SW_OK) return st;
      double e = colorbar_extent(c, ax, fs);
      if (e > right) right = e;
    }
  }
  double left = pad + (ylab_w > 0 ? ylab_w + GAP_FS * fs : 0) + ytick_w + (GAP_FS + TICK_FS) * fs;
  double right_base = pad + right;
  right = right_base;

  /* x ticks; the last label may stick out past the plot, so widen the right margin and redo */
  for (int pass = 0; pass < 3; pass++) {
    double pw = W - left - right;
    if (pw < 3 * fs)
      return sw_fail(ctx, SW_EDATA, "chart of %.0f x %.0f pt is too narrow for its text", W, H);
    double over = 0;
    for (size_t i = 0; i < np; i++) {
      sw_axes_t *ax = c->panels[i];
      ax->px = left, ax->pw = pw;
      plot_axis_t *xa = xdef(c, i);
      if (c->share_x && i + 1 < np) continue; /* the bottom panel's axis is computed last */
      sw_status_t st = axis_ticks(ctx, c, xa, c->share_x ? &shared : &xr[i], pw, true, fs);
      if (st != SW_OK) return st;
      for (size_t k = xa->n_ticks; k-- > 0;)
        if (xa->labelled[k]) {
          double t0 = tr(xa, xa->lo), t1 = tr(xa, xa->hi);
          double pos = (tr(xa, xa->ticks[k]) - t0) / (t1 - t0) * pw;
          double half = text_measure(c, xa->text[k], fs, false).w / 2;
          double o = pos + half - (pw + right - pad);
          if (o > over) over = o;
          break;
        }
    }
    if (over <= 0.01) break;
    right += over;
  }
  if (c->share_x)
    for (size_t i = 0; i + 1 < np; i++)
      axis_layout_copy(&c->panels[i]->axis[SW_AXIS_X], xdef(c, i));

  /* label boxes in final positions */
  for (size_t i = 0; i < np; i++) {
    sw_axes_t *ax = c->panels[i];
    plot_axis_t *xa = &ax->axis[SW_AXIS_X], *ya = &ax->axis[SW_AXIS_Y];
    for (size_t k = 0; k < xa->n_ticks; k++) {
      text_box_t b = text_measure(c, xa->text[k], fs, false);
      double xc = map_x(ax, xa->ticks[k]);
      xa->box[k] = (sw_plot_box_t){xc - b.w / 2, ax->py + ax->ph + xlabels_offset(c, fs), b.w, b.h};
    }
    for (size_t k = 0; k < ya->n_ticks; k++) {
      text_box_t b = text_measure(c, ya->text[k], fs, false);
      double yc = map_y(ax, ya->ticks[k]);
      ya->box[k] = (sw_plot_box_t){ax->px - (TICK_FS + GAP_FS) * fs - b.w, yc - b.h / 2, b.w, b.h};
    }
    if (ax->has_cbar) {
      plot_axis_t *cb = &ax->axis[SW_AXIS_COLORBAR];
      double x0 = ax->px + ax->pw + (CBAR_GAP_FS + CBAR_W_FS + TICK_FS + GAP_FS) * fs;
      for (size_t k = 0; k < cb->n_ticks; k++) {
        text_box_t b = text_measure(c, cb->text[k], fs, false);
        double yc = ax->py + ax->ph - (cb->ticks[k] - cb->lo) / (cb->hi - cb->lo) * ax->ph;
        cb->box[k] = (sw_plot_box_t){x0, yc - b.h / 2, b.w, b.h};
      }
    }
  }
  return SW_OK;
}

/* ------------------------------------------------------------ drawing ---- */

static void source_style(cairo_t *cr, const sw_style_t *s) {
  cairo_set_source_rgba(cr, s->rgb[0], s->rgb[1], s->rgb[2], s->alpha);
}

static void dash_set(cairo_t *cr, sw_dash_t d, double lw) {
  double k = lw > 1 ? lw : 1;
  static const double dashed[] = {5, 3}, dotted[] = {0.01, 2.5}, dashdot[] = {6, 2.5, 0.01, 2.5};
  double p[4];
  const double *src = NULL;
  int n = 0;
  switch (d) {
  case SW_DASH_DASHED: src = dashed, n = 2; break;
  case SW_DASH_DOTTED: src = dotted, n = 2; break;
  case SW_DASH_DASHDOT: src = dashdot, n = 4; break;
  default: break;
  }
  for (int i = 0; i < n; i++)
    p[i] = src[i] * k;
  cairo_set_dash(cr, n ? p : NULL, n, 0);
  cairo_set_line_cap(cr, d == SW_DASH_DOTTED || d == SW_DASH_DASHDOT ? CAIRO_LINE_CAP_ROUND
                                                                     : CAIRO_LINE_CAP_BUTT);
}

static void marker_path(cairo_t *cr, sw_marker_t m, double x, double y, double size) {
  double r = size / 2;
  switch (m) {
  case SW_MARKER_CIRCLE: cairo_new_sub_path(cr), cairo_arc(cr, x, y, r, 0, 2 * SW_PI); break;
  case SW_MARKER_SQUARE: cairo_rectangle(cr, x - 0.85 * r, y - 0.85 * r, 1.7 * r, 1.7 * r); break;
  case SW_MARKER_TRIANGLE:
    cairo_move_to(cr, x, y - 1.1 * r);
    cairo_line_to(cr, x + r, y + 0.7 * r);
    cairo_line_to(cr, x - r, y + 0.7 * r);
    cairo_close_path(cr);
    break;
  case SW_MARKER_DIAMOND:
    cairo_move_to(cr, x, y - 1.15 * r);
    cairo_line_to(cr, x + 0.85 * r, y);
    cairo_line_to(cr, x, y + 1.15 * r);
    cairo_line_to(cr, x - 0.85 * r, y);
    cairo_close_path(cr);
    break;
  case SW_MARKER_CROSS:
    cairo_move_to(cr, x - r, y - r), cairo_line_to(cr, x + r, y + r);
    cairo_move_to(cr, x - r, y + r), cairo_line_to(cr, x + r, y - r);
    break;
  default: break;
  }
}

static void marker_draw(cairo_t *cr, const sw_style_t *s, double x, double y) {
  if (s->marker == SW_MARKER_NONE) return;
  cairo_set_dash(cr, NULL, 0, 0);
  marker_path(cr, s->marker, x, y, s->marker_size_pt);
  if (s->marker == SW_MARKER_CROSS) {
    cairo_set_line_width(cr, 1.2);
    source_style(cr, s);
    cairo_stroke(cr);
    return;
  }
  if (s->marker_open)
    cairo_set_source_rgb(cr, 1, 1, 1);
  else
    source_style(cr, s);
  cairo_fill_preserve(cr);
  source_style(cr, s);
  cairo_set_line_width(cr, s->marker_open ? 1.2 : 0.5);
  cairo_stroke(cr);
}

static bool inside(const plot_axis_t *a, double v) {
  double eps = 1e-9 * fabs(a->hi - a->lo);
  return v >= a->lo - eps && v <= a->hi + eps;
}

/* Markers are drawn after the clip is lifted, so a point on the frame is whole; points
 * outside the limits are not drawn. */
static void markers_draw(cairo_t *cr, const sw_axes_t *ax, const plot_item_t *it) {
  const plot_axis_t *xa = &ax->axis[SW_AXIS_X], *ya = &ax->axis[SW_AXIS_Y];
  if (it->style.marker == SW_MARKER_NONE) return;
  for (size_t k = 0; k < it->n; k++)
    if (usable(it->x[k], xa->scale) && usable(it->y[k], ya->scale) && inside(xa, it->x[k]) &&
        inside(ya, it->y[k]))
      marker_draw(cr, &it->style, map_x(ax, it->x[k]), map_y(ax, it->y[k]));
}

static void series_draw(cairo_t *cr, const sw_axes_t *ax, const plot_item_t *it) {
  sw_scale_t sx = ax->axis[SW_AXIS_X].scale, sy = ax->axis[SW_AXIS_Y].scale;
  const sw_style_t *s = &it->style;
  if (s->line_width_pt > 0) {
    bool pen = false;
    for (size_t k = 0; k < it->n; k++) {
      if (!usable(it->x[k], sx) || !usable(it->y[k], sy)) {
        pen = false;
        continue;
      }
      double X = map_x(ax, it->x[k]), Y = map_y(ax, it->y[k]);
      if (pen)
        cairo_line_to(cr, X, Y);
      else
        cairo_move_to(cr, X, Y);
      pen = true;
    }
    cairo_set_line_width(cr, s->line_width_pt);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    dash_set(cr, s->dash, s->line_width_pt);
    source_style(cr, s);
    cairo_stroke(cr);
  }
  double cap = s->marker_size_pt * 0.6 + 1.5;
  if (it->kind == PLOT_ERRORBARS) {
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_set_line_width(cr, 1.0);
    source_style(cr, s);
    for (size_t k = 0; k < it->n; k++) {
      if (!usable(it->x[k], sx) || !usable(it->y[k], sy)) continue;
      double X = map_x(ax, it->x[k]), Y = map_y(ax, it->y[k]);
      if (it->ylo && it->yhi && usable(it->ylo[k], sy) && usable(it->yhi[k], sy)) {
        double y0 = map_y(ax, it->ylo[k]), y1 = map_y(ax, it->yhi[k]);
        cairo_move_to(cr, X, y0), cairo_line_to(cr, X, y1);
        cairo_move_to(cr, X - cap, y0), cairo_line_to(cr, X + cap, y0);
        cairo_move_to(cr, X - cap, y1), cairo_line_to(cr, X + cap, y1);
      }
      if (it->xlo && it->xhi && usable(it->xlo[k], sx) && usable(it->xhi[k], sx)) {
        double x0 = map_x(ax, it->xlo[k]), x1 = map_x(ax, it->xhi[k]);
        cairo_move_to(cr, x0, Y), cairo_line_to(cr, x1, Y);
        cairo_move_to(cr, x0, Y - cap), cairo_line_to(cr, x0, Y + cap);
        cairo_move_to(cr, x1, Y - cap), cairo_line_to(cr, x1, Y + cap);
      }
    }
    cairo_stroke(cr);
  }
}

static void bars_draw(cairo_t *cr, const sw_axes_t *ax, const plot_item_t *it) {
  sw_scale_t sx = ax->axis[SW_AXIS_X].scale;
  const plot_axis_t *cb = &ax->axis[SW_AXIS_COLORBAR];
  double base = ax->axis[SW_AXIS_Y].scale == SW_SCALE_LOG ? ax->axis[SW_AXIS_Y].lo : 0;
  cairo_set_dash(cr, NULL, 0, 0);
  for (size_t k = 0; k < it->n; k++) {
    if (!usable(it->x[k], sx) || !usable(it->y[k], ax->axis[SW_AXIS_Y].scale)) continue;
    double x0 = map_x(ax, it->x[k] - it->a / 2), x1 = map_x(ax, it->x[k] + it->a / 2);
    double y0 = map_y(ax, base), y1 = map_y(ax, it->y[k]);
    cairo_rectangle(cr, x0, fmin(y0, y1), x1 - x0, fabs(y1 - y0));
    if (it->values && ax->has_cbar && isfinite(it->values[k])) {
      double rgb[3];
      sw_colormap(ax->cmap, (it->values[k] - cb->lo) / (cb->hi - cb->lo), rgb);
      cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    } else {
      source_style(cr, &it->style);
    }
    cairo_fill_preserve(cr);
    bool thick = it->outline && it->outline[k];
    cairo_set_line_width(cr, thick ? 2.4 : 0.6);
    if (thick)
      cairo_set_source_rgb(cr, it->style.rgb[0], it->style.rgb[1], it->style.rgb[2]);
    else
      cairo_set_source_rgba(cr, 0, 0, 0, 0.6);
    cairo_stroke(cr);
  }
}

/* The path of a shaded area: each run of usable points out along yhi and back
 * along ylo, closed. */
static void fill_path(cairo_t *cr, const sw_axes_t *ax, const plot_item_t *it) {
  sw_scale_t sx = ax->axis[SW_AXIS_X].scale, sy = ax->axis[SW_AXIS_Y].scale;
  size_t k = 0;
  while (k < it->n) {
    while (k < it->n && !(usable(it->x[k], sx) && usable(it->ylo[k], sy) && usable(it->yhi[k], sy)))
      k++;
    size_t k0 = k;
    while (k < it->n && usable(it->x[k], sx) && usable(it->ylo[k], sy) && usable(it->yhi[k], sy))
      k++;
    if (k - k0 < 2) continue;
    cairo_move_to(cr, map_x(ax, it->x[k0]), map_y(ax, it->yhi[k0]));
    for (size_t j = k0 + 1; j < k; j++)
      cairo_line_to(cr, map_x(ax, it->x[j]), map_y(ax, it->yhi[j]));
    for (size_t j = k; j-- > k0;)
      cairo_line_to(cr, map_x(ax, it->x[j]), map_y(ax, it->ylo[j]));
    cairo_close_path(cr);
  }
}

/* Semi-opaque white behind text drawn over data, so it stays legible. */
static void backing(cairo_t *cr, sw_plot_box_t b, double fs) {
  double m = 0.15 * fs;
  cairo_rectangle(cr, b.x - m, b.y, b.w + 2 * m, b.h);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.8);
  cairo_fill(cr);
}

static void refline_draw(cairo_t *cr, const sw_axes_t *ax, const plot_item_t *it) {
  cairo_set_line_width(cr, it->style.line_width_pt > 0 ? it->style.line_width_pt : 1.2);
  dash_set(cr, it->style.dash, it->style.line_width_pt);
  source_style(cr, &it->style);
  if (it->axis == SW_AXIS_Y) {
    double Y = map_y(ax, it->a);
    cairo_move_to(cr, ax->px, Y), cairo_line_to(cr, ax->px + ax->pw, Y);
  } else {
    double X = map_x(ax, it->a);
    cairo_move_to(cr, X, ax->py), cairo_line_to(cr, X, ax->py + ax->ph);
  }
  cairo_stroke(cr);
}

/* Where a reference line's label goes: (X, Y) with alignment (ha, va) and its box. */
static sw_plot_box_t refline_label_at(const sw_chart_t *c, const sw_axes_t *ax, const plot_item_t *it,
                                      double *X, double *Y, double *ha, double *va) {
  double fs = c->base_pt;
  text_box_t b = text_measure(c, it->text, 0.95 * fs, false);
  if (it->axis == SW_AXIS_Y) {
    *X = ax->px + ax->pw - 0.4 * fs, *ha = 1;
    *Y = map_y(ax, it->a) - 0.15 * fs, *va = 1;
    if (*Y - b.h < ax->py) *Y = map_y(ax, it->a) + 0.15 * fs, *va = 0;
  } else {
    *X = map_x(ax, it->a) + 0.3 * fs, *ha = 0;
    *Y = ax->py + 0.3 * fs, *va = 0;
    if (*X + b.w > ax->px + ax->pw) *X = map_x(ax, it->a) - 0.3 * fs, *ha = 1;
  }
  return (sw_plot_box_t){*X - *ha * b.w, *Y - *va * b.h, b.w, b.h};
}

static void refline_label(cairo_t *cr, const sw_chart_t *c, const sw_axes_t *ax, const plot_item_t *it) {
  if (!it->text) return;
  double X, Y, ha, va;
  sw_plot_box_t box = refline_label_at(c, ax, it, &X, &Y, &ha, &va);
  backing(cr, box, c->base_pt);
  text_draw(cr, c, it->text, 0.95 * c->base_pt, false, X, Y, ha, va, it->style.rgb, 0);
}

/* Where the segment from the box's centre towards (px, py) leaves the box (margin m). */
static void box_exit(sw_plot_box_t b, double m, double px, double py, double *ex, double *ey) {
  double cx = b.x + b.w / 2, cy = b.y + b.h / 2, dx = px - cx, dy = py - cy;
  double hx = b.w / 2 + m, hy = b.h / 2 + m;
  double s = 1;
  if (fabs(dx) * hy > fabs(dy) * hx)
    s = dx != 0 ? hx / fabs(dx) : 1;
  else
    s = dy != 0 ? hy / fabs(dy) : 1;
  if (s > 1) s = 1;
  *ex = cx + s * dx, *ey = cy + s * dy;
}

/* Box of an annotation's text: offset from its point, kept inside the plot area. */
static bool annot_box(const sw_chart_t *c, const sw_axes_t *ax, const plot_item_t *it, sw_plot_box_t *b) {
  double fs = c->base_pt;
  if (!usable(it->p, ax->axis[SW_AXIS_X].scale) || !usable(it->q, ax->axis[SW_AXIS_Y].scale)) return false;
  double X = map_x(ax, it->p), Y = map_y(ax, it->q);
  text_box_t tb = text_measure(c, it->text, 0.95 * fs, false);
  double cx = X + it->a, cy = Y - it->b, m = 0.3 * fs;
  if (cx - tb.w / 2 < ax->px + m) cx = ax->px + m + tb.w / 2;
  if (cx + tb.w / 2 > ax->px + ax->pw - m) cx = ax->px + ax->pw - m - tb.w / 2;
  if (cy - tb.h / 2 < ax->py + m) cy = ax->py + m + tb.h / 2;
  if (cy + tb.h / 2 > ax->py + ax->ph - m) cy = ax->py + ax->ph - m - tb.h / 2;
  *b = (sw_plot_box_t){cx - tb.w / 2, cy - tb.h / 2, tb.w, tb.h};
  return true;
}

static void annot_draw(cairo_t *cr, const sw_chart_t *c, const sw_axes_t *ax, const plot_item_t *it) {
  double fs = c->base_pt;
  sw_plot_box_t b;
  if (!annot_box(c, ax, it, &b)) return;
  double X = map_x(ax, it->p), Y = map_y(ax, it->q);
  double ex, ey;
  box_exit(b, 0.2 * fs, X, Y, &ex, &ey);
  double dx = X - ex, dy = Y - ey, L = hypot(dx, dy);
  if (L > 0.8 * fs) {
    /* stop short of the point so the marker stays visible */
    double stop = 0.35 * fs, ux = dx / L, uy = dy / L;
    double tx = X - stop * ux, ty = Y - stop * uy, head = 0.55 * fs;
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_set_line_width(cr, 0.9);
    cairo_set_source_rgb(cr, it->style.rgb[0], it->style.rgb[1], it->style.rgb[2]);
    cairo_move_to(cr, ex, ey);
    cairo_line_to(cr, tx - head * ux * 0.8, ty - head * uy * 0.8);
    cairo_stroke(cr);
    cairo_move_to(cr, tx, ty);
    cairo_line_to(cr, tx - head * ux - 0.35 * head * uy, ty - head * uy + 0.35 * head * ux);
    cairo_line_to(cr, tx - head * ux + 0.35 * head * uy, ty - head * uy - 0.35 * head * ux);
    cairo_close_path(cr);
    cairo_fill(cr);
  }
  backing(cr, b, fs);
  text_draw(cr, c, it->text, 0.95 * fs, false, b.x + b.w / 2, b.y + b.h / 2, 0.5, 0.5, it->style.rgb, 0);
}

static bool text_box(const sw_chart_t *c, const sw_axes_t *ax, const plot_item_t *it, sw_plot_box_t *b) {
  double fs = c->base_pt;
  if (!usable(it->p, ax->axis[SW_AXIS_X].scale) || !usable(it->q, ax->axis[SW_AXIS_Y].scale)) return false;
  text_box_t tb = text_measure(c, it->text, 0.95 * fs, false);
  double x = map_x(ax, it->p) - it->a * tb.w, y = map_y(ax, it->q) - it->b * tb.h, m = 0.3 * fs;
  if (x + tb.w > ax->px + ax->pw - m) x = ax->px + ax->pw - m - tb.w;
  if (x < ax->px + m) x = ax->px + m;
  if (y + tb.h > ax->py + ax->ph - m) y = ax->py + ax->ph - m - tb.h;
  if (y < ax->py + m) y = ax->py + m;
  *b = (sw_plot_box_t){x, y, tb.w, tb.h};
  return true;
}

static void text_item_draw(cairo_t *cr, const sw_chart_t *c, const sw_axes_t *ax, const plot_item_t *it) {
  sw_plot_box_t b;
  if (!text_box(c, ax, it, &b)) return;
  backing(cr, b, c->base_pt);
  text_draw(cr, c, it->text, 0.95 * c->base_pt, false, b.x, b.y, 0, 0, it->style.rgb, 0);
}

/* Boxes of the texts placed over the data (reference-line labels, texts, annotations). */
static size_t label_boxes(const sw_chart_t *c, const sw_axes_t *ax, sw_plot_box_t *out, size_t cap) {
  size_t n = 0;
  for (size_t i = 0; i < ax->n_items && n < cap; i++) {
    const plot_item_t *it = &ax->items[i];
    double X, Y, ha, va;
    if (it->kind == PLOT_REFLINE && it->text)
      out[n++] = refline_label_at(c, ax, it, &X, &Y, &ha, &va);
    else if (it->kind == PLOT_TEXT && text_box(c, ax, it, &out[n]))
      n++;
    else if (it->kind == PLOT_ANNOT && annot_box(c, ax, it, &out[n]))
      n++;
  }
  return n;
}

static bool boxes_meet(sw_plot_box_t a, sw_plot_box_t b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

/* ------------------------------------------------------------- legend ---- */

static bool in_legend(const plot_item_t *it) {
  return it->text && (it->kind == PLOT_SERIES || it->kind == PLOT_ERRORBARS || it->kind == PLOT_BARS ||
                      it->kind == PLOT_RUG || it->kind == PLOT_YBAND || it->kind == PLOT_FILL);
}

static size_t points_inside(const sw_axes_t *ax, double x, double y, double w, double h) {
  size_t n = 0;
  sw_scale_t sx = ax->axis[SW_AXIS_X].scale, sy = ax->axis[SW_AXIS_Y].scale;
  for (size_t i = 0; i < ax->n_items; i++) {
    const plot_item_t *it = &ax->items[i];
    if (it->kind != PLOT_SERIES && it->kind != PLOT_ERRORBARS && it->kind != PLOT_BARS) continue;
    for (size_t k = 0; k < it->n; k++) {
      if (!usable(it->x[k], sx) || !usable(it->y[k], sy)) continue;
      double X = map_x(ax, it->x[k]), Y = map_y(ax, it->y[k]);
      if (it->kind == PLOT_BARS) {
        /* a bar covers from its top to the base line */
        double Y0 = map_y(ax, sy == SW_SCALE_LOG ? ax->axis[SW_AXIS_Y].lo : 0);
        if (X >= x && X <= x + w && fmax(Y, Y0) >= y && fmin(Y, Y0) <= y + h) n += 4;
      } else if (X >= x && X <= x + w && Y >= y && Y <= y + h) {
        n++;
      }
      /* the segment's midpoint too, so a line crossing the box counts */
      if (it->kind == PLOT_SERIES && it->style.line_width_pt > 0 && k + 1 < it->n &&
          usable(it->x[k + 1], sx) && usable(it->y[k + 1], sy)) {
        double Xm = (X + map_x(ax, it->x[k + 1])) / 2, Ym = (Y + map_y(ax, it->y[k + 1])) / 2;
        if (Xm >= x && Xm <= x + w && Ym >= y && Ym <= y + h) n++;
      }
    }
  }
  return n;
}

static void legend_draw(cairo_t *cr, const sw_chart_t *c, const sw_axes_t *ax) {
  if (ax->legend == SW_LEGEND_NONE) return;
  double fs = c->base_pt, f = 0.95 * fs, pad = 0.5 * fs, sample = 2.2 * fs;
  size_t n = 0;
  double tw = 0, th = 0;
  for (size_t i = 0; i < ax->n_items; i++) {
    if (!in_legend(&ax->items[i])) continue;
    text_box_t b = text_measure(c, ax->items[i].text, f, false);
    if (b.w > tw) tw = b.w;
    if (b.h > th) th = b.h;
    n++;
  }
  if (!n) return;
  double row = fmax(th, 1.1 * fs);
  double w = 2 * pad + sample + 0.5 * fs + tw, h = 2 * pad + (double)n * row;
  /* in a plot this small the legend would hide the data: the caption has to say it */
  if (w > 0.6 * ax->pw || h > 0.6 * ax->ph) return;
  double inset = 0.5 * fs;
  /* corners first (preferred on ties), then the middles of the edges and the centre */
  double L = ax->px + inset, C = ax->px + (ax->pw - w) / 2, R = ax->px + ax->pw - inset - w;
  double T = ax->py + inset, M = ax->py + (ax->ph - h) / 2, B = ax->py + ax->ph - inset - h;
  double cx[9] = {R, L, R, L, C, C, L, R, C}, cy[9] = {T, T, B, B, T, B, M, M, M};
  int pick = 0;
  if (ax->legend == SW_LEGEND_BEST) {
    size_t best = (size_t)-1;
    sw_plot_box_t obst[32];
    size_t nob = label_boxes(c, ax, obst, 32);
    for (int k = 0; k < 9; k++) {
      size_t cnt = points_inside(ax, cx[k], cy[k], w, h);
      sw_plot_box_t me = {cx[k], cy[k], w, h};
      for (size_t j = 0; j < nob; j++)
        if (boxes_meet(me, obst[j])) cnt += 1000; /* never cover a label */
      for (size_t i = 0; i < ax->n_items; i++) {
        const plot_item_t *it = &ax->items[i];
        if (it->kind != PLOT_REFLINE) continue;
        double v = it->axis == SW_AXIS_Y ? map_y(ax, it->a) : map_x(ax, it->a);
        bool cross = it->axis == SW_AXIS_Y ? v >= me.y && v <= me.y + h : v >= me.x && v <= me.x + w;
        if (cross) cnt += 200; /* nor hide a code limit */
      }
      if (cnt < best) best = cnt, pick = k;
    }
  } else {
    pick = (int)ax->legend - (int)SW_LEGEND_UPPER_RIGHT;
  }
  double x = cx[pick], y = cy[pick];
  cairo_set_dash(cr, NULL, 0, 0);
  cairo_rectangle(cr, x, y, w, h);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.7, 0.7, 0.7);
  cairo_set_line_width(cr, 0.6);
  cairo_stroke(cr);
  double yy = y + pad;
  for (size_t i = 0; i < ax->n_items; i++) {
    const plot_item_t *it = &ax->items[i];
    if (!in_legend(it)) continue;
    double sx0 = x + pad, sx1 = sx0 + sample, ym = yy + row / 2;
    const sw_style_t *s = &it->style;
    switch (it->kind) {
    case PLOT_SERIES:
    case PLOT_ERRORBARS:
      if (s->line_width_pt > 0) {
        cairo_move_to(cr, sx0, ym), cairo_line_to(cr, sx1, ym);
        cairo_set_line_width(cr, s->line_width_pt);
        dash_set(cr, s->dash, s->line_width_pt);
        source_style(cr, s);
        cairo_stroke(cr);
      }
      if (it->kind == PLOT_ERRORBARS) {
        cairo_set_dash(cr, NULL, 0, 0);
        cairo_set_line_width(cr, 1.0);
        source_style(cr, s);
        cairo_move_to(cr, (sx0 + sx1) / 2, ym - 0.45 * row),
            cairo_line_to(cr, (sx0 + sx1) / 2, ym + 0.45 * row);
        cairo_stroke(cr);
      }
      marker_draw(cr, s, (sx0 + sx1) / 2, ym);
      break;
    case PLOT_BARS:
      cairo_rectangle(cr, sx0 + 0.3 * sample, ym - 0.35 * row, 0.4 * sample, 0.7 * row);
      if (it->values && ax->has_cbar) {
        double rgb[3];
        sw_colormap(ax->cmap, 0.5, rgb);
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
      } else {
        source_style(cr, s);
      }
      cairo_fill_preserve(cr);
      cairo_set_source_rgba(cr, 0, 0, 0, 0.6);
      cairo_set_line_width(cr, 0.6);
      cairo_stroke(cr);
      break;
    case PLOT_RUG:
      cairo_move_to(cr, (sx0 + sx1) / 2, ym - 0.4 * row), cairo_line_to(cr, (sx0 + sx1) / 2, ym + 0.4 * row);
      cairo_set_line_width(cr, s->line_width_pt > 0 ? s->line_width_pt : 1);
      cairo_set_dash(cr, NULL, 0, 0);
      source_style(cr, s);
      cairo_stroke(cr);
      break;
    case PLOT_YBAND:
    case PLOT_FILL:
      cairo_rectangle(cr, sx0, ym - 0.35 * row, sample, 0.7 * row);
      source_style(cr, s);
      cairo_fill(cr);
      break;
    default: break;
    }
    text_draw(cr, c, it->text, f, false, sx1 + 0.5 * fs, ym, 0, 0.5, BLACK, 0);
    yy += row;
  }
}

/* ---------------------------------------------------------- colour bar ---- */

static void colorbar_draw(cairo_t *cr, const sw_chart_t *c, const sw_axes_t *ax) {
  if (!ax->has_cbar) return;
  double fs = c->base_pt;
  const plot_axis_t *cb = &ax->axis[SW_AXIS_COLORBAR];
  double x0 = ax->px + ax->pw + CBAR_GAP_FS * fs, w = CBAR_W_FS * fs, y0 = ax->py, h = ax->ph;
  /* a linear gradient through the map's anchors: exactly the piecewise-linear map, vector in PDF */
  cairo_pattern_t *p = cairo_pattern_create_linear(0, y0 + h, 0, y0);
  for (int k = 0; k <= 16; k++) {
    double rgb[3], t = k / 16.0;
    sw_colormap(ax->cmap, t, rgb);
    cairo_pattern_add_color_stop_rgb(p, t, rgb[0], rgb[1], rgb[2]);
  }
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_set_source(cr, p);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(p);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, FRAME_W);
  cairo_set_dash(cr, NULL, 0, 0);
  cairo_stroke(cr);
  double lab_right = x0 + w;
  for (size_t k = 0; k < cb->n_ticks; k++) {
    double Y = y0 + h - (cb->ticks[k] - cb->lo) / (cb->hi - cb->lo) * h;
    cairo_move_to(cr, x0 + w, Y), cairo_line_to(cr, x0 + w + TICK_FS * fs, Y);
    cairo_stroke(cr);
    if (!cb->labelled[k]) continue;
    text_draw(cr, c, cb->text[k], fs, false, cb->box[k].x, cb->box[k].y, 0, 0, BLACK, 0);
    if (cb->box[k].x + cb->box[k].w > lab_right) lab_right = cb->box[k].x + cb->box[k].w;
  }
  if (cb->label)
    text_draw(cr, c, cb->label, 1.1 * fs, false, lab_right + GAP_FS * fs, y0 + h / 2, 0.5, 0, BLACK,
              -SW_PI / 2);
}

/* --------------------------------------------------------------- panel ---- */

/* The panel's shaded regions, under everything else: x spans, y bands and the
 * areas between two curves; *has_rug set when some rug item asks for room. */
static void draw_shaded(cairo_t *cr, const sw_axes_t *ax, bool *has_rug) {
  for (size_t i = 0; i < ax->n_items; i++) {
    const plot_item_t *it = &ax->items[i];
    if (it->kind == PLOT_XSPAN) {
      double x0 = map_x(ax, it->a), x1 = map_x(ax, it->b);
      if (!isfinite(x0) || !isfinite(x1)) continue;
      cairo_rectangle(cr, x0, ax->py, x1 - x0, ax->ph);
    } else if (it->kind == PLOT_YBAND) {
      double y0 = map_y(ax, it->a), y1 = map_y(ax, it->b);
      if (!isfinite(y0) || !isfinite(y1)) continue;
      cairo_rectangle(cr, ax->px, y1, ax->pw, y0 - y1);
    } else if (it->kind == PLOT_FILL) {
      fill_path(cr, ax, it);
    } else {
      if (it->kind == PLOT_RUG && it->a != 0) *has_rug = true;
      continue;
    }
    source_style(cr, &it->style);
    cairo_fill(cr);
  }
}

static void panel_draw(cairo_t *cr, const sw_chart_t *c, const sw_axes_t *ax, double x_label_left) {
  double fs = c->base_pt;
  const plot_axis_t *xa = &ax->axis[SW_AXIS_X], *ya = &ax->axis[SW_AXIS_Y];
  bool has_rug = false;

  cairo_save(cr);
  cairo_rectangle(cr, ax->px, ax->py, ax->pw, ax->ph);
  cairo_clip(cr);
  draw_shaded(cr, ax, &has_rug);
  /* grid */
  if (ax->grid) {
    cairo_set_source_rgb(cr, GRID_GREY, GRID_GREY, GRID_GREY);
    cairo_set_line_width(cr, GRID_W);
    cairo_set_dash(cr, NULL, 0, 0);
    for (size_t k = 0; k < xa->n_ticks; k++) {
      double X = map_x(ax, xa->ticks[k]);
      cairo_move_to(cr, X, ax->py), cairo_line_to(cr, X, ax->py + ax->ph);
    }
    for (size_t k = 0; k < ya->n_ticks; k++) {
      double Y = map_y(ax, ya->ticks[k]);
      cairo_move_to(cr, ax->px, Y), cairo_line_to(cr, ax->px + ax->pw, Y);
    }
    cairo_stroke(cr);
  }
  /* zero line of a linear y axis crossing zero */
  if (ya->scale == SW_SCALE_LINEAR && ya->lo < 0 && ya->hi > 0) {
    double Y = map_y(ax, 0);
    cairo_move_to(cr, ax->px, Y), cairo_line_to(cr, ax->px + ax->pw, Y);
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
    cairo_set_line_width(cr, 0.7);
    cairo_stroke(cr);
  }
  for (size_t i = 0; i < ax->n_items; i++) {
    const plot_item_t *it = &ax->items[i];
    switch (it->kind) {
    case PLOT_BARS: bars_draw(cr, ax, it); break;
    case PLOT_SERIES:
    case PLOT_ERRORBARS: series_draw(cr, ax, it); break;
    case PLOT_REFLINE: refline_draw(cr, ax, it); break;
    case PLOT_RUG:
      cairo_set_line_width(cr, it->style.line_width_pt > 0 ? it->style.line_width_pt : 1);
      cairo_set_dash(cr, NULL, 0, 0);
      source_style(cr, &it->style);
      for (size_t k = 0; k < it->n; k++) {
        if (!usable(it->x[k], xa->scale)) continue;
        double X = map_x(ax, it->x[k]), y0 = it->a != 0 ? ax->py : ax->py + ax->ph;
        cairo_move_to(cr, X, y0), cairo_line_to(cr, X, y0 + (it->a != 0 ? 1 : -1) * RUG_FS * fs);
      }
      cairo_stroke(cr);
      break;
    default: break;
    }
  }
  cairo_restore(cr);
  for (size_t i = 0; i < ax->n_items; i++)
    if (ax->items[i].kind == PLOT_SERIES || ax->items[i].kind == PLOT_ERRORBARS)
      markers_draw(cr, ax, &ax->items[i]);

  /* frame and ticks */
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, FRAME_W);
  cairo_set_dash(cr, NULL, 0, 0);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
  cairo_rectangle(cr, ax->px, ax->py, ax->pw, ax->ph);
  cairo_stroke(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  double tl = TICK_FS * fs;
  for (size_t k = 0; k < xa->n_ticks; k++) {
    double X = map_x(ax, xa->ticks[k]);
    cairo_move_to(cr, X, ax->py + ax->ph), cairo_line_to(cr, X, ax->py + ax->ph + tl);
  }
  for (size_t k = 0; k < xa->n_minor; k++) {
    double X = map_x(ax, xa->minor[k]);
    cairo_move_to(cr, X, ax->py + ax->ph), cairo_line_to(cr, X, ax->py + ax->ph + tl / 2);
  }
  for (size_t k = 0; k < ya->n_ticks; k++) {
    double Y = map_y(ax, ya->ticks[k]);
    cairo_move_to(cr, ax->px, Y), cairo_line_to(cr, ax->px - tl, Y);
  }
  for (size_t k = 0; k < ya->n_minor; k++) {
    double Y = map_y(ax, ya->minor[k]);
    cairo_move_to(cr, ax->px, Y), cairo_line_to(cr, ax->px - tl / 2, Y);
  }
  cairo_stroke(cr);

  /* tick labels */
  if (xa->show_labels)
    for (size_t k = 0; k < xa->n_ticks; k++)
      if (xa->labelled[k])
        text_draw(cr, c, xa->text[k], fs, false, xa->box[k].x, xa->box[k].y, 0, 0, BLACK, 0);
  for (size_t k = 0; k < ya->n_ticks; k++)
    if (ya->labelled[k]) text_draw(cr, c, ya->text[k], fs, false, ya->box[k].x, ya->box[k].y, 0, 0, BLACK, 0);

  /* axis labels: x centred under the plot, y rotated at the chart's left margin */
  const char *xlab = c->share_x ? c->panels[c->n_panels - 1]->axis[SW_AXIS_X].label : xa->label;
  if (xa->show_labels && xlab) {
    double y = ax->py + ax->ph + xlabels_offset(c, fs) + text_measure(c, "0", fs, false).h + GAP_FS * fs;
    text_draw(cr, c, xlab, 1.1 * fs, false, ax->px + ax->pw / 2, y, 0.5, 0, BLACK, 0);
  }
  if (ya->label)
    text_draw(cr, c, ya->label, 1.1 * fs, false, x_label_left, ax->py + ax->ph / 2, 0.5, 0, BLACK,
              -SW_PI / 2);

  /* labels over the data; a span label that would run into another one is left out */
  sw_plot_box_t spans[16];
  size_t n_spans = 0;
  for (size_t i = 0; i < ax->n_items; i++) {
    const plot_item_t *it = &ax->items[i];
    if (it->kind == PLOT_XSPAN && it->text) {
      double x0 = fmax(map_x(ax, it->a), ax->px), x1 = fmin(map_x(ax, it->b), ax->px + ax->pw);
      if (!(x1 > x0)) continue;
      text_box_t b = text_measure(c, it->text, 0.95 * fs, false);
      double xc = (x0 + x1) / 2;
      if (xc - b.w / 2 < ax->px + 0.3 * fs) xc = ax->px + 0.3 * fs + b.w / 2;
      if (xc + b.w / 2 > ax->px + ax->pw - 0.3 * fs) xc = ax->px + ax->pw - 0.3 * fs - b.w / 2;
      double y = ax->py + (has_rug ? RUG_FS + 0.3 : 0.3) * fs;
      sw_plot_box_t me = {xc - b.w / 2 - 0.3 * fs, y, b.w + 0.6 * fs, b.h};
      bool clash = false;
      for (size_t k = 0; k < n_spans; k++)
        clash = clash || boxes_meet(me, spans[k]);
      if (clash) continue;
      if (n_spans < 16) spans[n_spans++] = me;
      text_draw(cr, c, it->text, 0.95 * fs, false, xc, y, 0.5, 0, DARK, 0);
    }
  }
  for (size_t i = 0; i < ax->n_items; i++) {
    const plot_item_t *it = &ax->items[i];
    if (it->kind == PLOT_REFLINE)
      refline_label(cr, c, ax, it);
    else if (it->kind == PLOT_TEXT)
      text_item_draw(cr, c, ax, it);
    else if (it->kind == PLOT_ANNOT)
      annot_draw(cr, c, ax, it);
  }
  legend_draw(cr, c, ax);
  colorbar_draw(cr, c, ax);
}

sw_status_t sw_chart_draw(sw_ctx_t *ctx, sw_chart_t *c, cairo_t *cr, double x, double y, double w, double h) {
  if (!c || !cr) return sw_fail(ctx, SW_EDATA, "chart draw: no chart or no cairo context");
  if (!(w > 0) || !(h > 0) || !isfinite(w) || !isfinite(h))
    return sw_fail(ctx, SW_EDATA, "chart draw: rectangle %g x %g is empty", w, h);
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
    return sw_fail(ctx, SW_ESOFTWARE, "chart draw: cairo context in error: %s",
                   cairo_status_to_string(cairo_status(cr)));
  cairo_save(cr);
  cairo_translate(cr, x, y);
  /* text metrics follow this context's transformation and target */
  pango_cairo_update_context(cr, c->pctx);
  c->w = w, c->h = h;
  sw_status_t st = layout(ctx, c, w, h);
  if (st != SW_OK) {
    cairo_restore(cr);
    return st;
  }
  cairo_rectangle(cr, 0, 0, w, h);
  cairo_clip(cr);
  double fs = c->base_pt;
  if (c->title) {
    /* centred over the plots when it fits there, else over the chart */
    double size = title_size(c, w), tw = text_measure(c, c->title, size, true).w;
    double xc = c->panels[0]->px + c->panels[0]->pw / 2;
    if (xc - tw / 2 < PAD_FS * fs || xc + tw / 2 > w - PAD_FS * fs) xc = w / 2;
    text_draw(cr, c, c->title, size, true, xc, PAD_FS * fs, 0.5, 0, BLACK, 0);
  }
  for (size_t i = 0; i < c->n_panels; i++)
    panel_draw(cr, c, c->panels[i], PAD_FS * fs);
  cairo_restore(cr);
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
    return sw_fail(ctx, SW_ESOFTWARE, "chart draw: cairo failed: %s",
                   cairo_status_to_string(cairo_status(cr)));
  return SW_OK;
}
