/* Overviews: every span's latest assessment, as index.json and a one-table
 * index.pdf (a traffic light per span), for one bridge (OUT/<bridge>/, next to the
 * span folders) or a whole line (OUT/, a row per span of every bridge). */
#include <cairo-pdf.h>
#include <jansson.h>
#include <math.h>
#include <pango/pangocairo.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sw_report.h"

#define IDX_PAGE_W 595.276 /* A4, pt */
#define IDX_PAGE_H 841.89
#define IDX_MARGIN 56.7 /* 20 mm */
#define IDX_ROW_H 22.0
/* findings not classed a degradation and gauges needing attention listed under the
 * table (issue 24), at most */
#define IDX_MAX_ITEM_NOTES 24

static void idx_text(cairo_t *cr, PangoLayout *l, double x, double y, double w, const char *font,
                     const char *s, bool right) {
  PangoFontDescription *fd = pango_font_description_from_string(font);
  pango_layout_set_font_description(l, fd);
  pango_font_description_free(fd);
  pango_layout_set_width(l, (int)(w * PANGO_SCALE));
  pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
  pango_layout_set_height(l, -1); /* one line */
  pango_layout_set_alignment(l, right ? PANGO_ALIGN_RIGHT : PANGO_ALIGN_LEFT);
  pango_layout_set_text(l, s, -1);
  cairo_move_to(cr, x, y);
  pango_cairo_show_layout(cr, l);
}

static void condition_rgb(const char *c, double rgb[3]) {
  /* Okabe–Ito: bluish green, orange, vermillion */
  if (strcmp(c, "alert") == 0)
    sw_palette_okabe_ito(6, rgb);
  else if (strcmp(c, "watch") == 0)
    sw_palette_okabe_ito(1, rgb);
  else
    sw_palette_okabe_ito(3, rgb);
}

static json_t *num_or_null(double v) { return isfinite(v) ? json_real(v) : json_null(); }

static sw_status_t rows_push(sw_ctx_t *ctx, sw_index_rows_t *rows, sw_index_row_t **out) {
  if (rows->n == rows->cap) {
    size_t cap = rows->cap ? 2 * rows->cap : 16;
    sw_index_row_t *nr = sw_realloc(ctx, rows->row, cap, sizeof *nr);
    if (!nr) return SW_ENOMEM;
    rows->row = nr;
    rows->cap = cap;
  }
  *out = &rows->row[rows->n++];
  memset(*out, 0, sizeof **out);
  return SW_OK;
}

sw_status_t sw_index_rows_add_empty(sw_ctx_t *ctx, sw_index_rows_t *rows, const char *bridge, unsigned span) {
  sw_index_row_t *r;
  sw_status_t st = rows_push(ctx, rows, &r);
  if (st) return st;
  snprintf(r->bridge, sizeof r->bridge, "%s", bridge);
  r->span = span;
  return SW_OK;
}

sw_status_t sw_index_rows_add_archive(sw_ctx_t *ctx, sw_index_rows_t *rows, sw_archive_t *a,
                                      const char *bridge) {
  char **per = NULL, **res = NULL, **base = NULL;
  unsigned *spans = NULL;
  size_t n = 0;
  sw_status_t st = sw_archive_latest_assessments(ctx, a, bridge, &spans, &per, &base, &res, &n);
  for (size_t i = 0; st == SW_OK && i < n; i++) {
    sw_index_row_t *r;
    st = rows_push(ctx, rows, &r);
    if (st) break;
    snprintf(r->bridge, sizeof r->bridge, "%s", bridge);
    r->span = spans[i];
    snprintf(r->period, sizeof r->period, "%s", per[i]);
    snprintf(r->baseline, sizeof r->baseline, "%s", base[i]);
    r->json = res[i];
    res[i] = NULL;
  }
  free(spans);
  sw_archive_free_strings(per, n);
  sw_archive_free_strings(base, n);
  sw_archive_free_strings(res, n);
  return st;
}

