/* Tests of the plot module: nice ticks on closed cases (1-2-5 steps, negative and tiny
 * ranges, log decades, label texts); golden PNGs of the nine report charts and of one
 * PDF rasterised with pdftoppm, compared with a per-pixel tolerance; layout properties at
 * three sizes (tick labels never overlap and stay inside the figure, ticks cover the data,
 * the colour bar spans the data); PDF fonts embedded and text extractable; same input,
 * same bytes; and the error paths a user can reach (unwritable path, empty or all-NaN
 * data, bad markup, a figure too small for its text). NaN points are skipped, not drawn.
 *
 * SW_UPDATE_REFERENCE=1 rewrites the reference images (tests/reference/plot/); without it
 * a missing reference is a failure. On a mismatch the new image and a diff image are kept
 * in plot-out/ under the test's working folder and their paths printed. */
#include <dirent.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "plot_fixtures.h"

/* Golden-image tolerance. A pixel differs when any channel is off by more than 8 counts
 * in 255: pixman's SIMD paths and FreeType versions change antialiased edges by a few
 * counts, which is not a change of the figure. At most 0.2 % of the pixels may differ
 * (800 of the 400 000 of an 800 x 500 figure): room for the rasterisation of a few
 * glyphs to drift, while a moved legend, a missing series or a changed colour changes
 * several thousand. Single tick labels are checked exactly by the property tests. */
#define TOL_COUNTS 8
#define TOL_FRACTION 0.002

#define GOLD_W 800
#define GOLD_H 500
#define GOLD_DPI 100.0

static char ref_dir[1024], out_dir[1024];
static int update_refs;

static void paths_init(void) {
  const char *data = getenv("SW_TEST_DATA");
  snprintf(ref_dir, sizeof ref_dir, "%s/../reference/plot", data ? data : "tests/data");
  char cwd[900];
  if (!getcwd(cwd, sizeof cwd)) snprintf(cwd, sizeof cwd, ".");
  snprintf(out_dir, sizeof out_dir, "%s/plot-out", cwd);
  mkdir(out_dir, 0755);
  const char *u = getenv("SW_UPDATE_REFERENCE");
  update_refs = u && strcmp(u, "1") == 0;
  if (update_refs) {
    char parent[1100];
    snprintf(parent, sizeof parent, "%s/../reference", data ? data : "tests/data");
    mkdir(parent, 0755);
    mkdir(ref_dir, 0755);
  }
}

static bool file_exists(const char *p) { return access(p, F_OK) == 0; }

static int copy_file(const char *from, const char *to) {
  FILE *a = fopen(from, "rb"), *b = a ? fopen(to, "wb") : NULL;
  if (!a || !b) {
    if (a) fclose(a);
    return -1;
  }
  char buf[65536];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, a)) > 0)
    fwrite(buf, 1, n, b);
  fclose(a);
  return fclose(b);
}

