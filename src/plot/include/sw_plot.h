/* strainwatch plot: colour maps and palettes shared by the Cairo charts and the
 * OSMesa render (colour-blind safe: Okabe–Ito for lines, viridis and cividis for maps),
 * a small chart API (panels, nice ticks, series, bands, reference lines, legends,
 * colour bars; text through Pango markup; one drawing path for PNG, PDF and a
 * caller's cairo_t) and the report's figures built on it. */
#ifndef SW_PLOT_H
#define SW_PLOT_H

#include <cairo.h>
#include <pango/pangocairo.h>
#include <stdbool.h>
#include <stddef.h>

#include "sw_core.h"

typedef enum sw_colormap_id { SW_COLORMAP_VIRIDIS, SW_COLORMAP_CIVIDIS } sw_colormap_id_t;

/* Colour of map m at t in [0, 1] (clamped; NaN gives the map's start) as red, green,
 * blue in [0, 1]: piecewise-linear between the map's published anchor colours
 * (viridis: van der Walt and Smith, matplotlib 2015, CC0; cividis: Nuñez, Anderton and
 * Renslow 2018, PLOS ONE 13(7) e0199239). */
void sw_colormap(sw_colormap_id_t m, double t, double rgb[3]);

/* Okabe and Ito (2008), "Color Universal Design": the eight colours, black first,
 * then orange, sky blue, bluish green, yellow, blue, vermillion, reddish purple. i is
 * taken modulo 8. */
void sw_palette_okabe_ito(size_t i, double rgb[3]);

/* ======================================================================= ticks ==== */

/* "Nice" ticks on [lo, hi]: the smallest step of the form {1, 2, 5} x 10^k giving at
 * most max_ticks ticks from floor(lo/step)*step to ceil(hi/step)*step, so the ticks
 * cover the range. Writes up to cap ticks to out (each computed as i*step, not by
 * accumulation), their count to *n and the step to *step (may be NULL).
 * SW_EDATA for non-finite or reversed bounds, max_ticks < 2 or cap too small.
 * lo == hi is widened to a unit of its magnitude first; a range across zero always
 * takes at least 3 ticks (-s, 0, s), whatever max_ticks. */
sw_status_t sw_plot_ticks_nice(sw_ctx_t *ctx, double lo, double hi, size_t max_ticks, double *out, size_t cap,
                               size_t *n, double *step);

/* Decade ticks of a log axis on [lo, hi] (both > 0): 10^floor(log10 lo) ... 10^ceil(log10 hi),
 * every every-th decade (every >= 1). SW_EDATA for non-positive or non-finite bounds. */
sw_status_t sw_plot_ticks_log(sw_ctx_t *ctx, double lo, double hi, size_t every, double *out, size_t cap,
                              size_t *n);

/* Ticks of a colour bar whose ends are its data range [lo, hi] (lo < hi, finite): lo
 * and hi themselves, labelled with up to two more decimals than the step so they print
 * exactly, and between them the multiples of the {1, 2, 5} x 10^k step nearest
 * (hi - lo) / 5 that lie more than a third of a step from either end. Labels are plain
 * text (U+2212 minus, no "-0"), label k at labels + k * label_n (label_n bytes each,
 * 32 is enough). Writes at most cap (>= 2) values and labels; returns how many. Unlike
 * sw_plot_ticks_nice the ticks do not cover a wider range: the bar ends at the data. */
size_t sw_plot_ticks_bar(double lo, double hi, double *values, char *labels, size_t label_n, size_t cap);

/* Tick label text (Pango markup) of value v on a linear axis of the given step:
 * as many decimals as the step needs, U+2212 minus, "0" never "-0", and
 * "m×10<sup>k</sup>" when the numbers are very small or very large. */
void sw_plot_tick_format(double v, double step, char *buf, size_t n);

/* ======================================================================== text ==== */
/* Used by the charts, by the 3-D render's overlay and by the report's page layout: the
 * render module depends on plot (both are drawing layers; render already takes its
 * colour map and palette from here), report on both. */

