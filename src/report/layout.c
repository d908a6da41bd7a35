/* The paged condition report: a template laid out on A4 portrait pages with Cairo and
 * Pango — header and footer with the page count, headings (PDF bookmarks), wrapped
 * text, the condition light, tables, charts as vector drawings and the girder as an
 * image — into a PDF and a PNG of every page. The same layout runs three times: to
 * count the pages, onto the PDF surface, onto one image surface per page; text is
 * measured in one Pango context with unhinted metrics, so the page breaks of all
 * three agree. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cairo-pdf.h>

#include "sw_report.h"

/* A4 in points (ISO 216: 210 x 297 mm) */
#define PT_PER_MM (72.0 / 25.4)
#define PAGE_W (210.0 * PT_PER_MM)
#define PAGE_H (297.0 * PT_PER_MM)
#define MARGIN_X (20.0 * PT_PER_MM)
#define MARGIN_TOP (22.0 * PT_PER_MM)
#define MARGIN_BOTTOM (20.0 * PT_PER_MM)
#define CONTENT_W (PAGE_W - 2 * MARGIN_X)
#define CONTENT_TOP MARGIN_TOP
#define CONTENT_BOTTOM (PAGE_H - MARGIN_BOTTOM)
#define CONTENT_H (CONTENT_BOTTOM - CONTENT_TOP)
/* type sizes (pt) */
#define BODY_PT 9.5
#define SMALL_PT 7.5
#define TABLE_PT 8.5
static const double heading_pt[4] = {0, 15, 12, 10.5};
/* a heading is kept with at least this much of what follows (pt), or with the whole
 * figure that follows it */
#define KEEP_WITH_NEXT 90.0
/* charts are drawn at this scale of their size on the page: their text, sized for the
 * stand-alone figures, at 0.85 of it (about 8 pt) suits a report page */
#define CHART_SCALE 0.85
/* vertical gap after a block (pt) */
#define GAP 7.0
#define CELL_PAD 3.0
#define LIGHT_R 13.0

typedef enum sink { SINK_MEASURE, SINK_PDF, SINK_PNG } sink_t;

typedef struct lay {
  sw_ctx_t *ctx;
  const sw_template_t *t;
  const sw_tr_t *tr; /* the words that are not the template's labels (NULL: English) */
  json_t *vars;      /* the caller's, copied, with page and pages */
  const sw_report_figure_t *figs;
  size_t n_figs;
  PangoFontMap *fm;
  PangoContext *pc;
  sink_t sink;
  cairo_surface_t *surface; /* PDF, or the page image */
  cairo_t *cr;
  double dpi;
  const char *png_dir;
  size_t page, pages;
  double y;
  int outline[4]; /* bookmark id of the last heading of each level */
  sw_status_t st;
} lay_t;

/* A Pango layout of markup at size_pt in the template's font, wrapped at width_pt
 * (<= 0: unwrapped). Bad markup falls back to the text as it is. */
static PangoLayout *text_layout(lay_t *L, const char *markup, double size_pt, bool bold, bool italic,
                                double width_pt) {
  PangoLayout *pl = pango_layout_new(L->pc);
  PangoFontDescription *fd = pango_font_description_from_string(L->t->font);
  pango_font_description_set_size(fd, (gint)lround(size_pt * PANGO_SCALE));
  if (bold) pango_font_description_set_weight(fd, PANGO_WEIGHT_BOLD);
  if (italic) pango_font_description_set_style(fd, PANGO_STYLE_ITALIC);
  pango_layout_set_font_description(pl, fd);
  pango_font_description_free(fd);
  if (width_pt > 0) {
    pango_layout_set_width(pl, (int)lround(width_pt * PANGO_SCALE));
    pango_layout_set_wrap(pl, PANGO_WRAP_WORD_CHAR);
  }
  pango_layout_set_markup(pl, markup, -1);
  return pl;
}

static double layout_h(PangoLayout *pl) {
  int w, h;
  pango_layout_get_size(pl, &w, &h);
  return (double)h / PANGO_SCALE;
}
static double layout_w(PangoLayout *pl) {
  int w, h;
  pango_layout_get_size(pl, &w, &h);
  return (double)w / PANGO_SCALE;
}

static void show(lay_t *L, PangoLayout *pl, double x, double y, double r, double g, double b) {
  if (L->sink == SINK_MEASURE) return;
  const double rgb[3] = {r, g, b};
  sw_plot_text_show(L->cr, pl, x, y, 0, 0, SW_PLOT_TEXT_ORIGIN, rgb, 0);
}

static char *expand(lay_t *L, const char *text, size_t line, bool markup) {
  char *s = sw_template_expand(L->ctx, L->t, text ? text : "", line, L->vars, markup);
  if (!s && L->st == SW_OK) L->st = L->ctx->status ? L->ctx->status : SW_ENOMEM;
  return s;
}

/* Markup-escaped copy of plain text (a label, a value). */
static char *esc(const char *s) { return g_markup_escape_text(s ? s : "", -1); }

/* Header (left | right) at the top and footer at the bottom of the page. */
static void header_footer(lay_t *L) {
  json_object_set_new(L->vars, "page", json_integer((json_int_t)L->page));
  json_object_set_new(L->vars, "pages", json_integer((json_int_t)L->pages));
  const char *txt[2] = {L->t->header, L->t->footer};
  size_t line[2] = {L->t->header_line, L->t->footer_line};
  for (int k = 0; k < 2; k++) {
    if (!txt[k]) continue;
    /* split at " | " before expanding: a value with " | " in it stays whole, and each
     * side is the markup the template parser checked */
    const char *bar = strstr(txt[k], " | ");
    char *raw = g_strndup(txt[k], bar ? (gsize)(bar - txt[k]) : strlen(txt[k]));
    char *s = expand(L, raw, line[k], true);
    g_free(raw);
    char *sr = bar && s ? expand(L, bar + 3, line[k], true) : NULL;
    if (!s || (bar && !sr)) {
      free(s);
      return;
    }
    double yb = k == 0 ? MARGIN_TOP - 9.0 * PT_PER_MM : PAGE_H - MARGIN_BOTTOM + 5.0 * PT_PER_MM;
    PangoLayout *left = text_layout(L, s, SMALL_PT, false, false, -1);
    PangoLayout *right = sr ? text_layout(L, sr, SMALL_PT, false, false, -1) : NULL;
    show(L, left, MARGIN_X, yb, 0.3, 0.3, 0.3);
    if (right) show(L, right, PAGE_W - MARGIN_X - layout_w(right), yb, 0.3, 0.3, 0.3);
    if (L->sink != SINK_MEASURE) {
      double yl = k == 0 ? yb + layout_h(left) + 2 : yb - 3;
      cairo_save(L->cr);
      cairo_set_source_rgb(L->cr, 0.6, 0.6, 0.6);
      cairo_set_line_width(L->cr, 0.5);
      cairo_move_to(L->cr, MARGIN_X, yl);
      cairo_line_to(L->cr, PAGE_W - MARGIN_X, yl);
      cairo_stroke(L->cr);
      cairo_restore(L->cr);
    }
    g_object_unref(left);
    if (right) g_object_unref(right);
    free(s);
    free(sr);
  }
}

static void page_begin(lay_t *L) {
  L->page++;
  L->y = CONTENT_TOP;
  if (L->sink == SINK_PNG) {
    double k = L->dpi / 72;
    L->surface =
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)lround(PAGE_W * k), (int)lround(PAGE_H * k));
    L->cr = cairo_create(L->surface);
    cairo_set_source_rgb(L->cr, 1, 1, 1);
    cairo_paint(L->cr);
    cairo_scale(L->cr, k, k);
  }
  header_footer(L);
}

static void page_end(lay_t *L) {
  if (L->sink == SINK_PDF) {
    cairo_show_page(L->cr);
  } else if (L->sink == SINK_PNG) {
    cairo_destroy(L->cr);
    L->cr = NULL;
    char path[4096];
    snprintf(path, sizeof path, "%s/page-%zu.png", L->png_dir, L->page);
    sw_file_tmp_t f;
    sw_status_t st = L->st ? L->st : sw_file_tmp_open(L->ctx, path, &f);
    if (st == SW_OK) {
      cairo_status_t cs = cairo_surface_write_to_png_stream(L->surface, sw_cairo_write_tmp, &f);
      if (cs != CAIRO_STATUS_SUCCESS) {
        st = sw_cairo_write_failed(L->ctx, &f, "PNG", cs);
      } else {
        st = sw_file_tmp_commit(L->ctx, &f);
      }
    }
    if (L->st == SW_OK) L->st = st;
    cairo_surface_destroy(L->surface);
    L->surface = NULL;
  }
}

/* Starts a new page unless h points fit below (or the page is still empty). */
static void ensure(lay_t *L, double h) {
  if (L->y + h <= CONTENT_BOTTOM || L->y <= CONTENT_TOP + 0.5) return;
  page_end(L);
  page_begin(L);
}

/* The plain text of markup (for bookmarks). */
static char *plain_text(const char *markup) {
  char *txt = NULL;
  if (!pango_parse_markup(markup, -1, 0, NULL, &txt, NULL, NULL)) txt = g_strdup(markup);
  return txt;
}