sw_status_t sw_index_rows_take(sw_ctx_t *ctx, sw_index_rows_t *dst, sw_index_rows_t *src) {
  for (size_t i = 0; i < src->n; i++) {
    sw_index_row_t *r;
    sw_status_t st = rows_push(ctx, dst, &r);
    if (st) return st;
    *r = src->row[i];
    src->row[i].json = NULL; /* moved */
  }
  sw_index_rows_free(src);
  return SW_OK;
}

void sw_index_rows_free(sw_index_rows_t *rows) {
  for (size_t i = 0; i < rows->n; i++)
    free(rows->row[i].json);
  free(rows->row);
  memset(rows, 0, sizeof *rows);
}

/* The table's columns: the bridge's own overview, and the line's with a bridge column.
 * "f1 ref" is f1 at the reference temperature, "T" the period's median girder
 * temperature (issue 17), "Life" the governing fatigue detail's remaining life (issue
 * 20; notes under the table say so); the line's findings header without its (α), for room. */
#define IDX_COLS_MAX 12
typedef struct idx_cols {
  int n;
  bool bridge; /* a bridge column first */
  const char *head[IDX_COLS_MAX];
  double x[IDX_COLS_MAX], w[IDX_COLS_MAX];
  bool right[IDX_COLS_MAX];
} idx_cols_t;

static const idx_cols_t bridge_cols = {
    11,
    false,
    {SW_NC_("overview", "Span"), SW_NC_("overview", "Period"), SW_NC_("overview", "Baseline"),
     SW_NC_("overview", "Condition"), "f1 (Hz)", SW_NC_("overview", "f1 ref"), "T (°C)", "dmax (mm)",
     SW_NC_("overview", "Life (a)"), SW_NC_("overview", "Findings (α)"), SW_NC_("overview", "Gauges")},
    {0, 26, 68, 114, 166, 204, 240, 272, 324, 364, 424},
    {24, 40, 44, 50, 36, 34, 30, 50, 38, 58, 58},
    {false, false, false, false, true, true, true, true, true, false, false}};
static const idx_cols_t line_cols = {
    12,
    true,
    {SW_NC_("overview", "Bridge"), SW_NC_("overview", "Span"), SW_NC_("overview", "Period"),
     SW_NC_("overview", "Baseline"), SW_NC_("overview", "Condition"), "f1 (Hz)", SW_NC_("overview", "f1 ref"),
     "T (°C)", "dmax (mm)", SW_NC_("overview", "Life (a)"), SW_NC_("overview", "Findings"),
     SW_NC_("overview", "Gauges")},
    {0, 46, 74, 116, 160, 214, 252, 292, 326, 368, 402, 444},
    {44, 26, 40, 42, 52, 36, 38, 32, 40, 32, 40, 38},
    {false, false, false, false, false, true, true, true, true, true, false, false}};

/* The gauges needing attention of a stored assessment ("S05, S09"), "none", or "—" in
 * one stored before the gauges' health (issue 24). */
static void gauges_cell(const sw_stored_assessment_t *j, const sw_tr_t *tr, char *buf, size_t n) {
  snprintf(buf, n, "%s", !j || !j->has_health ? "—" : j->n_attention ? "" : sw_trc(tr, "overview", "none"));
  size_t len = strlen(buf);
  for (size_t k = 0; j && k < j->n_sensors && len + 2 < n; k++) {
    if (!j->sensor[k].attention) continue;
    snprintf(buf + len, n - len, "%s%s", len ? ", " : "", j->sensor[k].id);
    len = strlen(buf);
  }
}

/* The governing fatigue detail's remaining life in years: "> 1000" when capped, "—"
 * without fatigue details. */
static void life_cell(const sw_stored_assessment_t *j, char *buf, size_t n) {
  if (!j || j->fatigue_governing >= j->n_fatigue ||
      !isfinite(j->fatigue[j->fatigue_governing].remaining_life_years)) {
    snprintf(buf, n, "—");
    return;
  }
  const sw_stored_fatigue_t *f = &j->fatigue[j->fatigue_governing];
  double y = f->remaining_life_years;
  if (f->life_capped)
    snprintf(buf, n, "> %.0f", y);
  else
    snprintf(buf, n, y < 10 ? "%.1f" : "%.0f", y);
}