/* Whole file into memory; caller frees. */
static unsigned char *slurp(const char *p, size_t *n) {
  FILE *f = fopen(p, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long len = ftell(f);
  fseek(f, 0, SEEK_SET);
  unsigned char *d = malloc(len > 0 ? (size_t)len : 1);
  *n = d ? fread(d, 1, (size_t)len, f) : 0;
  fclose(f);
  return d;
}

/* Compares got with the reference of that name (PNG). Returns whether they match; on a
 * mismatch writes NAME.diff.png next to got (red where beyond tolerance). */
static bool image_compare(const char *got, const char *name) {
  char ref[1200], diff[1200];
  snprintf(ref, sizeof ref, "%s/%s.png", ref_dir, name);
  snprintf(diff, sizeof diff, "%s/%s.diff.png", out_dir, name);
  if (update_refs) {
    if (copy_file(got, ref) != 0) {
      fprintf(stderr, "cannot write reference %s\n", ref);
      return false;
    }
    printf("updated reference %s\n", ref);
    return true;
  }
  if (!file_exists(ref)) {
    fprintf(stderr,
            "%s: reference image missing (%s); new image kept at %s; run with SW_UPDATE_REFERENCE=1 to "
            "create it\n",
            name, ref, got);
    return false;
  }
  cairo_surface_t *a = cairo_image_surface_create_from_png(got),
                  *b = cairo_image_surface_create_from_png(ref);
  bool ok = false;
  if (cairo_surface_status(a) || cairo_surface_status(b)) {
    fprintf(stderr, "%s: cannot read %s or %s\n", name, got, ref);
  } else if (cairo_image_surface_get_width(a) != cairo_image_surface_get_width(b) ||
             cairo_image_surface_get_height(a) != cairo_image_surface_get_height(b)) {
    fprintf(stderr, "%s: size %dx%d, reference %dx%d; new image at %s\n", name,
            cairo_image_surface_get_width(a), cairo_image_surface_get_height(a),
            cairo_image_surface_get_width(b), cairo_image_surface_get_height(b), got);
  } else {
    int w = cairo_image_surface_get_width(a), h = cairo_image_surface_get_height(a);
    cairo_surface_t *d = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_surface_flush(a), cairo_surface_flush(b), cairo_surface_flush(d);
    const unsigned char *pa = cairo_image_surface_get_data(a), *pb = cairo_image_surface_get_data(b);
    unsigned char *pd = cairo_image_surface_get_data(d);
    int sa = cairo_image_surface_get_stride(a), sb = cairo_image_surface_get_stride(b),
        sd = cairo_image_surface_get_stride(d);
    size_t bad = 0;
    int worst = 0;
    for (int y = 0; y < h; y++)
      for (int x = 0; x < w; x++) {
        const unsigned char *qa = pa + y * sa + 4 * x, *qb = pb + y * sb + 4 * x;
        unsigned char *qd = pd + y * sd + 4 * x;
        int m = 0;
        for (int k = 0; k < 3; k++)
          m = abs(qa[k] - qb[k]) > m ? abs(qa[k] - qb[k]) : m;
        if (m > worst) worst = m;
        if (m > TOL_COUNTS) {
          bad++;
          qd[0] = 0, qd[1] = 0, qd[2] = 255, qd[3] = 255; /* BGRA: red */
        } else {
          unsigned char g = (unsigned char)(191 + (qb[0] + qb[1] + qb[2]) / 12);
          qd[0] = qd[1] = qd[2] = g, qd[3] = 255;
        }
      }
    cairo_surface_mark_dirty(d);
    double frac = (double)bad / ((double)w * h);
    ok = frac <= TOL_FRACTION;
    if (!ok) {
      cairo_surface_write_to_png(d, diff);
      fprintf(stderr,
              "%s: %zu pixels (%.3f %%) differ by more than %d counts (worst %d), allowed %.2f %%\n  new:  "
              "%s\n  diff: %s\n  ref:  %s\n",
              name, bad, 100 * frac, TOL_COUNTS, worst, 100 * TOL_FRACTION, got, diff, ref);
    }
    cairo_surface_destroy(d);
  }
  cairo_surface_destroy(a);
  cairo_surface_destroy(b);
  return ok;
}

/* ------------------------------------------------------------- ticks ---- */

static void test_ticks_nice(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  double t[64], step;
  size_t n;

  CHECK(sw_plot_ticks_nice(&ctx, 0, 7.3, 10, t, 64, &n, &step) == SW_OK);
  CHECK(n == 9 && step == 1);
  for (size_t k = 0; k < n && k < 9; k++)
    CHECK(t[k] == (double)k);

  CHECK(sw_plot_ticks_nice(&ctx, 0, 7.3, 5, t, 64, &n, &step) == SW_OK);
  CHECK(n == 5 && step == 2);
  CHECK(t[0] == 0 && t[1] == 2 && t[2] == 4 && t[3] == 6 && t[4] == 8);

  /* negative range: covered, no -0 */
  CHECK(sw_plot_ticks_nice(&ctx, -7.3, -0.2, 10, t, 64, &n, &step) == SW_OK);
  CHECK(n == 9 && step == 1 && t[0] == -8 && t[8] == 0 && !signbit(t[8]));

  /* straddling zero */
  CHECK(sw_plot_ticks_nice(&ctx, -3, 12, 6, t, 64, &n, &step) == SW_OK);
  CHECK(n == 5 && step == 5 && t[0] == -5 && t[4] == 15);

  /* decimal steps are exact decimals (0.1 * 3 would be 0.30000000000000004) */
  CHECK(sw_plot_ticks_nice(&ctx, 0, 0.72, 10, t, 64, &n, &step) == SW_OK);
  CHECK(n == 9 && t[3] == 0.3 && t[7] == 0.7 && t[8] == 0.8);

  /* tiny ranges */
  CHECK(sw_plot_ticks_nice(&ctx, 1.0e-6, 3.7e-6, 6, t, 64, &n, &step) == SW_OK);
  CHECK(n == 4);
  CHECK_REL(step, 1e-6, 1e-12);
  CHECK_REL(t[0], 1e-6, 1e-12);
  CHECK_REL(t[3], 4e-6, 1e-12);
  CHECK(sw_plot_ticks_nice(&ctx, 1.000001, 1.000004, 6, t, 64, &n, &step) == SW_OK);
  CHECK(n == 4 && t[0] <= 1.000001 && t[n - 1] >= 1.000004);
  CHECK_REL(step, 1e-6, 1e-9);

  /* one value is widened around it */
  CHECK(sw_plot_ticks_nice(&ctx, 5, 5, 6, t, 64, &n, &step) == SW_OK);
  CHECK(n >= 2 && t[0] < 5 && t[n - 1] > 5);
  CHECK(sw_plot_ticks_nice(&ctx, 0, 0, 6, t, 64, &n, &step) == SW_OK);
  CHECK(n >= 2 && t[0] < 0 && t[n - 1] > 0);

  /* every case: covers the range and has at most max ticks */
  static const double cases[][2] = {{0.013, 0.97}, {-1234, 56789}, {3.3e9, 3.31e9}, {-2e-9, 7e-9}, {99, 101}};
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++)
    for (size_t m = 2; m <= 12; m++) {
      CHECK(sw_plot_ticks_nice(&ctx, cases[i][0], cases[i][1], m, t, 64, &n, &step) == SW_OK);
      size_t most = m == 2 && cases[i][0] < 0 && cases[i][1] > 0 ? 3 : m;
      CHECK(n <= most && n >= 2 && t[0] <= cases[i][0] && t[n - 1] >= cases[i][1]);
    }

  /* bad input */
  CHECK(sw_plot_ticks_nice(&ctx, NAN, 1, 6, t, 64, &n, &step) == SW_EDATA);
  CHECK(sw_plot_ticks_nice(&ctx, 2, 1, 6, t, 64, &n, &step) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "[2, 1]");
  CHECK(sw_plot_ticks_nice(&ctx, 0, 1, 1, t, 64, &n, &step) == SW_EDATA);
  CHECK(sw_plot_ticks_nice(&ctx, 0, 1, 40, t, 3, &n, &step) == SW_EDATA);
}

