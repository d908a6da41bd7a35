/* Timings of the report figures: each built from the test fixtures and written as a
 * 1600 x 1000 px PNG at 150 dpi (chart creation, layout with Pango measurement,
 * drawing and PNG encoding), median of several runs; also the drawing alone and a PDF.
 * Goal: at most 150 ms per figure. Prints figures only, asserts nothing. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "../tests/plot_fixtures.h"

#define RUNS 9

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, size_t n) {
  qsort(v, n, sizeof *v, cmp);
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

int main(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  plot_fixture_t *f = calloc(1, sizeof *f);
  if (!f) return 1;
  plot_fixture_fill(f);
  char png[64], pdf[64];
  snprintf(png, sizeof png, "/tmp/bench_plot_%ld.png", (long)getpid());
  snprintf(pdf, sizeof pdf, "/tmp/bench_plot_%ld.pdf", (long)getpid());
  printf("figure        PNG 1600x1000@150 (ms)   draw only (ms)   PDF 576x360 pt (ms)   median of %d\n",
         RUNS);
  for (int i = 0; i < FX_N_FIG; i++) {
    double tp[RUNS], td[RUNS], tf[RUNS];
    for (int r = 0; r < RUNS; r++) {
      sw_chart_t *c = NULL;
      double t0 = sw_clock_s();
      if (plot_fixture_chart(&ctx, f, i, &c) != SW_OK ||
          sw_chart_write_png(&ctx, c, png, 1600, 1000, 150) != SW_OK) {
        fprintf(stderr, "%s: %s\n", fx_names[i], ctx.msg);
        return 1;
      }
      tp[r] = sw_clock_s() - t0;
      sw_chart_destroy(c);

      /* drawing only: onto an image surface, no encoding */
      plot_fixture_chart(&ctx, f, i, &c);
      cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1600, 1000);
      cairo_t *cr = cairo_create(s);
      cairo_scale(cr, 150 / 72.0, 150 / 72.0);
      t0 = sw_clock_s();
      sw_chart_draw(&ctx, c, cr, 0, 0, 1600 * 72 / 150.0, 1000 * 72 / 150.0);
      cairo_surface_flush(s);
      td[r] = sw_clock_s() - t0;
      cairo_destroy(cr);
      cairo_surface_destroy(s);
      sw_chart_destroy(c);

      plot_fixture_chart(&ctx, f, i, &c);
      t0 = sw_clock_s();
      sw_chart_write_pdf(&ctx, c, pdf, 576, 360);
      tf[r] = sw_clock_s() - t0;
      sw_chart_destroy(c);
    }
    printf("%-12s  %10.1f               %8.1f          %8.1f\n", fx_names[i], 1e3 * median(tp, RUNS),
           1e3 * median(td, RUNS), 1e3 * median(tf, RUNS));
  }
  remove(png);
  remove(pdf);
  free(f);
  return 0;
}