/* A box in the drawing's units (points; PNG pixels are points x dpi/72), origin at the
 * top left of the rectangle the chart was drawn into, y down. */
typedef struct sw_plot_box {
  double x, y, w, h;
} sw_plot_box_t;

/* A Pango context on the font map fm whose text does not depend on the device: no
 * hinting, no metric hinting, antialiasing aa (CAIRO_ANTIALIAS_DEFAULT leaves the
 * surface's), resolution units per inch (<= 0 keeps Pango's default of 96; 72 makes
 * font sizes in points user units), glyph positions rounded to whole device units or
 * not. NULL when Pango cannot make it (or fm is NULL). Caller g_object_unref()s. */
PangoContext *sw_plot_text_context(PangoFontMap *fm, double resolution, cairo_antialias_t aa,
                                   bool round_glyphs);

/* Which box of a layout sw_plot_text_show aligns, and how it places it. */
typedef enum sw_plot_text_box {
  /* the logical box in Pango units, placed through cairo_translate (and rotated by the
   * angle), the layout first updated to cr's matrix (pango_cairo_update_layout): the
   * charts, whose text scales with the DPI of a PNG */
  SW_PLOT_TEXT_LOGICAL,
  /* the logical box rounded to whole pixels (pango_layout_get_pixel_extents), placed
   * directly in cr's user space; the caller keeps the layout updated (the 3-D overlay
   * does so once per cairo_t) */
  SW_PLOT_TEXT_PIXELS,
  /* the layout's origin and its logical size (pango_layout_get_size), placed directly;
   * no update (the report lays out in one context for all its surfaces) */
  SW_PLOT_TEXT_ORIGIN
} sw_plot_text_box_t;

/* Draws layout l in colour rgb with the (halign, valign) point of its box (0 left/top,
 * 0.5 centre, 1 right/bottom) at (x, y) of cr's user space, rotated by angle radians
 * about that point (a rotated text is always placed through cairo_translate). cr's
 * state (source, matrix) is restored; its current path keeps the move to the text.
 * Returns the unrotated box: (x - halign w, y - valign h, w, h). */
sw_plot_box_t sw_plot_text_show(cairo_t *cr, PangoLayout *l, double x, double y, double halign, double valign,
                                sw_plot_text_box_t box, const double rgb[3], double angle);

/* ======================================================================= chart ==== */

typedef struct sw_chart sw_chart_t;
typedef struct sw_axes sw_axes_t; /* one panel of a chart; owned by the chart */

typedef enum sw_axis_id { SW_AXIS_X, SW_AXIS_Y, SW_AXIS_COLORBAR } sw_axis_id_t;
typedef enum sw_scale { SW_SCALE_LINEAR, SW_SCALE_LOG } sw_scale_t;
typedef enum sw_dash { SW_DASH_SOLID, SW_DASH_DASHED, SW_DASH_DOTTED, SW_DASH_DASHDOT } sw_dash_t;
typedef enum sw_marker {
  SW_MARKER_NONE,
  SW_MARKER_CIRCLE,
  SW_MARKER_SQUARE,
  SW_MARKER_TRIANGLE,
  SW_MARKER_DIAMOND,
  SW_MARKER_CROSS
} sw_marker_t;
typedef enum sw_legend_pos {
  SW_LEGEND_BEST, /* the corner covering the fewest data points */
  SW_LEGEND_UPPER_RIGHT,
  SW_LEGEND_UPPER_LEFT,
  SW_LEGEND_LOWER_RIGHT,
  SW_LEGEND_LOWER_LEFT,
  SW_LEGEND_NONE
} sw_legend_pos_t;

/* How a series, bar or line is drawn. Sizes in points (1/72 in); they scale with the
 * DPI of a PNG. line_width_pt 0 draws no line (markers only: a scatter). */
typedef struct sw_style {
  double rgb[3];
  double alpha; /* opacity in [0, 1] */
  double line_width_pt;
  sw_dash_t dash;
  sw_marker_t marker;
  double marker_size_pt; /* diameter */
  bool marker_open;      /* outline only */
} sw_style_t;

