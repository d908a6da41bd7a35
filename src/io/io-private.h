/* What the io module's files share and nothing else may use: the reader of
 * loggers' time stamps (stamp.c). */
#ifndef SW_IO_PRIVATE_H
#define SW_IO_PRIVATE_H

#include <stddef.h>

/* A parsed time stamp: whole seconds since 1970-01-01T00:00:00Z and the fraction
 * of a second, with the number of fraction digits the stamp had (its resolution). */
typedef struct io__stamp {
  long long s;
  double frac_s;
  unsigned frac_digits;
} io__stamp_t;

/* Parses [b, e) with fmt, strptime-like: %Y (4 digits), %y (2 digits, 1970-2069),
 * %m, %d, %H, %M, %S (1 or 2 digits), %b (Jan ... Dec, any case), %% and literal
 * characters; after %S a fraction of the second may follow, '.' or dec first. An
 * empty fmt reads ISO 8601: YYYY-MM-DD[T| ]HH:MM:SS[.fff][Z|+HH:MM|+HHMM|+HH].
 * zone_s (seconds east of UTC) applies unless the stamp carries its own zone. No
 * locale and no libc time calls: it runs once a sample. Returns 0, or -1 with the
 * offset of the first character that does not fit in *bad_at and what was
 * expected there in want (IO__WANT_MAX bytes). */
int io__stamp_parse(const char *b, const char *e, const char *fmt, char dec, int zone_s, io__stamp_t *out,
                    size_t *bad_at, char *want);
/* Size of the want buffer of io__stamp_parse. */
#define IO__WANT_MAX 96

#endif
