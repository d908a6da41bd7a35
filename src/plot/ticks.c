/* Nice tick values (1-2-5 steps, log decades, colour bars) and their label texts. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot-private.h"

/* relative slack for floor/ceil of lo/step so 7.3/0.1 = 72.99999 does not add a tick */
#define TICK_EPS 1e-9

static const char MINUS[] = "\xe2\x88\x92"; /* U+2212 MINUS SIGN */

/* k * m * 10^e computed so that 0.1-steps give the shortest decimals (divide by 10^-e). */
static double tick_value(long long k, double m, int e) {
  double km = (double)k * m;
  return e >= 0 ? km * pow(10, e) : km / pow(10, -e);
}

/* floor and ceil that treat a quotient within rounding of an integer as that integer,
 * so 0.7/0.1 = 6.999999999999999 gives 7 and not a tick beyond the data */
static double snap_floor(double q) {
  double r = round(q);
  return fabs(q - r) <= TICK_EPS * fmax(1, fabs(q)) ? r : floor(q);
}
static double snap_ceil(double q) {
  double r = round(q);
  return fabs(q - r) <= TICK_EPS * fmax(1, fabs(q)) ? r : ceil(q);
}

sw_status_t sw_plot_ticks_nice(sw_ctx_t *ctx, double lo, double hi, size_t max_ticks, double *out, size_t cap,
                               size_t *n, double *step) {
  if (!isfinite(lo) || !isfinite(hi) || lo > hi)
    return sw_fail(ctx, SW_EDATA, "ticks: range [%g, %g] is not a finite increasing interval", lo, hi);
  if (max_ticks < 2)
    return sw_fail(ctx, SW_EDATA, "ticks: at most %zu ticks asked, need at least 2", max_ticks);
  if (lo == hi) {
    double m = lo != 0 ? pow(10, floor(log10(fabs(lo)))) : 1;
    lo -= m / 2;
    hi += m / 2;
  }
  /* ticks covering a range across zero are at least -s, 0, s */
  if (max_ticks == 2 && lo < 0 && hi > 0) max_ticks = 3;
  static const double mant[3] = {1, 2, 5};
  double raw = (hi - lo) / (double)(max_ticks - 1);
  int e = (int)floor(log10(raw)) - 1;
  for (int tries = 0; tries < 40; tries++, e++) {
    for (int j = 0; j < 3; j++) {
      double s = tick_value(1, mant[j], e);
      double i0 = snap_floor(lo / s), i1 = snap_ceil(hi / s);
      if (i1 - i0 + 1 > (double)max_ticks) continue;
      size_t cnt = (size_t)(i1 - i0) + 1;
      if (cnt > cap) return sw_fail(ctx, SW_EDATA, "ticks: %zu ticks do not fit in %zu", cnt, cap);
      for (size_t k = 0; k < cnt; k++) {
        out[k] = tick_value((long long)i0 + (long long)k, mant[j], e);
        if (out[k] == 0) out[k] = 0; /* no -0 */
      }
      *n = cnt;
      if (step) *step = s;
      return SW_OK;
    }
  }
  return sw_fail(ctx, SW_ENUMERIC, "ticks: no step found for [%g, %g]", lo, hi);
}

sw_status_t sw_plot_ticks_log(sw_ctx_t *ctx, double lo, double hi, size_t every, double *out, size_t cap,
                              size_t *n) {
  if (!isfinite(lo) || !isfinite(hi) || !(lo > 0) || lo > hi)
    return sw_fail(ctx, SW_EDATA, "log ticks: range [%g, %g] is not positive and increasing", lo, hi);
  if (every < 1) every = 1;
  double e = (double)every;
  double d0 = floor(log10(lo) + TICK_EPS), d1 = ceil(log10(hi) - TICK_EPS);
  if (d1 <= d0) d1 = d0 + 1;
  d0 = floor(d0 / e) * e;
  d1 = ceil(d1 / e) * e;
  size_t cnt = (size_t)((d1 - d0) / e) + 1;
  if (cnt > cap) return sw_fail(ctx, SW_EDATA, "log ticks: %zu decades do not fit in %zu", cnt, cap);
  for (size_t k = 0; k < cnt; k++)
    out[k] = pow(10, d0 + e * (double)k);
  *n = cnt;
  return SW_OK;
}

