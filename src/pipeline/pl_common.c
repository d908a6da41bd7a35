/* What the stages share: the configuration and the time of "generated". */
#include <time.h>

#include "sw_pipeline.h"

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