/* A solid 1.5 pt line in Okabe–Ito colour i (sw_palette_okabe_ito), no markers. */
sw_style_t sw_style_line(size_t i);
/* Filled markers of Okabe–Ito colour i, no line. */
sw_style_t sw_style_scatter(size_t i, sw_marker_t m);

/* Creates a chart of n_panels panels stacked top to bottom (1..8). Text uses the font
 * family (fontconfig name, "DejaVu Sans" if NULL) at base_pt points for tick labels
 * (axis labels and title a little larger; 9 if <= 0). The chart makes its own Pango
 * font map unless one is given with sw_chart_font_map_set. Caller destroys with
 * sw_chart_destroy. */
sw_status_t sw_chart_create(sw_ctx_t *ctx, size_t n_panels, const char *font_family, double base_pt,
                            sw_chart_t **out);
/* Frees the chart and its panels; NULL and half-built charts are fine. */
void sw_chart_destroy(sw_chart_t *c);
/* Uses the caller's font map (borrowed; must outlive the chart) instead of the chart's own,
 * so many charts on one report share font caches. */
void sw_chart_font_map_set(sw_chart_t *c, PangoFontMap *fm);
/* Title above the panels (Pango markup, copied; NULL removes it). SW_EDATA on bad markup. */
sw_status_t sw_chart_title_set(sw_ctx_t *ctx, sw_chart_t *c, const char *markup);
/* Panels share the x axis: same limits, x tick labels and x label on the bottom one only. */
void sw_chart_share_x(sw_chart_t *c, bool share);
/* Relative height of panel i (default 1). */
void sw_chart_panel_weight_set(sw_chart_t *c, size_t i, double weight);
size_t sw_chart_panels(const sw_chart_t *c);
/* Panel i (0 = top), or NULL if out of range. */
sw_axes_t *sw_chart_axes(sw_chart_t *c, size_t i);

/* Draws the chart onto the caller's cairo context into the rectangle (x, y, w, h) of its
 * user space, whose units are taken as points. The context's state is restored. SW_EDATA
 * when a panel has nothing to draw or the rectangle is too small for the text. The tick
 * label boxes of this drawing can be read afterwards (sw_axes_tick_labels). */
sw_status_t sw_chart_draw(sw_ctx_t *ctx, sw_chart_t *c, cairo_t *cr, double x, double y, double w, double h);
/* Cairo's stream writer onto an atomic file (closure: the sw_file_tmp_t), for PNG and
 * PDF surfaces; a failed write keeps its errno for the message. */
cairo_status_t sw_cairo_write_tmp(void *closure, const unsigned char *data, unsigned int n);
/* SW_EIO "PATH: cannot write KIND: why" after cairo failed writing t (aborted). */
sw_status_t sw_cairo_write_failed(sw_ctx_t *ctx, sw_file_tmp_t *t, const char *kind, cairo_status_t cs);
/* Writes a PNG of w_px x h_px pixels at dpi (text sizes are points, so they scale
 * with dpi), white background, atomically (temporary file then rename). */
sw_status_t sw_chart_write_png(sw_ctx_t *ctx, sw_chart_t *c, const char *path, int w_px, int h_px,
                               double dpi);
/* Writes a one-page vector PDF of w_pt x h_pt points, fonts embedded, atomically. The
 * creation and modification dates are SOURCE_DATE_EPOCH when it is set (reproducible
 * builds convention), so the same chart gives the same bytes. */
sw_status_t sw_chart_write_pdf(sw_ctx_t *ctx, sw_chart_t *c, const char *path, double w_pt, double h_pt);
/* Draws the chart as an SVG 1.1 document of w_pt x h_pt points into memory (*svg,
 * *len; caller frees), for web pages. Cairo numbers its surfaces process-wide; the
 * document's surface ids are renumbered from 1, so the same chart gives the same bytes
 * whatever was drawn before. */
sw_status_t sw_chart_svg(sw_ctx_t *ctx, sw_chart_t *c, double w_pt, double h_pt, char **svg, size_t *len);

/* ---- axes of a panel ---- */