/* Replaces a leading '-' of s by U+2212. */
static void minus_fix(char *s, size_t n) {
  if (s[0] != '-') return;
  size_t len = strlen(s);
  if (len + 3 > n) return;
  memmove(s + 3, s + 1, len); /* includes the NUL */
  memcpy(s, MINUS, 3);
}

void sw_plot_tick_format(double v, double step, char *buf, size_t n) {
  if (!(step > 0) || !isfinite(v)) {
    snprintf(buf, n, "%g", v);
    return;
  }
  if (fabs(v) < step * 1e-6) {
    snprintf(buf, n, "0");
    return;
  }
  int e = (int)floor(log10(step) + TICK_EPS);
  /* exponent of the step's last digit: 0.25 -> -2, 2.5 -> -1, 5 -> 0, 1.5e7 -> 6 */
  int last = e;
  while (last > e - 12) {
    double q = step / pow(10, last);
    if (fabs(q - round(q)) <= 1e-6 * q) break;
    last--;
  }
  int mag = (int)floor(log10(fabs(v)) + TICK_EPS);
  if (e <= -5 || mag >= 6) {
    /* mantissa x 10^mag with the digits the step needs */
    double m = v / pow(10, mag);
    int dec = mag - last;
    if (dec < 0) dec = 0;
    if (dec > 6) dec = 6;
    char mb[48], eb[16];
    snprintf(mb, sizeof mb, "%.*f", dec, m);
    minus_fix(mb, sizeof mb);
    snprintf(eb, sizeof eb, "%d", mag);
    minus_fix(eb, sizeof eb);
    snprintf(buf, n, "%s×10<sup>%s</sup>", mb, eb);
    return;
  }
  int dec = last < 0 ? -last : 0;
  snprintf(buf, n, "%.*f", dec, v);
  minus_fix(buf, n);
}

void plot_log_format(int decade, char *buf, size_t n) {
  if (decade >= -3 && decade <= 4) {
    snprintf(buf, n, "%.*f", decade < 0 ? -decade : 0, pow(10, decade));
    return;
  }
  char eb[16];
  snprintf(eb, sizeof eb, "%d", decade);
  minus_fix(eb, sizeof eb);
  snprintf(buf, n, "10<sup>%s</sup>", eb);
}

/* ---- colour bar ticks (the 3-D render's strain bar) ---- */

/* Decimals that print v exactly (to 1e-9 relative), from lo up to hi. */
static int decimals_for(double v, int lo, int hi) {
  for (int d = lo; d < hi; d++) {
    char b[64];
    snprintf(b, sizeof b, "%.*f", d, v);
    if (fabs(strtod(b, NULL) - v) <= 1e-9 * fmax(1.0, fabs(v))) return d;
  }
  return hi;
}

/* "%.*f" (at most 27 bytes) with a typographic minus and no "-0": plain text. */
static void bar_format(char *buf, size_t n, double v, int dec) {
  char b[28];
  snprintf(b, sizeof b, "%.*f", dec, v);
  if (b[0] == '-' && strtod(b, NULL) == 0) memmove(b, b + 1, strlen(b));
  snprintf(buf, n, "%s", b);
  minus_fix(buf, n);
}

size_t sw_plot_ticks_bar(double lo, double hi, double *values, char *labels, size_t label_n, size_t cap) {
  /* steps of 1, 2 or 5 × 10^k giving about five intervals */
  double raw = (hi - lo) / 5, e = pow(10.0, floor(log10(raw))), q = raw / e;
  double step = (q < 1.5 ? 1 : q < 3 ? 2 : q < 7 ? 5 : 10) * e;
  int dec = (int)fmax(0.0, -floor(log10(step) + TICK_EPS));
  size_t n = 0;
  int d_lo = decimals_for(lo, dec, dec + 2), d_hi = decimals_for(hi, dec, dec + 2);
  values[n] = lo;
  bar_format(labels + n * label_n, label_n, lo, d_lo);
  n++;
  /* inner ticks, kept clear of the end labels by a third of a step */
  for (double k = ceil(lo / step); n + 1 < cap; k++) {
    double v = k * step;
    if (v > hi - step / 3) break;
    if (v < lo + step / 3) continue;
    values[n] = v;
    bar_format(labels + n * label_n, label_n, v, dec);
    n++;
  }
  values[n] = hi;
  bar_format(labels + n * label_n, label_n, hi, d_hi);
  return n + 1;
}
