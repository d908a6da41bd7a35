/* The pipeline called as a library, no argv: a few passages of the preset simulated
 * into a temporary folder for a healthy month and a later one, ingested into an
 * archive (a second ingest finds them all archived), span 2 calibrated on the
 * healthy month with few degradation degrees (the run stays short), and the later month assessed: the
 * result names span 2 with a condition of good/watch/alert, the baseline and the
 * calibration, and as many passages as record files of span 2 were written. The
 * passages stage lists the later month's passages as a table and as JSON. */
#include <dirent.h>
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "sw_pipeline.h"

#define BASELINE "2026-09"
#define LATER "2026-11"

static char root[64];

/* Record files in dir (names ending in .csv); only those containing infix if given. */
static size_t count_records(const char *dir, const char *infix) {
  DIR *d = opendir(dir);
  if (!d) return 0;
  size_t n = 0;
  struct dirent *e;
  while ((e = readdir(d))) {
    size_t len = strlen(e->d_name);
    if (len > 4 && strcmp(e->d_name + len - 4, ".csv") == 0 && (!infix || strstr(e->d_name, infix))) n++;
  }
  closedir(d);
  return n;
}

static sw_status_t simulate(sw_ctx_t *ctx, const char *dir, const char *period, size_t passages,
                            unsigned long long seed) {
  sw_simulate_options_t o;
  sw_simulate_options_init(&o);
  o.out_dir = dir;
  o.period = period;
  o.passages = passages;
  o.seed = seed;
  o.jobs = 2;
  return sw_pipeline_simulate(ctx, &o);
}

/* The passages stage on the archive: the table's lines (header, one a passage,
 * summary) and the JSON array, one object a passage of the period with its axles;
 * a period without passages an empty list; no archive SW_ENOINPUT. */
static void check_passages(sw_ctx_t *ctx, const char *arch, size_t n_later) {
  sw_passages_options_t o;
  sw_passages_options_init(&o);
  o.archive = arch;
  o.period = LATER;
  char *buf = NULL;
  size_t len = 0;
  o.out = open_memstream(&buf, &len);
  CHECK(o.out != NULL);
  if (!o.out) return;
  CHECK(sw_pipeline_passages(ctx, &o) == SW_OK);
  fclose(o.out);
  size_t lines = 0;
  for (size_t i = 0; i < len; i++)
    lines += buf[i] == '\n';
  CHECK(lines == n_later + 2);
  CHECK(strncmp(buf, "start (UTC)", 11) == 0);
  char want[64];
  snprintf(want, sizeof want, "\n%zu passages; trains: ", n_later);
  CHECK_CONTAINS(buf, want);
  free(buf);

  o.json = true;
  o.out = open_memstream(&buf, &len);
  CHECK(sw_pipeline_passages(ctx, &o) == SW_OK);
  fclose(o.out);
  json_error_t err;
  json_t *a = json_loads(buf, 0, &err);
  CHECK(json_is_array(a) && json_array_size(a) == n_later);
  size_t i;
  json_t *v;
  json_array_foreach(a, i, v) {
    CHECK_STR(json_string_value(json_object_get(v, "period")), LATER);
    CHECK(json_array_size(json_object_get(v, "axles")) ==
          (size_t)json_integer_value(json_object_get(v, "n_axles")));
    CHECK(json_integer_value(json_object_get(v, "n_axles")) > 0);
  }
  json_decref(a);
  free(buf);

  o.period = "2026-10";
  o.out = open_memstream(&buf, &len);
  CHECK(sw_pipeline_passages(ctx, &o) == SW_OK);
  fclose(o.out);
  CHECK(len > 0 && buf[0] == '[' && strchr(buf, '{') == NULL);
  free(buf);
  o.period = "2026-13";
  o.out = NULL;
  CHECK(sw_pipeline_passages(ctx, &o) == SW_EUSAGE);
  o.period = NULL;
  o.archive = "/nonexistent/archive.db";
  CHECK(sw_pipeline_passages(ctx, &o) == SW_ENOINPUT);
}