/* Axis label (Pango markup, copied), e.g. "Strain ε (µε)", "f<sub>1</sub> (Hz)". */
sw_status_t sw_axes_label_set(sw_ctx_t *ctx, sw_axes_t *ax, sw_axis_id_t axis, const char *markup);
/* Linear (default) or log scale; a log axis skips values <= 0. */
void sw_axes_scale_set(sw_axes_t *ax, sw_axis_id_t axis, sw_scale_t scale);
/* Fixed limits instead of the automatic ones (which are the nice ticks covering the data
 * and the reference lines). lo < hi, both finite; ticks are then the nice ones inside. */
sw_status_t sw_axes_limits_set(sw_ctx_t *ctx, sw_axes_t *ax, sw_axis_id_t axis, double lo, double hi);
/* Categories on the x axis: x = 0..n-1 are labelled with these texts (copied, markup),
 * limits -0.5..n-0.5; labels are thinned to every k-th when they would overlap. */
sw_status_t sw_axes_categories_set(sw_ctx_t *ctx, sw_axes_t *ax, const char *const *labels, size_t n);
/* Grid lines at the major ticks (default on). */
void sw_axes_grid_set(sw_axes_t *ax, bool on);
/* Legend position (default SW_LEGEND_BEST: of nine places, the one covering the fewest
 * points, no label and no reference line). A legend wider or taller than 60 % of its plot
 * is left out (tiny figures): the caption must then carry it. */
void sw_axes_legend_set(sw_axes_t *ax, sw_legend_pos_t pos);
/* Limits of the last drawing (after sw_chart_draw); the colour bar's are its data range. */
void sw_axes_limits_get(const sw_axes_t *ax, sw_axis_id_t axis, double *lo, double *hi);
/* Tick values and label boxes of the last drawing; returns how many ticks are labelled
 * (writes at most cap of each; either pointer may be NULL). */
size_t sw_axes_tick_labels(const sw_axes_t *ax, sw_axis_id_t axis, double *values, sw_plot_box_t *boxes,
                           size_t cap);
/* Plot area (inside the frame) of the last drawing, for placing things over a figure. */
void sw_axes_plot_area(const sw_axes_t *ax, sw_plot_box_t *box);

/* ---- what a panel shows (arrays are copied; NaN points are skipped, a line breaks
 * there; legend texts are markup, NULL for no legend entry) ---- */

/* Line and/or markers through (x[i], y[i]). */
sw_status_t sw_axes_series_add(sw_ctx_t *ctx, sw_axes_t *ax, const double *x, const double *y, size_t n,
                               const sw_style_t *style, const char *legend);
/* Error bars: (x[i], y[i]) with vertical [ylo, yhi] and/or horizontal [xlo, xhi] intervals
 * (NULL arrays for none), capped; markers drawn with the style. */
sw_status_t sw_axes_errorbars_add(sw_ctx_t *ctx, sw_axes_t *ax, const double *x, const double *y,
                                  const double *xlo, const double *xhi, const double *ylo, const double *yhi,
                                  size_t n, const sw_style_t *style, const char *legend);
/* Bars from 0 to y[i] centred on x[i], width in data units. When values is not NULL each
 * bar is coloured by values[i] through the panel's colour bar (sw_axes_colorbar_set);
 * outline[i] (may be NULL) != 0 draws that bar's outline thick in the style's colour. */
sw_status_t sw_axes_bars_add(sw_ctx_t *ctx, sw_axes_t *ax, const double *x, const double *y, size_t n,
                             double width, const double *values, const unsigned char *outline,
                             const sw_style_t *style, const char *legend);
/* Short vertical marks along the top (at_top) or bottom edge at x[i] (axle passages,
 * sensor positions). */
sw_status_t sw_axes_rug_add(sw_ctx_t *ctx, sw_axes_t *ax, const double *x, size_t n, bool at_top,
                            const sw_style_t *style, const char *legend);
/* Shaded x-interval [x0, x1] over the whole height, with an optional label at its top. */
sw_status_t sw_axes_xspan_add(sw_ctx_t *ctx, sw_axes_t *ax, double x0, double x1, const double rgb[3],
                              double alpha, const char *label);