static void test_ticks_log_and_format(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  double t[64];
  size_t n;
  CHECK(sw_plot_ticks_log(&ctx, 0.03, 450, 1, t, 64, &n) == SW_OK);
  CHECK(n == 6);
  CHECK_REL(t[0], 0.01, 1e-15);
  CHECK_REL(t[5], 1000, 1e-15);
  CHECK(sw_plot_ticks_log(&ctx, 0.03, 450, 2, t, 64, &n) == SW_OK);
  CHECK(n == 4);
  CHECK_REL(t[0], 0.01, 1e-15);
  CHECK_REL(t[3], 1e4, 1e-15);
  CHECK(sw_plot_ticks_log(&ctx, 10, 100, 1, t, 64, &n) == SW_OK); /* exact decades stay */
  CHECK(n == 2 && t[0] == 10 && t[1] == 100);
  CHECK(sw_plot_ticks_log(&ctx, 0, 10, 1, t, 64, &n) == SW_EDATA);
  CHECK(sw_plot_ticks_log(&ctx, -1, 10, 1, t, 64, &n) == SW_EDATA);

  char b[64];
  sw_plot_tick_format(0, 1, b, sizeof b);
  CHECK_STR(b, "0");
  sw_plot_tick_format(-1e-17, 0.1, b, sizeof b); /* rounding residue, never "-0.0" */
  CHECK_STR(b, "0");
  sw_plot_tick_format(-2, 1, b, sizeof b);
  CHECK_STR(b, "\xe2\x88\x92"
               "2");
  sw_plot_tick_format(0.3, 0.1, b, sizeof b);
  CHECK_STR(b, "0.3");
  sw_plot_tick_format(12.5, 2.5, b, sizeof b); /* not a 1-2-5 step: still its digits */
  CHECK_STR(b, "12.5");
  sw_plot_tick_format(40, 20, b, sizeof b);
  CHECK_STR(b, "40");
  sw_plot_tick_format(2.5e-6, 5e-7, b, sizeof b);
  CHECK_STR(b, "2.5×10<sup>\xe2\x88\x92"
               "6</sup>");
  sw_plot_tick_format(3e7, 1e7, b, sizeof b);
  CHECK_STR(b, "3×10<sup>7</sup>");
}

/* ------------------------------------------------------- golden images ---- */

static void test_golden(const plot_fixture_t *f) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  for (int i = 0; i < FX_N_FIG; i++) {
    sw_chart_t *c = NULL;
    char path[1200];
    snprintf(path, sizeof path, "%s/%s.png", out_dir, fx_names[i]);
    CHECK(plot_fixture_chart(&ctx, f, i, &c) == SW_OK);
    CHECK(c && sw_chart_write_png(&ctx, c, path, GOLD_W, GOLD_H, GOLD_DPI) == SW_OK);
    if (ctx.status) fprintf(stderr, "%s: %s\n", fx_names[i], ctx.msg);
    sw_chart_destroy(c);
    CHECK(image_compare(path, fx_names[i]));
  }
}

/* ----------------------------------------------------------- properties ---- */