static void do_heading(lay_t *L, const sw_template_item_t *it, const sw_template_item_t *next) {
  char *s = expand(L, it->text, it->line, true);
  if (!s) return;
  PangoLayout *pl = text_layout(L, s, heading_pt[it->level], true, false, CONTENT_W);
  double h = layout_h(pl);
  double before = it->level == 1 ? 6 : 4;
  if (L->y > CONTENT_TOP + 0.5) L->y += before;
  double keep = KEEP_WITH_NEXT;
  if (next && next->op == SW_TEMPLATE_FIGURE) keep = fmax(keep, next->height * CONTENT_H + 24);
  ensure(L, h + keep);
  show(L, pl, MARGIN_X, L->y, 0.05, 0.2, 0.4);
  if (L->sink == SINK_PDF) {
    char *plain = plain_text(s);
    char attr[96];
    snprintf(attr, sizeof attr, "page=%zu pos=[%.1f %.1f]", L->page, MARGIN_X, L->y);
    int parent = CAIRO_PDF_OUTLINE_ROOT;
    for (int l = it->level - 1; l >= 1; l--)
      if (L->outline[l]) {
        parent = L->outline[l];
        break;
      }
    L->outline[it->level] = cairo_pdf_surface_add_outline(L->surface, parent, plain, attr, 0);
    for (int l = it->level + 1; l < 4; l++)
      L->outline[l] = 0;
    g_free(plain);
  }
  if (it->level == 1 && L->sink != SINK_MEASURE) {
    cairo_save(L->cr);
    cairo_set_source_rgb(L->cr, 0.05, 0.2, 0.4);
    cairo_set_line_width(L->cr, 1.0);
    cairo_move_to(L->cr, MARGIN_X, L->y + h + 2);
    cairo_line_to(L->cr, PAGE_W - MARGIN_X, L->y + h + 2);
    cairo_stroke(L->cr);
    cairo_restore(L->cr);
  }
  L->y += h + (it->level == 1 ? 8 : 4);
  g_object_unref(pl);
  free(s);
}

static void paragraph(lay_t *L, const char *markup, double size_pt, bool italic, double indent) {
  PangoLayout *pl = text_layout(L, markup, size_pt, false, italic, CONTENT_W - indent);
  double h = layout_h(pl);
  ensure(L, h);
  show(L, pl, MARGIN_X + indent, L->y, 0.1, 0.1, 0.1);
  L->y += h + GAP;
  g_object_unref(pl);
}

static void do_text(lay_t *L, const sw_template_item_t *it) {
  if (it->name && !sw_template_has_value(L->vars, it->name)) return; /* text if=KEY */
  char *s = expand(L, it->text, it->line, true);
  if (!s) return;
  paragraph(L, s, BODY_PT, false, 0);
  free(s);
}

static const char *json_str(const json_t *o, const char *key) {
  const json_t *v = json_object_get(o, key);
  return json_is_string(v) ? json_string_value(v) : NULL;
}

/* The traffic light: a coloured disc (Okabe–Ito bluish green, orange, vermillion:
 * distinguishable with colour-blindness; the word says it too), the condition word
 * and the reasons. */
static void do_condition(lay_t *L) {
  const char *c = json_str(L->vars, "condition");
  const char *word = "—";
  double rgb[3] = {0.6, 0.6, 0.6};
  if (c && strcmp(c, "good") == 0) word = L->t->label[SW_LABEL_good], sw_palette_okabe_ito(3, rgb);
  if (c && strcmp(c, "watch") == 0) word = L->t->label[SW_LABEL_watch], sw_palette_okabe_ito(1, rgb);
  if (c && strcmp(c, "alert") == 0) word = L->t->label[SW_LABEL_alert], sw_palette_okabe_ito(6, rgb);
  char *lab = esc(L->t->label[SW_LABEL_condition]), *w = esc(word);
  char *head = g_strdup_printf("%s: <b>%s</b>", lab, w);
  const char *reasons = json_str(L->vars, "condition_reasons");
  char *rs = esc(reasons && *reasons ? reasons : "");
  double tx = 2 * LIGHT_R + 16;
  PangoLayout *hl = text_layout(L, head, 14, false, false, CONTENT_W - tx - 8);
  PangoLayout *rl = text_layout(L, rs, BODY_PT, false, false, CONTENT_W - tx - 8);
  double h = fmax(2 * LIGHT_R + 12, layout_h(hl) + (*rs ? layout_h(rl) + 3 : 0) + 12);
  ensure(L, h);
  if (L->sink != SINK_MEASURE) {
    cairo_t *cr = L->cr;
    cairo_save(cr);
    cairo_rectangle(cr, MARGIN_X, L->y, CONTENT_W, h);
    cairo_set_source_rgb(cr, 0.97, 0.97, 0.97);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    cairo_arc(cr, MARGIN_X + 8 + LIGHT_R, L->y + h / 2, LIGHT_R, 0, 2 * G_PI);
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    cairo_restore(cr);
  }
  show(L, hl, MARGIN_X + tx, L->y + 6, 0.1, 0.1, 0.1);
  if (*rs) show(L, rl, MARGIN_X + tx, L->y + 6 + layout_h(hl) + 3, 0.15, 0.15, 0.15);
  L->y += h + GAP + 2;
  g_object_unref(hl);
  g_object_unref(rl);
  g_free(lab);
  g_free(w);
  g_free(head);
  g_free(rs);
}

/* ---- tables ---- */

typedef struct column {
  double frac; /* of the content width */
  bool right;  /* numbers: right-aligned */
} column_t;

/* One row of cells (markup) drawn at L->y; header rows shaded. Returns its height. */
static double table_row(lay_t *L, const column_t *col, size_t nc, char *const *cells, bool header,
                        bool measure_only) {
  PangoLayout *pl[16];
  double h = 0;
  for (size_t j = 0; j < nc; j++) {
    double w = col[j].frac * CONTENT_W - 2 * CELL_PAD;
    pl[j] = text_layout(L, cells[j] ? cells[j] : "", TABLE_PT, header, false, w);
    pango_layout_set_alignment(pl[j], col[j].right ? PANGO_ALIGN_RIGHT : PANGO_ALIGN_LEFT);
    h = fmax(h, layout_h(pl[j]));
  }
  h += 2 * CELL_PAD;
  double tw = 0; /* the table's width: its columns' */
  for (size_t j = 0; j < nc; j++)
    tw += col[j].frac * CONTENT_W;
  if (!measure_only) {
    if (L->sink != SINK_MEASURE) {
      cairo_save(L->cr);
      if (header) {
        cairo_rectangle(L->cr, MARGIN_X, L->y, tw, h);
        cairo_set_source_rgb(L->cr, 0.88, 0.91, 0.95);
        cairo_fill(L->cr);
      }
      cairo_set_source_rgb(L->cr, 0.7, 0.7, 0.7);
      cairo_set_line_width(L->cr, 0.5);
      cairo_move_to(L->cr, MARGIN_X, L->y + h);
      cairo_line_to(L->cr, MARGIN_X + tw, L->y + h);
      cairo_stroke(L->cr);
      cairo_restore(L->cr);
    }
    double x = MARGIN_X;
    for (size_t j = 0; j < nc; j++) {
      show(L, pl[j], x + CELL_PAD, L->y + CELL_PAD, 0.1, 0.1, 0.1);
      x += col[j].frac * CONTENT_W;
    }
    L->y += h;
  }
  for (size_t j = 0; j < nc; j++)
    g_object_unref(pl[j]);
  return h;
}

/* A table: header, then rows; a row that does not fit starts a new page with the
 * header again. rows[i * nc + j] are markup (freed here). */
static void table(lay_t *L, const column_t *col, size_t nc, char **head, char **rows, size_t nr) {
  double hh = table_row(L, col, nc, head, true, true);
  double first = nr ? table_row(L, col, nc, rows, false, true) : 0;
  ensure(L, hh + first);
  table_row(L, col, nc, head, true, false);
  for (size_t i = 0; i < nr; i++) {
    double rh = table_row(L, col, nc, rows + i * nc, false, true);
    if (L->y + rh > CONTENT_BOTTOM) {
      page_end(L);
      page_begin(L);
      table_row(L, col, nc, head, true, false);
    }
    table_row(L, col, nc, rows + i * nc, false, false);
  }
  L->y += GAP + 2;
  for (size_t j = 0; j < nc; j++)
    g_free(head[j]);
  for (size_t i = 0; i < nr * nc; i++)
    g_free(rows[i]);
}

/* A number of o[key] with the given decimals, or "—". */
static char *num(const json_t *o, const char *key, int decimals) {
  const json_t *v = json_object_get(o, key);
  if (!json_is_number(v)) return g_strdup("—");
  char *s = g_strdup_printf("%.*f", decimals, json_number_value(v));
  /* "-0.0" is zero; otherwise U+2212 minus, as the charts print it */
  if (s[0] == '-' && strspn(s + 1, "0.") == strlen(s + 1)) memmove(s, s + 1, strlen(s));
  if (s[0] == '-') {
    char *m = g_strdup_printf("−%s", s + 1);
    g_free(s);
    s = m;
  }
  return s;
}

static char *lab(lay_t *L, sw_template_label_t l) { return esc(L->t->label[l]); }

/* a signed percentage with U+2212 for the minus */
static char *percent(double frac) {
  double v = 100 * frac;
  return g_strdup_printf("%s%.0f %%", v <= -0.5 ? "−" : "", fabs(v));
}

