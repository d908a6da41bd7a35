/* Chart output: PNG (pixels at a DPI) and vector PDF through the same drawing path,
 * both written atomically (temporary file in the same folder, renamed into place). */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include "plot-private.h"

/* PNGs larger than this on either side are refused (a typo, not a figure). */
#define PNG_MAX_PX 20000

cairo_status_t sw_cairo_write_tmp(void *closure, const unsigned char *data, unsigned int n) {
  return sw_file_tmp_write(closure, data, n) ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

sw_status_t sw_cairo_write_failed(sw_ctx_t *ctx, sw_file_tmp_t *t, const char *kind, cairo_status_t cs) {
  int e = t->err;
  char path[sizeof t->path];
  snprintf(path, sizeof path, "%s", t->path);
  sw_file_tmp_abort(t);
  return sw_fail(ctx, SW_EIO, "%s: cannot write %s: %s", path, kind,
                 e ? strerror(e) : cairo_status_to_string(cs));
}

sw_status_t sw_chart_write_png(sw_ctx_t *ctx, sw_chart_t *c, const char *path, int w_px, int h_px,
                               double dpi) {
  if (w_px < 16 || h_px < 16 || w_px > PNG_MAX_PX || h_px > PNG_MAX_PX)
    return sw_fail(ctx, SW_EDATA, "%s: image size %d x %d px: each side must be 16 to %d", path, w_px, h_px,
                   PNG_MAX_PX);
  if (!(dpi >= 10 && dpi <= 2400))
    return sw_fail(ctx, SW_EDATA, "%s: resolution %g dpi: must be 10 to 2400", path, dpi);
  cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w_px, h_px);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    return sw_fail(ctx, SW_ENOMEM, "%s: cannot make a %d x %d image", path, w_px, h_px);
  }
  cairo_t *cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double k = dpi / 72; /* pixels per point */
  cairo_scale(cr, k, k);
  sw_status_t st = sw_chart_draw(ctx, c, cr, 0, 0, w_px / k, h_px / k);
  cairo_destroy(cr);
  if (st != SW_OK) {
    cairo_surface_destroy(s);
    return sw_fail_prefix(ctx, "%s", path);
  }
  sw_file_tmp_t t;
  st = sw_file_tmp_open(ctx, path, &t);
  if (st != SW_OK) {
    cairo_surface_destroy(s);
    return st;
  }
  cairo_status_t cs = cairo_surface_write_to_png_stream(s, sw_cairo_write_tmp, &t);
  cairo_surface_destroy(s);
  if (cs != CAIRO_STATUS_SUCCESS) return sw_cairo_write_failed(ctx, &t, "PNG", cs);
  return sw_file_tmp_commit(ctx, &t);
}

sw_status_t sw_chart_write_pdf(sw_ctx_t *ctx, sw_chart_t *c, const char *path, double w_pt, double h_pt) {
  if (!(w_pt >= 36 && h_pt >= 36 && w_pt <= 14400 && h_pt <= 14400))
    return sw_fail(ctx, SW_EDATA, "%s: page %g x %g pt: each side must be 36 to 14400", path, w_pt, h_pt);
  char date[32];
  bool dated;
  sw_status_t st = sw_source_date_utc(ctx, date, sizeof date, &dated);
  if (st != SW_OK) return st;
  sw_file_tmp_t t;
  st = sw_file_tmp_open(ctx, path, &t);
  if (st != SW_OK) return st;
  cairo_surface_t *s = cairo_pdf_surface_create_for_stream(sw_cairo_write_tmp, &t, w_pt, h_pt);
  if (dated) {
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, date);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_MOD_DATE, date);
  }
  char creator[64];
  snprintf(creator, sizeof creator, "strainwatch %s", sw_version());
  cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, creator);
  cairo_t *cr = cairo_create(s);
  st = sw_chart_draw(ctx, c, cr, 0, 0, w_pt, h_pt);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  cairo_status_t cs = cairo_surface_status(s);
  cairo_surface_destroy(s);
  if (st != SW_OK) {
    sw_file_tmp_abort(&t);
    return sw_fail_prefix(ctx, "%s", path);
  }
  if (cs != CAIRO_STATUS_SUCCESS) return sw_cairo_write_failed(ctx, &t, "PDF", cs);
  return sw_file_tmp_commit(ctx, &t);
}