static bool boxes_meet(sw_plot_box_t a, sw_plot_box_t b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

/* Draws c as sw_chart_write_png would, without encoding; returns the status. */
static sw_status_t draw_pixels(sw_ctx_t *ctx, sw_chart_t *c, int w, int h, double dpi,
                               cairo_surface_t **keep) {
  cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t *cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_scale(cr, dpi / 72, dpi / 72);
  sw_status_t st = sw_chart_draw(ctx, c, cr, 0, 0, w * 72 / dpi, h * 72 / dpi);
  cairo_destroy(cr);
  if (keep)
    *keep = s;
  else
    cairo_surface_destroy(s);
  return st;
}

static void finite_minmax(const double *v, size_t n, double *lo, double *hi) {
  *lo = INFINITY, *hi = -INFINITY;
  for (size_t i = 0; i < n; i++)
    if (isfinite(v[i])) *lo = fmin(*lo, v[i]), *hi = fmax(*hi, v[i]);
}

/* Ticks of an automatic axis cover the data: first tick <= min, last >= max. */
static void check_covers(sw_axes_t *ax, sw_axis_id_t axis, const double *v, size_t n) {
  double lo, hi, t[64];
  finite_minmax(v, n, &lo, &hi);
  size_t m = sw_axes_tick_labels(ax, axis, t, NULL, 64);
  double alo, ahi;
  sw_axes_limits_get(ax, axis, &alo, &ahi);
  CHECK(alo <= lo && ahi >= hi);
  CHECK(m >= 2);
  if (m < 2) fprintf(stderr, "  only %zu labelled ticks on [%g, %g]\n", m, alo, ahi);
  /* automatic limits are the outer ticks themselves, and labelled ticks lie inside */
  if (m >= 2) CHECK(t[0] >= alo && t[m - 1] <= ahi);
}

/* Charts whose labels do not fit at the first-guess tick spacing, so the measured
 * thinning has to act: long x numbers with a log y axis of 24 decades, and 40 weekly
 * period labels on a category axis. */
#define N_STRESS 2
static const char *const stress_names[N_STRESS] = {"stress-numbers", "stress-weeks"};

static sw_status_t stress_chart(sw_ctx_t *ctx, int which, sw_chart_t **out) {
  sw_status_t st = sw_chart_create(ctx, 1, NULL, 9, out);
  if (st != SW_OK) return st;
  sw_axes_t *ax = sw_chart_axes(*out, 0);
  double x[40], y[40];
  if (which == 0) {
    for (int i = 0; i < 40; i++)
      x[i] = 1000000.5 + 0.5 * i, y[i] = pow(10, -12 + 24.0 * i / 39);
    sw_axes_scale_set(ax, SW_AXIS_Y, SW_SCALE_LOG);
    st = sw_axes_series_add(ctx, ax, x, y, 40, NULL, "wide numbers");
  } else {
    char names[40][24];
    const char *lab[40];
    for (int i = 0; i < 40; i++) {
      snprintf(names[i], sizeof names[i], "2026-W%02d", i + 1);
      lab[i] = names[i];
      x[i] = i, y[i] = sin(i / 5.0);
    }
    st = sw_axes_categories_set(ctx, ax, lab, 40);
    if (st == SW_OK) st = sw_axes_series_add(ctx, ax, x, y, 40, NULL, NULL);
  }
  if (st == SW_OK) st = sw_axes_label_set(ctx, ax, SW_AXIS_X, "stress");
  return st;
}

static void test_layout_properties(const plot_fixture_t *f) {
  static const int sizes[][2] = {{800, 500}, {1600, 1000}, {3200, 2000}};
  static const double dpis[] = {72, 150, 300};
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  size_t overlaps = 0, outside = 0, drawn = 0;
  for (int i = 0; i < FX_N_FIG + N_STRESS; i++)
    for (int s = 0; s < 3; s++)
      for (int d = 0; d < 3; d++) {
        sw_chart_t *c = NULL;
        const char *name = i < FX_N_FIG ? fx_names[i] : stress_names[i - FX_N_FIG];
        CHECK((i < FX_N_FIG ? plot_fixture_chart(&ctx, f, i, &c) : stress_chart(&ctx, i - FX_N_FIG, &c)) ==
              SW_OK);
        int w = sizes[s][0], h = sizes[s][1];
        double dpi = dpis[d];
        sw_status_t st = draw_pixels(&ctx, c, w, h, dpi, NULL);
        if (st != SW_OK) {
          /* only a figure too small for its text may refuse, and it says so */
          CHECK(st == SW_EDATA && strstr(ctx.msg, "too") != NULL);
          CHECK(w * 72 / dpi < 300);
          if (w * 72 / dpi >= 300) fprintf(stderr, "  %s %dx%d@%g: %s\n", name, w, h, dpi, ctx.msg);
          sw_ctx_clear(&ctx);
          sw_chart_destroy(c);
          continue;
        }
        drawn++;
        sw_plot_box_t all[512];
        size_t na = 0;
        double W = w * 72 / dpi, H = h * 72 / dpi;
        for (size_t p = 0; p < sw_chart_panels(c); p++) {
          sw_axes_t *ax = sw_chart_axes(c, p);
          for (int a = 0; a < 3; a++) {
            sw_plot_box_t b[64];
            size_t m = sw_axes_tick_labels(ax, (sw_axis_id_t)a, NULL, b, 64);
            if (a == SW_AXIS_Y) CHECK(m >= 2);
            if (a == SW_AXIS_Y && m < 2)
              fprintf(stderr, "  %s %dx%d@%g panel %zu: %zu y labels\n", name, w, h, dpi, p, m);
            for (size_t k = 0; k < m && k < 64 && na < 512; k++)
              all[na++] = b[k];
          }
        }
        for (size_t a = 0; a < na; a++) {
          if (all[a].x < 0 || all[a].y < 0 || all[a].x + all[a].w > W || all[a].y + all[a].h > H) outside++;
          for (size_t b = a + 1; b < na; b++)
            if (boxes_meet(all[a], all[b])) {
              overlaps++;
              if (overlaps < 5)
                fprintf(stderr,
                        "%s %dx%d@%g: tick labels overlap: (%.1f %.1f %.1f %.1f) (%.1f %.1f %.1f %.1f)\n",
                        name, w, h, dpi, all[a].x, all[a].y, all[a].w, all[a].h, all[b].x, all[b].y, all[b].w,
                        all[b].h);
            }
        }
        /* the bottom panel's x axis is labelled with at least two ticks */
        CHECK(sw_axes_tick_labels(sw_chart_axes(c, sw_chart_panels(c) - 1), SW_AXIS_X, NULL, NULL, 0) >= 2);
        int failed_before = check_failed_;
        if (i == 0) check_covers(sw_chart_axes(c, 0), SW_AXIS_Y, f->e, FX_N_T);
        if (i == 3) {
          check_covers(sw_chart_axes(c, 0), SW_AXIS_Y, f->base, FX_N_S);
          check_covers(sw_chart_axes(c, 0), SW_AXIS_Y, f->cur, FX_N_S);
        }
        if (i == 4) { /* the colour bar spans exactly the scores */
          double lo, hi, zlo, zhi;
          sw_axes_limits_get(sw_chart_axes(c, 0), SW_AXIS_COLORBAR, &lo, &hi);
          finite_minmax(f->z, FX_N_S, &zlo, &zhi);
          CHECK(lo == zlo && hi == zhi);
        }
        if (i == 6) {
          check_covers(sw_chart_axes(c, 0), SW_AXIS_X, f->ca, FX_N_CAL);
          check_covers(sw_chart_axes(c, 0), SW_AXIS_Y, f->cb, FX_N_CAL);
        }
        if (i == 7) {
          check_covers(sw_chart_axes(c, 0), SW_AXIS_Y, f->f1, FX_N_P);
          check_covers(sw_chart_axes(c, 1), SW_AXIS_Y, f->dmax, FX_N_P);
          check_covers(sw_chart_axes(c, 2), SW_AXIS_Y, f->pa, 2 * FX_N_P);
        }
        if (i == 8) { /* the temperatures of both periods and the band are on the axes */
          check_covers(sw_chart_axes(c, 0), SW_AXIS_X, f->tb, FX_N_TB);
          check_covers(sw_chart_axes(c, 0), SW_AXIS_X, f->tc, FX_N_TC);
          check_covers(sw_chart_axes(c, 0), SW_AXIS_Y, f->fb, FX_N_TB);
          check_covers(sw_chart_axes(c, 0), SW_AXIS_Y, f->fc, FX_N_TC);
        }
        if (check_failed_ > failed_before) fprintf(stderr, "  (%s at %dx%d, %g dpi)\n", name, w, h, dpi);
        sw_chart_destroy(c);
      }
  CHECK(overlaps == 0);
  CHECK(outside == 0);
  CHECK(drawn >= (FX_N_FIG + N_STRESS) * 7); /* all but the smallest print sizes draw */
  printf("layout: %zu drawings checked, %zu overlapping label pairs, %zu labels outside\n", drawn, overlaps,
         outside);
}

/* A log amplitude axis: decades only, covering the data. */
static void test_log_axis(const plot_fixture_t *f) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_plot_spectrum_t d = f->spectrum;
  d.log_amplitude = true;
  d.n_t = 0;
  sw_chart_t *c = NULL;
  CHECK(sw_plot_spectrum_create(&ctx, &d, &c) == SW_OK);
  CHECK(draw_pixels(&ctx, c, 1600, 1000, 150, NULL) == SW_OK);
  sw_axes_t *ax = sw_chart_axes(c, 0);
  double t[64], lo, hi, dlo, dhi;
  size_t m = sw_axes_tick_labels(ax, SW_AXIS_Y, t, NULL, 64);
  CHECK(m >= 2);
  for (size_t k = 0; k < m; k++)
    CHECK_ABS(log10(t[k]), round(log10(t[k])), 1e-12);
  sw_axes_limits_get(ax, SW_AXIS_Y, &lo, &hi);
  finite_minmax(f->amp, FX_N_F, &dlo, &dhi);
  CHECK(lo <= dlo && hi >= dhi);
  char path[1200];
  snprintf(path, sizeof path, "%s/spectrum_log.png", out_dir);
  CHECK(sw_chart_write_png(&ctx, c, path, GOLD_W, GOLD_H, GOLD_DPI) == SW_OK);
  CHECK(image_compare(path, "spectrum_log"));
  sw_chart_destroy(c);
}

