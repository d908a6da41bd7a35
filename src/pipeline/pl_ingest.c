/* ingest: records in, features out, kept in the SQLite archive. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "pipeline-private.h"

void sw_ingest_options_init(sw_ingest_options_t *o) {
  memset(o, 0, sizeof *o);
  o->jobs = sysconf(_SC_NPROCESSORS_ONLN);
}

sw_status_t sw_pipeline_ingest(sw_ctx_t *ctx, const sw_ingest_options_t *o, sw_ingest_stats_t *stats) {
  pl_setup_t s;
  sw_extractor_t *x[SW_INGEST_MAX_WORKERS] = {NULL};
  long jobs = o->jobs < 1 ? 1 : o->jobs > SW_INGEST_MAX_WORKERS ? SW_INGEST_MAX_WORKERS : o->jobs;
  sw_archive_t *a = NULL;
  sw_status_t st = pl_setup_open(ctx, &s, o->config, o->config_path, PL_TRAINS | PL_MODEL);
  const sw_config_t *cfg = s.cfg;
  if (st == SW_OK) {
    sw_feature_options_t fo;
    sw_feature_options_default(&fo);
    /* records of up to ten minutes at the configured rate */
    size_t max_samples = (size_t)(cfg->records.rate_hz * 600.0);
    /* one extractor per worker, made here: their FFTW plans must not be made in threads */
    for (long k = 0; st == SW_OK && k < jobs; k++)
      st = sw_extractor_create(ctx, s.model, s.lib, &fo, max_samples, &x[k]);
  }
  if (st == SW_OK) st = sw_archive_open(ctx, o->archive, &a);
  if (st == SW_OK) st = sw_ingest_paths(ctx, a, x, (size_t)jobs, cfg, o->filter, o->paths, o->n_paths, stats);
  if (st == SW_OK)
    sw_log(ctx, SW_LOG_INFO,
           "%zu record files (%.1f MB): %zu passages ingested, %zu already archived, %zu rejected",
           stats->files, (double)stats->bytes / 1e6, stats->ingested, stats->duplicates, stats->rejected);
  sw_archive_close(a);
  for (long k = 0; k < jobs; k++)
    sw_extractor_destroy(x[k]);
  pl_setup_close(&s);
  return st;
}
