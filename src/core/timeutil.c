/* UTC time stamps and monitoring-period ids, without the process time zone: all
 * conversions use days-from-civil arithmetic (H. Hinnant's algorithm). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <time.h>

#include "sw_core.h"

/* Days since 1970-01-01 of a proleptic Gregorian date. */
static long long days_from_civil(long long y, unsigned m, unsigned d) {
  y -= m <= 2;
  long long era = (y >= 0 ? y : y - 399) / 400;
  unsigned yoe = (unsigned)(y - era * 400);
  unsigned doy = (153 * (m + (m > 2 ? (unsigned)-3 : 9)) + 2) / 5 + d - 1;
  unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + (long long)doe - 719468;
}

static void civil_from_days(long long z, long long *y, unsigned *m, unsigned *d) {
  z += 719468;
  long long era = (z >= 0 ? z : z - 146096) / 146097;
  unsigned doe = (unsigned)(z - era * 146097);
  unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  long long yy = (long long)yoe + era * 400;
  unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  unsigned mp = (5 * doy + 2) / 153;
  *d = doy - (153 * mp + 2) / 5 + 1;
  *m = mp < 10 ? mp + 3 : mp - 9;
  *y = yy + (*m <= 2);
}

static long long floor_div(long long a, long long b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/* Monday of ISO week 1 of year y, in days. */
static long long iso_week1_monday(long long y) {
  long long jan4 = days_from_civil(y, 1, 4);
  long long wd = ((jan4 % 7) + 7 + 3) % 7; /* 1970-01-01 was a Thursday: Monday = 0 */
  return jan4 - wd;
}

void sw_time_format_utc(long long t, char *buf, size_t n) {
  long long days = floor_div(t, 86400), sec = t - days * 86400;
  long long y;
  unsigned m, d;
  civil_from_days(days, &y, &m, &d);
  snprintf(buf, n, "%04lld-%02u-%02uT%02lld:%02lld:%02lldZ", y, m, d, sec / 3600, (sec / 60) % 60, sec % 60);
}

sw_status_t sw_time_parse_utc(sw_ctx_t *ctx, const char *s, long long *t, double *frac_s) {
  int y, mo, d, h, mi, se, used = 0;
  if (sscanf(s, "%4d-%2d-%2dT%2d:%2d:%2d%n", &y, &mo, &d, &h, &mi, &se, &used) != 6 || used != 19)
    return sw_fail(ctx, SW_EDATA, "'%s' is not a UTC time, expected YYYY-MM-DDTHH:MM:SSZ", s);
  double frac = 0;
  const char *p = s + 19;
  if (*p == '.') {
    char *end;
    frac = strtod(p, &end);
    p = end;
  }
  if (strcmp(p, "Z") != 0 || mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || se > 60 || y < 1970)
    return sw_fail(ctx, SW_EDATA, "'%s' is not a UTC time, expected YYYY-MM-DDTHH:MM:SSZ", s);
  long long days = days_from_civil(y, (unsigned)mo, (unsigned)d);
  long long yy;
  unsigned mm, dd;
  civil_from_days(days, &yy, &mm, &dd);
  if (mm != (unsigned)mo || dd != (unsigned)d) return sw_fail(ctx, SW_EDATA, "'%s': no such date", s);
  *t = days * 86400 + h * 3600 + mi * 60 + se;
  if (frac_s) *frac_s = frac;
  return SW_OK;
}

int sw_time_zone_parse(const char *s, int *zone_s) {
  if (strcmp(s, "UTC") == 0 || strcmp(s, "Z") == 0) {
    *zone_s = 0;
    return 0;
  }
  if (s[0] != '+' && s[0] != '-') return -1;
  const char *p = s + 1;
  int dig[4], n = 0;
  for (; *p && n < 4; p++) {
    if (*p == ':' && n == 2 && p[1]) continue;
    if ((unsigned)(*p - '0') >= 10) return -1;
    dig[n++] = *p - '0';
  }
  if (*p || (n != 2 && n != 4)) return -1;
  int h = dig[0] * 10 + dig[1], m = n == 4 ? dig[2] * 10 + dig[3] : 0;
  if (h > 18 || m > 59 || (h == 18 && m > 0)) return -1;
  *zone_s = (s[0] == '-' ? -1 : 1) * (h * 3600 + m * 60);
  return 0;
}

/* Whether id has digits wherever the pattern has '9' and the pattern's other
 * characters elsewhere: sscanf alone would take " 5" and "+5" for numbers, and a
 * period id names a folder of the reports. */
static bool matches(const char *id, const char *pattern) {
  for (; *pattern; id++, pattern++)
    if (*pattern == '9' ? !(*id >= '0' && *id <= '9') : *id != *pattern) return false;
  return *id == '\0';
}

sw_status_t sw_period_parse(sw_ctx_t *ctx, const char *id, long long *start, long long *end,
                            sw_period_unit_t *unit) {
  int y, a, b, used = 0;
  if (!matches(id, "9999-W99") && !matches(id, "9999-99-99") && !matches(id, "9999-99"))
    return sw_fail(ctx, SW_EUSAGE,
                   "period '%s': expected a month (2026-11), an ISO week (2026-W45) or a day (2026-11-03)",
                   id);
  if (sscanf(id, "%4d-W%2d%n", &y, &a, &used) == 2 && (size_t)used == strlen(id) && strlen(id) == 8) {
    long long w1 = iso_week1_monday(y), next = iso_week1_monday(y + 1);
    long long nweeks = (next - w1) / 7;
    if (a < 1 || a > nweeks) return sw_fail(ctx, SW_EUSAGE, "period '%s': %d has no week %d", id, y, a);
    *start = (w1 + 7LL * (a - 1)) * 86400;
    *end = *start + 7 * 86400;
    *unit = SW_PERIOD_UNIT_WEEK;
    return SW_OK;
  }
  used = 0;
  if (sscanf(id, "%4d-%2d-%2d%n", &y, &a, &b, &used) == 3 && (size_t)used == strlen(id) && strlen(id) == 10) {
    long long t;
    char buf[32];
    snprintf(buf, sizeof buf, "%s", id);
    snprintf(buf + 10, sizeof buf - 10, "T00:00:00Z");
    if (sw_time_parse_utc(NULL, buf, &t, NULL) != SW_OK)
      return sw_fail(ctx, SW_EUSAGE, "period '%s': no such day", id);
    *start = t;
    *end = t + 86400;
    *unit = SW_PERIOD_UNIT_DAY;
    return SW_OK;
  }
  used = 0;
  if (sscanf(id, "%4d-%2d%n", &y, &a, &used) == 2 && (size_t)used == strlen(id) && strlen(id) == 7 &&
      a >= 1 && a <= 12 && y >= 1970) {
    *start = days_from_civil(y, (unsigned)a, 1) * 86400;
    *end = (a == 12 ? days_from_civil(y + 1, 1, 1) : days_from_civil(y, (unsigned)a + 1, 1)) * 86400;
    *unit = SW_PERIOD_UNIT_MONTH;
    return SW_OK;
  }
  return sw_fail(ctx, SW_EUSAGE,
                 "period '%s': expected a month (2026-11), an ISO week (2026-W45) or a day (2026-11-03)", id);
}

bool sw_baseline_is_period(const char *id) { return !strchr(id, ',') && !strstr(id, ".."); }

/* One element of a baseline list, [p, e): a period or a range "A..B". */
static sw_status_t baseline_part(sw_ctx_t *ctx, const char *id, const char *p, const char *e,
                                 sw_time_range_t *r) {
  char a[32], b[32];
  const char *dots = NULL;
  for (const char *q = p; q + 1 < e; q++)
    if (q[0] == '.' && q[1] == '.') {
      dots = q;
      break;
    }
  const char *ae = dots ? dots : e, *bs = dots ? dots + 2 : p;
  if (ae - p <= 0 || ae - p >= (long)sizeof a || e - bs <= 0 || e - bs >= (long)sizeof b)
    return sw_fail(ctx, SW_EUSAGE,
                   "baseline '%s': '%.*s' is not a period or a range of periods (2026-01..2026-12)", id,
                   (int)(e - p), p);
  snprintf(a, sizeof a, "%.*s", (int)(ae - p), p);
  snprintf(b, sizeof b, "%.*s", (int)(e - bs), bs);
  long long s0, e0, s1, e1;
  sw_period_unit_t u;
  if (sw_period_parse(ctx, a, &s0, &e0, &u) != SW_OK || sw_period_parse(ctx, b, &s1, &e1, &u) != SW_OK)
    return sw_fail_prefix(ctx, "baseline '%s'", id);
  if (e1 <= s0)
    return sw_fail(ctx, SW_EUSAGE, "baseline '%s': the range %s..%s ends before it starts", id, a, b);
  r->start_s = s0;
  r->end_s = e1;
  return SW_OK;
}

sw_status_t sw_baseline_parse(sw_ctx_t *ctx, const char *id, sw_time_range_t *r, size_t max, size_t *n) {
  *n = 0;
  if (!id || !id[0])
    return sw_fail(ctx, SW_EUSAGE, "baseline: empty, expected a period or a range of periods");
  if (strlen(id) >= 64) return sw_fail(ctx, SW_EUSAGE, "baseline '%.20s...': longer than 63 characters", id);
  for (const char *p = id;;) {
    const char *e = strchr(p, ',');
    if (!e) e = p + strlen(p);
    if (*n == max) return sw_fail(ctx, SW_EUSAGE, "baseline '%s': more than %zu periods or ranges", id, max);
    sw_status_t st = baseline_part(ctx, id, p, e, &r[*n]);
    if (st != SW_OK) return st;
    /* in order, and not overlapping: a passage counts once */
    size_t k = (*n)++;
    while (k > 0 && r[k - 1].start_s > r[k].start_s) {
      sw_time_range_t t = r[k - 1];
      r[k - 1] = r[k];
      r[k] = t;
      k--;
    }
    if (!*e) break;
    p = e + 1;
  }
  for (size_t k = 1; k < *n; k++)
    if (r[k].start_s < r[k - 1].end_s)
      return sw_fail(ctx, SW_EUSAGE, "baseline '%s': its periods overlap, expected each period once", id);
  return SW_OK;
}

void sw_period_id(long long t, sw_period_unit_t unit, char *buf, size_t n) {
  long long days = floor_div(t, 86400), y;
  unsigned m, d;
  civil_from_days(days, &y, &m, &d);
  if (unit == SW_PERIOD_UNIT_MONTH) {
    snprintf(buf, n, "%04lld-%02u", y, m);
  } else if (unit == SW_PERIOD_UNIT_DAY) {
    snprintf(buf, n, "%04lld-%02u-%02u", y, m, d);
  } else {
    long long yy = y + 1;
    while (days < iso_week1_monday(yy))
      yy--;
    long long w = (days - iso_week1_monday(yy)) / 7 + 1;
    snprintf(buf, n, "%04lld-W%02lld", yy, w);
  }
}

double sw_clock_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

sw_status_t sw_source_date(sw_ctx_t *ctx, long long *t, bool *set) {
  *set = false;
  *t = 0;
  const char *e = getenv("SOURCE_DATE_EPOCH");
  if (!e || !*e) return SW_OK;
  char *end;
  errno = 0;
  long long v = strtoll(e, &end, 10);
  if (errno || *end || v < 0 || v > 253402300799LL) /* up to 9999-12-31 */
    return sw_fail(ctx, SW_EUSAGE,
                   "SOURCE_DATE_EPOCH=\"%s\": expected seconds since 1970 (a non-negative integer)", e);
  *t = v;
  *set = true;
  return SW_OK;
}

sw_status_t sw_source_date_utc(sw_ctx_t *ctx, char *buf, size_t n, bool *set) {
  long long t;
  sw_status_t st = sw_source_date(ctx, &t, set);
  if (st == SW_OK && *set) sw_time_format_utc(t, buf, n);
  return st;
}
