/* What the stages share: the configuration and what is built from it, and the time
 * of "generated". */
#include <string.h>
#include <time.h>

#include "pipeline-private.h"

sw_status_t sw_pipeline_load_config(sw_ctx_t *ctx, const char *path, sw_config_t **out) {
  if (path) return sw_config_load_file(ctx, path, out);
  return sw_config_load_preset(ctx, SW_CONFIG_DEFAULT_PRESET, out);
}

/* The time of {generated}: SOURCE_DATE_EPOCH when set (the same bytes on a rerun),
 * otherwise now. SW_EUSAGE when it is malformed. */
sw_status_t sw_pipeline_generated_time(sw_ctx_t *ctx, char *buf, size_t n) {
  long long sde;
  bool set;
  sw_status_t st = sw_source_date(ctx, &sde, &set);
  if (st) return st;
  time_t t = set ? (time_t)sde : time(NULL);
  struct tm tm;
  if (!gmtime_r(&t, &tm)) return sw_fail(ctx, SW_EUSAGE, "the time %lld is out of range", (long long)t);
  strftime(buf, n, "%Y-%m-%d %H:%M UTC", &tm);
  return SW_OK;
}

sw_status_t pl_setup_open(sw_ctx_t *ctx, pl_setup_t *s, const sw_config_t *cfg, const char *config_path,
                          unsigned what) {
  memset(s, 0, sizeof *s);
  sw_status_t st = SW_OK;
  if (cfg) {
    s->cfg = cfg;
  } else {
    st = sw_pipeline_load_config(ctx, config_path, &s->own);
    s->cfg = s->own;
  }
  if (st == SW_OK && (what & PL_TRAINS)) st = sw_train_library_load(ctx, &s->lib);
  if (st == SW_OK && (what & PL_MODEL)) st = sw_bridge_model_create(ctx, s->cfg, NULL, 0, &s->model);
  if (st == SW_OK && (what & PL_CODES)) st = sw_code_table_load(ctx, NULL, &s->codes);
  if (st == SW_OK && (what & PL_CODES)) st = sw_sn_table_load(ctx, NULL, &s->sn);
  return st;
}

void pl_setup_close(pl_setup_t *s) {
  sw_code_table_destroy(s->codes);
  sw_sn_table_destroy(s->sn);
  sw_bridge_model_destroy(s->model);
  sw_train_library_destroy(s->lib);
  sw_config_destroy(s->own);
  memset(s, 0, sizeof *s);
}

sw_status_t pl_archive_open_existing(sw_ctx_t *ctx, const char *path, sw_archive_t **a) {
  *a = NULL;
  FILE *probe = fopen(path, "rb");
  if (!probe) return sw_fail(ctx, SW_ENOINPUT, "%s: no such archive (ingest creates it)", path);
  fclose(probe);
  return sw_archive_open(ctx, path, a);
}