static sw_status_t write_json(sw_ctx_t *ctx, const sw_index_rows_t *rows,
                              const sw_stored_assessment_t *const *js, const char *line, const char *bridge,
                              const char *dir, const char *generated) {
  json_t *root = json_object(), *arr = json_array();
  json_object_set_new(root, line ? "line" : "bridge", json_string(line ? line : bridge));
  json_object_set_new(root, "generated", json_string(generated));
  for (size_t i = 0; i < rows->n; i++) {
    const sw_index_row_t *r = &rows->row[i];
    json_t *o = json_object();
    if (line) json_object_set_new(o, "bridge", json_string(r->bridge));
    json_object_set_new(o, "span", json_integer(r->span));
    if (!js[i]) {
      json_object_set_new(o, "period", json_null());
      json_object_set_new(o, "condition", json_null());
      json_object_set_new(o, "note", json_string("not assessed yet"));
      json_array_append_new(arr, o);
      continue;
    }
    json_t *fd = json_array();
    char rep[200];
    if (line)
      snprintf(rep, sizeof rep, "%s/span-%u/%s/report.pdf", r->bridge, r->span, r->period);
    else
      snprintf(rep, sizeof rep, "span-%u/%s/report.pdf", r->span, r->period);
    json_object_set_new(o, "period", json_string(r->period));
    json_object_set_new(o, "baseline", json_string(r->baseline));
    const sw_stored_assessment_t *sa = js[i];
    if (sa->has_condition) json_object_set_new(o, "condition", json_string(sw_condition_name(sa->condition)));
    if (sa->has_reasons) json_object_set_new(o, "condition_reasons", json_string(sa->reasons));
    json_object_set_new(o, "f1_hz", num_or_null(sa->f1_hz));
    json_object_set_new(o, "f1_normalised_hz", num_or_null(sa->f1_normalised_hz));
    json_object_set_new(o, "temperature_c", num_or_null(sa->temperature_c));
    json_object_set_new(o, "temperature_extrapolated", json_boolean(sa->temperature_extrapolated));
    json_object_set_new(o, "d_max_mm", num_or_null(sa->d_max_mm));
    bool g = sa->fatigue_governing < sa->n_fatigue;
    const sw_stored_fatigue_t *fg = g ? &sa->fatigue[sa->fatigue_governing] : NULL;
    json_object_set_new(o, "fatigue_governing", g ? json_string(fg->name) : json_null());
    json_object_set_new(o, "fatigue_life_years", g ? num_or_null(fg->remaining_life_years) : json_null());
    json_object_set_new(o, "fatigue_life_capped", g ? json_boolean(fg->life_capped) : json_null());
    for (size_t k = 0; k < sa->n_findings; k++) {
      const sw_stored_finding_t *d = &sa->finding[k];
      bool ci = isfinite(d->alpha_lo_pct) && isfinite(d->alpha_hi_pct);
      json_array_append_new(
          fd,
          json_pack("{s:o,s:o,s:o,s:o,s:o}", "sensor", d->has_sensor ? json_string(d->sensor) : json_null(),
                    "x_m", num_or_null(d->x_m), "alpha_pct", num_or_null(d->alpha_pct), "alpha_ci_pct",
                    ci ? json_pack("[ff]", d->alpha_lo_pct, d->alpha_hi_pct) : json_null(), "class",
                    d->has_class ? json_string(sw_finding_class_name(d->cls)) : json_null()));
    }
    json_object_set_new(o, "findings", fd);
    json_t *ga = json_array(); /* the gauges needing attention (issue 24; null: not assessed then) */
    for (size_t k = 0; k < sa->n_sensors; k++)
      if (sa->sensor[k].attention)
        json_array_append_new(ga, json_pack("{s:s,s:s}", "id", sa->sensor[k].id, "why", sa->sensor[k].why));
    json_object_set_new(o, "gauges_attention", sa->has_health ? ga : json_null());
    if (!sa->has_health) json_decref(ga);
    json_object_set_new(o, "report", json_string(rep));
    json_array_append_new(arr, o);
  }
  json_object_set_new(root, "spans", arr);
  char path[4200];
  snprintf(path, sizeof path, "%s/index.json", dir);
  sw_file_tmp_t f;
  sw_status_t st = sw_file_tmp_open(ctx, path, &f);
  if (st == SW_OK &&
      (json_dumpf(root, f.f, JSON_INDENT(2) | JSON_REAL_PRECISION(15)) || fputc('\n', f.f) == EOF))
    st = sw_fail(ctx, SW_EIO, "%s: cannot write", path);
  if (st == SW_OK) st = sw_file_tmp_commit(ctx, &f);
  sw_file_tmp_abort(&f);
  json_decref(root);
  return st;
}

