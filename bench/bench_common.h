/* Shared by the benchmarks (included, not compiled alone): what several of them do
 * on the way to what they measure. */
#ifndef SW_BENCH_COMMON_H
#define SW_BENCH_COMMON_H

#include <time.h>

#include "sw_pipeline.h"

/* The calling thread's CPU time (s): what a comparison of two computations should use
 * on a machine that other work keeps busy (the wall clock then measures the others). */
static inline double bench_cpu_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Ingests every record under dir into the archive at arch with cfg, on two threads. */
static inline sw_status_t bench_ingest_dir(sw_ctx_t *ctx, const sw_config_t *cfg, const char *dir,
                                           const char *arch, sw_ingest_stats_t *stats) {
  sw_ingest_options_t io;
  sw_ingest_options_init(&io);
  const char *paths[] = {dir};
  io.config = cfg;
  io.archive = arch;
  io.paths = paths;
  io.n_paths = 1;
  io.jobs = 2;
  return sw_pipeline_ingest(ctx, &io, stats);
}

/* The built-in train library, the bridge model of a configuration and a passage
 * feature extractor over them with the default options: what the benchmarks of the
 * passage features time against. */
typedef struct bench_extractor {
  sw_train_library_t *lib;
  sw_bridge_model_t *model;
  sw_extractor_t *ex;
} bench_extractor_t;

/* b's parts for cfg, the extractor for records of up to max_samples; on failure
 * the status (ctx->msg), what was made left for bench_extractor_close. */
static inline sw_status_t bench_extractor_open(sw_ctx_t *ctx, const sw_config_t *cfg, size_t max_samples,
                                               bench_extractor_t *b) {
  b->lib = NULL, b->model = NULL, b->ex = NULL;
  sw_feature_options_t fo;
  sw_feature_options_default(&fo);
  sw_status_t st = sw_train_library_load(ctx, &b->lib);
  if (st == SW_OK) st = sw_bridge_model_create(ctx, cfg, NULL, 0, &b->model);
  if (st == SW_OK) st = sw_extractor_create(ctx, b->model, b->lib, &fo, max_samples, &b->ex);
  return st;
}

static inline void bench_extractor_close(bench_extractor_t *b) {
  sw_extractor_destroy(b->ex);
  sw_bridge_model_destroy(b->model);
  sw_train_library_destroy(b->lib);
}

#endif
