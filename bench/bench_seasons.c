/* Timings of the seasons' assessment (issue 17) on the built-in bridge with its
 * climate switched on: a healthy year of 12 × 30 passages simulated and ingested,
 * then the calibration against the whole year (model updating, the temperature
 * model with the model's freezing, the degradation calibration of span 2) on two
 * threads, and the assessment of one month against it. Prints figures only; the
 * scratch folder is removed. Goals: the calibration under 60 s, a month's
 * assessment under 1 s. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <jansson.h>

#include "bench_common.h"

int main(void) {
  char root[64] = "/tmp/sw-bench-seasons-XXXXXX", rec[128], arch[128], cfg_path[128];
  if (!mkdtemp(root)) {
    perror("mkdtemp");
    return 1;
  }
  snprintf(rec, sizeof rec, "%s/rec", root);
  snprintf(arch, sizeof arch, "%s/a.db", root);
  snprintf(cfg_path, sizeof cfg_path, "%s/seasons.yaml", root);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.verbosity = SW_QUIET;
  sw_config_t *cfg = NULL;
  int rc = 1;
  if (sw_pipeline_load_config(&ctx, NULL, &cfg) != SW_OK) goto done;
  cfg->environment.enabled = true;
  /* simulate reads its configuration from a file: the preset with its seasons on */
  FILE *cf = fopen(cfg_path, "w");
  if (!cf) goto done;
  sw_config_write(cfg, cf);
  fclose(cf);
  double t0 = sw_clock_s();
  for (int m = 1; m <= 12; m++) {
    char period[24], dir[192];
    snprintf(period, sizeof period, "2026-%02d", m);
    snprintf(dir, sizeof dir, "%s/%s", rec, period);
    sw_simulate_options_t so;
    sw_simulate_options_init(&so);
    so.config_path = cfg_path;
    so.out_dir = dir;
    so.period = period;
    so.passages = 30;
    so.seed = 7;
    so.jobs = 2;
    if (sw_pipeline_simulate(&ctx, &so) != SW_OK) goto done;
  }
  double t1 = sw_clock_s();
  sw_ingest_stats_t stats;
  if (bench_ingest_dir(&ctx, cfg, rec, arch, &stats) != SW_OK) goto done;
  double t2 = sw_clock_s();
  printf("a year with seasons: 360 passages simulated in %.1f s, %zu ingested in %.1f s (2 threads)\n",
         t1 - t0, (size_t)stats.ingested, t2 - t1);
  sw_calibrate_options_t co;
  sw_calibrate_options_init(&co);
  co.config = cfg;
  co.archive = arch;
  co.baseline = "2026-01..2026-12";
  co.span = 2;
  co.jobs = 2;
  double t3 = sw_clock_s();
  if (sw_pipeline_calibrate(&ctx, &co, NULL) != SW_OK) goto done;
  double t4 = sw_clock_s();
  printf("calibration against the year (span 2, 2 threads): %.1f s (goal < 60 s)\n", t4 - t3);
  sw_assess_options_t ao;
  sw_assess_options_init(&ao);
  ao.config = cfg;
  ao.archive = arch;
  ao.period = "2026-01";
  ao.baseline = co.baseline;
  double best = 1e9;
  for (int i = 0; i < 5; i++) {
    json_t *res = NULL;
    double a0 = sw_clock_s();
    if (sw_pipeline_assess(&ctx, &ao, &res) != SW_OK) goto done;
    double a1 = sw_clock_s();
    json_decref(res);
    if (a1 - a0 < best) best = a1 - a0;
  }
  printf("assessment of a month (30 passages) against it: %.3f s, best of 5 (goal < 1 s)\n", best);
  rc = 0;
done:
  if (rc) fprintf(stderr, "bench_seasons: %s\n", ctx.msg);
  sw_config_destroy(cfg);
  sw_remove_tree(root);
  return rc;
}
