/* The static site of a large line (issue 22): a synthetic output folder of SPANS spans
 * (10 bridges) x PERIODS periods, each period folder holding a copy of a real
 * assessment.json (its condition and f1 varied; a tenth of them watch or alert with
 * the copy's reasons and findings, the others good without) and the names of a report's files
 * (empty: images are not part of the figure), then sw_report_site_write timed three
 * times: the first writing (every page new), a rewrite with nothing changed, and a
 * nightly rewrite after one span's latest period changed. Prints the times, the pages
 * written and the largest page. Goal (issue 22): the first writing under a minute on
 * one core, pages under 100 kB without their images, the nightly rewrite under a
 * second.
 * Usage: bench_site ASSESSMENT.json [SPANS [PERIODS [DIR]]]  (default 1000 24, a
 * folder under /tmp removed after) */
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "sw_report.h"

static const char *const files[] = {"report.pdf",
                                    "fig-1-strain-history.png",
                                    "fig-2-spectrum.png",
                                    "fig-3-deflection.png",
                                    "fig-4-strain-envelope.png",
                                    "fig-5-degradation.png",
                                    "fig-6-strain-modes.png",
                                    "fig-8-trends.png",
                                    "fig-9-girder.png",
                                    "fig-10-temperature.png",
                                    "fig-11-fatigue.png",
                                    "fig-12-loads.png"};

/* One period's assessment: the model's with span, baseline, condition and f1 set. A
 * line in service is mostly good: 1 span-period in 15 is watch and 1 in 30 alert, as
 * the model has it (its reasons and located zones); a good one has neither. */
static int write_period(json_t *model, const char *dir, unsigned span, unsigned k, unsigned periods) {
  unsigned r = (span * 7 + k * 3) % 30;
  const char *cond = r == 0 ? "alert" : r < 3 ? "watch" : "good";
  json_t *a = json_deep_copy(model);
  if (!a) return -1;
  json_object_set_new(a, "span", json_integer(span));
  json_object_set_new(a, "baseline", json_string("2024-01"));
  json_object_set_new(a, "condition", json_string(cond));
  json_object_set_new(a, "f1_hz", json_real(8.0 - 0.01 * k + 0.001 * (span % 13)));
  if (r >= 3) {
    json_object_set_new(a, "condition_reasons", json_string(""));
    json_object_set_new(a, "damage", json_array());
  }
  char p[4200];
  snprintf(p, sizeof p, "%s/assessment.json", dir);
  int bad = json_dump_file(a, p, JSON_INDENT(2) | JSON_REAL_PRECISION(15));
  json_decref(a);
  if (bad) return -1;
  for (size_t i = 0; i < sizeof files / sizeof *files; i++) {
    snprintf(p, sizeof p, "%s/%s", dir, files[i]);
    FILE *f = fopen(p, "w");
    if (!f) return -1;
    fclose(f);
  }
  (void)periods;
  return 0;
}

static int make_tree(sw_ctx_t *ctx, json_t *model, const char *root, unsigned spans, unsigned periods) {
  char d[4200];
  for (unsigned s = 0; s < spans; s++) {
    unsigned bridge = s % 10 + 1, span = s / 10 + 1;
    for (unsigned k = 0; k < periods; k++) {
      snprintf(d, sizeof d, "%s/bridge-%02u/span-%u/%04u-%02u", root, bridge, span, 2024 + (k + 1) / 12,
               (k + 1) % 12 + 1);
      if (sw_mkdir_p(ctx, d) != SW_OK || write_period(model, d, span, k, periods)) {
        fprintf(stderr, "bench_site: %s: %s\n", d, ctx->msg);
        return -1;
      }
    }
  }
  return 0;
}

static int timed(sw_ctx_t *ctx, const char *root, const sw_template_t *t, const char *what) {
  sw_site_stats_t st;
  double t0 = sw_clock_s(), c0 = (double)clock() / CLOCKS_PER_SEC;
  if (sw_report_site_write(ctx, root, "bench-line", t, NULL, NULL, &st) != SW_OK) {
    fprintf(stderr, "bench_site: %s\n", ctx->msg);
    return -1;
  }
  double wall = sw_clock_s() - t0, cpu = (double)clock() / CLOCKS_PER_SEC - c0;
  printf("%-34s %8.2f s wall %8.2f s CPU   %6zu of %6zu files written, %zu span-periods, largest page "
         "%.1f kB\n",
         what, wall, cpu, st.written, st.pages, st.periods, (double)st.largest_bytes / 1024);
  return 0;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: bench_site ASSESSMENT.json [SPANS [PERIODS [DIR]]]\n");
    return 64;
  }
  unsigned spans = argc > 2 ? (unsigned)atoi(argv[2]) : 1000,
           periods = argc > 3 ? (unsigned)atoi(argv[3]) : 24;
  char root[4096];
  if (argc > 4)
    snprintf(root, sizeof root, "%s", argv[4]);
  else
    snprintf(root, sizeof root, "/tmp/bench_site_%ld", (long)getpid());
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  json_t *model = json_load_file(argv[1], 0, NULL);
  sw_template_t *t = NULL;
  if (!model || sw_template_builtin(&ctx, "en", &t) != SW_OK) {
    fprintf(stderr, "bench_site: %s: not an assessment\n", argv[1]);
    return 66;
  }
  printf("bench_site: %u spans x %u periods in %s, assessment.json of %s\n", spans, periods, root, argv[1]);
  double t0 = sw_clock_s();
  if (make_tree(&ctx, model, root, spans, periods)) return 1;
  printf("%-34s %8.2f s\n", "the synthetic output folder", sw_clock_s() - t0);
  int rc = timed(&ctx, root, t, "first writing (every page new)");
  if (!rc) rc = timed(&ctx, root, t, "rewrite, nothing changed");
  /* the nightly run: one span's latest period reported again, its condition changed */
  char d[4200];
  snprintf(d, sizeof d, "%s/bridge-01/span-1/%04u-%02u", root, 2024 + periods / 12, periods % 12 + 1);
  json_object_set_new(model, "condition_reasons", json_string("changed tonight"));
  if (!rc && write_period(model, d, 1, periods + 1, periods)) rc = 1;
  if (!rc) rc = timed(&ctx, root, t, "rewrite after one span changed");
  snprintf(d, sizeof d, "%s/index.html", root);
  struct stat sb;
  if (!rc && stat(d, &sb) == 0) printf("the line's index.html: %.1f kB\n", (double)sb.st_size / 1024);
  if (argc <= 4) sw_remove_tree(root);
  sw_template_destroy(t);
  json_decref(model);
  return rc ? 1 : 0;
}