/* Whether a finding is classed other than a degradation (issue 24: a possible gauge
 * fault or undecided; its cell marked "?", a note under the table says which). */
static bool questioned(const sw_stored_finding_t *d) {
  return d->has_class && d->cls != SW_FINDING_DEGRADATION;
}

/* The condition's word in tr's language. */
static const char *condition_word(sw_condition_t c, const sw_tr_t *tr) {
  switch (c) {
  case SW_CONDITION_GOOD: return sw_trc(tr, "overview", "good");
  case SW_CONDITION_WATCH: return sw_trc(tr, "overview", "watch");
  default: return sw_trc(tr, "overview", "alert");
  }
}

/* The row's span for a note: "span 2", on a line's overview "viaduct-1 span 2". */
static void span_who(const sw_index_row_t *r, bool line, const sw_tr_t *tr, char *who, size_t n) {
  if (line)
    snprintf(who, n, sw_trc(tr, "overview", "%s span %u"), r->bridge, r->span);
  else
    snprintf(who, n, sw_trc(tr, "overview", "span %u"), r->span);
}

static void draw_row(cairo_t *cr, PangoLayout *l, const idx_cols_t *cols, double x0, double y,
                     const sw_index_row_t *r, const sw_stored_assessment_t *j, const sw_tr_t *tr) {
  const char *cond = j && j->has_condition ? sw_condition_name(j->condition) : NULL;
  char span[16], f1s[32] = "—", fns[32] = "—", ts[32] = "—", dms[32] = "—", life[32], finds[256] = "";
  snprintf(span, sizeof span, "%u", r->span);
  const char *cell[IDX_COLS_MAX];
  int c = 0;
  if (cols->bridge) cell[c++] = r->bridge;
  cell[c++] = span;
  cell[c++] = j ? r->period : "—";
  cell[c++] = j ? r->baseline : "—";
  int cond_col = c;
  cell[c++] =
      j ? (cond ? condition_word(j->condition, tr) : "?") : sw_trc(tr, "overview", "not assessed yet");
  double f1 = j ? j->f1_hz : NAN, dm = j ? j->d_max_mm : NAN;
  if (isfinite(f1)) snprintf(f1s, sizeof f1s, "%.3f", f1);
  if (isfinite(dm)) snprintf(dms, sizeof dms, "%.3f", dm);
  double fn = j ? j->f1_normalised_hz : NAN, tc = j ? j->temperature_c : NAN;
  /* an extrapolated correction is marked, as the note under the table explains */
  if (isfinite(fn)) snprintf(fns, sizeof fns, "%.3f%s", fn, j->temperature_extrapolated ? "*" : "");
  if (isfinite(tc)) {
    double t1 = round(10 * tc) / 10;
    snprintf(ts, sizeof ts, "%s%.1f", t1 < 0 ? "−" : "", fabs(t1));
  }
  cell[c++] = f1s;
  cell[c++] = fns;
  cell[c++] = ts;
  cell[c++] = dms;
  life_cell(j, life, sizeof life);
  cell[c++] = life;
  size_t len = 0;
  for (size_t k = 0; j && k < j->n_findings; k++) {
    const char *sn = j->finding[k].has_sensor ? j->finding[k].sensor : NULL;
    double al = j->finding[k].alpha_pct;
    const char *cm = questioned(&j->finding[k]) ? "?" : "";
    int m = isfinite(al)
                ? snprintf(finds + len, sizeof finds - len, "%s%s %.0f %%%s", len ? ", " : "", sn ? sn : "?",
                           al, cm)
                : snprintf(finds + len, sizeof finds - len, "%s%s%s", len ? ", " : "", sn ? sn : "?", cm);
    if (m > 0 && (size_t)m < sizeof finds - len) len += (size_t)m;
  }
  if (!len) snprintf(finds, sizeof finds, "%s", j ? sw_trc(tr, "overview", "none") : "");
  cell[c++] = finds;
  char gauges[256];
  gauges_cell(j, tr, gauges, sizeof gauges);
  cell[c++] = gauges;
  if (j) {
    double rgb[3];
    condition_rgb(cond ? cond : "?", rgb);
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_new_path(cr);
    cairo_arc(cr, x0 + cols->x[cond_col] + 6, y + 6.5, 5.5, 0, 2 * SW_PI);
    cairo_fill(cr);
  }
  for (int i = 0; i < cols->n; i++) {
    bool is_cond = i == cond_col;
    double g = j ? 0.0 : 0.45; /* a span not assessed yet in grey, its note across the rest of the row */
    cairo_set_source_rgb(cr, g, g, g);
    double dx = is_cond && j ? 16 : 0;
    double w = is_cond && !j ? cols->x[cols->n - 1] + cols->w[cols->n - 1] - cols->x[i] : cols->w[i] - dx;
    idx_text(cr, l, x0 + cols->x[i] + dx, y, w, is_cond && j ? "DejaVu Sans Bold 9" : "DejaVu Sans 9",
             cell[i], cols->right[i] && j);
    if (is_cond && !j) break;
  }
}

