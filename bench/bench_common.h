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

#endif