static void table_code_checks(lay_t *L) {
  enum { NC = 7 };
  static const column_t col[NC] = {{0.17, false}, {0.27, false}, {0.11, false}, {0.11, true},
                                   {0.12, true},  {0.09, true},  {0.13, false}};
  char *head[NC] = {lab(L, SW_LABEL_cc_code),  lab(L, SW_LABEL_cc_check), lab(L, SW_LABEL_cc_quantity),
                    lab(L, SW_LABEL_cc_value), lab(L, SW_LABEL_cc_limit), lab(L, SW_LABEL_cc_margin),
                    lab(L, SW_LABEL_cc_result)};
  const json_t *a = json_object_get(L->vars, "code_checks");
  size_t n = json_is_array(a) ? json_array_size(a) : 0;
  char **rows = calloc(n * NC + 1, sizeof *rows);
  if (!rows) {
    L->st = sw_fail(L->ctx, SW_ENOMEM, "out of memory");
    for (size_t j = 0; j < NC; j++)
      g_free(head[j]);
    return;
  }
  for (size_t i = 0; i < n; i++) {
    const json_t *c = json_array_get(a, i);
    const char *q = json_str(c, "quantity");
    bool defl = q && strcmp(q, "deflection") == 0, freq = q && strcmp(q, "frequency") == 0;
    /* deflections are stored in m, shown in mm; frequencies in Hz */
    const char *unit = defl ? " mm" : freq ? " Hz" : "";
    double k = defl ? 1000 : 1;
    const json_t *v = json_object_get(c, "value"), *lim = json_object_get(c, "limit");
    char **r = rows + i * NC;
    r[0] = esc(json_str(c, "code"));
    /* the code's name from the design-code catalogue, in the report's language */
    r[1] = esc(json_str(c, "name") ? sw_tr(L->tr, json_str(c, "name")) : NULL);
    r[2] = esc(defl ? L->t->label[SW_LABEL_deflection] : freq ? L->t->label[SW_LABEL_frequency] : q);
    r[3] = json_is_number(v) ? g_strdup_printf("%.*f%s", defl ? 3 : 2, k * json_number_value(v), unit)
                             : g_strdup("—");
    r[4] = json_is_number(lim) ? g_strdup_printf("%.*f%s", defl ? 3 : 2, k * json_number_value(lim), unit)
                               : g_strdup("—");
    const json_t *m = json_object_get(c, "margin");
    r[5] = json_is_number(m) ? percent(json_number_value(m)) : g_strdup("—");
    bool evaluated = !json_is_false(json_object_get(c, "evaluated"));
    bool informative = json_is_true(json_object_get(c, "informative"));
    bool pass = json_is_true(json_object_get(c, "pass"));
    char *word = esc(L->t->label[!evaluated ? SW_LABEL_not_evaluated : pass ? SW_LABEL_pass : SW_LABEL_fail]);
    char *inf = esc(L->t->label[SW_LABEL_informative]);
    r[6] = !evaluated ? g_strdup(word)
           : pass     ? g_strdup_printf("<span foreground=\"#007a56\">%s</span>%s%s%s", word,
                                    informative ? " (" : "", informative ? inf : "", informative ? ")" : "")
                      : g_strdup_printf("<span foreground=\"#b34700\" weight=\"bold\">%s</span>%s%s%s", word,
                                    informative ? " (" : "", informative ? inf : "", informative ? ")" : "");
    g_free(word);
    g_free(inf);
  }
  table(L, col, NC, head, rows, n);
  free(rows);
}

/* "21 (15–27)": the estimate at key with its interval at ci_key, or NULL when the
 * estimate is missing (g_free). */
static char *estimate_text(const json_t *d, const char *key, const char *ci_key) {
  const json_t *v = json_object_get(d, key), *ci = json_object_get(d, ci_key);
  if (!json_is_number(v)) return NULL;
  if (json_is_array(ci) && json_array_size(ci) == 2 && json_is_number(json_array_get(ci, 0)) &&
      json_is_number(json_array_get(ci, 1)))
    return g_strdup_printf("%.0f (%.0f–%.0f)", json_number_value(v), json_number_value(json_array_get(ci, 0)),
                           json_number_value(json_array_get(ci, 1)));
  return g_strdup_printf("%.0f", json_number_value(v));
}

/* The label of a finding's class as the JSON names it (NULL: none given). */
static const char *class_label(lay_t *L, const char *cls) {
  if (!cls) return NULL;
  if (strcmp(cls, "degradation") == 0) return L->t->label[SW_LABEL_cls_degradation];
  if (strcmp(cls, "possible gauge fault") == 0) return L->t->label[SW_LABEL_cls_gauge_fault];
  return L->t->label[SW_LABEL_cls_undecided];
}

static void table_findings(lay_t *L) {
  const json_t *a = json_object_get(L->vars, "damage");
  size_t n = json_is_array(a) ? json_array_size(a) : 0;
  if (n == 0) {
    /* "located" says whether the location ran (enough passages matched the baseline) */
    bool ran = !json_is_false(json_object_get(L->vars, "located"));
    char *s = lab(L, ran ? SW_LABEL_no_findings : SW_LABEL_not_located);
    paragraph(L, s, BODY_PT, true, 0);
    g_free(s);
    return;
  }
  static const column_t col[] = {{0.12, false}, {0.07, true}, {0.08, true}, {0.07, true},
                                 {0.14, true},  {0.20, true}, {0.32, false}};
  char *head[7] = {lab(L, SW_LABEL_fd_sensor), lab(L, SW_LABEL_fd_x),    lab(L, SW_LABEL_fd_delta),
                   lab(L, SW_LABEL_fd_z),      lab(L, SW_LABEL_fd_beta), lab(L, SW_LABEL_fd_alpha),
                   lab(L, SW_LABEL_fd_basis)};
  char **rows = calloc(n * 7 + 1, sizeof *rows);
  if (!rows) {
    L->st = sw_fail(L->ctx, SW_ENOMEM, "out of memory");
    for (size_t j = 0; j < 7; j++)
      g_free(head[j]);
    return;
  }
  for (size_t i = 0; i < n; i++) {
    const json_t *d = json_array_get(a, i);
    char **r = rows + i * 7;
    const char *cls = class_label(L, json_str(d, "class"));
    r[0] = cls ? g_markup_printf_escaped("<b>%s</b>\n<span size=\"smaller\">%s</span>",
                                         json_str(d, "sensor") ? json_str(d, "sensor") : "?", cls)
               : g_markup_printf_escaped("<b>%s</b>", json_str(d, "sensor") ? json_str(d, "sensor") : "?");
    r[1] = num(d, "x_m", 1);
    r[2] = num(d, "delta_strain_ue", 2);
    r[3] = num(d, "z_score", 1);
    /* β with its standard uncertainty */
    const json_t *bs = json_object_get(d, "beta_sigma_pct");
    char *bv = num(d, "beta_pct", 1);
    r[4] = json_is_number(bs) && json_is_number(json_object_get(d, "beta_pct"))
               ? g_strdup_printf("%s ± %.1f", bv, json_number_value(bs))
               : g_strdup(bv);
    g_free(bv);
    char *al = num(d, "alpha_pct", 1);
    const json_t *ci = json_object_get(d, "alpha_ci_pct");
    if (json_is_array(ci) && json_array_size(ci) == 2 && json_is_number(json_array_get(ci, 0)) &&
        json_is_number(json_array_get(ci, 1)))
      r[5] = g_strdup_printf("<b>%s</b> (%.1f–%.1f)", al, json_number_value(json_array_get(ci, 0)),
                             json_number_value(json_array_get(ci, 1)));
    else
      r[5] = g_strdup_printf("<b>%s</b>", al);
    g_free(al);
    bool disagree = json_is_true(json_object_get(d, "alpha_disagree"));
    /* the basis is an enumeration of the assessment (English in the JSON), its words here */
    static const char *const bases[] = {SW_N_("not calibrated"), SW_N_("strain mode"),
                                        SW_N_("quasi-static strain")};
    (void)bases;
    char *basis = esc(json_str(d, "alpha_basis") ? sw_tr(L->tr, json_str(d, "alpha_basis")) : "—");
    /* both estimates with their intervals, or why β gave none */
    char *eb = estimate_text(d, "alpha_from_beta_pct", "alpha_from_beta_ci_pct"),
         *es = estimate_text(d, "alpha_from_strain_pct", "alpha_from_strain_ci_pct");
    const json_t *hw = json_object_get(d, "beta_alpha_halfwidth_pct");
    char *bwhy = !eb && json_is_number(hw)
                     ? g_strdup_printf(sw_tr(L->tr, "±%.0f, too uncertain"), json_number_value(hw))
                     : NULL;
    r[6] = g_strdup_printf(sw_tr(L->tr, "%s%s\n<span size=\"smaller\">β: %s; strain: %s</span>"), basis,
                           disagree ? sw_tr(L->tr, " (β and strain disagree)") : "",
                           eb     ? eb
                           : bwhy ? bwhy
                                  : "—",
                           es ? es : "—");
    g_free(basis);
    g_free(eb);
    g_free(es);
    g_free(bwhy);
  }
  table(L, col, 7, head, rows, n);
  free(rows);
}

/* "−0.68": a percentage with 2 decimals (or 1 above 10), "—" when missing (g_free) */
static char *pct(const json_t *o, const char *key) {
  const json_t *v = json_object_get(o, key);
  return num(o, key, json_is_number(v) && fabs(json_number_value(v)) >= 10 ? 1 : 2);
}

/* One row of the evidence table: the line's name (NULL: the line is missing), its
 * predictions, observation, z-scores and whether it entered the class. */
static void evidence_row(lay_t *L, char **r, const char *first, const char *name, const json_t *l) {
  r[0] = g_strdup(first);
  r[1] = esc(name);
  r[2] = pct(l, "predicted_pct");
  r[3] = pct(l, "alternative_pct");
  char *o = pct(l, "observed_pct"), *s = pct(l, "sigma_pct");
  r[4] = g_strdup_printf("%s ± %s", o, s);
  g_free(o);
  g_free(s);
  char *zp = num(l, "z_as_predicted", 1), *za = num(l, "z_alternative", 1);
  r[5] = g_strdup_printf("%s / %s", zp, za);
  g_free(zp);
  g_free(za);
  bool w = json_is_true(json_object_get(l, "weighed"));
  const char *why = w                                                  ? L->t->label[SW_LABEL_yes]
                    : json_is_false(json_object_get(l, "independent")) ? L->t->label[SW_LABEL_fe_shared]
                                                                       : L->t->label[SW_LABEL_fe_unresolved];
  r[6] = w ? g_markup_printf_escaped("<b>%s</b>", why) : g_markup_printf_escaped("%s", why);
}

