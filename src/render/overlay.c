/* Labels composited with Cairo and Pango onto the downsampled GL image: title,
 * magnification, span numbers, the strain colour bar with its ticks, the legend. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "render-private.h"
#include "sw_plot.h"

static const double INK[3] = {0.10, 0.10, 0.10};
static const double INK_SOFT[3] = {0.30, 0.30, 0.30};

void render_ticks(double lo, double hi, sw_render_info_t *in) {
  in->n_ticks = sw_plot_ticks_bar(lo, hi, in->tick_ue, in->tick_label[0], sizeof in->tick_label[0],
                                  SW_RENDER_TICKS_MAX);
}

/* Sets plain text s at size pixels in the renderer's layout. */
static void text_set(sw_renderer_t *r, const char *s, double size, bool bold) {
  PangoFontDescription *fd = pango_font_description_new();
  pango_font_description_set_family(fd, r->font);
  pango_font_description_set_weight(fd, bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
  pango_font_description_set_absolute_size(fd, size * PANGO_SCALE);
  pango_layout_set_font_description(r->layout, fd);
  pango_font_description_free(fd);
  pango_layout_set_text(r->layout, s, -1);
}

/* Width in pixels of s set at size. */
static double measure(sw_renderer_t *r, const char *s, double size, bool bold) {
  text_set(r, s, size, bold);
  PangoRectangle logical;
  pango_layout_get_pixel_extents(r->layout, NULL, &logical);
  return logical.width;
}

/* Draws text with its logical box (whole pixels) aligned at (x, y): ax, ay 0 =
 * left/top, 0.5 = centre, 1 = right/bottom. Returns the width drawn in pixels. */
static double text(sw_renderer_t *r, cairo_t *cr, const char *s, double x, double y, double size, bool bold,
                   double ax, double ay, const double rgb[3]) {
  text_set(r, s, size, bold);
  return sw_plot_text_show(cr, r->layout, x, y, ax, ay, SW_PLOT_TEXT_PIXELS, rgb, 0).w;
}

void render_overlay(sw_renderer_t *r, const sw_render_scene_t *sc, bool any_zone, bool any_sensor) {
  const sw_render_layout_t *L = &r->lay;
  const sw_render_info_t *in = &r->info;
  const sw_bridge_model_t *m = sc->model;
  const sw_tr_t *tr = sc->tr;
  memset(r->info.colorbar_px, 0, sizeof r->info.colorbar_px);
  double fp = r->font_px;
  cairo_t *cr = cairo_create(r->surf);
  pango_cairo_update_context(cr, r->pctx);
  pango_layout_context_changed(r->layout);

  /* title and the line saying what is drawn */
  text(r, cr, in->title, 0.8 * fp, 0.6 * fp, 1.3 * fp, true, 0, 0, INK);
  char line[768];
  if (in->peak_deflection_m > 0)
    snprintf(line, sizeof line, sw_tr(tr, "Deformed shape, %s%s%s%s"), in->magnification_label,
             in->has_colorbar ? sw_tr(tr, "; colour: bottom-fibre strain") : "",
             sc->note ? sw_trc(tr, "list separator", "; ") : "", sc->note ? sc->note : "");
  else
    snprintf(line, sizeof line, sw_tr(tr, "Undeformed shape%s%s%s"),
             in->has_colorbar ? sw_tr(tr, "; colour: bottom-fibre strain") : "",
             sc->note ? sw_trc(tr, "list separator", "; ") : "", sc->note ? sc->note : "");
  text(r, cr, line, 0.8 * fp, 2.25 * fp, fp, false, 0, 0, INK_SOFT);

  /* span numbers above the middle of each deck */
  for (size_t i = 0; i < m->n_spans; i++) {
    const sw_span_model_t *s = &m->spans[i];
    /* above the highest corner of the mid-span section in the picture */
    double px = 0, py = INFINITY, X = s->line_start_m + s->span_m / 2;
    const double yz[4][2] = {{-r->sec.top_w_m / 2, r->sec.soffit_m + r->sec.depth_m},
                             {r->sec.top_w_m / 2, r->sec.soffit_m + r->sec.depth_m},
                             {-r->sec.bottom_w_m / 2, r->sec.soffit_m},
                             {r->sec.bottom_w_m / 2, r->sec.soffit_m}};
    for (int q = 0; q < 4; q++) {
      double qx, qy;
      if (render_project_world(r, X, yz[q][0], yz[q][1], &qx, &qy) && qy < py) px = qx, py = qy;
    }
    /* only over a deck in the picture (a focused figure cuts its neighbours) */
    if (!isfinite(py) || px < L->view_x || px > L->view_x + L->view_w || py < L->view_y ||
        py > L->view_y + L->view_h)
      continue;
    char b[96];
    snprintf(b, sizeof b, sw_tr(tr, "span %u"), s->number);
    text(r, cr, b, px, py - 0.5 * fp, fp, true, 0.5, 1, INK);
  }

  if (in->has_colorbar) {
    /* caption, then the bar one pixel row at a time in the map's own colours */
    /* caption over the bar, moved left as far as it must to stay inside the image */
    const char *cap[2] = {sw_tr(tr, "bottom-fibre"), sw_tr(tr, "strain (µε)")};
    for (int k = 0; k < 2; k++) {
      double cw = measure(r, cap[k], 0.9 * fp, false), cx = fmin(L->bar_x, (double)r->w - 0.4 * fp - cw);
      text(r, cr, cap[k], cx, L->bar_y - (k ? 0.8 : 2.4) * fp, 0.9 * fp, false, 0, 1, INK);
    }
    double y0 = round(L->bar_y), y1 = round(L->bar_y + L->bar_h), x0 = round(L->bar_x), bw = round(L->bar_w);
    r->info.colorbar_px[0] = x0, r->info.colorbar_px[1] = y0, r->info.colorbar_px[2] = bw;
    r->info.colorbar_px[3] = y1 - y0;
    for (double y = y0; y < y1; y++) {
      double rgb[3];
      sw_colormap(SW_COLORMAP_VIRIDIS, (y1 - 1 - y) / (y1 - 1 - y0), rgb);
      cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
      cairo_rectangle(cr, x0, y, bw, 1);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, INK_SOFT[0], INK_SOFT[1], INK_SOFT[2]);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, x0 - 0.5, y0 - 0.5, bw + 1, y1 - y0 + 1);
    cairo_stroke(cr);
    double lo = in->strain_min_ue, hi = in->strain_max_ue;
    for (size_t k = 0; k < in->n_ticks; k++) {
      double y = (y1 - 0.5) - (in->tick_ue[k] - lo) / (hi - lo) * (y1 - y0 - 1);
      /* the marks after the first in the labels' ink, as they always were drawn */
      if (k > 0) cairo_set_source_rgb(cr, INK[0], INK[1], INK[2]);
      cairo_move_to(cr, x0 + bw, round(y) + 0.5);
      cairo_line_to(cr, x0 + bw + 0.4 * fp, round(y) + 0.5);
      cairo_stroke(cr);
      text(r, cr, in->tick_label[k], x0 + bw + 0.6 * fp, round(y) + 0.5, 0.9 * fp, false, 0, 0.5, INK);
    }
  }

  /* legend */
  double x = 0.8 * fp, y = L->legend_y;
  if (any_zone) {
    double rgb[3];
    sw_palette_okabe_ito(6, rgb);
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_set_line_width(cr, 2);
    cairo_rectangle(cr, x + 1, y - 0.4 * fp, 1.6 * fp, 0.8 * fp);
    cairo_stroke(cr);
    x += 2.1 * fp;
    x += text(r, cr, sw_tr(tr, "degradation zone"), x, y, 0.9 * fp, false, 0, 0.5, INK) + 1.5 * fp;
  }
  if (any_sensor) {
    double rgb[3];
    sw_palette_okabe_ito(0, rgb);
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_rectangle(cr, x + 0.4 * fp, y - 0.3 * fp, 0.6 * fp, 0.6 * fp);
    cairo_fill(cr);
    x += 1.4 * fp;
    x += text(r, cr, sw_tr(tr, "strain sensor"), x, y, 0.9 * fp, false, 0, 0.5, INK) + 1.5 * fp;
  }
  text(r, cr, sw_tr(tr, "substructure schematic"), x, y, 0.9 * fp, false, 0, 0.5, INK_SOFT);
  cairo_destroy(cr);
}
