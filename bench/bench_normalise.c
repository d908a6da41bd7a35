/* The assessment's two load normalisations compared (issue 21, README "Weighing"):
 * on the built-in bridge, for each of three seeds a healthy baseline month of 30
 * passages, a healthy month and months with a 1 m zone at S13 (12.3 m) of alpha 10,
 * 20 and 35 %, ingested into one archive, calibrated and assessed once with
 * weighing.normalise weighed and once with median_ratio. Prints per month and
 * normalisation the condition, the located sensors with their strain change and z,
 * and alpha. Figures only; the scratch folder is removed. */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bench_common.h"

enum { N_SEEDS = 3, N_MONTHS = 5 };
static const char *const months[N_MONTHS] = {"2026-11", "2026-12", "2027-01", "2027-02", "2027-03"};
static const char *const damage[N_MONTHS] = {NULL, NULL, "span=2,x=12.3,length=1.0,alpha=0.10",
                                             "span=2,x=12.3,length=1.0,alpha=0.20",
                                             "span=2,x=12.3,length=1.0,alpha=0.35"};
static const double truth_pct[N_MONTHS] = {0, 0, 10, 20, 35};

/* One line: the span's condition and findings in month m. */
static void print_span(const json_t *res, const char *norm, int seed, int m) {
  const json_t *sp = json_array_get(json_object_get(res, "spans"), 0);
  printf("seed %d %s (alpha %2.0f %%) %-12s %-5s", seed, months[m], truth_pct[m], norm,
         json_string_value(json_object_get(sp, "condition")));
  const json_t *d = json_object_get(sp, "damage");
  size_t i;
  const json_t *o;
  json_array_foreach(d, i, o) {
    printf("  %s change %+.2f %% z %.1f alpha %.1f %%", json_string_value(json_object_get(o, "sensor")),
           json_real_value(json_object_get(o, "change_pct")), json_real_value(json_object_get(o, "z_score")),
           json_is_real(json_object_get(o, "alpha_pct")) ? json_real_value(json_object_get(o, "alpha_pct"))
                                                         : NAN);
  }
  const char *used = json_string_value(json_object_get(sp, "load_normalisation"));
  printf("%s%s\n", used && strcmp(used, norm) != 0 ? "  (used: " : "",
         used && strcmp(used, norm) != 0 ? used : "");
}

/* Simulates the seed's months into rec. */
static sw_status_t simulate_seed(sw_ctx_t *ctx, const char *rec, int seed) {
  sw_status_t st = SW_OK;
  for (int m = 0; st == SW_OK && m < N_MONTHS; m++) {
    char dir[200];
    snprintf(dir, sizeof dir, "%s/%d/%s", rec, seed, months[m]);
    sw_simulate_options_t so;
    sw_simulate_options_init(&so);
    so.out_dir = dir;
    so.period = months[m];
    so.passages = 30;
    so.seed = (unsigned long long)(100 * seed + m);
    so.jobs = 2;
    so.damage = damage[m] ? &damage[m] : NULL;
    so.n_damage = damage[m] ? 1 : 0;
    st = sw_pipeline_simulate(ctx, &so);
  }
  return st;
}

/* Calibrates the archive against the baseline month and assesses the others with cfg. */
static sw_status_t assess_seed(sw_ctx_t *ctx, sw_config_t *cfg, const char *arch, const char *norm,
                               int seed) {
  sw_calibrate_options_t co;
  sw_calibrate_options_init(&co);
  co.config = cfg;
  co.archive = arch;
  co.baseline = months[0];
  co.span = 2;
  co.jobs = 2;
  sw_status_t st = sw_pipeline_calibrate(ctx, &co, NULL);
  for (int m = 1; st == SW_OK && m < N_MONTHS; m++) {
    sw_assess_options_t ao;
    sw_assess_options_init(&ao);
    ao.config = cfg;
    ao.archive = arch;
    ao.period = months[m];
    ao.baseline = months[0];
    json_t *res = NULL;
    st = sw_pipeline_assess(ctx, &ao, &res);
    if (st == SW_OK) print_span(res, norm, seed, m);
    json_decref(res);
  }
  return st;
}

int main(void) {
  char root[64] = "/tmp/sw-bench-normalise-XXXXXX", rec[128];
  if (!mkdtemp(root)) {
    perror("mkdtemp");
    return 1;
  }
  snprintf(rec, sizeof rec, "%s/rec", root);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.verbosity = SW_QUIET;
  sw_config_t *cfg = NULL;
  int rc = 1;
  if (sw_pipeline_load_config(&ctx, NULL, &cfg) != SW_OK) goto done;
  for (int seed = 1; seed <= N_SEEDS; seed++) {
    char dir[160];
    snprintf(dir, sizeof dir, "%s/%d", rec, seed);
    if (simulate_seed(&ctx, rec, seed) != SW_OK) goto done;
    for (int k = 0; k < 2; k++) {
      char arch[200];
      snprintf(arch, sizeof arch, "%s/a%d-%d.db", root, seed, k);
      sw_ingest_stats_t stats;
      if (bench_ingest_dir(&ctx, cfg, dir, arch, &stats) != SW_OK) goto done;
      cfg->weighing.normalise = k == 0 ? SW_LOAD_NORM_WEIGHED : SW_LOAD_NORM_MEDIAN_RATIO;
      if (assess_seed(&ctx, cfg, arch, k == 0 ? "weighed" : "median_ratio", seed) != SW_OK) goto done;
    }
  }
  rc = 0;
done:
  if (rc) fprintf(stderr, "bench_normalise: %s\n", ctx.msg);
  sw_config_destroy(cfg);
  sw_remove_tree(root);
  return rc;
}