/* Gauge fault or degradation (issue 24): per finding its class and each line of
 * evidence that was computed; the first frequency's row names the smallest α it
 * resolves there. */
static void table_fault_evidence(lay_t *L) {
  const json_t *a = json_object_get(L->vars, "damage");
  size_t n = json_is_array(a) ? json_array_size(a) : 0;
  if (n == 0) return; /* the findings table has said there is none */
  enum { NC = 7, NL = 4 };
  static const column_t col[] = {{0.17, false}, {0.23, false}, {0.10, true}, {0.10, true},
                                 {0.14, true},  {0.13, true},  {0.13, false}};
  char *head[NC] = {lab(L, SW_LABEL_fd_sensor),    lab(L, SW_LABEL_fe_line),
                    lab(L, SW_LABEL_fe_predicted), lab(L, SW_LABEL_fe_alternative),
                    lab(L, SW_LABEL_fe_observed),  lab(L, SW_LABEL_fe_z),
                    lab(L, SW_LABEL_fe_weighed)};
  char **rows = calloc(n * NL * NC + 1, sizeof *rows);
  if (!rows) {
    L->st = sw_fail(L->ctx, SW_ENOMEM, "out of memory");
    for (size_t j = 0; j < NC; j++)
      g_free(head[j]);
    return;
  }
  static const char *const key[NL] = {"frequency", "strain_mode", "redundant", "deflection"};
  const sw_template_label_t name[NL] = {SW_LABEL_fe_frequency, SW_LABEL_fe_strain_mode, SW_LABEL_fe_redundant,
                                        SW_LABEL_fe_deflection};
  size_t nr = 0;
  for (size_t i = 0; i < n; i++) {
    const json_t *d = json_array_get(a, i), *e = json_object_get(d, "evidence");
    const char *cls = class_label(L, json_str(d, "class"));
    char *first = g_markup_printf_escaped(
        "<b>%s</b>\n%s", json_str(d, "sensor") ? json_str(d, "sensor") : "?", cls ? cls : "—");
    size_t shown = 0;
    for (size_t k = 0; k < NL && json_is_object(e); k++) {
      const json_t *l = json_object_get(e, key[k]);
      if (!json_is_object(l)) continue;
      char *label = NULL;
      const json_t *ar = json_object_get(e, "alpha_resolvable_pct"),
                   *rg = json_object_get(e, "redundant_gauge");
      if (k == 0 && json_is_number(ar))
        label = g_strdup_printf("%s (%s %.0f %%)", L->t->label[name[k]], L->t->label[SW_LABEL_fe_resolves],
                                json_number_value(ar));
      else if (k == 2 && json_is_string(rg))
        label = g_strdup_printf("%s (%s)", L->t->label[name[k]], json_string_value(rg));
      else
        label = g_strdup(L->t->label[name[k]]);
      evidence_row(L, rows + nr * NC, shown ? "" : first, label, l);
      g_free(label);
      nr++, shown++;
    }
    if (!shown) {
      char **r = rows + nr * NC;
      r[0] = g_strdup(first);
      r[1] = lab(L, SW_LABEL_fe_none);
      for (size_t j = 2; j < NC; j++)
        r[j] = g_strdup("");
      nr++;
    }
    g_free(first);
  }
  table(L, col, NC, head, rows, nr);
  free(rows);
}

static void table_passages(lay_t *L) {
  static const column_t col[] = {{0.55, false}, {0.15, true}};
  char *head[2] = {lab(L, SW_LABEL_ps_item), lab(L, SW_LABEL_ps_count)};
  static const char *const keys[] = {"passages", "passages_used", "passages_unmatched", "passages_rejected"};
  const sw_template_label_t labels[] = {SW_LABEL_ps_total, SW_LABEL_ps_used, SW_LABEL_ps_unmatched,
                                        SW_LABEL_ps_rejected};
  char *rows[10];
  for (size_t i = 0; i < 4; i++) {
    rows[2 * i] = lab(L, labels[i]);
    rows[2 * i + 1] = num(L->vars, keys[i], 0);
  }
  /* the passages of measured trains left out, when there are (archives before
   * schema 3 have none) */
  const json_t *lo = json_object_get(L->vars, "passages_left_out");
  size_t nrows = 4;
  if (json_is_integer(lo) && json_integer_value(lo) > 0) {
    rows[8] = lab(L, SW_LABEL_ps_left_out);
    rows[9] = num(L->vars, "passages_left_out", 0);
    nrows = 5;
  }
  table(L, col, 2, head, rows, nrows);
  const char *low = json_string_value(json_object_get(L->vars, "passages_left_out_reason"));
  if (nrows == 5 && low) {
    char *ew = esc(low);
    char *s = g_strdup_printf("<span foreground=\"#666666\">%s</span>", ew);
    paragraph(L, s, BODY_PT, true, 0);
    g_free(ew);
    g_free(s);
  }
  /* each rejected record with its reason (cut to a paragraph's length) */
  size_t k;
  const json_t *r;
  json_array_foreach(json_object_get(L->vars, "rejections"), k, r) {
    const char *path = json_string_value(json_object_get(r, "path")),
               *why = json_string_value(json_object_get(r, "reason"));
    const char *base = path ? strrchr(path, '/') : NULL;
    char cut[320];
    snprintf(cut, sizeof cut, "%s", why ? why : "");
    if (why && strlen(why) >= sizeof cut) {
      size_t at = sizeof cut - 4;
      while (at > 0 && ((unsigned char)cut[at] & 0xC0) == 0x80)
        at--; /* not inside a UTF-8 character */
      memcpy(cut + at, "...", 4);
    }
    char *ep = esc(base ? base + 1 : path), *ew = esc(cut);
    char *s = g_strdup_printf("<span foreground=\"#666666\">%s: %s</span>", ep, ew);
    paragraph(L, s, BODY_PT, true, 0);
    g_free(ep);
    g_free(ew);
    g_free(s);
  }
}

/* "−2.5 … 6.0": a range of o's min and max with one decimal, "—" without both */
static char *range_cell(const json_t *o) {
  if (!json_is_number(json_object_get(o, "min")) || !json_is_number(json_object_get(o, "max")))
    return g_strdup("—");
  char *lo = num(o, "min", 1), *hi = num(o, "max", 1);
  char *s = g_strdup_printf("%s … %s", lo, hi);
  g_free(lo);
  g_free(hi);
  return s;
}

/* "−0.42 (z −1.3)": a change in % with its z */
static char *change_cell(const json_t *o, const char *pct, const char *z) {
  char *c = num(o, pct, 2);
  if (!json_is_number(json_object_get(o, z))) return c;
  char *zs = num(o, z, 1);
  char *s = g_strdup_printf("%s (z %s)", c, zs);
  g_free(c);
  g_free(zs);
  return s;
}

/* The girder's temperature and f1 normalised to the reference temperature (issue 17):
 * the period's and the baseline's temperatures, f1 as measured and at the reference
 * temperature with their changes, and whether the correction was extrapolated; a
 * note instead when f1 was not normalised and no temperature was measured. */
static void table_temperature(lay_t *L) {
  const json_t *v = L->vars, *t = json_object_get(v, "temperature");
  const json_t *pc = json_object_get(t, "period_c"), *bc = json_object_get(t, "baseline_c");
  bool norm = json_is_true(json_object_get(t, "normalised"));
  bool measured = json_is_number(json_object_get(pc, "min"));
  if (norm || measured) {
    static const column_t col[] = {{0.52, false}, {0.24, true}, {0.24, true}};
    char *head[3] = {lab(L, SW_LABEL_tp_item), lab(L, SW_LABEL_tp_period), lab(L, SW_LABEL_tp_baseline)};
    char *rows[8 * 3];
    size_t n = 0;
#define ROW(label, a, b) (rows[3 * n] = lab(L, label), rows[3 * n + 1] = (a), rows[3 * n + 2] = (b), n++)
    ROW(SW_LABEL_tp_range, range_cell(pc), range_cell(bc));
    ROW(SW_LABEL_tp_median, num(pc, "median", 1), g_strdup(""));
    if (norm) ROW(SW_LABEL_tp_reference, num(t, "reference_c", 1), num(t, "reference_c", 1));
    ROW(SW_LABEL_tp_f1, num(v, "f1_hz", 3), num(v, "f1_baseline_hz", 3));
    if (norm)
      ROW(SW_LABEL_tp_f1_reference, num(v, "f1_normalised_hz", 3), num(v, "f1_baseline_normalised_hz", 3));
    ROW(SW_LABEL_tp_change,
        norm ? change_cell(v, "f1_change_measured_pct", "f1_z_measured")
             : change_cell(v, "f1_change_pct", "f1_z"),
        g_strdup(""));
    if (norm) ROW(SW_LABEL_tp_change_reference, change_cell(v, "f1_change_pct", "f1_z"), g_strdup(""));
    if (norm) {
      bool ex = json_is_true(json_object_get(v, "temperature_extrapolated"));
      ROW(SW_LABEL_tp_extrapolated,
          ex ? g_markup_printf_escaped("<b>%s</b>", L->t->label[SW_LABEL_yes]) : lab(L, SW_LABEL_no),
          g_strdup(""));
    }
#undef ROW
    table(L, col, 3, head, rows, n);
  }
  const char *note = NULL, *colour = "#666666";
  if (norm && json_is_true(json_object_get(v, "temperature_extrapolated")))
    note = L->t->label[SW_LABEL_tp_extrapolated_note], colour = "#b34700";
  else if (!norm)
    note = L->t->label[SW_LABEL_tp_not_normalised];
  if (note) {
    char *e = esc(note);
    char *s = g_strdup_printf("<span foreground=\"%s\">%s</span>", colour, e);
    paragraph(L, s, BODY_PT, true, 0);
    g_free(e);
    g_free(s);
  }
}