typedef char idx_note_t[512];
/* The notes under the overview's table into notes (their texts in gnote): what the
 * temperature and life columns hold when any row has them, then every finding not
 * classed a degradation and every gauge needing attention with its reasons (the
 * columns may be cut short); how many. */
static int table_notes(const sw_index_rows_t *rows, const sw_stored_assessment_t *const *js, bool line,
                       const sw_tr_t *tr, const char **notes, idx_note_t *gnote) {
  bool any_t = false, any_x = false, any_f = false;
  for (size_t i = 0; i < rows->n; i++)
    if (js[i]) {
      any_t = any_t || isfinite(js[i]->f1_normalised_hz) || isfinite(js[i]->temperature_c);
      any_x = any_x || (isfinite(js[i]->f1_normalised_hz) && js[i]->temperature_extrapolated);
      any_f = any_f || js[i]->n_fatigue > 0;
    }
  int nn = 0;
  if (any_t)
    notes[nn++] = sw_trc(tr, "overview",
                         "f1 ref: f1 at the reference temperature (the calibration's temperature model).");
  if (any_t) notes[nn++] = sw_trc(tr, "overview", "T: the period's median girder temperature.");
  if (any_x)
    notes[nn++] = sw_trc(tr, "overview",
                         "*: temperature extrapolated, the period lies beyond the baseline's temperatures.");
  if (any_f)
    notes[nn++] =
        sw_trc(tr, "overview",
               "Life (a): the governing fatigue detail's remaining life in years; —: no fatigue details.");
  int ng = 0;
  for (size_t i = 0; i < rows->n; i++)
    for (size_t k = 0; js[i] && k < js[i]->n_findings && ng < IDX_MAX_ITEM_NOTES; k++) {
      const sw_stored_finding_t *d = &js[i]->finding[k];
      if (!questioned(d)) continue;
      char who[96], alpha[32] = "";
      span_who(&rows->row[i], line, tr, who, sizeof who);
      if (isfinite(d->alpha_pct)) snprintf(alpha, sizeof alpha, " (α %.0f %%)", d->alpha_pct);
      snprintf(
          gnote[ng], sizeof gnote[ng],
          d->cls == SW_FINDING_GAUGE_FAULT
              ? sw_trc(
                    tr, "overview",
                    "?: %s, %s%s: possibly a fault of the gauge rather than a degradation; check the gauge.")
              : sw_trc(
                    tr, "overview",
                    "?: %s, %s%s: a degradation or a fault of the gauge, not told apart; check the gauge."),
          who, d->has_sensor ? d->sensor : "?", alpha);
      notes[nn++] = gnote[ng++];
    }
  for (size_t i = 0; i < rows->n; i++)
    for (size_t k = 0; js[i] && k < js[i]->n_sensors; k++) {
      const sw_stored_sensor_t *g = &js[i]->sensor[k];
      if (!g->attention || ng == IDX_MAX_ITEM_NOTES) continue;
      char who[96];
      span_who(&rows->row[i], line, tr, who, sizeof who);
      char why[400];
      sw_stored_sensor_why(js[i], g, tr, why, sizeof why);
      snprintf(gnote[ng], sizeof gnote[ng], sw_trc(tr, "overview", "Gauge %s of %s needs attention: %s."),
               g->id, who, why);
      notes[nn++] = gnote[ng++];
    }
  return nn;
}

