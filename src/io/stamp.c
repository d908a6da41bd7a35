/* Loggers' time stamps: a strptime-like reader of the few conversions their exports
 * use, and ISO 8601. Runs once a sample, so it calls no locale or time function of
 * libc (they take locks, and mktime/timegm depend on the process's TZ). */
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "io-private.h"

/* Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant, "chrono-Compatible
 * Low-Level Date Algorithms", days_from_civil). */
static long long days_from_civil(long long y, unsigned m, unsigned d) {
  y -= m <= 2;
  long long era = (y >= 0 ? y : y - 399) / 400;
  unsigned yoe = (unsigned)(y - era * 400);
  unsigned doy = (153 * (m + (m > 2 ? (unsigned)-3 : 9)) + 2) / 5 + d - 1;
  unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + (long long)doe - 719468;
}

/* 10000-01-01T00:00:00Z: stamps are refused from there on (and before 1970), as
 * start_utc is written YYYY-MM-DDTHH:MM:SSZ. */
#define STAMP_END_S 253402300800LL

static unsigned days_in_month(long long y, unsigned m) {
  static const unsigned n[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  return m == 2 && leap ? 29 : n[m - 1];
}

/* Reads min..max digits at *p (< e) into *v; returns 0 or -1. */
static int digits(const char **p, const char *e, int min, int max, int *v) {
  int n = 0, x = 0;
  while (*p < e && n < max && (unsigned)(**p - '0') < 10) {
    x = x * 10 + (**p - '0');
    (*p)++;
    n++;
  }
  if (n < min) return -1;
  *v = x;
  return 0;
}

/* The fraction of a second after the separator at *p ('.' or dec), if any. */
static int fraction(const char **p, const char *e, char dec, double *frac, unsigned *nd) {
  *frac = 0;
  *nd = 0;
  if (*p >= e || (**p != '.' && **p != dec)) return 0;
  const char *q = *p + 1;
  unsigned long long m = 0;
  double scale = 1;
  unsigned n = 0;
  while (q < e && (unsigned)(*q - '0') < 10) {
    if (n < 18) {
      m = m * 10 + (unsigned)(*q - '0');
      scale *= 10;
    }
    q++;
    n++;
  }
  if (n == 0) return -1;
  *frac = (double)m / scale;
  *nd = n < 18 ? n : 18;
  *p = q;
  return 0;
}

/* A zone designator at *p: Z, +HH:MM, +HHMM or +HH; *zone_s set, 1 when one was
 * there, 0 when none, -1 when malformed. */
static int zone(const char **p, const char *e, int *zone_s) {
  if (*p >= e) return 0;
  if (**p == 'Z') {
    (*p)++;
    *zone_s = 0;
    return 1;
  }
  if (**p != '+' && **p != '-') return 0;
  int sign = **p == '-' ? -1 : 1, h, m = 0;
  const char *q = *p + 1;
  if (digits(&q, e, 2, 2, &h)) return -1;
  if (q < e && *q == ':') {
    q++;
    if (digits(&q, e, 2, 2, &m)) return -1;
  } else if (q < e && (unsigned)(*q - '0') < 10) {
    if (digits(&q, e, 2, 2, &m)) return -1;
  }
  if (h > 18 || m > 59) return -1;
  *zone_s = sign * (h * 3600 + m * 60);
  *p = q;
  return 1;
}

static const char *const month_abbr[12] = {"jan", "feb", "mar", "apr", "may", "jun",
                                           "jul", "aug", "sep", "oct", "nov", "dec"};

/* Fields of a stamp as read. */
typedef struct fields {
  int y, mo, d, h, mi, se;
  double frac;
  unsigned nd;
  int zone_s;
  bool has_zone;
} fields_t;

#define FAIL(at, what)                                                                                       \
  do {                                                                                                       \
    *bad_at = (size_t)((at)-b);                                                                              \
    snprintf(want, IO__WANT_MAX, "%s", (what));                                                              \
    return -1;                                                                                               \
  } while (0)

static int read_iso(const char *b, const char *e, char dec, fields_t *f, size_t *bad_at, char *want) {
  const char *p = b;
  if (digits(&p, e, 4, 4, &f->y)) FAIL(p, "a 4-digit year (YYYY-MM-DDTHH:MM:SS)");
  if (p >= e || *p++ != '-') FAIL(p - 1, "'-' after the year");
  if (digits(&p, e, 2, 2, &f->mo)) FAIL(p, "a 2-digit month");
  if (p >= e || *p++ != '-') FAIL(p - 1, "'-' after the month");
  if (digits(&p, e, 2, 2, &f->d)) FAIL(p, "a 2-digit day");
  if (p >= e || (*p != 'T' && *p != ' ')) FAIL(p, "'T' between date and time");
  p++;
  if (digits(&p, e, 2, 2, &f->h)) FAIL(p, "2-digit hours");
  if (p >= e || *p++ != ':') FAIL(p - 1, "':' after the hours");
  if (digits(&p, e, 2, 2, &f->mi)) FAIL(p, "2-digit minutes");
  if (p >= e || *p++ != ':') FAIL(p - 1, "':' after the minutes");
  if (digits(&p, e, 2, 2, &f->se)) FAIL(p, "2-digit seconds");
  if (fraction(&p, e, dec, &f->frac, &f->nd)) FAIL(p, "digits of the fraction of a second");
  int z = zone(&p, e, &f->zone_s);
  if (z < 0) FAIL(p, "a zone Z, +HH:MM or +HHMM");
  f->has_zone = z == 1;
  if (p != e) FAIL(p, "the end of the stamp (or a zone Z, +HH:MM)");
  return 0;
}

static int read_format(const char *b, const char *e, const char *fmt, char dec, fields_t *f, size_t *bad_at,
                       char *want) {
  const char *p = b;
  for (const char *c = fmt; *c; c++) {
    if (*c != '%' || c[1] == '%') {
      if (*c == '%') c++;
      if (p >= e || *p != *c) {
        *bad_at = (size_t)(p - b);
        snprintf(want, IO__WANT_MAX, "'%c'", *c);
        return -1;
      }
      p++;
      continue;
    }
    c++;
    switch (*c) {
    case 'Y':
      if (digits(&p, e, 4, 4, &f->y)) FAIL(p, "a 4-digit year (%Y)");
      break;
    case 'y':
      if (digits(&p, e, 2, 2, &f->y)) FAIL(p, "a 2-digit year (%y)");
      f->y += f->y < 70 ? 2000 : 1900; /* records are after 1970: 70-99 are 19xx */
      break;
    case 'm':
      if (digits(&p, e, 1, 2, &f->mo)) FAIL(p, "a month number (%m)");
      break;
    case 'd':
      if (digits(&p, e, 1, 2, &f->d)) FAIL(p, "a day of the month (%d)");
      break;
    case 'H':
      if (digits(&p, e, 1, 2, &f->h)) FAIL(p, "hours (%H)");
      break;
    case 'M':
      if (digits(&p, e, 1, 2, &f->mi)) FAIL(p, "minutes (%M)");
      break;
    case 'S':
      if (digits(&p, e, 1, 2, &f->se)) FAIL(p, "seconds (%S)");
      if (fraction(&p, e, dec, &f->frac, &f->nd)) FAIL(p, "digits of the fraction of a second");
      break;
    case 'b': {
      int k = -1;
      if (e - p >= 3)
        for (int i = 0; i < 12 && k < 0; i++) {
          int same = 1;
          for (int j = 0; j < 3; j++)
            same &= (p[j] | 0x20) == month_abbr[i][j];
          if (same) k = i;
        }
      if (k < 0) FAIL(p, "a month name Jan ... Dec (%b)");
      f->mo = k + 1;
      p += 3;
      break;
    }
    default: FAIL(p, "a format of %Y %y %m %d %H %M %S %b (the dialect's time_format)");
    }
  }
  if (p != e) FAIL(p, "the end of the stamp (time_format)");
  return 0;
}

int io__stamp_parse(const char *b, const char *e, const char *fmt, char dec, int zone_s, io__stamp_t *out,
                    size_t *bad_at, char *want) {
  fields_t f = {1970, 1, 1, 0, 0, 0, 0, 0, zone_s, false};
  int rc = fmt[0] ? read_format(b, e, fmt, dec, &f, bad_at, want) : read_iso(b, e, dec, &f, bad_at, want);
  if (rc) return rc;
  *bad_at = 0;
  if (f.mo < 1 || f.mo > 12) {
    snprintf(want, IO__WANT_MAX, "a month from 1 to 12");
    return -1;
  }
  if (f.d < 1 || (unsigned)f.d > days_in_month(f.y, (unsigned)f.mo)) {
    snprintf(want, IO__WANT_MAX, "a day that the month has");
    return -1;
  }
  if (f.h > 23 || f.mi > 59 || f.se > 60) {
    snprintf(want, IO__WANT_MAX, "a time of day from 00:00:00 to 23:59:60");
    return -1;
  }
  long long t =
      days_from_civil(f.y, (unsigned)f.mo, (unsigned)f.d) * 86400 + f.h * 3600 + f.mi * 60 + f.se - f.zone_s;
  if (t < 0 || t >= STAMP_END_S) {
    snprintf(want, IO__WANT_MAX, "a time from 1970 to 9999 in UTC");
    return -1;
  }
  out->s = t;
  out->frac_s = f.frac;
  out->frac_digits = f.nd;
  return 0;
}