/* ---- fatigue (issue 20) ---- */

/* A number in plain text (no markup, so placeholders can carry it too): 3 significant
 * digits from 0.001 to 1000, "1.2 × 10⁻¹⁷" beyond (Unicode superscripts), "0", and
 * "—" when not finite. */
static char *sci_text(double v) {
  if (!isfinite(v)) return g_strdup("—");
  double a = fabs(v);
  if (a == 0) return g_strdup("0");
  if (a >= 1e-3 && a < 1e3) return g_strdup_printf("%.3g", v);
  int e = (int)floor(log10(a));
  double m = v / pow(10, e);
  if (fabs(m) >= 9.95) m /= 10, e++; /* 9.96e-18 prints as 1.0 × 10⁻¹⁷ */
  static const char *const sup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  GString *g = g_string_new(NULL);
  g_string_append_printf(g, "%.1f × 10", m);
  if (e < 0) g_string_append(g, "⁻");
  char digits[16];
  snprintf(digits, sizeof digits, "%d", abs(e));
  for (const char *c = digits; *c; c++)
    g_string_append(g, sup[*c - '0']);
  return g_string_free(g, FALSE);
}

/* A detail's remaining life in years: "> 1000" when capped, "—" when unknown. */
static char *life_text(const json_t *d) {
  const json_t *v = json_object_get(d, "remaining_life_years");
  if (!json_is_number(v)) return g_strdup("—");
  double y = json_number_value(v);
  if (json_is_true(json_object_get(d, "remaining_life_capped")))
    return g_strdup_printf(">\u00a0%.0f", y); /* no break after the sign */
  return g_strdup_printf(y < 10 ? "%.1f" : "%.0f", y);
}

/* The governing detail of the fatigue block (NULL: none). */
static const json_t *fatigue_governing(const json_t *vars) {
  const json_t *fo = json_object_get(vars, "fatigue");
  const char *gov = json_str(fo, "governing");
  size_t k;
  const json_t *d;
  json_array_foreach(json_object_get(fo, "details"), k, d) {
    const char *name = json_str(d, "name");
    if (gov && name && strcmp(gov, name) == 0) return d;
  }
  return NULL;
}

/* The fatigue placeholders (templates/README.md) from the assessment's fatigue block:
 * absent (so "—") without a governing detail. The level is negligible when even the
 * governing detail's life is beyond the cap, to be watched when the assessment says
 * so, else accumulating. */
static void fatigue_vars(json_t *vars, const sw_template_t *t) {
  const json_t *g = fatigue_governing(vars);
  if (!g) return;
  const json_t *fo = json_object_get(vars, "fatigue");
  sw_template_label_t level = json_is_true(json_object_get(fo, "watch")) ? SW_LABEL_ft_watch
                              : json_is_true(json_object_get(g, "remaining_life_capped"))
                                  ? SW_LABEL_ft_negligible
                                  : SW_LABEL_ft_accumulating;
  json_object_set_new(vars, "fatigue_level", json_string(t->label[level]));
  json_object_set_new(vars, "fatigue_governing", json_string(json_str(g, "name")));
  char *s = life_text(g);
  json_object_set_new(vars, "fatigue_life", json_string(s));
  g_free(s);
  static const char *const keys[][2] = {{"fatigue_damage_total", "damage_total"},
                                        {"fatigue_damage_period", "damage_period"}};
  for (size_t i = 0; i < 2; i++) {
    const json_t *v = json_object_get(g, keys[i][1]);
    s = sci_text(json_is_number(v) ? json_number_value(v) : NAN);
    json_object_set_new(vars, keys[i][0], json_string(s));
    g_free(s);
  }
  const json_t *eq = json_object_get(g, "equivalent_range_MPa");
  if (json_is_number(eq))
    json_object_set_new(vars, "fatigue_equivalent_range_MPa", json_real(json_number_value(eq)));
  const char *basis = json_str(fo, "traffic_basis");
  if (basis) json_object_set_new(vars, "fatigue_basis", json_string(basis));
}

/* A grey italic note under a table. */
static void note(lay_t *L, const char *label, const char *text) {
  char *el = esc(label), *et = esc(text);
  char *s = g_strdup_printf("<span foreground=\"#666666\">%s: %s</span>", el, et);
  paragraph(L, s, BODY_PT, true, 0);
  g_free(el);
  g_free(et);
  g_free(s);
}

/* Every fatigue detail: name, curve and its source, equivalent range, damage in the
 * period and so far, remaining life; the governing detail's stress path and the
 * traffic the damage rate is taken at as notes; one line when there are none. */
static void table_fatigue(lay_t *L) {
  const json_t *fo = json_object_get(L->vars, "fatigue"), *jd = json_object_get(fo, "details");
  size_t n = json_array_size(jd);
  if (n == 0) {
    char *e = esc(L->t->label[SW_LABEL_ft_none]);
    char *s = g_strdup_printf("<span foreground=\"#666666\">%s</span>", e);
    paragraph(L, s, BODY_PT, true, 0);
    g_free(e);
    g_free(s);
    return;
  }
  static const column_t col[] = {{0.16, false}, {0.33, false}, {0.13, true},
                                 {0.12, true},  {0.12, true},  {0.14, true}};
  char *head[6] = {lab(L, SW_LABEL_ft_detail),       lab(L, SW_LABEL_ft_curve),
                   lab(L, SW_LABEL_ft_equivalent),   lab(L, SW_LABEL_ft_damage_period),
                   lab(L, SW_LABEL_ft_damage_total), lab(L, SW_LABEL_ft_life)};
  char **rows = calloc(6 * n, sizeof *rows);
  if (!rows) {
    L->st = sw_fail(L->ctx, SW_ENOMEM, "out of memory");
    for (size_t j = 0; j < 6; j++)
      g_free(head[j]);
    return;
  }
  const json_t *g = fatigue_governing(L->vars);
  size_t k;
  const json_t *d;
  json_array_foreach(jd, k, d) {
    char **r = rows + 6 * k;
    const char *src = json_str(d, "curve_source");
    r[0] = g_markup_printf_escaped(d == g ? "<b>%s</b>\n<span size=\"smaller\">%s</span>" : "%s%s",
                                   json_str(d, "name") ? json_str(d, "name") : "—",
                                   d == g ? L->t->label[SW_LABEL_ft_governing] : "");
    r[1] = g_markup_printf_escaped("%s\n<span size=\"smaller\" foreground=\"#555555\">%s</span>",
                                   json_str(d, "curve") ? json_str(d, "curve") : "—",
                                   src ? sw_tr(L->tr, src) : "—");
    const json_t *eq = json_object_get(d, "equivalent_range_MPa"), *dp = json_object_get(d, "damage_period"),
                 *dt = json_object_get(d, "damage_total");
    char *t[3] = {sci_text(json_is_number(eq) ? json_number_value(eq) : NAN),
                  sci_text(json_is_number(dp) ? json_number_value(dp) : NAN),
                  sci_text(json_is_number(dt) ? json_number_value(dt) : NAN)};
    for (size_t j = 0; j < 3; j++) {
      r[2 + j] = esc(t[j]);
      g_free(t[j]);
    }
    char *life = life_text(d);
    r[5] = esc(life);
    g_free(life);
  }
  table(L, col, 6, head, rows, n);
  free(rows);
  if (g && json_str(g, "path")) {
    char path[512];
    sw_fatigue_path_translate(json_str(g, "path"), L->tr, path, sizeof path);
    note(L, L->t->label[SW_LABEL_ft_path], path);
  }
  if (json_str(fo, "traffic_basis")) note(L, L->t->label[SW_LABEL_ft_basis], json_str(fo, "traffic_basis"));
}

/* ---- loads (issue 21) ---- */

static double jnum_or(const json_t *o, const char *key, double dflt) {
  const json_t *v = json_object_get(o, key);
  return json_is_number(v) ? json_number_value(v) : dflt;
}

/* "61.3 ± 0.4" of o[key] and o[ukey] with the decimals, "—" when not a number. */
static char *value_u(const json_t *o, const char *key, const char *ukey, int decimals) {
  double v = jnum_or(o, key, NAN), u = jnum_or(o, ukey, NAN);
  if (!isfinite(v)) return g_strdup("—");
  if (!isfinite(u)) return g_strdup_printf("%.*f", decimals, v);
  return g_strdup_printf("%.*f ± %.*f", decimals, v, decimals, u);
}

/* Where a flag is: "PASSAGE (vehicle 2, bogie 1, axle 3)", the axle only for an axle's. */
static char *place_text(const sw_template_t *t, const json_t *f) {
  long long axle = json_integer_value(json_object_get(f, "axle"));
  char ax[96] = "";
  if (axle > 0) snprintf(ax, sizeof ax, ", %s %lld", t->label[SW_LABEL_ld_at_axle], axle);
  return g_strdup_printf(
      "%s (%s %lld, %s %lld%s)", json_str(f, "passage") ? json_str(f, "passage") : "—",
      t->label[SW_LABEL_ld_at_vehicle], (long long)json_integer_value(json_object_get(f, "vehicle")),
      t->label[SW_LABEL_ld_at_bogie], (long long)json_integer_value(json_object_get(f, "bogie")), ax);
}

