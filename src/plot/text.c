/* Text set-up and drawing shared by the charts, the 3-D render's overlay and the
 * report's pages: the device-independent Pango context and one function that draws a
 * laid-out text at an anchor. */
#include "plot-private.h"

PangoContext *sw_plot_text_context(PangoFontMap *fm, double resolution, cairo_antialias_t aa,
                                   bool round_glyphs) {
  PangoContext *pc = fm ? pango_font_map_create_context(fm) : NULL;
  if (!pc) return NULL;
  if (resolution > 0) pango_cairo_context_set_resolution(pc, resolution);
  if (!round_glyphs) pango_context_set_round_glyph_positions(pc, FALSE);
  cairo_font_options_t *fo = cairo_font_options_create();
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  if (aa != CAIRO_ANTIALIAS_DEFAULT) cairo_font_options_set_antialias(fo, aa);
  pango_cairo_context_set_font_options(pc, fo);
  cairo_font_options_destroy(fo);
  return pc;
}

sw_plot_box_t sw_plot_text_show(cairo_t *cr, PangoLayout *l, double x, double y, double halign, double valign,
                                sw_plot_text_box_t box, const double rgb[3], double angle) {
  double w, h, ox = 0, oy = 0;
  if (box == SW_PLOT_TEXT_PIXELS) {
    PangoRectangle r;
    pango_layout_get_pixel_extents(l, NULL, &r);
    w = r.width, h = r.height, ox = r.x, oy = r.y;
  } else if (box == SW_PLOT_TEXT_LOGICAL) {
    PangoRectangle r;
    pango_layout_get_extents(l, NULL, &r);
    w = (double)r.width / PANGO_SCALE, h = (double)r.height / PANGO_SCALE;
    ox = (double)r.x / PANGO_SCALE, oy = (double)r.y / PANGO_SCALE;
  } else {
    int iw, ih;
    pango_layout_get_size(l, &iw, &ih);
    w = (double)iw / PANGO_SCALE, h = (double)ih / PANGO_SCALE;
  }
  cairo_save(cr);
  if (box == SW_PLOT_TEXT_LOGICAL || angle != 0) {
    cairo_translate(cr, x, y);
    if (angle != 0) cairo_rotate(cr, angle);
    cairo_move_to(cr, -halign * w - ox, -valign * h - oy);
  } else {
    cairo_move_to(cr, x - halign * w - ox, y - valign * h - oy);
  }
  cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
  if (box == SW_PLOT_TEXT_LOGICAL) pango_cairo_update_layout(cr, l);
  pango_cairo_show_layout(cr, l);
  cairo_restore(cr);
  sw_plot_box_t b = {x - halign * w, y - valign * h, w, h};
  return b;
}
