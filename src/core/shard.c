/* Shards: which work units of a fixed list one task of a split job does, from the
 * command line ("I/N") or a Slurm array task's environment. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "sw_core.h"

static bool parse_uint(const char *s, unsigned long *v) {
  if (!s || *s < '0' || *s > '9') return false;
  char *end;
  errno = 0;
  *v = strtoul(s, &end, 10);
  return errno == 0 && *end == '\0' && *v <= 1000000000ul;
}

sw_status_t sw_shard_parse(sw_ctx_t *ctx, const char *s, sw_shard_t *out) {
  unsigned long i = 0, n = 0;
  const char *slash = s ? strchr(s, '/') : NULL;
  char head[24];
  bool ok = slash && (size_t)(slash - s) < sizeof head;
  if (ok) {
    memcpy(head, s, (size_t)(slash - s));
    head[slash - s] = '\0';
    ok = parse_uint(head, &i) && parse_uint(slash + 1, &n);
  }
  if (!ok || n < 1 || n > SW_SHARD_MAX || i < 1 || i > n)
    return sw_fail(ctx, SW_EUSAGE, "--shard %s: expected I/N with 1 <= I <= N <= %d, e.g. 2/8", s ? s : "",
                   SW_SHARD_MAX);
  out->index = (unsigned)(i - 1);
  out->count = (unsigned)n;
  return SW_OK;
}

static sw_status_t env_uint(sw_ctx_t *ctx, const char *name, unsigned long *v, bool *set) {
  const char *e = getenv(name);
  *set = e && *e;
  if (!*set) return SW_OK;
  if (!parse_uint(e, v)) return sw_fail(ctx, SW_EUSAGE, "%s=\"%s\": expected a whole number", name, e);
  return SW_OK;
}

sw_status_t sw_shard_from_env(sw_ctx_t *ctx, sw_shard_t *out, bool *found) {
  *found = false;
  unsigned long id = 0, cnt = 0, lo = 0, hi = 0;
  bool has_id, has_cnt, has_lo, has_hi;
  sw_status_t st = env_uint(ctx, "SLURM_ARRAY_TASK_ID", &id, &has_id);
  if (st || !has_id) return st;
  if ((st = env_uint(ctx, "SLURM_ARRAY_TASK_COUNT", &cnt, &has_cnt)) ||
      (st = env_uint(ctx, "SLURM_ARRAY_TASK_MIN", &lo, &has_lo)) ||
      (st = env_uint(ctx, "SLURM_ARRAY_TASK_MAX", &hi, &has_hi)))
    return st;
  if (!has_lo) lo = 0;
  if (!has_cnt) {
    if (!has_lo || !has_hi || hi < lo)
      return sw_fail(ctx, SW_EUSAGE,
                     "SLURM_ARRAY_TASK_ID=%lu without SLURM_ARRAY_TASK_COUNT or SLURM_ARRAY_TASK_MIN/MAX: "
                     "cannot tell this task's share; give --shard I/N",
                     id);
    cnt = hi - lo + 1;
  }
  if (cnt < 1 || cnt > SW_SHARD_MAX || id < lo || id - lo >= cnt)
    return sw_fail(ctx, SW_EUSAGE,
                   "SLURM_ARRAY_TASK_ID=%lu does not fit an array of %lu task(s) from %lu "
                   "(an array with gaps or steps, or one element resubmitted alone): give --shard I/N",
                   id, cnt, lo);
  out->index = (unsigned)(id - lo);
  out->count = (unsigned)cnt;
  *found = true;
  return SW_OK;
}

bool sw_shard_has(const sw_shard_t *sh, size_t k) { return sh->count <= 1 || k % sh->count == sh->index; }