/* The imbalance within the bogies in the template's words: not observable, none over
 * the level, or the axles over it. */
static char *imbalance_text(const sw_template_t *t, const json_t *lo) {
  const json_t *im = json_object_get(lo, "imbalance");
  if (!json_is_true(json_object_get(im, "observable"))) return g_strdup(t->label[SW_LABEL_ld_not_observable]);
  const json_t *axles = json_object_get(im, "axles");
  if (!json_array_size(axles)) return g_strdup(t->label[SW_LABEL_ld_no_imbalance]);
  GString *g = g_string_new(NULL);
  g_string_append_printf(g, "%lld", (long long)json_integer_value(json_object_get(im, "count")));
  size_t k;
  const json_t *a;
  json_array_foreach(axles, k, a) {
    char *where = place_text(t, a);
    g_string_append_printf(g, "%s%s +%.0f %%", k ? "; " : ": ", where, jnum_or(a, "excess_pct", NAN));
    g_free(where);
  }
  return g_string_free(g, FALSE);
}

/* A train's name for the reader: the unknown trains' id in words. */
static const char *train_word(const sw_tr_t *tr, const char *train) {
  return strcmp(train, SW_TRAIN_UNKNOWN) == 0 ? sw_trc(tr, "train", "unknown") : train;
}

/* The loads placeholders (templates/README.md): absent without a weighed passage. */
static void loads_vars(json_t *vars, const sw_template_t *t, const sw_tr_t *tr) {
  const json_t *lo = json_object_get(vars, "loads");
  if (!json_is_object(lo) || json_integer_value(json_object_get(lo, "weighed")) == 0) return;
  GString *g = g_string_new(NULL);
  size_t k;
  const json_t *ty;
  json_array_foreach(json_object_get(lo, "types"), k, ty) {
    if (!json_integer_value(json_object_get(ty, "weighed"))) continue;
    const char *train = json_str(ty, "train") ? json_str(ty, "train") : "";
    train = train_word(tr, train);
    g_string_append_printf(g, "%s%s %.1f t (%lld)", g->len ? ", " : "", train,
                           jnum_or(ty, "mean_mass_t", NAN),
                           (long long)json_integer_value(json_object_get(ty, "weighed")));
  }
  json_object_set_new(vars, "loads_types", json_string(g->str));
  g_string_free(g, TRUE);
  const json_t *v0 = json_array_get(json_object_get(lo, "heaviest_vehicles"), 0);
  const json_t *a0 = json_array_get(json_object_get(lo, "heaviest_axles"), 0);
  if (isfinite(jnum_or(v0, "mass_t", NAN)))
    json_object_set_new(vars, "loads_heaviest_vehicle_t", json_real(jnum_or(v0, "mass_t", NAN)));
  if (isfinite(jnum_or(a0, "load_kN", NAN)))
    json_object_set_new(vars, "loads_heaviest_axle_kN", json_real(jnum_or(a0, "load_kN", NAN)));
  char *im = imbalance_text(t, lo);
  json_object_set_new(vars, "loads_imbalance", json_string(im));
  g_free(im);
}

/* A bold line that stays with the table under it. */
static void sub_caption(lay_t *L, sw_template_label_t l) {
  ensure(L, 4 * TABLE_PT + 4 * CELL_PAD + 2 * BODY_PT + 8);
  char *e = lab(L, l), *s = g_strdup_printf("<b>%s</b>", e);
  paragraph(L, s, BODY_PT, false, 0);
  g_free(e);
  g_free(s);
}

/* Per train type: passages, weighed (trusted), mean ± sd and range of the train mass. */
static void loads_types_table(lay_t *L, const json_t *lo) {
  static const column_t col[] = {{0.22, false}, {0.13, true}, {0.2, true}, {0.25, true}, {0.2, true}};
  char *head[5] = {lab(L, SW_LABEL_ld_train), lab(L, SW_LABEL_ld_passages), lab(L, SW_LABEL_ld_weighed),
                   lab(L, SW_LABEL_ld_mean), lab(L, SW_LABEL_ld_range)};
  const json_t *types = json_object_get(lo, "types");
  size_t n = json_array_size(types);
  char **rows = calloc(5 * (n ? n : 1), sizeof *rows);
  if (!rows) {
    L->st = sw_fail(L->ctx, SW_ENOMEM, "out of memory");
    for (size_t j = 0; j < 5; j++)
      g_free(head[j]);
    return;
  }
  size_t k;
  const json_t *t;
  json_array_foreach(types, k, t) {
    char **r = rows + 5 * k;
    r[0] = esc(train_word(L->tr, json_str(t, "train") ? json_str(t, "train") : ""));
    r[1] = g_strdup_printf("%lld", (long long)json_integer_value(json_object_get(t, "passages")));
    r[2] = g_strdup_printf("%lld (%lld)", (long long)json_integer_value(json_object_get(t, "weighed")),
                           (long long)json_integer_value(json_object_get(t, "trusted")));
    r[3] = value_u(t, "mean_mass_t", "sd_mass_t", 1);
    double lo_t = jnum_or(t, "min_mass_t", NAN), hi_t = jnum_or(t, "max_mass_t", NAN);
    r[4] = isfinite(lo_t) ? g_strdup_printf("%.1f … %.1f", lo_t, hi_t) : g_strdup("—");
  }
  table(L, col, 5, head, rows, n);
  free(rows);
}

/* The heaviest vehicles (axles false) or axles: train, passage, where, mass or load
 * ± u, the over-the-limit mark ("—" without a limit). */
static void loads_heaviest_table(lay_t *L, const json_t *lo, bool axles) {
  static const column_t cv[] = {{0.14, false}, {0.40, false}, {0.1, true}, {0.18, true}, {0.18, false}};
  static const column_t ca[] = {{0.14, false}, {0.32, false}, {0.1, true},
                                {0.08, true},  {0.18, true},  {0.18, false}};
  size_t nc = axles ? 6 : 5;
  const json_t *list = json_object_get(lo, axles ? "heaviest_axles" : "heaviest_vehicles");
  size_t n = json_array_size(list);
  if (!n) return;
  bool limit = json_is_number(json_object_get(lo, axles ? "axle_limit_kN" : "vehicle_limit_t"));
  sub_caption(L, axles ? SW_LABEL_ld_heaviest_axles : SW_LABEL_ld_heaviest_vehicles);
  char *head[6] = {lab(L, SW_LABEL_ld_train),
                   lab(L, SW_LABEL_ld_passage),
                   lab(L, SW_LABEL_ld_vehicle),
                   lab(L, axles ? SW_LABEL_ld_axle : SW_LABEL_ld_mass),
                   lab(L, axles ? SW_LABEL_ld_load : SW_LABEL_ld_over),
                   axles ? lab(L, SW_LABEL_ld_over) : NULL};
  char **rows = calloc(nc * n, sizeof *rows);
  if (!rows) {
    L->st = sw_fail(L->ctx, SW_ENOMEM, "out of memory");
    for (size_t j = 0; j < nc; j++)
      g_free(head[j]);
    return;
  }
  char *mark = lab(L, SW_LABEL_ld_over_mark);
  size_t k;
  const json_t *e;
  json_array_foreach(list, k, e) {
    char **r = rows + nc * k;
    r[0] = esc(json_str(e, "train"));
    r[1] = esc(json_str(e, "passage"));
    r[2] = g_strdup_printf("%lld", (long long)json_integer_value(json_object_get(e, "vehicle")));
    size_t j = 3;
    if (axles) r[j++] = g_strdup_printf("%lld", (long long)json_integer_value(json_object_get(e, "axle")));
    r[j++] = axles ? value_u(e, "load_kN", "load_u_kN", 1) : value_u(e, "mass_t", "mass_u_t", 2);
    r[j] = !limit ? g_strdup("—")
           : json_is_true(json_object_get(e, "over_limit"))
               ? g_strdup_printf("<b><span foreground=\"#b34700\">%s</span></b>", mark)
               : g_strdup("");
  }
  g_free(mark);
  table(L, axles ? ca : cv, nc, head, rows, n);
  free(rows);
}

/* The counts over the limits, the heavy bogies and the imbalance within a bogie. */
static void loads_notes(lay_t *L, const json_t *lo) {
  const sw_template_t *t = L->t;
  static const char *const keys[2][3] = {{"vehicle_limit_t", "vehicles_over_limit", "vehicles_weighed"},
                                         {"axle_limit_kN", "axles_over_limit", "axles_weighed"}};
  for (int i = 0; i < 2; i++) {
    double lim = jnum_or(lo, keys[i][0], NAN);
    char *s = isfinite(lim) ? g_strdup_printf("%lld / %lld (> %g %s)",
                                              (long long)json_integer_value(json_object_get(lo, keys[i][1])),
                                              (long long)json_integer_value(json_object_get(lo, keys[i][2])),
                                              lim, i ? "kN" : "t")
                            : g_strdup(t->label[SW_LABEL_ld_no_limit]);
    note(L, t->label[i ? SW_LABEL_ld_axles_over : SW_LABEL_ld_vehicles_over], s);
    g_free(s);
  }
  const json_t *hb = json_object_get(lo, "heavy_bogies");
  long long nh = json_integer_value(json_object_get(hb, "count"));
  GString *g = g_string_new(NULL);
  if (!nh)
    g_string_append(g, t->label[SW_LABEL_ld_none_flagged]);
  else
    g_string_append_printf(g, "%lld (> %g %%)", nh, jnum_or(lo, "heavy_bogie_pct", NAN));
  size_t k;
  const json_t *f;
  json_array_foreach(json_object_get(hb, "flags"), k, f) {
    char *where = place_text(t, f);
    g_string_append_printf(g, "%s%s +%.0f %%", k ? "; " : ": ", where, jnum_or(f, "excess_pct", NAN));
    g_free(where);
  }
  if ((size_t)nh > json_array_size(json_object_get(hb, "flags"))) g_string_append(g, "; …");
  note(L, t->label[SW_LABEL_ld_heavy_bogies], g->str);
  g_string_free(g, TRUE);
  char *im = imbalance_text(t, lo);
  note(L, t->label[SW_LABEL_ld_imbalance], im);
  g_free(im);
}