/* ----------------------------------------------------------------- PDF ---- */

static bool tool(const char *path) {
  if (access(path, X_OK) == 0) return true;
  printf("SKIP: %s not found (Debian package poppler-utils, scripts/setup.sh)\n", path);
  return false;
}

static void test_pdf(const plot_fixture_t *f) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char p1[1200], p2[1200], cmd[2600];
  snprintf(p1, sizeof p1, "%s/calibration.pdf", out_dir);
  snprintf(p2, sizeof p2, "%s/calibration-again.pdf", out_dir);
  setenv("SOURCE_DATE_EPOCH", "1767225600", 1); /* 2026-01-01T00:00:00Z */
  sw_chart_t *c = NULL;
  CHECK(sw_plot_calibration_create(&ctx, &f->calibration, &c) == SW_OK);
  CHECK(sw_chart_write_pdf(&ctx, c, p1, 460, 290) == SW_OK);
  sw_chart_destroy(c);
  CHECK(sw_plot_calibration_create(&ctx, &f->calibration, &c) == SW_OK);
  CHECK(sw_chart_write_pdf(&ctx, c, p2, 460, 290) == SW_OK);
  sw_chart_destroy(c);
  size_t n1 = 0, n2 = 0;
  unsigned char *a = slurp(p1, &n1), *b = slurp(p2, &n2);
  CHECK(a && b && n1 > 1000 && n1 == n2 && memcmp(a, b, n1) == 0); /* same chart, same bytes */
  bool dated = false;
  for (size_t i = 0; a && i + 14 < n1; i++)
    if (memcmp(a + i, "20260101000000", 14) == 0) dated = true; /* cairo 1.16 writes no "D:" */
  CHECK(dated);
  free(a), free(b);

  /* a malformed SOURCE_DATE_EPOCH is an error, not silently today */
  setenv("SOURCE_DATE_EPOCH", "yesterday", 1);
  CHECK(sw_plot_calibration_create(&ctx, &f->calibration, &c) == SW_OK);
  CHECK(sw_chart_write_pdf(&ctx, c, p2, 460, 290) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "SOURCE_DATE_EPOCH");
  sw_chart_destroy(c);
  setenv("SOURCE_DATE_EPOCH", "1767225600", 1);

  if (tool("/usr/bin/pdffonts")) {
    snprintf(cmd, sizeof cmd, "/usr/bin/pdffonts '%s'", p1);
    FILE *pp = popen(cmd, "r");
    char line[512];
    int lines = 0, fonts = 0, embedded = 0;
    while (pp && fgets(line, sizeof line, pp)) {
      if (++lines <= 2) continue; /* header and rule */
      char *tok[32];
      int nt = 0;
      for (char *s = strtok(line, " \t\n"); s && nt < 32; s = strtok(NULL, " \t\n"))
        tok[nt++] = s;
      if (nt < 6) continue;
      fonts++;
      if (strcmp(tok[nt - 5], "yes") == 0)
        embedded++; /* columns from the end: emb sub uni object ID */
      else
        fprintf(stderr, "pdffonts: font %s not embedded\n", tok[0]);
    }
    CHECK(pp && pclose(pp) == 0);
    CHECK(fonts >= 1 && embedded == fonts);
  }
  if (tool("/usr/bin/pdftotext")) {
    snprintf(cmd, sizeof cmd, "/usr/bin/pdftotext -q '%s' -", p1);
    FILE *pp = popen(cmd, "r");
    char text[16384];
    size_t n = pp ? fread(text, 1, sizeof text - 1, pp) : 0;
    text[n] = '\0';
    CHECK(pp && pclose(pp) == 0);
    CHECK_CONTAINS(text, "Degradation degree");
    CHECK_CONTAINS(text, "Degradation index");
    CHECK_CONTAINS(text, "(%)");
    CHECK_CONTAINS(text, "simulated degradation");
    CHECK_CONTAINS(text, "α");
  }
  if (tool("/usr/bin/pdftoppm")) {
    char base[1200], png[1300];
    snprintf(base, sizeof base, "%s/calibration_pdf", out_dir);
    snprintf(png, sizeof png, "%s.png", base);
    snprintf(cmd, sizeof cmd, "/usr/bin/pdftoppm -q -png -r 100 -singlefile '%s' '%s'", p1, base);
    CHECK(system(cmd) == 0);
    CHECK(image_compare(png, "calibration_pdf"));
  }
}

