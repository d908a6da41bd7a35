/* ingest: records in, features out, kept in the SQLite archive. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sw_pipeline.h"

void sw_ingest_options_init(sw_ingest_options_t *o) {
  memset(o, 0, sizeof *o);
  o->jobs = sysconf(_SC_NPROCESSORS_ONLN);
}

static sw_status_t ingest(sw_ctx_t *ctx, const sw_config_t *cfg, const char *archive, const char *const *paths,
                          size_t n_paths, long jobs, const sw_ingest_filter_t *filter, sw_ingest_stats_t *stats) {
  sw_train_library_t *lib = NULL;
  sw_bridge_model_t *model = NULL;
  sw_extractor_t *x[SW_INGEST_MAX_WORKERS] = {NULL};
  if (jobs < 1) jobs = 1;
  if (jobs > SW_INGEST_MAX_WORKERS) jobs = SW_INGEST_MAX_WORKERS;
  sw_archive_t *a = NULL;
  sw_status_t st = sw_train_library_load(ctx, &lib);
  if (st == SW_OK) st = sw_bridge_model_create(ctx, cfg, NULL, 0, &model);
  if (st == SW_OK) {
    sw_feature_options_t fo;
    sw_feature_options_default(&fo);
    /* records of up to ten minutes at the configured rate */
    size_t max_samples = (size_t)(cfg->records.rate_hz * 600.0);
    /* one extractor per worker, made here: their FFTW plans must not be made in threads */
    for (long k = 0; st == SW_OK && k < jobs; k++) st = sw_extractor_create(ctx, model, lib, &fo, max_samples, &x[k]);
  }
  if (st == SW_OK) st = sw_archive_open(ctx, archive, &a);
  if (st == SW_OK) st = sw_ingest_paths(ctx, a, x, (size_t)jobs, cfg, filter, paths, n_paths, stats);
  if (st == SW_OK)
    sw_log(ctx, SW_LOG_INFO, "%zu record files (%.1f MB): %zu passages ingested, %zu already archived, %zu rejected",
           stats->files, (double)stats->bytes / 1e6, stats->ingested, stats->duplicates, stats->rejected);
  sw_archive_close(a);
  for (long k = 0; k < jobs; k++) sw_extractor_destroy(x[k]);
  sw_bridge_model_destroy(model);
  sw_train_library_destroy(lib);
  return st;
}

sw_status_t sw_pipeline_ingest(sw_ctx_t *ctx, const sw_ingest_options_t *o, sw_ingest_stats_t *stats) {
  if (o->config) return ingest(ctx, o->config, o->archive, o->paths, o->n_paths, o->jobs, o->filter, stats);
  sw_config_t *cfg = NULL;
  sw_status_t st = sw_pipeline_load_config(ctx, o->config_path, &cfg);
  if (st == SW_OK) st = ingest(ctx, cfg, o->archive, o->paths, o->n_paths, o->jobs, o->filter, stats);
  sw_config_destroy(cfg);
  return st;
}