/* Shaded y-band [y0, y1] over the whole width. */
sw_status_t sw_axes_yband_add(sw_ctx_t *ctx, sw_axes_t *ax, double y0, double y1, const double rgb[3],
                              double alpha, const char *legend);
/* Shaded area between two curves, ylo[i] to yhi[i] at x[i] (x increasing; a NaN point
 * breaks the area): a model's scatter band. It counts in the automatic limits. */
sw_status_t sw_axes_fill_add(sw_ctx_t *ctx, sw_axes_t *ax, const double *x, const double *ylo,
                             const double *yhi, size_t n, const double rgb[3], double alpha,
                             const char *legend);
/* Horizontal (axis SW_AXIS_Y, at y = v) or vertical (SW_AXIS_X, x = v) reference line
 * over the whole panel with its label at the end (code limits, thresholds). It counts in
 * the automatic limits, so it is always visible. */
sw_status_t sw_axes_refline_add(sw_ctx_t *ctx, sw_axes_t *ax, sw_axis_id_t axis, double v,
                                const sw_style_t *style, const char *label);
/* Text (markup) at data point (x, y); halign/valign in [0, 1] (0 left/top, 0.5 centre).
 * Kept inside the panel. */
sw_status_t sw_axes_text_add(sw_ctx_t *ctx, sw_axes_t *ax, double x, double y, double halign, double valign,
                             const char *markup);
/* Text (markup) placed dx_pt, dy_pt points from data point (x, y) (y up), with an arrow
 * from the text to the point. */
sw_status_t sw_axes_annotate(sw_ctx_t *ctx, sw_axes_t *ax, double x, double y, double dx_pt, double dy_pt,
                             const char *markup, const double rgb[3]);
/* Colour bar at the right of the panel for the map over [lo, hi] (lo < hi, finite:
 * normally the data's range), with its label (markup). */
sw_status_t sw_axes_colorbar_set(sw_ctx_t *ctx, sw_axes_t *ax, sw_colormap_id_t map, double lo, double hi,
                                 const char *label);

/* ===================================================================== figures ==== */
/* Each builds a chart from plain arrays (borrowed for the call only; all copied) and labels.
 * NaN values are skipped. Caller destroys the chart with sw_chart_destroy. SW_EDATA names
 * the field when required data are missing or inconsistent. Strain in µε, x along the span
 * in m from the fixed bearing, deflection in mm (downward positive), frequency in Hz. */