/* The period's loads: per train type, the heaviest vehicles and axles, the notes; one
 * line when nothing was weighed. */
static void table_loads(lay_t *L) {
  const json_t *lo = json_object_get(L->vars, "loads");
  if (!json_is_object(lo) || json_integer_value(json_object_get(lo, "weighed")) == 0) {
    char *e = esc(L->t->label[SW_LABEL_ld_none]);
    char *s = g_strdup_printf("<span foreground=\"#666666\">%s</span>", e);
    paragraph(L, s, BODY_PT, true, 0);
    g_free(e);
    g_free(s);
    return;
  }
  loads_types_table(L, lo);
  if (L->st == SW_OK) loads_heaviest_table(L, lo, false);
  if (L->st == SW_OK) loads_heaviest_table(L, lo, true);
  if (L->st == SW_OK) loads_notes(L, lo);
}

/* ---- the gauges' health (issue 24) ---- */

/* The health placeholders: {health_attention}, the ids of the gauges needing attention
 * ("S05, S09"), or the hl_none_needed label. */
static void health_vars(json_t *vars, const sw_template_t *t) {
  const json_t *h = json_object_get(vars, "health");
  if (!json_is_object(h)) return;
  GString *g = g_string_new(NULL);
  size_t k;
  const json_t *id;
  json_array_foreach(json_object_get(h, "attention"), k, id)
      g_string_append_printf(g, "%s%s", k ? ", " : "", json_string_value(id) ? json_string_value(id) : "");
  json_object_set_new(vars, "health_attention",
                      json_string(g->len ? g->str : t->label[SW_LABEL_hl_none_needed]));
  g_string_free(g, TRUE);
}

/* v with the decimals, a value that rounds to zero without a sign ("0.0", not "-0.0"). */
static char *fixed_text(double v, int decimals, bool plus) {
  if (fabs(v) < 0.5 * pow(10, -decimals)) v = 0;
  return g_strdup_printf(plus && v != 0 ? "%+.*f" : "%.*f", decimals, v);
}

/* "12.3" of o[key] with the decimals, "—" when not a number. */
static char *num_text(const json_t *o, const char *key, int decimals) {
  double v = jnum_or(o, key, NAN);
  return isfinite(v) ? fixed_text(v, decimals, false) : g_strdup("—");
}

/* The change of o[key] from o[base] in percent, signed, "—" when either is missing. */
static char *change_text(const json_t *o, const char *key, const char *base) {
  double v = jnum_or(o, key, NAN), b = jnum_or(o, base, NAN);
  if (!isfinite(v) || !isfinite(b) || b == 0) return g_strdup("—");
  return fixed_text(100 * (v / b - 1), 1, true);
}

/* A gauge's unusable passages by kind ("flat 3, dropout 1"), "" when none. */
static char *unusable_text(const json_t *g) {
  GString *s = g_string_new(NULL);
  const char *k;
  const json_t *v;
  json_object_foreach((json_t *)json_object_get(g, "unusable"), k, v)
      g_string_append_printf(s, "%s%s %lld", s->len ? ", " : "", k, (long long)json_integer_value(v));
  char *e = esc(s->str);
  g_string_free(s, TRUE);
  return e;
}

/* One row of the health table; a gauge needing attention in bold vermillion. */
static void health_row(lay_t *L, const json_t *g, char **r) {
  bool att = json_is_true(json_object_get(g, "attention"));
  double share = jnum_or(g, "usable_share", NAN);
  double nz = jnum_or(g, "noise_ue", NAN), nb = jnum_or(g, "noise_baseline_ue", NAN);
  char *id = esc(json_str(g, "id"));
  r[0] = att ? g_strdup_printf("<b><span foreground=\"#b34700\">%s</span></b>", id) : g_strdup(id);
  g_free(id);
  r[1] = isfinite(share) ? g_strdup_printf("%.0f", 100 * share) : g_strdup("—");
  r[2] = unusable_text(g);
  r[3] = num_text(g, "offset_ue", 1);
  r[4] = num_text(g, "offset_drift_rel_ue_per_month", 1);
  r[5] = isfinite(nz) && isfinite(nb) && nb > 0 ? g_strdup_printf("%.2f  × %.1f", nz, nz / nb)
                                                : num_text(g, "noise_ue", 2);
  r[6] = change_text(g, "sensitivity_model", "sensitivity_model_baseline");
  r[7] = change_text(g, "sensitivity_neighbours", "sensitivity_neighbours_baseline");
  char *mark = lab(L, SW_LABEL_hl_attention_mark);
  r[8] = att ? g_strdup_printf("<b><span foreground=\"#b34700\">%s</span></b>", mark) : g_strdup("");
  g_free(mark);
}

/* Every gauge of the span: usable share and why not, zero level and its walk apart from
 * the others, noise and its ratio to the baseline's, the sensitivities' changes, the
 * attention mark; under it each gauge needing attention with its reasons. */
static void table_health(lay_t *L) {
  const json_t *gs = json_object_get(L->vars, "sensors");
  size_t n = json_array_size(gs);
  if (!json_is_array(gs) || !n) {
    char *e = esc(L->t->label[SW_LABEL_hl_not_assessed]);
    char *s = g_strdup_printf("<span foreground=\"#666666\">%s</span>", e);
    paragraph(L, s, BODY_PT, true, 0);
    g_free(e);
    g_free(s);
    return;
  }
  static const column_t col[] = {{0.08, false}, {0.08, true}, {0.13, false}, {0.08, true}, {0.11, true},
                                 {0.14, true},  {0.12, true}, {0.14, true},  {0.12, false}};
  char *head[9] = {
      lab(L, SW_LABEL_hl_gauge),      lab(L, SW_LABEL_hl_usable),          lab(L, SW_LABEL_hl_unusable),
      lab(L, SW_LABEL_hl_offset),     lab(L, SW_LABEL_hl_drift),           lab(L, SW_LABEL_hl_noise),
      lab(L, SW_LABEL_hl_sens_model), lab(L, SW_LABEL_hl_sens_neighbours), lab(L, SW_LABEL_hl_attention)};
  char **rows = calloc(9 * n, sizeof *rows);
  if (!rows) {
    L->st = sw_fail(L->ctx, SW_ENOMEM, "out of memory");
    for (size_t j = 0; j < 9; j++)
      g_free(head[j]);
    return;
  }
  size_t k;
  const json_t *g;
  json_array_foreach(gs, k, g) health_row(L, g, rows + 9 * k);
  table(L, col, 9, head, rows, n);
  free(rows);
  json_array_foreach(gs, k, g) {
    if (L->st != SW_OK) break;
    if (!json_is_true(json_object_get(g, "attention"))) continue;
    char *what = g_strdup_printf("%s %s", L->t->label[SW_LABEL_hl_reasons], json_str(g, "id"));
    note(L, what, json_str(g, "attention_why") ? json_str(g, "attention_why") : "");
    g_free(what);
  }
}

/* ---- figures ---- */

/* the figures' names in words, for the note of a missing one (the template names them
 * by these identifiers; README's list) */
static const char *const figure_words[] = {
    SW_NC_("figure", "strain-history"),  SW_NC_("figure", "spectrum"),    SW_NC_("figure", "deflection"),
    SW_NC_("figure", "strain-envelope"), SW_NC_("figure", "degradation"), SW_NC_("figure", "strain-modes"),
    SW_NC_("figure", "calibration"),     SW_NC_("figure", "trends"),      SW_NC_("figure", "girder"),
    SW_NC_("figure", "temperature"),     SW_NC_("figure", "fatigue"),     SW_NC_("figure", "loads"),
    SW_NC_("figure", "influence-lines")};

static void missing_figure(lay_t *L, const char *name) {
  (void)figure_words;
  char *m = esc(L->t->label[SW_LABEL_figure_missing]), *n = esc(sw_trc(L->tr, "figure", name));
  char *s = g_strdup_printf("<span foreground=\"#666666\">%s%s</span>", m, n);
  paragraph(L, s, BODY_PT, true, 0);
  g_free(m);
  g_free(n);
  g_free(s);
}

static void draw_image(lay_t *L, const sw_report_figure_t *f, double x, double y, double w, double h) {
  cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)f->w_px, (int)f->h_px);
  unsigned char *dst = cairo_image_surface_get_data(img);
  int ds = cairo_image_surface_get_stride(img);
  if (!dst) {
    cairo_surface_destroy(img);
    return;
  }
  cairo_surface_flush(img);
  for (size_t r = 0; r < f->h_px; r++)
    memcpy(dst + r * (size_t)ds, f->argb + r * f->stride, 4 * f->w_px);
  cairo_surface_mark_dirty(img);
  double k = fmin(w / (double)f->w_px, h / (double)f->h_px);
  double dw = k * (double)f->w_px, dh = k * (double)f->h_px;
  cairo_save(L->cr);
  cairo_translate(L->cr, x + (w - dw) / 2, y + (h - dh) / 2);
  cairo_scale(L->cr, k, k);
  cairo_set_source_surface(L->cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(L->cr), CAIRO_FILTER_GOOD);
  cairo_paint(L->cr);
  cairo_restore(L->cr);
  cairo_surface_destroy(img);
}

