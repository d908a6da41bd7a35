/* The demo: the whole pipeline on the built-in bridge and nothing else — a healthy
 * baseline month and a later month with degradation on span 2 simulated, ingested,
 * calibrated, assessed and reported — by running the stages themselves in order, so
 * the demo shows exactly what they do. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sw_pipeline.h"

#define DEMO_PATH_MAX 4096

/* The scenario: the paper's working-condition style, on the preset. */
static const char *const demo_damage[] = {"span=2,x=16.3,length=1,alpha=0.30",
                                          "span=2,x=4.3,length=1,alpha=0.15"};

static int dir_is_empty_or_absent(const char *path) {
  struct stat st;
  if (stat(path, &st) != 0) return errno == ENOENT;
  if (!S_ISDIR(st.st_mode)) return 0;
  char probe[DEMO_PATH_MAX + 16];
  snprintf(probe, sizeof probe, "%s/archive.db", path);
  /* an empty folder, or one without a demo's archive, is used */
  return access(probe, F_OK) != 0;
}

void sw_demo_options_init(sw_demo_options_t *o) {
  memset(o, 0, sizeof *o);
  o->out_dir = "strainwatch-demo";
}

/* Announces a step on stderr (an xgettext keyword: its format is translated here): its name, in the messages'
 * language, into what (the failed step's when it fails), shown unless quiet. */
static void demo_step(const sw_ctx_t *ctx, char what[SW_DEMO_STEP_MAX], const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void demo_step(const sw_ctx_t *ctx, char what[SW_DEMO_STEP_MAX], const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, SW_DEMO_STEP_MAX, sw_msg(fmt), ap);
  va_end(ap);
  if (ctx->verbosity >= SW_NORMAL) fprintf(stderr, sw_msg("strainwatch demo: %s\n"), what);
}

sw_status_t sw_pipeline_demo(sw_ctx_t *ctx, const sw_demo_options_t *o, sw_demo_result_t *result) {
  sw_demo_result_t dummy;
  if (!result) result = &dummy;
  result->failed_step[0] = '\0';
  result->rejected = false;
  const char *out = o->out_dir;
  if (strlen(out) > DEMO_PATH_MAX - 64) return sw_fail(ctx, SW_EUSAGE, "-o: path too long");
  if (!dir_is_empty_or_absent(out))
    return sw_fail(
        ctx, SW_ECANTCREAT,
        "%s: holds an earlier demo (archive.db) or is not a folder; remove it or give another -o DIR", out);
  if (mkdir(out, 0777) != 0 && errno != EEXIST)
    return sw_fail(ctx, SW_ECANTCREAT, "%s: cannot create: %s", out, strerror(errno));

  char rec_b[DEMO_PATH_MAX], rec_c[DEMO_PATH_MAX], arch[DEMO_PATH_MAX], rec[DEMO_PATH_MAX],
      rep[DEMO_PATH_MAX];
  snprintf(rec, sizeof rec, "%s/records", out);
  snprintf(rec_b, sizeof rec_b, "%s/records/%s", out, SW_DEMO_BASELINE);
  snprintf(rec_c, sizeof rec_c, "%s/records/%s", out, SW_DEMO_PERIOD);
  snprintf(arch, sizeof arch, "%s/archive.db", out);
  snprintf(rep, sizeof rep, "%s/reports", out);
  /* the steps' own output (the paths they write) is not shown: the demo prints its summary */
  sw_simulate_options_t sim;
  sw_simulate_options_init(&sim);
  sim.out_dir = rec_b, sim.period = SW_DEMO_BASELINE, sim.passages = SW_DEMO_PASSAGES, sim.seed = 1;
  sim.progress = o->progress, sim.thread_init = o->thread_init;
  char what[SW_DEMO_STEP_MAX];
  demo_step(ctx, what, "simulating the healthy month %s", SW_DEMO_BASELINE);
  sw_status_t st = sw_pipeline_simulate(ctx, &sim);
  if (st == SW_OK) {
    sim.out_dir = rec_c, sim.period = SW_DEMO_PERIOD, sim.seed = 2;
    sim.damage = demo_damage, sim.n_damage = sizeof demo_damage / sizeof demo_damage[0];
    demo_step(ctx, what, "simulating %s, degraded: 30 %% at 16.3 m, 15 %% at 4.3 m", SW_DEMO_PERIOD);
    st = sw_pipeline_simulate(ctx, &sim);
  }
  if (st == SW_OK) {
    const char *paths[1] = {rec};
    sw_ingest_options_t io;
    sw_ingest_options_init(&io);
    io.archive = arch, io.paths = paths, io.n_paths = 1;
    sw_ingest_stats_t stats;
    demo_step(ctx, what, "ingesting the records");
    st = sw_pipeline_ingest(ctx, &io, &stats);
    /* a record rejected stops the demo (the records are its own) */
    if (st == SW_OK && stats.rejected) {
      memcpy(result->failed_step, what, sizeof what);
      result->rejected = true;
      return SW_OK;
    }
  }
  if (st == SW_OK) {
    sw_calibrate_options_t co;
    sw_calibrate_options_init(&co);
    co.archive = arch, co.baseline = SW_DEMO_BASELINE, co.progress = o->progress;
    demo_step(ctx, what, "calibrating span 2 on %s", SW_DEMO_BASELINE);
    st = sw_pipeline_calibrate(ctx, &co, NULL);
  }
  sw_report_options_t ro;
  sw_report_options_init(&ro);
  ro.archive = arch, ro.out_dir = rep;
  if (st == SW_OK) {
    ro.period = SW_DEMO_BASELINE;
    demo_step(ctx, what, "assessing and reporting %s", SW_DEMO_BASELINE);
    st = sw_pipeline_report(ctx, &ro, NULL);
  }
  if (st == SW_OK) {
    ro.period = SW_DEMO_PERIOD;
    demo_step(ctx, what, "assessing and reporting %s", SW_DEMO_PERIOD);
    st = sw_pipeline_report(ctx, &ro, NULL);
  }
  if (st != SW_OK) {
    memcpy(result->failed_step, what, sizeof what);
    return st;
  }
  if (o->out)
    fprintf(o->out, "%s/yang-zhuang/span-2/%s/\n%s/yang-zhuang/span-2/%s/\n", rep, SW_DEMO_BASELINE, rep,
            SW_DEMO_PERIOD);
  if (ctx->verbosity >= SW_NORMAL)
    fprintf(
        stderr,
        sw_msg(
            "strainwatch demo: done. The reports are in %s/yang-zhuang/span-2/ (%s healthy, %s degraded);\n"
            "  start with report.pdf of %s.\n"),
        rep, SW_DEMO_BASELINE, SW_DEMO_PERIOD, SW_DEMO_PERIOD);
  return SW_OK;
}