/* 1) Strain time history at a sensor (paper Fig. 13). */
typedef struct sw_plot_history {
  const char *title;  /* markup or NULL */
  const char *sensor; /* e.g. "S05 (mid-span, bottom flange)" */
  const double *t_s, *strain_ue;
  size_t n;
  double forced_t0_s, forced_t1_s; /* forced-vibration stage (train on the span); NaN: none */
  double free_t0_s, free_t1_s;     /* free-vibration stage; NaN: none */
  const double *axle_t_s;          /* times the axles pass the sensor */
  size_t n_axles;
  const sw_tr_t *tr; /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_history_t;
sw_status_t sw_plot_history_create(sw_ctx_t *ctx, const sw_plot_history_t *d, sw_chart_t **out);

/* 2) Free-vibration spectrum with the identified f1 and the half-power band (Fig. 15);
 * the free-vibration signal in a panel above when n_t > 0. */
typedef struct sw_plot_spectrum {
  const char *title;
  const double *t_s, *strain_ue; /* free vibration (optional) */
  size_t n_t;
  const double *f_hz, *amplitude_ue; /* amplitude spectrum */
  size_t n_f;
  double f1_hz;                  /* identified first frequency */
  double band_lo_hz, band_hi_hz; /* half-power band; NaN: none */
  double damping_ratio;          /* from the band; NaN: not shown */
  bool log_amplitude;            /* log amplitude axis */
  const sw_tr_t *tr;             /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_spectrum_t;
sw_status_t sw_plot_spectrum_create(sw_ctx_t *ctx, const sw_plot_spectrum_t *d, sw_chart_t **out);

/* 3) Deflection along the span derived from strain (Figs. 14, 16), the true one when given,
 * the code limit as a line. */
typedef struct sw_plot_deflection {
  const char *title;
  double span_m;
  const double *x_m, *derived_mm;
  size_t n;
  const double *true_x_m, *true_mm; /* optional (simulation) */
  size_t n_true;
  const double *sensor_x_m; /* sensor positions marked along the axis (optional) */
  size_t n_sensors;
  double limit_mm;         /* NaN: none */
  const char *limit_label; /* e.g. "EN 1990 A2: L/1600" */
  const sw_tr_t *tr;       /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_deflection_t;
sw_status_t sw_plot_deflection_create(sw_ctx_t *ctx, const sw_plot_deflection_t *d, sw_chart_t **out);

/* 4) Peak-strain envelope along the span, baseline against current (Fig. 17). */
typedef struct sw_plot_envelope {
  const char *title;
  double span_m;
  const double *x_m, *baseline_ue, *current_ue; /* per sensor */
  size_t n;
  const char *baseline_label, *current_label; /* e.g. period ids */
  const sw_tr_t *tr;                          /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_envelope_t;
sw_status_t sw_plot_envelope_create(sw_ctx_t *ctx, const sw_plot_envelope_t *d, sw_chart_t **out);

/* 5) Degradation map (Figs. 18-19): score per sensor along the span (bars coloured by the
 * score, with a colour bar), the threshold line; flagged sensors outlined and labelled
 * "α = 28 ± 4 %" when their degree is known. */
typedef struct sw_plot_degradation {
  const char *title;
  double span_m;
  const double *x_m, *score; /* per sensor */
  size_t n;
  const char *const *sensor_ids; /* optional */
  const char *score_label;       /* axis label, e.g. "z-score of Δε" */
  double threshold;
  const unsigned char *flagged;           /* per sensor, optional */
  const double *alpha_pct, *alpha_ci_pct; /* per sensor degree and its ± (NaN: unknown), optional */
  const sw_tr_t *tr;                      /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_degradation_t;
sw_status_t sw_plot_degradation_create(sw_ctx_t *ctx, const sw_plot_degradation_t *d, sw_chart_t **out);

/* 6) Strain mode shapes, baseline against current, with β per sensor as bars below. */
typedef struct sw_plot_modes {
  const char *title;
  double span_m;
  const double *x_m, *baseline, *current; /* normalised mode shapes per sensor */
  size_t n;
  const double *beta_pct; /* per sensor, optional */
  const char *baseline_label, *current_label;
  const double *baseline_lo, *baseline_hi, *current_lo, *current_hi; /* the shapes' intervals, optional */
  const double *beta_sigma_pct; /* β's standard uncertainty per sensor, optional */
  double beta_z;                /* β's healthy band ± beta_z σ drawn as error bars (NaN: ±1 σ) */
  const sw_tr_t *tr;            /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_modes_t;
sw_status_t sw_plot_modes_create(sw_ctx_t *ctx, const sw_plot_modes_t *d, sw_chart_t **out);

/* 7) Calibration curve β(α) (Fig. 20): simulated points, fitted β = c0 + c1 α + c2 α² with
 * its equation, the estimate with its interval. α and β in %. */
typedef struct sw_plot_calibration {
  const char *title;
  const double *alpha_pct, *beta_pct; /* simulated */
  size_t n;
  double coef[3];      /* c0, c1, c2 */
  double correlation;  /* r of the fit; NaN: not shown */
  double beta_est_pct; /* observed β; NaN: no estimate */
  double beta_lo_pct, beta_hi_pct;
  double alpha_est_pct, alpha_lo_pct, alpha_hi_pct;
  double beta_band_lo_pct, beta_band_hi_pct; /* the measured β's interval as a band (none unless hi > lo) */
  const char *beta_band_label;               /* its legend */
  const sw_tr_t *tr;                         /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_calibration_t;
sw_status_t sw_plot_calibration_create(sw_ctx_t *ctx, const sw_plot_calibration_t *d, sw_chart_t **out);

/* 8) Trends across monitoring periods: f1 (and f1 at the reference temperature), d_max
 * and α at flagged locations in panels sharing the period axis, code limits as lines. */
typedef struct sw_plot_trends {
  const char *title;
  const char *const *periods; /* labels of the x axis */
  size_t n_periods;
  const double *f1_hz, *d_max_mm; /* per period */
  double f1_limit_hz, d_limit_mm; /* NaN: none */
  const char *f1_limit_label, *d_limit_label;
  size_t n_locations;                 /* flagged locations (may be 0: no α panel) */
  const char *const *location_labels; /* e.g. "S05 (4.3 m)" */
  const double *alpha_pct;            /* n_locations x n_periods, row-major */
  const double *alpha_ci_pct;         /* same shape, ± ; optional */
  /* f1 at the reference temperature per period (issue 17), beside the measured f1 when
   * any is finite (NULL: none); the legend names the temperature reference_c (NaN:
   * "at the reference temperature") */
  const double *f1_normalised_hz;
  double reference_c;
  const sw_tr_t *tr; /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_trends_t;
sw_status_t sw_plot_trends_create(sw_ctx_t *ctx, const sw_plot_trends_t *d, sw_chart_t **out);

/* 10) f1 against the girder's temperature (issue 17): the baseline's passages as small
 * grey markers, the temperature model's curve (solid over the baseline's temperatures,
 * dashed where it is extrapolated) with its ±2σ band, the period's passages coloured,
 * the freezing knee and the reference temperature as vertical lines; when extrapolated
 * a note under the title. Temperatures in °C, f1 in Hz. */
typedef struct sw_plot_temperature {
  const char *title;
  const double *base_t_c, *base_f1_hz; /* baseline passages (optional: n_base 0) */
  size_t n_base;
  const double *cur_t_c, *cur_f1_hz; /* the period's passages */
  size_t n_cur;
  const double *model_t_c, *model_f1_hz; /* the model's curve, T increasing */
  size_t n_model;
  double sigma_hz;                    /* the model's residual scatter: a ±2σ band; NaN or 0: none */
  double base_t_min_c, base_t_max_c;  /* the baseline's temperatures: the curve dashed outside */
  double knee_c;                      /* freezing knee; NaN: none */
  bool knee_fitted;                   /* found from the data (else configured) */
  double reference_c;                 /* NaN: none */
  bool extrapolated;                  /* the period lies beyond the baseline's temperatures */
  const char *base_label, *cur_label; /* legend texts (plain), e.g. the period ids */
  double f1_lo_hz, f1_hi_hz;          /* the f1 axis when lo < hi (else automatic) */
  size_t n_off_scale;                 /* passages beyond it (not drawn), counted under the title */
  const sw_tr_t *tr;                  /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_temperature_t;
sw_status_t sw_plot_temperature_create(sw_ctx_t *ctx, const sw_plot_temperature_t *d, sw_chart_t **out);

/* 11) Fatigue (issue 20). Top, the S-N diagram of a detail, log-log (x: cycles N, y:
 * stress range in MPa): the design curve (measured ranges against the resistance over
 * the partial factors) with its knee and cut-off marked (the cut-off's range continued
 * to the right, dashed), the period's stress ranges as the cumulative exceedance
 * spectrum (the cycles at or above each range, at the bins' mean ranges) and the
 * damage-equivalent range at eq_N. Below, when any is above zero, the cumulative
 * Miner's sum of every detail over the periods (log y). */
typedef struct sw_plot_fatigue {
  const char *title;
  const char *detail;                /* the S-N diagram's detail (plain text) */
  const char *curve_label;           /* the curve in the legend, e.g. its id (plain) */
  const double *sn_N, *sn_range_MPa; /* the curve, N increasing, down to the cut-off */
  size_t n_sn;
  double knee_N, knee_range_MPa;              /* NaN: no knee */
  double cutoff_N, cutoff_range_MPa;          /* NaN: no cut-off */
  const double *spec_cycles, *spec_range_MPa; /* the exceedance spectrum (may be n_spec 0) */
  size_t n_spec;
  double eq_N, eq_range_MPa;  /* NaN or 0: not marked */
  const char *const *periods; /* the damage panel's x axis (n_periods 0: no panel) */
  size_t n_periods;
  const char *const *detail_names; /* plain text */
  size_t n_details;
  const double *damage_total; /* n_details x n_periods, row-major; NaN: not assessed then */
  size_t governing;           /* index of the S-N diagram's detail in detail_names (SIZE_MAX: none) */
  const sw_tr_t *tr;          /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_fatigue_t;
sw_status_t sw_plot_fatigue_create(sw_ctx_t *ctx, const sw_plot_fatigue_t *d, sw_chart_t **out);

/* 12) Loads (issue 21): the period's train-mass histogram per train type — on bins
 * shared by the types, each bin's passages stacked by type (the first type at the
 * bottom), one colour a type, with a legend (x: train mass in t, y: passages).
 * SW_EDATA without bins or types. */
typedef struct sw_plot_loads {
  const char *title;
  double bin_lo_t, bin_width_t; /* bin b is [lo + b w, lo + (b + 1) w) */
  size_t n_bins;
  const char *const *types; /* the legend's names (plain text) */
  size_t n_types;
  const double *counts; /* n_types × n_bins, row-major: passages of type k in bin b */
  const sw_tr_t *tr;    /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_loads_t;
sw_status_t sw_plot_loads_create(sw_ctx_t *ctx, const sw_plot_loads_t *d, sw_chart_t **out);

/* 14) The gauges' health (issue 24): at every gauge (x: its position, m) four bars, each
 * rule's measure as a share of its limit (y; 1: at the limit, the dashed line): the
 * passages it was unusable in over the share allowed (100 − min_usable_pct), its noise
 * ratio's excess over the baseline over the allowed excess (noise_factor − 1), |its zero
 * walk| over drift_limit_ue_month, and the larger |sensitivity change| (model or
 * neighbours) over sensitivity_limit_pct; a bar beyond its limit outlined, a gauge
 * needing attention (reasons ≠ 0) named in vermillion. NaN values draw no bar. SW_EDATA
 * without gauges. */
typedef struct sw_plot_health {
  const char *title;
  size_t n;
  const double *x_m;
  const char *const *ids; /* plain text */
  const double *usable_pct, *noise_ratio, *drift_ue_month, *sens_model_pct, *sens_neighbours_pct;
  const unsigned *reasons;
  double min_usable_pct, noise_factor, drift_limit_ue_month, sensitivity_limit_pct;
  const sw_tr_t *tr; /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_health_t;
sw_status_t sw_plot_health_create(sw_ctx_t *ctx, const sw_plot_health_t *d, sw_chart_t **out);

/* 13) The weighing's influence lines (issue 21): above, the calibrated line (solid)
 * and the updated model's (dashed) of a few sensors, one colour a sensor, against the
 * load's position (m; y: µε per kN), each sensor's position marked; below, at every
 * sensor's position the calibrated line's scale on the model's (%), filled where the
 * calibrated line was chosen, open where the model's. SW_EDATA without lines. */
typedef struct sw_plot_infl {
  const char *title;
  const double *node_m; /* n_nodes */
  size_t n_nodes;
  size_t n_lines;
  const char *const *sensor; /* n_lines ids (plain text) */
  const double *sensor_x_m;  /* n_lines */
  const double *cal;         /* n_lines × n_nodes (NAN: not calibrated) */
  const double *model;       /* n_lines × n_nodes */
  const bool *chosen;        /* n_lines: the calibrated line chosen */
  const double *scale_pct;   /* n_lines: (calibrated / model − 1) in % (NAN: none) */
  const size_t *shown;       /* the lines drawn above, at most 6 */
  size_t n_shown;
  const sw_tr_t *tr; /* the language of the figure's words (NULL: English; sw_tr) */
} sw_plot_infl_t;
sw_status_t sw_plot_infl_create(sw_ctx_t *ctx, const sw_plot_infl_t *d, sw_chart_t **out);

#endif