static void do_figure(lay_t *L, const sw_template_item_t *it) {
  char *cap = it->text ? expand(L, it->text, it->line, true) : NULL;
  if (it->text && !cap) return;
  size_t found = 0;
  for (size_t i = 0; i < L->n_figs && L->st == SW_OK; i++) {
    const sw_report_figure_t *f = &L->figs[i];
    if (strcmp(f->name, it->name) != 0) continue;
    found++;
    double h = it->height * CONTENT_H;
    /* an image is no taller than the text width gives it: no gap above and below */
    if (!f->chart) h = fmin(h, CONTENT_W * (double)f->h_px / (double)f->w_px);
    PangoLayout *cl = cap ? text_layout(L, cap, SMALL_PT + 0.5, false, false, CONTENT_W) : NULL;
    double ch = cl ? layout_h(cl) + 3 : 0;
    ensure(L, h + ch);
    if (L->sink != SINK_MEASURE) {
      if (f->chart) {
        sw_ctx_t c;
        sw_ctx_init(&c);
        cairo_save(L->cr);
        cairo_translate(L->cr, MARGIN_X, L->y);
        cairo_scale(L->cr, CHART_SCALE, CHART_SCALE);
        sw_status_t cs = sw_chart_draw(&c, f->chart, L->cr, 0, 0, CONTENT_W / CHART_SCALE, h / CHART_SCALE);
        cairo_restore(L->cr);
        if (cs != SW_OK)
          L->st = sw_fail(L->ctx, c.status == SW_EDATA ? SW_ECONFIG : c.status,
                          "%s:%zu: figure %s: %s (a larger height= may help)", L->t->path, it->line, it->name,
                          c.msg);
      } else if (f->argb) {
        draw_image(L, f, MARGIN_X, L->y, CONTENT_W, h);
      }
    }
    L->y += h + 3;
    if (cl) {
      show(L, cl, MARGIN_X, L->y, 0.25, 0.25, 0.25);
      L->y += ch;
      g_object_unref(cl);
    }
    L->y += GAP;
  }
  if (!found) missing_figure(L, it->name);
  free(cap);
}

static void do_logo(lay_t *L, const sw_template_item_t *it) {
  cairo_surface_t *img = cairo_image_surface_create_from_png(it->name);
  if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
    L->st = sw_fail(L->ctx, SW_ECONFIG, "%s:%zu: logo %s: cannot read it as PNG: %s", L->t->path, it->line,
                    it->name, cairo_status_to_string(cairo_surface_status(img)));
    cairo_surface_destroy(img);
    return;
  }
  double h = it->height * PT_PER_MM;
  double iw = cairo_image_surface_get_width(img), ih = cairo_image_surface_get_height(img);
  double k = h / ih;
  if (k * iw > CONTENT_W) k = CONTENT_W / iw;
  ensure(L, k * ih);
  if (L->sink != SINK_MEASURE) {
    cairo_save(L->cr);
    cairo_translate(L->cr, MARGIN_X, L->y);
    cairo_scale(L->cr, k, k);
    cairo_set_source_surface(L->cr, img, 0, 0);
    cairo_paint(L->cr);
    cairo_restore(L->cr);
  }
  L->y += k * ih + GAP;
  cairo_surface_destroy(img);
}

/* One pass of the whole layout onto L's sink. */
static void run(lay_t *L) {
  memset(L->outline, 0, sizeof L->outline);
  L->page = 0;
  page_begin(L);
  for (size_t i = 0; i < L->t->n_items && L->st == SW_OK; i++) {
    const sw_template_item_t *it = &L->t->item[i];
    switch (it->op) {
    case SW_TEMPLATE_HEADING: do_heading(L, it, i + 1 < L->t->n_items ? &L->t->item[i + 1] : NULL); break;
    case SW_TEMPLATE_TEXT: do_text(L, it); break;
    case SW_TEMPLATE_CONDITION: do_condition(L); break;
    case SW_TEMPLATE_TABLE:
      if (strcmp(it->name, "code_checks") == 0)
        table_code_checks(L);
      else if (strcmp(it->name, "findings") == 0)
        table_findings(L);
      else if (strcmp(it->name, "temperature") == 0)
        table_temperature(L);
      else if (strcmp(it->name, "fatigue") == 0)
        table_fatigue(L);
      else if (strcmp(it->name, "loads") == 0)
        table_loads(L);
      else if (strcmp(it->name, "health") == 0)
        table_health(L);
      else if (strcmp(it->name, "fault_evidence") == 0)
        table_fault_evidence(L);
      else
        table_passages(L);
      break;
    case SW_TEMPLATE_FIGURE: do_figure(L, it); break;
    case SW_TEMPLATE_LOGO: do_logo(L, it); break;
    case SW_TEMPLATE_PAGEBREAK:
      if (L->y > CONTENT_TOP + 0.5) {
        page_end(L);
        page_begin(L);
      }
      break;
    case SW_TEMPLATE_SPACE: L->y += it->height; break;
    }
  }
  page_end(L);
}

static sw_status_t pdf_pass(lay_t *L, const char *path) {
  char date[32];
  bool dated;
  sw_status_t st = sw_source_date_utc(L->ctx, date, sizeof date, &dated);
  if (st) return st;
  sw_file_tmp_t f;
  st = sw_file_tmp_open(L->ctx, path, &f);
  if (st) return st;
  L->surface = cairo_pdf_surface_create_for_stream(sw_cairo_write_tmp, &f, PAGE_W, PAGE_H);
  if (dated) {
    cairo_pdf_surface_set_metadata(L->surface, CAIRO_PDF_METADATA_CREATE_DATE, date);
    cairo_pdf_surface_set_metadata(L->surface, CAIRO_PDF_METADATA_MOD_DATE, date);
  }
  char creator[64];
  snprintf(creator, sizeof creator, "strainwatch %s", sw_version());
  cairo_pdf_surface_set_metadata(L->surface, CAIRO_PDF_METADATA_CREATOR, creator);
  static const cairo_pdf_metadata_t meta[SW_TEMPLATE_META_COUNT] = {
      CAIRO_PDF_METADATA_TITLE, CAIRO_PDF_METADATA_SUBJECT, CAIRO_PDF_METADATA_KEYWORDS,
      CAIRO_PDF_METADATA_AUTHOR};
  for (size_t m = 0; m < SW_TEMPLATE_META_COUNT && L->st == SW_OK; m++) {
    if (!L->t->meta[m]) continue;
    char *s = expand(L, L->t->meta[m], L->t->meta_line[m], false);
    if (s) cairo_pdf_surface_set_metadata(L->surface, meta[m], s);
    free(s);
  }
  L->cr = cairo_create(L->surface);
  L->sink = SINK_PDF;
  if (L->st == SW_OK) run(L);
  cairo_destroy(L->cr);
  L->cr = NULL;
  cairo_surface_finish(L->surface);
  cairo_status_t cs = cairo_surface_status(L->surface);
  cairo_surface_destroy(L->surface);
  L->surface = NULL;
  if (L->st != SW_OK) {
    sw_file_tmp_abort(&f);
    return L->st;
  }
  if (cs != CAIRO_STATUS_SUCCESS) return sw_cairo_write_failed(L->ctx, &f, "PDF", cs);
  return sw_file_tmp_commit(L->ctx, &f);
}

sw_status_t sw_report_layout(sw_ctx_t *ctx, const sw_template_t *t, const json_t *vars,
                             const sw_report_figure_t *figs, size_t n_figs, const sw_report_layout_opts_t *o,
                             size_t *n_pages) {
  if (o->png_dir && !(o->png_dpi >= 30 && o->png_dpi <= 600))
    return sw_fail(ctx, SW_EUSAGE, "page PNG resolution %g dpi: expected 30 to 600", o->png_dpi);
  for (size_t i = 0; i < n_figs; i++)
    if (!figs[i].chart &&
        (!figs[i].argb || figs[i].w_px < 1 || figs[i].h_px < 1 || figs[i].stride < 4 * figs[i].w_px))
      return sw_fail(ctx, SW_ESOFTWARE, "figure %s: neither a chart nor an image", figs[i].name);
  lay_t L = {.ctx = ctx,
             .t = t,
             .tr = o->tr,
             .figs = figs,
             .n_figs = n_figs,
             .dpi = o->png_dpi,
             .png_dir = o->png_dir};
  L.vars = json_copy((json_t *)vars);
  if (!L.vars) return sw_fail(ctx, SW_ENOMEM, "out of memory");
  fatigue_vars(L.vars, t);
  loads_vars(L.vars, t, o->tr);
  health_vars(L.vars, t);
  /* one font map and context for every pass: the same metrics, so the same page breaks */
  L.fm = pango_cairo_font_map_new();
  L.pc = sw_plot_text_context(L.fm, 72, CAIRO_ANTIALIAS_DEFAULT, false);
  pango_context_set_language(L.pc, pango_language_from_string(t->lang));

  /* pass 1: count the pages */
  L.sink = SINK_MEASURE;
  L.pages = 0;
  run(&L);
  L.pages = L.page;
  sw_status_t st = L.st;
  if (st == SW_OK && o->pdf_path) st = pdf_pass(&L, o->pdf_path);
  if (st == SW_OK && o->png_dir) {
    L.sink = SINK_PNG;
    run(&L);
    st = L.st;
    if (L.cr) cairo_destroy(L.cr);
    if (L.surface) cairo_surface_destroy(L.surface);
  }
  if (n_pages) *n_pages = L.pages;
  g_object_unref(L.pc);
  g_object_unref(L.fm);
  json_decref(L.vars);
  return st;
}