/* ------------------------------------------ trends at the reference temperature ---- */

/* Pixels of s within 40 counts of the Okabe–Ito bluish green (0, 158, 115) in the
 * top third of the picture (the f1 panel). */
static size_t green_pixels(cairo_surface_t *s) {
  cairo_surface_flush(s);
  const unsigned char *d = cairo_image_surface_get_data(s);
  int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s),
      st = cairo_image_surface_get_stride(s);
  size_t n = 0;
  for (int y = 0; y < h / 3; y++)
    for (int x = 0; x < w; x++) {
      const unsigned char *p = d + (size_t)y * (size_t)st + 4 * (size_t)x; /* B G R x */
      if (abs(p[2] - 0) < 40 && abs(p[1] - 158) < 40 && abs(p[0] - 115) < 40) n++;
    }
  return n;
}

/* f1 at the reference temperature is a second series in the f1 panel: none of its
 * colour without it, a line and markers of it with it, on the axis it needs. */
static void test_trends_normalised(const plot_fixture_t *f) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  double fn[FX_N_P];
  for (size_t p = 0; p < FX_N_P; p++)
    fn[p] = p == 2 ? NAN : f->f1[p] + 0.9; /* warmer periods: higher at the reference; one without */
  sw_plot_trends_t d = f->trends;
  sw_chart_t *c = NULL;
  cairo_surface_t *s = NULL;
  CHECK(sw_plot_trends_create(&ctx, &d, &c) == SW_OK);
  CHECK(c && draw_pixels(&ctx, c, 800, 500, 72, &s) == SW_OK);
  size_t without = s ? green_pixels(s) : 0;
  if (s) cairo_surface_destroy(s);
  sw_chart_destroy(c);
  d.f1_normalised_hz = fn;
  d.reference_c = 15;
  s = NULL;
  CHECK(sw_plot_trends_create(&ctx, &d, &c) == SW_OK);
  CHECK(c && draw_pixels(&ctx, c, 800, 500, 72, &s) == SW_OK);
  size_t with = s ? green_pixels(s) : 0;
  if (s) cairo_surface_destroy(s);
  CHECK(without == 0);
  CHECK(with > 150); /* more than the legend's sample alone */
  printf("trends: %zu pixels of the f1-at-15 °C series (%zu without it)\n", with, without);
  if (c) check_covers(sw_chart_axes(c, 0), SW_AXIS_Y, fn, FX_N_P);
  sw_chart_destroy(c);
}

/* ---------------------------------------------------------- same bytes ---- */

static void test_png_deterministic(const plot_fixture_t *f) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char p1[1200], p2[1200];
  snprintf(p1, sizeof p1, "%s/det1.png", out_dir);
  snprintf(p2, sizeof p2, "%s/det2.png", out_dir);
  sw_chart_t *c = NULL;
  CHECK(plot_fixture_chart(&ctx, f, 7, &c) == SW_OK);
  CHECK(sw_chart_write_png(&ctx, c, p1, 1600, 1000, 150) == SW_OK);
  sw_chart_destroy(c);
  CHECK(plot_fixture_chart(&ctx, f, 7, &c) == SW_OK);
  CHECK(sw_chart_write_png(&ctx, c, p2, 1600, 1000, 150) == SW_OK);
  sw_chart_destroy(c);
  size_t n1 = 0, n2 = 0;
  unsigned char *a = slurp(p1, &n1), *b = slurp(p2, &n2);
  CHECK(a && b && n1 > 1000 && n1 == n2 && memcmp(a, b, n1) == 0);
  free(a), free(b);
}

/* ---------------------------------------------------------------- NaN ---- */

static double pixel_grey(cairo_surface_t *s, double x_pt, double y_pt, double k) {
  cairo_surface_flush(s);
  const unsigned char *d = cairo_image_surface_get_data(s);
  int stride = cairo_image_surface_get_stride(s);
  int x = (int)lround(x_pt * k), y = (int)lround(y_pt * k);
  const unsigned char *p = d + y * stride + 4 * x;
  return (p[0] + p[1] + p[2]) / 3.0;
}