static sw_status_t write_pdf(sw_ctx_t *ctx, const sw_index_rows_t *rows,
                             const sw_stored_assessment_t *const *js, const char *line, const char *bridge,
                             const char *dir, const char *generated, const sw_tr_t *tr) {
  char date[32];
  bool dated;
  sw_status_t st = sw_source_date_utc(ctx, date, sizeof date, &dated);
  char path[4200];
  snprintf(path, sizeof path, "%s/index.pdf", dir);
  sw_file_tmp_t f;
  if (st == SW_OK) st = sw_file_tmp_open(ctx, path, &f);
  if (st) return st;
  const idx_cols_t *cols = line ? &line_cols : &bridge_cols;
  cairo_surface_t *s = cairo_pdf_surface_create_for_stream(sw_cairo_write_tmp, &f, IDX_PAGE_W, IDX_PAGE_H);
  char title[160];
  snprintf(title, sizeof title, sw_trc(tr, "overview", "Line overview: %s"), line ? line : bridge);
  cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, title);
  cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "strainwatch " SW_VERSION);
  if (dated) {
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, date);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_MOD_DATE, date);
  }
  cairo_t *cr = cairo_create(s);
  /* its own font map, freed with the page (the default one is process-wide and keeps
   * every font face it ever loaded); sizes in points on a points surface */
  PangoFontMap *fm = pango_cairo_font_map_new();
  PangoContext *pc = sw_plot_text_context(fm, 72, CAIRO_ANTIALIAS_DEFAULT, true);
  pango_cairo_update_context(cr, pc);
  PangoLayout *l = pango_layout_new(pc);
  double x0 = IDX_MARGIN, w = IDX_PAGE_W - 2 * IDX_MARGIN, y = IDX_MARGIN;
  cairo_set_source_rgb(cr, 0, 0.2, 0.45);
  idx_text(cr, l, x0, y, w, "DejaVu Sans Bold 16", title, false);
  y += 28;
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  char sub[240];
  size_t n_bad = 0, n_none = 0, n_gauges = 0;
  for (size_t i = 0; i < rows->n; i++) {
    n_gauges += js[i] ? js[i]->n_attention : 0;
    if (!js[i])
      n_none++;
    else if (!js[i]->has_condition || js[i]->condition != SW_CONDITION_GOOD)
      n_bad++;
  }
  snprintf(sub, sizeof sub,
           sw_trc(tr, "overview",
                  "%zu span(s): %zu on watch or alert, %zu not assessed; %zu gauge(s) need attention · "
                  "generated %s"),
           rows->n, n_bad, n_none, n_gauges, generated);
  idx_text(cr, l, x0, y, w, "DejaVu Sans 9", sub, false);
  y += 26;
  for (size_t i = 0; i <= rows->n; i++) {
    bool header = i == 0 || y > IDX_PAGE_H - IDX_MARGIN - IDX_ROW_H;
    if (header && i > 0) {
      cairo_show_page(cr);
      y = IDX_MARGIN;
    }
    if (header) { /* the column heads on every page */
      cairo_set_source_rgb(cr, 0.88, 0.91, 0.95);
      cairo_rectangle(cr, x0, y - 3, w, IDX_ROW_H);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      for (int c = 0; c < cols->n; c++)
        idx_text(cr, l, x0 + cols->x[c], y, cols->w[c], "DejaVu Sans Bold 9",
                 sw_trc(tr, "overview", cols->head[c]), cols->right[c]);
      y += IDX_ROW_H;
    }
    if (i == rows->n) break;
    draw_row(cr, l, cols, x0, y, &rows->row[i], js[i], tr);
    cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
    cairo_set_line_width(cr, 0.5);
    cairo_move_to(cr, x0, y + IDX_ROW_H - 4);
    cairo_line_to(cr, x0 + w, y + IDX_ROW_H - 4);
    cairo_stroke(cr);
    y += IDX_ROW_H;
  }
  if (rows->n == 0)
    idx_text(cr, l, x0, y, w, "DejaVu Sans 9", sw_trc(tr, "overview", "No span has been assessed yet."),
             false);
  const char *notes[4 + IDX_MAX_ITEM_NOTES];
  idx_note_t gnote[IDX_MAX_ITEM_NOTES];
  int nn = table_notes(rows, js, line != NULL, tr, notes, gnote);
  if (nn) {
    y += 4;
    if (y > IDX_PAGE_H - IDX_MARGIN - 11 * nn - IDX_ROW_H) {
      cairo_show_page(cr);
      y = IDX_MARGIN;
    }
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    for (int k = 0; k < nn; k++)
      idx_text(cr, l, x0, y + 11 * k, w, "DejaVu Sans 8", notes[k], false);
  }
  g_object_unref(l);
  g_object_unref(pc);
  g_object_unref(fm);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  cairo_status_t cs = cairo_surface_status(s);
  cairo_surface_destroy(s);
  if (cs != CAIRO_STATUS_SUCCESS) return sw_cairo_write_failed(ctx, &f, "PDF", cs);
  if (st == SW_OK) st = sw_file_tmp_commit(ctx, &f);
  sw_file_tmp_abort(&f);
  return st;
}

