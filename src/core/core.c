/* Status table, error context, logging and checked allocation. */
#include "sw_core.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static const struct {
  const char *name;
  int code;
  const char *msg;
} status_table[] = {
#define SW_X_ROW(name, code, msg) {#name, code, msg},
    SW_STATUS_MAP(SW_X_ROW)
#undef SW_X_ROW
};

const char *sw_status_text(sw_status_t s) {
  if ((unsigned)s >= SW_STATUS_COUNT) return sw_msg("unknown status");
  return sw_msg(status_table[s].msg);
}

const char *sw_status_name(sw_status_t s) {
  if ((unsigned)s >= SW_STATUS_COUNT) return "SW_UNKNOWN";
  return status_table[s].name;
}

int sw_status_exit_code(sw_status_t s) {
  if ((unsigned)s >= SW_STATUS_COUNT) return 70;
  return status_table[s].code;
}

void sw_ctx_init(sw_ctx_t *ctx) {
  memset(ctx, 0, sizeof *ctx);
  ctx->status = SW_OK;
  ctx->verbosity = SW_NORMAL;
  ctx->log = stderr;
}

void sw_ctx_clear(sw_ctx_t *ctx) {
  ctx->status = SW_OK;
  ctx->msg[0] = '\0';
}

sw_status_t sw_vfail(sw_ctx_t *ctx, sw_status_t code, const char *fmt, va_list ap) {
  if (ctx) {
    ctx->status = code;
    vsnprintf(ctx->msg, sizeof ctx->msg, sw_msg(fmt), ap);
  }
  return code;
}

sw_status_t sw_fail(sw_ctx_t *ctx, sw_status_t code, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  sw_vfail(ctx, code, fmt, ap);
  va_end(ap);
  return code;
}

sw_status_t sw_fail_prefix(sw_ctx_t *ctx, const char *fmt, ...) {
  if (!ctx) return SW_ESOFTWARE;
  char prefix[SW_MSG_MAX];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(prefix, sizeof prefix, sw_msg(fmt), ap);
  va_end(ap);
  size_t np = strlen(prefix), no = strlen(ctx->msg);
  if (np + 2 + no >= sizeof ctx->msg) no = sizeof ctx->msg - 1 - (np + 2 < sizeof ctx->msg ? np + 2 : 0);
  if (np + 2 >= sizeof ctx->msg) return ctx->status;
  memmove(ctx->msg + np + 2, ctx->msg, no);
  memcpy(ctx->msg, prefix, np);
  ctx->msg[np] = ':';
  ctx->msg[np + 1] = ' ';
  ctx->msg[np + 2 + no] = '\0';
  return ctx->status;
}

void sw_log(const sw_ctx_t *ctx, sw_log_level_t level, const char *fmt, ...) {
  if (!ctx || !ctx->log) return;
  int need;
  switch (level) {
  case SW_LOG_ERROR: need = SW_QUIET; break;
  case SW_LOG_WARN:
  case SW_LOG_INFO: need = SW_NORMAL; break;
  default: need = SW_VERBOSE; break;
  }
  if ((int)ctx->verbosity < need) return;
  const char *tag = level == SW_LOG_ERROR  ? sw_msg("error: ")
                    : level == SW_LOG_WARN ? sw_msg("warning: ")
                                           : "";
  fprintf(ctx->log, "strainwatch: %s", tag);
  va_list ap;
  va_start(ap, fmt);
  vfprintf(ctx->log, sw_msg(fmt), ap);
  va_end(ap);
  fputc('\n', ctx->log);
}

void *sw_calloc(sw_ctx_t *ctx, size_t n, size_t size) {
  if (n == 0 || size == 0) {
    n = 1;
    size = 1;
  }
  if (n > SIZE_MAX / size) {
    sw_fail(ctx, SW_ENOMEM, "allocation of %zu x %zu bytes overflows", n, size);
    return NULL;
  }
  void *p = calloc(n, size);
  if (!p) sw_fail(ctx, SW_ENOMEM, "out of memory allocating %zu bytes", n * size);
  return p;
}

void *sw_realloc(sw_ctx_t *ctx, void *p, size_t n, size_t size) {
  if (n == 0 || size == 0) {
    n = 1;
    size = 1;
  }
  if (n > SIZE_MAX / size) {
    sw_fail(ctx, SW_ENOMEM, "allocation of %zu x %zu bytes overflows", n, size);
    return NULL;
  }
  void *q = realloc(p, n * size);
  if (!q) sw_fail(ctx, SW_ENOMEM, "out of memory allocating %zu bytes", n * size);
  return q;
}

char *sw_strdup(sw_ctx_t *ctx, const char *s) {
  size_t n = strlen(s) + 1;
  char *d = sw_calloc(ctx, n, 1);
  if (d) memcpy(d, s, n);
  return d;
}

extern const sw_asset_t core_assets[];

const sw_asset_t *sw_asset_table(void) { return core_assets; }

const sw_asset_t *sw_asset_find(const char *name) {
  for (const sw_asset_t *a = core_assets; a->name; a++)
    if (strcmp(a->name, name) == 0) return a;
  return NULL;
}

const char *sw_version(void) { return SW_VERSION; }

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

void sw_sort_doubles(double *v, size_t n) {
  if (n > 1) qsort(v, n, sizeof *v, cmp_double);
}

void sw_format_double(char *buf, size_t n, double x) {
  /* whole numbers of ordinary size read better without an exponent */
  if (x == floor(x) && fabs(x) < 1e15) {
    snprintf(buf, n, "%.0f", x);
    if (strcmp(buf, "-0") == 0) snprintf(buf, n, "0");
    return;
  }
  for (int prec = 1; prec <= 17; prec++) {
    snprintf(buf, n, "%.*g", prec, x);
    if (strtod(buf, NULL) == x) return;
  }
}