static void test_nan_skipped(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  double x[5] = {0, 1, 2, 3, 4}, y[5] = {1, 1, NAN, 1, 1}, y_ok[5] = {1, 1, 1, 1, 1};
  for (int pass = 0; pass < 2; pass++) {
    sw_chart_t *c = NULL;
    CHECK(sw_chart_create(&ctx, 1, NULL, 9, &c) == SW_OK);
    sw_axes_t *ax = sw_chart_axes(c, 0);
    sw_axes_grid_set(ax, false);
    sw_style_t s = sw_style_line(0);
    s.line_width_pt = 4;
    CHECK(sw_axes_series_add(&ctx, ax, x, pass ? y_ok : y, 5, &s, NULL) == SW_OK);
    cairo_surface_t *img = NULL;
    CHECK(draw_pixels(&ctx, c, 600, 400, 72, &img) == SW_OK);
    sw_plot_box_t pa;
    sw_axes_plot_area(ax, &pa);
    double xlo, xhi, ylo, yhi;
    sw_axes_limits_get(ax, SW_AXIS_X, &xlo, &xhi);
    sw_axes_limits_get(ax, SW_AXIS_Y, &ylo, &yhi);
    CHECK(xlo <= 0 && xhi >= 4 && isfinite(ylo) && isfinite(yhi) && ylo < 1 && yhi > 1);
    double X2 = pa.x + (2 - xlo) / (xhi - xlo) * pa.w, X05 = pa.x + (0.5 - xlo) / (xhi - xlo) * pa.w;
    double Y1 = pa.y + pa.h - (1 - ylo) / (yhi - ylo) * pa.h;
    CHECK(pixel_grey(img, X05, Y1, 1) < 64); /* the line is there */
    if (pass == 0)
      CHECK(pixel_grey(img, X2, Y1, 1) > 240); /* and broken at the NaN */
    else
      CHECK(pixel_grey(img, X2, Y1, 1) < 64);
    cairo_surface_destroy(img);
    sw_chart_destroy(c);
  }
}

/* -------------------------------------------------------------- errors ---- */

static bool no_temp_files(void) {
  DIR *d = opendir(out_dir);
  if (!d) return false;
  bool clean = true;
  for (struct dirent *e; (e = readdir(d));)
    if (strstr(e->d_name, ".tmp")) clean = false, fprintf(stderr, "temporary file left: %s\n", e->d_name);
  closedir(d);
  return clean;
}

static void test_errors(const plot_fixture_t *f) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_chart_t *c = NULL;

  /* unwritable output path: named in the message, nothing left behind */
  CHECK(plot_fixture_chart(&ctx, f, 3, &c) == SW_OK);
  CHECK(sw_chart_write_png(&ctx, c, "/nonexistent-sw-dir/fig.png", 800, 500, 100) == SW_ECANTCREAT);
  CHECK_CONTAINS(ctx.msg, "/nonexistent-sw-dir/fig.png");
  CHECK(sw_chart_write_pdf(&ctx, c, "/nonexistent-sw-dir/fig.pdf", 400, 300) == SW_ECANTCREAT);
  CHECK_CONTAINS(ctx.msg, "/nonexistent-sw-dir/fig.pdf");
  CHECK(sw_chart_write_png(&ctx, c, out_dir, 800, 500, 100) != SW_OK); /* a folder, not a file */
  CHECK_CONTAINS(ctx.msg, out_dir);

  /* sizes */
  char path[1200];
  snprintf(path, sizeof path, "%s/too-small.png", out_dir);
  remove(path);
  CHECK(sw_chart_write_png(&ctx, c, path, 60, 40, 300) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "too");
  CHECK_CONTAINS(ctx.msg, path);
  CHECK(!file_exists(path));
  CHECK(sw_chart_write_png(&ctx, c, path, 0, 500, 100) == SW_EDATA);
  CHECK(sw_chart_write_png(&ctx, c, path, 800, 500, 0) == SW_EDATA);
  CHECK(sw_chart_write_pdf(&ctx, c, path, -1, 300) == SW_EDATA);
  sw_chart_destroy(c);
  CHECK(no_temp_files());

  /* empty and all-NaN data */
  sw_plot_history_t h = f->history;
  h.n = 0;
  CHECK(sw_plot_history_create(&ctx, &h, &c) == SW_EDATA && c == NULL);
  CHECK_CONTAINS(ctx.msg, "t_s is empty");
  double nan3[3] = {NAN, NAN, NAN}, t3[3] = {0, 1, 2};
  h.t_s = t3, h.strain_ue = nan3, h.n = 3;
  CHECK(sw_plot_history_create(&ctx, &h, &c) == SW_EDATA && c == NULL);
  CHECK_CONTAINS(ctx.msg, "strain_ue has no finite values");
  sw_plot_spectrum_t sp = f->spectrum;
  sp.amplitude_ue = NULL;
  CHECK(sw_plot_spectrum_create(&ctx, &sp, &c) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "amplitude_ue");
  sw_plot_deflection_t df = f->deflection;
  df.span_m = 0;
  CHECK(sw_plot_deflection_create(&ctx, &df, &c) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "span_m");
  sw_plot_envelope_t ev = f->envelope;
  ev.n = 0;
  CHECK(sw_plot_envelope_create(&ctx, &ev, &c) == SW_EDATA);
  sw_plot_degradation_t dg = f->degradation;
  dg.score = nan3, dg.x_m = t3, dg.n = 3;
  CHECK(sw_plot_degradation_create(&ctx, &dg, &c) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "score");
  sw_plot_modes_t md = f->modes;
  md.current = NULL;
  CHECK(sw_plot_modes_create(&ctx, &md, &c) == SW_EDATA);
  sw_plot_calibration_t cb = f->calibration;
  cb.coef[2] = NAN;
  CHECK(sw_plot_calibration_create(&ctx, &cb, &c) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "c2");
  sw_plot_trends_t tr = f->trends;
  tr.n_periods = 0;
  CHECK(sw_plot_trends_create(&ctx, &tr, &c) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "periods");
  tr = f->trends;
  tr.alpha_pct = NULL;
  CHECK(sw_plot_trends_create(&ctx, &tr, &c) == SW_EDATA);

  /* plain names with markup characters are escaped, not rejected */
  sw_plot_history_t h2 = f->history;
  h2.sensor = "S<06> & co";
  CHECK(sw_plot_history_create(&ctx, &h2, &c) == SW_OK);
  CHECK(draw_pixels(&ctx, c, 800, 500, 100, NULL) == SW_OK);
  sw_chart_destroy(c);

  /* chart API misuse */
  CHECK(sw_chart_create(&ctx, 0, NULL, 9, &c) == SW_EDATA && c == NULL);
  CHECK(sw_chart_create(&ctx, 1, NULL, 9, &c) == SW_OK);
  sw_axes_t *ax = sw_chart_axes(c, 0);
  CHECK(sw_chart_axes(c, 1) == NULL);
  CHECK(sw_axes_label_set(&ctx, ax, SW_AXIS_X, "<b>unclosed") == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "markup");
  CHECK(sw_chart_title_set(&ctx, c, "a < b") == SW_EDATA);
  CHECK(sw_axes_limits_set(&ctx, ax, SW_AXIS_Y, 2, 1) == SW_EDATA);
  sw_axes_scale_set(ax, SW_AXIS_Y, SW_SCALE_LOG);
  CHECK(sw_axes_limits_set(&ctx, ax, SW_AXIS_Y, 0, 1) == SW_EDATA);
  CHECK(sw_axes_colorbar_set(&ctx, ax, SW_COLORMAP_VIRIDIS, 1, 1, NULL) == SW_EDATA);
  CHECK(sw_axes_series_add(&ctx, ax, NULL, NULL, 0, NULL, NULL) == SW_EDATA);
  CHECK(sw_axes_refline_add(&ctx, ax, SW_AXIS_Y, NAN, NULL, "limit") == SW_EDATA);
  double bx[1] = {1}, by[1] = {2};
  CHECK(sw_axes_bars_add(&ctx, ax, bx, by, 1, 0, NULL, NULL, NULL, NULL) == SW_EDATA);
  /* nothing to draw: a clear error */
  CHECK(draw_pixels(&ctx, c, 800, 500, 100, NULL) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "no finite data");
  /* on a log axis, values <= 0 are skipped; none left is the same error */
  double ny[1] = {-3};
  CHECK(sw_axes_series_add(&ctx, ax, bx, ny, 1, NULL, NULL) == SW_OK);
  CHECK(draw_pixels(&ctx, c, 800, 500, 100, NULL) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "log axis");
  sw_chart_destroy(c);
  sw_chart_destroy(NULL);
}

