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

/* The weighing's influence lines of span from its latest calibration (issue 21), on
 * every extractor; the model's without one (or one stored before the influence-line
 * calibration). */
static sw_status_t weighing_lines(sw_ctx_t *ctx, sw_archive_t *a, const sw_bridge_model_t *model,
                                  unsigned span, sw_extractor_t *const *x, size_t n) {
  if (!model->spans[span - 1].n_sensors) return SW_OK;
  bool found = false;
  char base[SW_ID_MAX], *json = NULL;
  sw_status_t st =
      sw_archive_get_calibration(ctx, a, model->name, span, NULL, &found, base, sizeof base, &json);
  if (st != SW_OK || !found) return st;
  sw_span_calibration_t cal = {0};
  st = sw_span_calibration_from_json(ctx, json, &cal);
  free(json);
  size_t nc = 0;
  for (size_t j = 0; st == SW_OK && j < cal.infl.n_lines; j++)
    nc += cal.infl.line[j].calibrated;
  for (size_t k = 0; st == SW_OK && cal.infl.n_lines && k < n; k++)
    st = sw_extractor_set_weighing_lines(ctx, x[k], span, &cal.infl);
  if (st == SW_OK && cal.infl.n_lines)
    sw_log(
        ctx, SW_LOG_INFO,
        "span %u: weighing with the influence lines of the calibration against %s: %zu calibrated, %zu the "
        "updated model's",
        span, base, nc, cal.infl.n_lines - nc);
  sw_span_calibration_free(&cal);
  return st;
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
    st = sw_extractor_create(ctx, s.model, s.lib, &fo, max_samples, &x[0]);
    for (long k = 1; st == SW_OK && k < jobs; k++)
      st = sw_extractor_create_like(ctx, x[0], &x[k]);
  }
  if (st == SW_OK) st = sw_archive_open(ctx, o->archive, &a);
  for (size_t i = 0; st == SW_OK && i < s.model->n_spans; i++)
    st = weighing_lines(ctx, a, s.model, (unsigned)(i + 1), x, (size_t)jobs);
  if (st == SW_OK) st = sw_ingest_paths(ctx, a, x, (size_t)jobs, cfg, o->filter, o->paths, o->n_paths, stats);
  if (st == SW_OK)
    sw_log(ctx, SW_LOG_INFO,
           "%zu record files (%.1f MB): %zu passages ingested, %zu already archived, %zu rejected",
           stats->files, (double)stats->bytes / 1e6, stats->ingested, stats->duplicates, stats->rejected);
  sw_archive_close(a);
  for (long k = jobs - 1; k >= 0; k--) /* x[0] last: the others share its tables */
    sw_extractor_destroy(x[k]);
  pl_setup_close(&s);
  return st;
}