static void test_pipeline(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.verbosity = SW_QUIET;
  char rec[128], rec_b[160], rec_c[160], arch[128];
  snprintf(rec, sizeof rec, "%s/records", root);
  snprintf(rec_b, sizeof rec_b, "%s/%s", rec, BASELINE);
  snprintf(rec_c, sizeof rec_c, "%s/%s", rec, LATER);
  snprintf(arch, sizeof arch, "%s/archive.db", root);

  /* options that are wrong are refused before anything is written */
  sw_simulate_options_t bad;
  sw_simulate_options_init(&bad);
  bad.out_dir = rec_b;
  bad.period = "2026-13";
  CHECK(sw_pipeline_simulate(&ctx, &bad) == SW_EUSAGE);
  CHECK(access(rec_b, F_OK) != 0);

  CHECK(simulate(&ctx, rec_b, BASELINE, 3, 3) == SW_OK);
  CHECK(simulate(&ctx, rec_c, LATER, 2, 4) == SW_OK);
  size_t nb = count_records(rec_b, NULL), nc = count_records(rec_c, NULL);
  size_t nc2 = count_records(rec_c, "_span2_");
  /* one record per passage and span with sensors (span 2 has them) */
  CHECK(nb >= 3 && nb % 3 == 0);
  CHECK(nc >= 2 && nc % 2 == 0);
  CHECK(nc2 == 2);

  sw_ingest_options_t io;
  sw_ingest_options_init(&io);
  const char *paths[] = {rec};
  io.archive = arch;
  io.paths = paths;
  io.n_paths = 1;
  io.jobs = 2;
  sw_ingest_stats_t stats;
  CHECK(sw_pipeline_ingest(&ctx, &io, &stats) == SW_OK);
  CHECK(stats.ingested == nb + nc);
  CHECK(stats.rejected == 0);
  CHECK(stats.duplicates == 0);
  /* a second ingest of the same records adds nothing */
  CHECK(sw_pipeline_ingest(&ctx, &io, &stats) == SW_OK);
  CHECK(stats.ingested == 0);
  CHECK(stats.duplicates == nb + nc);
  check_passages(&ctx, arch, nc);

  /* the calibration of span 2 with three degrees (10, 20, 30 %) instead of ten, a
   * straight-line fit (a degree-2 fit needs four) */
  sw_config_t *cfg = NULL;
  CHECK(sw_pipeline_load_config(&ctx, NULL, &cfg) == SW_OK);
  if (!cfg) return;
  cfg->assessment.calibration.alpha_min_pct = 10;
  cfg->assessment.calibration.alpha_max_pct = 30;
  cfg->assessment.calibration.fit_degree = 1;
  cfg->assessment.calibration.alpha_step_pct = 10;
  sw_calibrate_options_t co;
  sw_calibrate_options_init(&co);
  co.config = cfg;
  co.archive = arch;
  co.baseline = BASELINE;
  co.span = 2;
  co.jobs = 2;
  sw_calibrate_result_t cr = {0, 0};
  sw_status_t st = sw_pipeline_calibrate(&ctx, &co, &cr);
  if (st != SW_OK) fprintf(stderr, "calibrate: %s\n", ctx.msg);
  CHECK(st == SW_OK);
  CHECK(cr.n_calibrated == 1);
  CHECK(cr.n_failed == 0);
  /* a baseline without passages has nothing to calibrate against */
  co.baseline = "2025-01";
  CHECK(sw_pipeline_calibrate(&ctx, &co, NULL) == SW_EDATA);

  sw_assess_options_t ao;
  sw_assess_options_init(&ao);
  ao.config = cfg;
  ao.archive = arch;
  ao.period = LATER;
  json_t *res = NULL;
  st = sw_pipeline_assess(&ctx, &ao, &res);
  if (st != SW_OK) fprintf(stderr, "assess: %s\n", ctx.msg);
  CHECK(st == SW_OK);
  CHECK(res != NULL);
  if (res) {
    CHECK_STR(json_string_value(json_object_get(res, "period")), LATER);
    CHECK_STR(json_string_value(json_object_get(res, "baseline")), BASELINE);
    json_t *spans = json_object_get(res, "spans");
    CHECK(json_is_array(spans));
    json_t *s2 = NULL;
    size_t i;
    json_t *v;
    json_array_foreach(spans, i, v) if (json_integer_value(json_object_get(v, "span")) == 2) s2 = v;
    CHECK(s2 != NULL);
    if (s2) {
      const char *cond = json_string_value(json_object_get(s2, "condition"));
      CHECK(cond && (!strcmp(cond, "good") || !strcmp(cond, "watch") || !strcmp(cond, "alert")));
      CHECK(json_is_true(json_object_get(s2, "calibrated")));
      CHECK(json_integer_value(json_object_get(s2, "passages")) == (json_int_t)nc2);
      CHECK(json_integer_value(json_object_get(s2, "baseline_passages")) ==
            (json_int_t)count_records(rec_b, "_span2_"));
      CHECK(json_integer_value(json_object_get(s2, "passages_rejected")) == 0);
    }
    json_decref(res);
  }
  /* a period without passages */
  ao.period = "2026-10";
  CHECK(sw_pipeline_assess(&ctx, &ao, NULL) == SW_EDATA);

  /* a baseline of several periods (issue 17): a range holding both months; the
   * passages of both are the baseline's, and a period inside it is assessed against it */
  co.baseline = BASELINE ".." LATER;
  st = sw_pipeline_calibrate(&ctx, &co, &cr);
  if (st != SW_OK) fprintf(stderr, "calibrate %s: %s\n", co.baseline, ctx.msg);
  CHECK(st == SW_OK && cr.n_calibrated == 1);
  ao.period = LATER;
  ao.baseline = BASELINE ".." LATER;
  res = NULL;
  CHECK(sw_pipeline_assess(&ctx, &ao, &res) == SW_OK);
  if (res) {
    CHECK_STR(json_string_value(json_object_get(res, "baseline")), BASELINE ".." LATER);
    json_t *s2 = NULL, *v;
    size_t i;
    json_array_foreach(json_object_get(res, "spans"), i,
                       v) if (json_integer_value(json_object_get(v, "span")) == 2) s2 = v;
    CHECK(s2 && json_integer_value(json_object_get(s2, "baseline_passages")) ==
                    (json_int_t)(count_records(rec_b, "_span2_") + nc2));
    json_decref(res);
  }
  /* a list naming a month without passages still takes the others' */
  co.baseline = "2026-10," BASELINE;
  CHECK(sw_pipeline_calibrate(&ctx, &co, &cr) == SW_OK);
  co.baseline = "2026-09..2026-13";
  CHECK(sw_pipeline_calibrate(&ctx, &co, NULL) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "2026-13");
  sw_config_destroy(cfg);
}

int main(void) {
  snprintf(root, sizeof root, "/tmp/sw-test-pipeline-XXXXXX");
  if (!mkdtemp(root)) {
    perror("mkdtemp");
    return 1;
  }
  test_pipeline();
  sw_remove_tree(root);
  return check_summary();
}