/* A chart drawn into a rectangle of a caller's page (the report's use) with a shared font map. */
static void test_draw_on_page(const plot_fixture_t *f) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  PangoFontMap *fm = pango_cairo_font_map_new();
  cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 595, 842);
  cairo_t *cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0.2, 0.4, 0.6);
  cairo_set_line_width(cr, 3);
  cairo_matrix_t before, after;
  cairo_get_matrix(cr, &before);
  for (int i = 0; i < 2; i++) {
    sw_chart_t *c = NULL;
    CHECK(plot_fixture_chart(&ctx, f, i == 0 ? 3 : 6, &c) == SW_OK);
    sw_chart_font_map_set(c, fm);
    CHECK(sw_chart_draw(&ctx, c, cr, 40, 60 + 380 * i, 515, 340) == SW_OK);
    /* the boxes are relative to the rectangle and inside it */
    sw_plot_box_t b[64];
    size_t m = sw_axes_tick_labels(sw_chart_axes(c, 0), SW_AXIS_X, NULL, b, 64);
    CHECK(m >= 2);
    for (size_t k = 0; k < m; k++)
      CHECK(b[k].x >= 0 && b[k].x + b[k].w <= 515 && b[k].y + b[k].h <= 340);
    sw_chart_destroy(c);
  }
  cairo_get_matrix(cr, &after);
  double rgb[3];
  cairo_pattern_get_rgba(cairo_get_source(cr), &rgb[0], &rgb[1], &rgb[2], NULL);
  CHECK(memcmp(&before, &after, sizeof before) == 0 && cairo_get_line_width(cr) == 3 &&
        rgb[2] == 0.6); /* restored */
  char path[1200];
  snprintf(path, sizeof path, "%s/page.png", out_dir);
  cairo_surface_write_to_png(s, path);
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  g_object_unref(fm);
}

int main(void) {
  paths_init();
  plot_fixture_t *f = calloc(1, sizeof *f);
  if (!f) return 2;
  plot_fixture_fill(f);
  test_ticks_nice();
  test_ticks_log_and_format();
  test_golden(f);
  test_log_axis(f);
  test_layout_properties(f);
  test_pdf(f);
  test_png_deterministic(f);
  test_trends_normalised(f);
  test_nan_skipped();
  test_errors(f);
  test_draw_on_page(f);
  free(f);
  printf("images in %s\n", out_dir);
  return check_summary();
}
