/* Shared by the pipeline's stages, not part of its API (sw_pipeline.h). */
#ifndef SW_PIPELINE_PRIVATE_H
#define SW_PIPELINE_PRIVATE_H

#include "sw_pipeline.h"

/* What a stage works on, set up in one order and torn down in one place: the
 * configuration (the caller's, or loaded from a path or the built-in preset), and as
 * asked, the train library, the bridge model and the design-code table. */
typedef struct pl_setup {
  const sw_config_t *cfg; /* the caller's or own */
  sw_config_t *own;       /* loaded here (NULL when the caller gave one) */
  sw_train_library_t *lib;
  sw_bridge_model_t *model;
  sw_code_table_t *codes;
  sw_sn_table_t *sn; /* the S-N curves of assets/codes/fatigue-sn.yaml, with the codes */
} pl_setup_t;

enum { PL_TRAINS = 1u, PL_MODEL = 2u, PL_CODES = 4u };

/* Fills s: cfg when not NULL, else the configuration at config_path (NULL: the
 * built-in preset); then the parts of `what` (PL_*), in the order trains, model,
 * codes. On failure the parts made so far stay in s for pl_setup_close. */
sw_status_t pl_setup_open(sw_ctx_t *ctx, pl_setup_t *s, const sw_config_t *cfg, const char *config_path,
                          unsigned what);
/* Opens the archive at path for reading what is in it: SW_ENOINPUT "PATH: no such
 * archive (ingest creates it)" when there is no file, and none is created. */
sw_status_t pl_archive_open_existing(sw_ctx_t *ctx, const char *path, sw_archive_t **a);

/* Destroys what pl_setup_open made (not the caller's configuration). */
void pl_setup_close(pl_setup_t *s);

/* ---- run's night summary (pl_summary.c) ---- */

/* What the summary collects while run works: the ingest's counts and the lists of
 * the summary's keys (README, "The night's summary"). */
typedef struct pl_summary {
  json_t *root;
  json_t *spans, *rejected, *assessed, *changed, *notified, *waiting, *errors;
  size_t files, passages, duplicates, n_rejected, skipped;
  char name[128]; /* the bridge's or the line's */
} pl_summary_t;

sw_status_t pl_summary_init(sw_ctx_t *ctx, pl_summary_t *s);
void pl_summary_free(pl_summary_t *s);
/* A JSON string of s, any byte outside ASCII as '?' when s is not UTF-8. */
json_t *pl_json_text(const char *s);
/* Appends an error's message (s may be NULL). */
void pl_summary_error(pl_summary_t *s, const char *msg);
/* Where the summary goes: the option's path, else OUT/run-summary.json (a shard
 * I/N: OUT/run-summary-I-of-N.json). */
sw_status_t pl_summary_path(sw_ctx_t *ctx, const sw_run_options_t *o, char *buf, size_t n);
/* Writes it there atomically. */
sw_status_t pl_summary_write(sw_ctx_t *ctx, const sw_run_options_t *o, const sw_run_result_t *r,
                             pl_summary_t *s);

/* An archive's passages per span and period and its last rejection, before an
 * ingest, so that what the ingest added can be told. */
typedef struct pl_ingest_mark {
  sw_period_info_t *periods;
  size_t n_periods;
  long long last_rejection;
} pl_ingest_mark_t;

sw_status_t pl_ingest_mark(sw_ctx_t *ctx, const char *archive, pl_ingest_mark_t *m);
void pl_ingest_mark_free(pl_ingest_mark_t *m);
/* Adds the ingest's counts, the passages it added per span and period and the
 * records it rejected (since m) to s. */
sw_status_t pl_ingest_since(sw_ctx_t *ctx, const char *archive, const char *bridge, const pl_ingest_mark_t *m,
                            const sw_ingest_stats_t *stats, pl_summary_t *s);

#endif