sw_status_t sw_report_index_write(sw_ctx_t *ctx, const sw_index_rows_t *rows, const char *line,
                                  const char *bridge, const char *dir, const char *generated,
                                  const sw_tr_t *tr) {
  /* every row's stored assessment, read through its codec (any version) */
  size_t n = rows->n ? rows->n : 1;
  sw_stored_assessment_t *sa = sw_calloc(ctx, n, sizeof *sa);
  const sw_stored_assessment_t **js = sw_calloc(ctx, n, sizeof *js);
  sw_status_t st = sa && js ? SW_OK : SW_ENOMEM;
  for (size_t i = 0; st == SW_OK && i < rows->n; i++) {
    const sw_index_row_t *r = &rows->row[i];
    if (!r->json) continue;
    char what[SW_ID_MAX + 48];
    snprintf(what, sizeof what, sw_msg("bridge %s, span %u, %s"), r->bridge, r->span, r->period);
    st = sw_assessment_from_json(ctx, r->json, what, &sa[i]);
    if (st == SW_OK) js[i] = &sa[i];
  }
  if (st == SW_OK) st = write_json(ctx, rows, js, line, bridge, dir, generated);
  if (st == SW_OK) st = write_pdf(ctx, rows, js, line, bridge, dir, generated, tr);
  for (size_t i = 0; sa && i < rows->n; i++)
    sw_stored_assessment_free(&sa[i]);
  free(sa);
  free(js);
  return st;
}

sw_status_t sw_report_line_index(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, const char *dir,
                                 const char *generated, const sw_tr_t *tr) {
  sw_index_rows_t rows = {0};
  sw_status_t st = sw_index_rows_add_archive(ctx, &rows, a, bridge);
  if (st == SW_OK) st = sw_report_index_write(ctx, &rows, NULL, bridge, dir, generated, tr);
  sw_index_rows_free(&rows);
  return st;
}