/* An SVG document growing in memory. */
typedef struct svg_buf {
  char *p;
  size_t n, cap;
  bool failed;
} svg_buf_t;

static cairo_status_t svg_write(void *closure, const unsigned char *data, unsigned int n) {
  svg_buf_t *b = closure;
  if (b->n + n + 1 > b->cap) {
    size_t cap = b->cap ? b->cap : 65536;
    while (cap < b->n + n + 1)
      cap *= 2;
    char *np = realloc(b->p, cap);
    if (!np) {
      b->failed = true;
      return CAIRO_STATUS_NO_MEMORY;
    }
    b->p = np, b->cap = cap;
  }
  memcpy(b->p + b->n, data, n);
  b->n += n;
  b->p[b->n] = '\0';
  return CAIRO_STATUS_SUCCESS;
}

/* Rewrites every "surfaceN" (ids and references) of the document in b to the order
 * of first appearance, 1, 2, ... (in place: the new numbers are never longer). */
static void svg_renumber_surfaces(svg_buf_t *b) {
  enum { MAP_MAX = 256 };
  unsigned long from[MAP_MAX];
  size_t nmap = 0, w = 0;
  static const char key[] = "surface";
  const size_t kn = sizeof key - 1;
  for (size_t r = 0; r < b->n;) {
    if (b->n - r > kn && memcmp(b->p + r, key, kn) == 0 && b->p[r + kn] >= '0' && b->p[r + kn] <= '9') {
      char *end;
      unsigned long id = strtoul(b->p + r + kn, &end, 10);
      size_t k = 0;
      while (k < nmap && from[k] != id)
        k++;
      if (k == nmap && nmap < MAP_MAX) from[nmap++] = id;
      memmove(b->p + w, key, kn);
      w += kn;
      char num[24];
      int m = snprintf(num, sizeof num, "%lu", k < MAP_MAX ? (unsigned long)k + 1 : id);
      memcpy(b->p + w, num, (size_t)m);
      w += (size_t)m;
      r = (size_t)(end - b->p);
      continue;
    }
    b->p[w++] = b->p[r++];
  }
  b->n = w;
  b->p[w] = '\0';
}

sw_status_t sw_chart_svg(sw_ctx_t *ctx, sw_chart_t *c, double w_pt, double h_pt, char **svg, size_t *len) {
  *svg = NULL, *len = 0;
  if (!(w_pt >= 36 && h_pt >= 36 && w_pt <= 14400 && h_pt <= 14400))
    return sw_fail(ctx, SW_EDATA, "SVG of %g x %g pt: each side must be 36 to 14400", w_pt, h_pt);
  svg_buf_t b = {0};
  cairo_surface_t *s = cairo_svg_surface_create_for_stream(svg_write, &b, w_pt, h_pt);
  cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
  cairo_t *cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  sw_status_t st = sw_chart_draw(ctx, c, cr, 0, 0, w_pt, h_pt);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  cairo_status_t cs = cairo_surface_status(s);
  cairo_surface_destroy(s);
  if (st == SW_OK && (cs != CAIRO_STATUS_SUCCESS || b.failed || !b.p))
    st = sw_fail(ctx, SW_ENOMEM, "cannot make an SVG: %s", cairo_status_to_string(cs));
  if (st != SW_OK) {
    free(b.p);
    return st;
  }
  svg_renumber_surfaces(&b);
  *svg = b.p, *len = b.n;
  return SW_OK;
}
