/* Chart output: PNG (pixels at a DPI) and vector PDF through the same drawing path,
 * both written atomically (temporary file in the same folder, renamed into place). */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cairo-pdf.h>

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
