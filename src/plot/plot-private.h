/* Internals of the plot module shared by its files: the chart, its panels and what
 * they hold, and the layout of the last drawing. */
#ifndef SW_PLOT_PRIVATE_H
#define SW_PLOT_PRIVATE_H

#include "sw_plot.h"

#define SW_PLOT_MAX_PANELS 8
#define SW_PLOT_MAX_TICKS 64
#define SW_PLOT_LABEL_MAX 96

typedef enum plot_item_kind {
  PLOT_SERIES,
  PLOT_ERRORBARS,
  PLOT_BARS,
  PLOT_RUG,
  PLOT_XSPAN,
  PLOT_YBAND,
  PLOT_FILL, /* the area between ylo and yhi along x */
  PLOT_REFLINE,
  PLOT_TEXT,
  PLOT_ANNOT
} plot_item_kind_t;

/* One thing a panel shows; arrays owned (copied at add time). */
typedef struct plot_item {
  plot_item_kind_t kind;
  sw_style_t style;
  size_t n;
  double *x, *y, *xlo, *xhi, *ylo, *yhi, *values;
  unsigned char *outline;
  double a, b;       /* span/band ends, refline value, bar width, text alignment, arrow offset */
  double p, q;       /* text anchor (data) */
  sw_axis_id_t axis; /* refline orientation */
  char *text;        /* legend entry, label or markup; NULL for none */
} plot_item_t;

/* One axis of a panel: its settings, and the ticks and label boxes of the last drawing. */
typedef struct plot_axis {
  sw_scale_t scale;
  char *label;
  bool fixed;
  double fix_lo, fix_hi;
  char **cats;
  size_t n_cats;
  /* layout of the last drawing */
  double lo, hi;
  size_t n_ticks;
  double ticks[SW_PLOT_MAX_TICKS];
  bool labelled[SW_PLOT_MAX_TICKS];
  char text[SW_PLOT_MAX_TICKS][SW_PLOT_LABEL_MAX];
  sw_plot_box_t box[SW_PLOT_MAX_TICKS];
  size_t n_minor;
  double minor[SW_PLOT_MAX_TICKS];
  bool show_labels; /* false on upper panels of a shared x axis */
} plot_axis_t;

struct sw_axes {
  sw_chart_t *chart;
  plot_axis_t axis[3]; /* x, y, colour bar */
  bool grid;
  sw_legend_pos_t legend;
  plot_item_t *items;
  size_t n_items, cap_items;
  bool has_cbar;
  sw_colormap_id_t cmap;
  double weight;
  /* plot area of the last drawing (points, relative to the chart's rectangle) */
  double px, py, pw, ph;
};

struct sw_chart {
  PangoFontMap *fm;
  bool own_fm;
  PangoContext *pctx;
  char *family;
  double base_pt;
  char *title;
  bool share_x;
  size_t n_panels;
  sw_axes_t *panels[SW_PLOT_MAX_PANELS];
  double w, h; /* rectangle of the last drawing */
};

/* Checks that a markup string parses; SW_EDATA naming it otherwise. NULL is fine. */
sw_status_t plot_markup_check(sw_ctx_t *ctx, const char *markup);
/* Decade label of a log axis ("0.01", "100", "10<sup>−6</sup>"). */
void plot_log_format(int decade, char *buf, size_t n);

#endif
