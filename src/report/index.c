/* The line overview of a bridge: every span's latest assessment in the archive, as
 * index.json and a one-table index.pdf (a traffic light per span), written into
 * OUT/<bridge>/ next to the span folders. */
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

static cairo_status_t idx_write(void *closure, const unsigned char *data, unsigned int len) {
  return fwrite(data, 1, len, closure) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

static void idx_text(cairo_t *cr, PangoLayout *l, double x, double y, double w, const char *font, const char *s,
                     bool right) {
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

static double jnum(const json_t *o, const char *k) {
  const json_t *v = json_object_get(o, k);
  return json_is_number(v) ? json_number_value(v) : NAN;
}

sw_status_t sw_report_line_index(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, const char *dir,
                                 const char *generated) {
  char **per = NULL, **res = NULL, **base = NULL;
  unsigned *spans = NULL;
  size_t n = 0;
  sw_status_t st = sw_archive_latest_assessments(ctx, a, bridge, &spans, &per, &base, &res, &n);
  if (st) return st;
  json_t *root = json_object(), *arr = json_array();
  json_object_set_new(root, "bridge", json_string(bridge));
  json_object_set_new(root, "generated", json_string(generated));
  json_t **js = sw_calloc(ctx, n ? n : 1, sizeof *js);
  if (!js) st = SW_ENOMEM;
  for (size_t i = 0; st == SW_OK && i < n; i++) {
    js[i] = json_loads(res[i], 0, NULL);
    if (!json_is_object(js[i])) {
      st = sw_fail(ctx, SW_EDATA, "the stored assessment of span %u, %s is not readable", spans[i], per[i]);
      break;
    }
    json_t *o = json_object(), *fd = json_array();
    char rep[96];
    snprintf(rep, sizeof rep, "span-%u/%s/report.pdf", spans[i], per[i]);
    json_object_set_new(o, "span", json_integer(spans[i]));
    json_object_set_new(o, "period", json_string(per[i]));
    json_object_set_new(o, "baseline", json_string(base[i]));
    json_object_set(o, "condition", json_object_get(js[i], "condition"));
    json_object_set(o, "condition_reasons", json_object_get(js[i], "condition_reasons"));
    json_object_set(o, "f1_hz", json_object_get(js[i], "f1_hz"));
    json_object_set(o, "d_max_mm", json_object_get(js[i], "d_max_mm"));
    size_t k;
    json_t *d;
    json_array_foreach(json_object_get(js[i], "damage"), k, d) {
      json_array_append_new(fd, json_pack("{s:O?,s:O?,s:O?,s:O?}", "sensor", json_object_get(d, "sensor"), "x_m",
                                          json_object_get(d, "x_m"), "alpha_pct", json_object_get(d, "alpha_pct"),
                                          "alpha_ci_pct", json_object_get(d, "alpha_ci_pct")));
    }
    json_object_set_new(o, "findings", fd);
    json_object_set_new(o, "report", json_string(rep));
    json_array_append_new(arr, o);
  }
  json_object_set_new(root, "spans", arr);
  char path[4200];
  if (st == SW_OK) {
    snprintf(path, sizeof path, "%s/index.json", dir);
    sw_file_tmp_t f;
    st = sw_file_tmp_open(ctx, path, &f);
    if (st == SW_OK && (json_dumpf(root, f.f, JSON_INDENT(2) | JSON_REAL_PRECISION(15)) || fputc('\n', f.f) == EOF))
      st = sw_fail(ctx, SW_EIO, "%s: cannot write", path);
    if (st == SW_OK) st = sw_file_tmp_commit(ctx, &f);
    sw_file_tmp_abort(&f);
  }
  if (st == SW_OK) {
    long long sde;
    bool dated;
    st = sw_source_date(ctx, &sde, &dated);
    snprintf(path, sizeof path, "%s/index.pdf", dir);
    sw_file_tmp_t f;
    if (st == SW_OK) st = sw_file_tmp_open(ctx, path, &f);
    if (st == SW_OK) {
      cairo_surface_t *s = cairo_pdf_surface_create_for_stream(idx_write, f.f, IDX_PAGE_W, IDX_PAGE_H);
      char title[160], date[32];
      snprintf(title, sizeof title, "Line overview: %s", bridge);
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, title);
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "strainwatch " SW_VERSION);
      if (dated) {
        sw_time_format_utc(sde, date, sizeof date);
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, date);
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_MOD_DATE, date);
      }
      cairo_t *cr = cairo_create(s);
      PangoLayout *l = pango_cairo_create_layout(cr);
      /* sizes in points on a points surface */
      pango_cairo_context_set_resolution(pango_layout_get_context(l), 72);
      pango_layout_context_changed(l);
      double x0 = IDX_MARGIN, w = IDX_PAGE_W - 2 * IDX_MARGIN, y = IDX_MARGIN;
      cairo_set_source_rgb(cr, 0, 0.2, 0.45);
      idx_text(cr, l, x0, y, w, "DejaVu Sans Bold 16", title, false);
      y += 28;
      cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
      char sub[200];
      snprintf(sub, sizeof sub, "Latest assessment of every span · generated %s", generated);
      idx_text(cr, l, x0, y, w, "DejaVu Sans 9", sub, false);
      y += 26;
      static const char *const head[] = {"Span", "Period", "Baseline", "Condition", "f1 (Hz)", "dmax (mm)",
                                         "Findings (α)"};
      static const double colx[] = {0, 36, 90, 150, 222, 272, 340}, colw[] = {34, 52, 58, 70, 46, 62, 142};
      cairo_set_source_rgb(cr, 0.88, 0.91, 0.95);
      cairo_rectangle(cr, x0, y - 3, w, IDX_ROW_H);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      for (int c = 0; c < 7; c++)
        idx_text(cr, l, x0 + colx[c], y, colw[c], "DejaVu Sans Bold 9", head[c], c == 4 || c == 5);
      y += IDX_ROW_H;
      for (size_t i = 0; i < n; i++) {
        if (y > IDX_PAGE_H - IDX_MARGIN - IDX_ROW_H) {
          cairo_show_page(cr);
          y = IDX_MARGIN;
        }
        const char *cond = json_string_value(json_object_get(js[i], "condition"));
        cond = cond ? cond : "?";
        char cell[4][64], finds[256] = "";
        snprintf(cell[0], sizeof cell[0], "%u", spans[i]);
        double f1 = jnum(js[i], "f1_hz"), dm = jnum(js[i], "d_max_mm");
        if (isfinite(f1)) snprintf(cell[1], sizeof cell[1], "%.3f", f1); else snprintf(cell[1], sizeof cell[1], "—");
        if (isfinite(dm)) snprintf(cell[2], sizeof cell[2], "%.3f", dm); else snprintf(cell[2], sizeof cell[2], "—");
        size_t k, len = 0;
        json_t *d;
        json_array_foreach(json_object_get(js[i], "damage"), k, d) {
          const char *sn = json_string_value(json_object_get(d, "sensor"));
          double al = jnum(d, "alpha_pct");
          int m = isfinite(al) ? snprintf(finds + len, sizeof finds - len, "%s%s %.0f %%", len ? ", " : "", sn ? sn : "?", al)
                               : snprintf(finds + len, sizeof finds - len, "%s%s", len ? ", " : "", sn ? sn : "?");
          if (m > 0 && (size_t)m < sizeof finds - len) len += (size_t)m;
        }
        if (!len) snprintf(finds, sizeof finds, "none");
        double rgb[3];
        condition_rgb(cond, rgb);
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_new_path(cr);
        cairo_arc(cr, x0 + colx[3] + 6, y + 6.5, 5.5, 0, 2 * SW_PI);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        idx_text(cr, l, x0 + colx[0], y, colw[0], "DejaVu Sans 9", cell[0], false);
        idx_text(cr, l, x0 + colx[1], y, colw[1], "DejaVu Sans 9", per[i], false);
        idx_text(cr, l, x0 + colx[2], y, colw[2], "DejaVu Sans 9", base[i], false);
        idx_text(cr, l, x0 + colx[3] + 16, y, colw[3] - 16, "DejaVu Sans Bold 9", cond, false);
        idx_text(cr, l, x0 + colx[4], y, colw[4], "DejaVu Sans 9", cell[1], true);
        idx_text(cr, l, x0 + colx[5], y, colw[5], "DejaVu Sans 9", cell[2], true);
        idx_text(cr, l, x0 + colx[6], y, colw[6], "DejaVu Sans 9", finds, false);
        cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
        cairo_set_line_width(cr, 0.5);
        cairo_move_to(cr, x0, y + IDX_ROW_H - 4);
        cairo_line_to(cr, x0 + w, y + IDX_ROW_H - 4);
        cairo_stroke(cr);
        y += IDX_ROW_H;
      }
      if (n == 0) idx_text(cr, l, x0, y, w, "DejaVu Sans 9", "No span has been assessed yet.", false);
      g_object_unref(l);
      cairo_destroy(cr);
      cairo_surface_finish(s);
      cairo_status_t cs = cairo_surface_status(s);
      cairo_surface_destroy(s);
      if (cs != CAIRO_STATUS_SUCCESS) st = sw_fail(ctx, SW_EIO, "%s: %s", path, cairo_status_to_string(cs));
      if (st == SW_OK) st = sw_file_tmp_commit(ctx, &f);
      sw_file_tmp_abort(&f);
    }
  }
  for (size_t i = 0; js && i < n; i++) json_decref(js[i]);
  free(js);
  json_decref(root);
  free(spans);
  sw_archive_free_strings(per, n);
  sw_archive_free_strings(base, n);
  sw_archive_free_strings(res, n);
  return st;
}
